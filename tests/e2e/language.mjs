// End-to-end test of the page's languages in real (headless) Chromium.
//
//   trunk build --release && node scripts/postbuild.mjs dist && node tests/e2e/language.mjs dist
//
// Reads the page's own catalogues (chainlab.js's messages(), the texts the page is built
// from), then for Slovak and Ukrainian: switches the page with its language select,
// opens the chain editor, checks an empty and a wrong step in the workbench, and scans
// every text node and every title, aria-label, placeholder and alt of the page for an
// English text of the catalogue (one whose translation differs) or a bare catalogue key.
// Content written in another language is marked so (a chain file's title and description
// where it gives none in the page's language: `lang="en"`) and skipped; the built-in
// models' own Slovak and Ukrainian titles are checked. A reload keeps the language; switching back gives English again.
// Screenshots go to tests/e2e/artifacts/language-*.png.

import { mkdir } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { animationFrames, check, distFromArgs, run, serve, waitForText, watchProblems, withBrowser } from './support.mjs';
import { showPanel } from './panels.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const artifacts = path.join(here, 'artifacts');
const SECTIONS = ['common', 'page', 'exercise', 'time', 'figures', 'results', 'workbench', 'check', 'editor', 'teach', 'lms', 'layout', 'depth', 'variants', 'steps', 'urdf', 'view', 'author', 'ux7', 'split', 'hand_in'];

/** Every text of an entry (a string, or a counted message's forms). */
const forms = (entry) => (typeof entry === 'string' ? [entry] : Object.values(entry));

/**
 * What must not be seen on a page in another language: the English texts whose
 * translation differs, as whole texts (no placeholder) or as their longer fixed pieces
 * (the words between placeholders).
 */
function englishTells(en, other) {
  const whole = new Set();
  const pieces = new Set();
  for (const [key, entry] of Object.entries(en)) {
    const translated = new Set(forms(other[key]));
    for (const text of forms(entry)) {
      if (translated.has(text)) continue;
      const parts = text.split(/\{[a-z_]+\}/);
      if (parts.length === 1) {
        if (/[a-z]{3}/i.test(text)) whole.add(text.trim());
      } else {
        for (const p of parts) {
          const piece = p.trim();
          // Only pieces of several words are telling ("the order of the product").
          if (piece.length >= 12 && /[a-z]{3}/i.test(piece) && piece.includes(' ')) pieces.add(piece);
        }
      }
    }
  }
  return { whole: [...whole], pieces: [...pieces] };
}

/** Every text a reader meets on the page, skipping parts marked as in another language. */
async function pageTexts(page, language) {
  return page.evaluate((language) => {
    const out = [];
    const foreign = (el) => {
      const marked = el.closest('[lang]');
      return marked && marked !== document.documentElement && marked.getAttribute('lang') !== language;
    };
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const el = n.parentElement;
      if (!el || el.closest('script, style, math, pre, code, .math') || foreign(el)) continue;
      const t = n.textContent.trim();
      if (t) out.push({ where: el.tagName.toLowerCase() + (el.dataset.testid ? `[${el.dataset.testid}]` : ''), text: t });
    }
    for (const el of document.body.querySelectorAll('[title], [aria-label], [placeholder], [alt]')) {
      if (foreign(el)) continue;
      for (const a of ['title', 'aria-label', 'placeholder', 'alt']) {
        const v = el.getAttribute(a);
        if (v && v.trim()) out.push({ where: `${el.tagName.toLowerCase()}@${a}`, text: v.trim() });
      }
    }
    return out;
  }, language);
}

async function main() {
  const dist = await distFromArgs('node tests/e2e/language.mjs <dist directory>');
  await mkdir(artifacts, { recursive: true });
  const { server, url } = await serve(dist);
  try {
    await withBrowser(async (context) => {
      const page = context.pages()[0] || (await context.newPage());
      const problems = watchProblems(page);
      await page.goto(url, { waitUntil: 'load' });
      const select = page.locator('[data-testid="language"]');
      await select.waitFor({ timeout: 20000 });

      const catalogues = await page.evaluate(async () => {
        const m = await import('./chainlab.js');
        await m.default();
        return { en: m.messages('en'), sk: m.messages('sk'), uk: m.messages('uk') };
      });
      const keys = Object.keys(catalogues.en);
      check(keys.length > 300, `the English catalogue has only ${keys.length} messages`);
      for (const l of ['sk', 'uk']) {
        const missing = keys.filter((k) => !(k in catalogues[l]));
        check(missing.length === 0, `${l} lacks ${missing.join(', ')}`);
      }
      const keyPattern = new RegExp(`^(${SECTIONS.join('|')})\\.[a-z0-9_]+(\\.[a-z0-9_]+)*$`);

      for (const [language, heading, check_label, model_title] of [
        ['sk', 'Pracovná plocha', 'Skontrolovať krok', 'Manipulátor R-R, ako v článku'],
        ['uk', 'Робоче поле', 'Перевірити крок', 'Маніпулятор R-R, як у статті'],
      ]) {
        await select.selectOption(language);
        await page.waitForFunction((l) => document.documentElement.lang === l, language, { timeout: 5000 });
        await waitForText(page, 'wb-check', check_label, `the workbench's check button in ${language}`);
        // Open the parts that are closed at first, and make the workbench say something.
        await showPanel(page, 'editor');
        await showPanel(page, 'chain');
        await showPanel(page, 'work');
        await page.getByTestId('wb-check').click();
        await page.getByTestId('wb-summary').waitFor({ timeout: 5000 });
        await page.locator('[data-testid="wb-cell-1"] input').fill('sin(q1');
        await page.getByTestId('wb-check').click();
        // The check of the unreadable entry is shown, in this language, before the page's
        // texts are read for English: the cell's spoken verdict is the catalogue's.
        const unreadable = catalogues[language]['workbench.verdict.unreadable'];
        check(unreadable && unreadable !== catalogues.en['workbench.verdict.unreadable'], `${language} has no own word for "unreadable"`);
        await waitForText(page, 'wb-verdict-1', unreadable, `the unreadable entry's verdict in ${language}`, 5000);
        await animationFrames(page, 2);
        await page.screenshot({ path: path.join(artifacts, `language-${language}.png`), fullPage: true });

        const tells = englishTells(catalogues.en, catalogues[language]);
        const found = [];
        for (const { where, text } of await pageTexts(page, language)) {
          if (keyPattern.test(text)) found.push(`${where}: the bare key "${text}"`);
          if (tells.whole.includes(text)) found.push(`${where}: "${text}"`);
          for (const piece of tells.pieces) {
            if (text.includes(piece)) found.push(`${where}: "${text}" (English "${piece}")`);
          }
        }
        check(found.length === 0, `English left on the ${language} page:\n  ${[...new Set(found)].join('\n  ')}`);
        check(
          (await page.locator('#wb-heading').textContent()).trim() === heading,
          `the workbench heading is not "${heading}" in ${language}`,
        );
        // The model file's own translation of its title, marked with its language.
        await waitForText(page, 'model-title', model_title, `the model's title in ${language}`);
        check(
          (await page.getByTestId('model-title').getAttribute('lang')) === language,
          `the model's title is not marked lang="${language}"`,
        );
        console.log(`${language}: no English text of the catalogue on the page (${tells.whole.length + tells.pieces.length} looked for)`);

        // The choice is remembered.
        await page.reload({ waitUntil: 'load' });
        await select.waitFor({ timeout: 20000 });
        await page.waitForFunction((l) => document.documentElement.lang === l, language, { timeout: 10000 });
        check((await select.inputValue()) === language, `after a reload the language is ${await select.inputValue()}, not ${language}`);
        await waitForText(page, 'wb-check', check_label, `the check button after a reload in ${language}`);
      }

      await select.selectOption('en');
      await waitForText(page, 'wb-check', 'Check the step', 'the check button back in English');
      check((await page.locator('#wb-heading').textContent()).trim() === 'Workbench', 'the heading is not English again');
      check(problems.length === 0, `problems:\n  ${problems.join('\n  ')}`);
      console.log('language: en → sk → uk → en, remembered across reloads');
    });
  } finally {
    server.close();
  }
}

run(main, 'language');
