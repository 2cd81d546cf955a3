// End-to-end test: an exercise that forbids revealing (`reveal = false`) shows none of
// its asked steps' solutions until the student has answered them, in real (headless)
// Chromium.
//
//   trunk build --release && node scripts/postbuild.mjs dist && node tests/e2e/integrity.mjs dist
//
// The solutions are read first from the page in free practice (the paper's R-R, which
// shows every step): each asked step's MathML, LaTeX and MATLAB text, multiplied out as
// the paper does and simplified, with the joints' names and with their labels; the
// simplified r_1M must be eq. (8). Then a homework copy of the shipped rr-paper exercise
// (reveal = false), served beside the page, is opened: in every rendering and naming, no
// text node, attribute or MathML element holds any of those solutions, nor eq. (8) as the
// companion note writes it; the export buttons are disabled with the reason shown. The
// student types T_12 correctly: its result may then appear (the Symbolic section lists
// it), the other steps stay hidden. Screenshot: tests/e2e/artifacts/integrity-homework.png.

import { mkdir, readFile } from 'node:fs/promises';
import path from 'node:path';

import { STEPS, assertAccepted, cellLabel, openStep } from './paper_rr.mjs';
import { check, distFromArgs, repo, run, serve, watchProblems, withBrowser } from './support.mjs';
import { showPanel } from './panels.mjs';

const artifacts = path.join(repo, 'tests', 'e2e', 'artifacts');
const ASKED = ['T_12', 'T_23[1]', 'T_23[2]', 'T_23', 'T_13', 'r_1M'];
const RENDERINGS = ['expanded', 'simplified'];

const squash = (s) => s.replace(/\s+/g, '');

/** Sets the Symbolic section's rendering and naming. */
async function choose(page, rendering, labels) {
  await showPanel(page, 'symbolic');
  await page.getByTestId(`rendering-${rendering}`).check();
  const box = page.getByTestId('use-labels');
  if (labels) await box.check();
  else await box.uncheck();
}

/** Every rendering of each asked step, from the Symbolic section of free practice. */
async function solutions(page) {
  const out = [];
  for (const rendering of RENDERINGS) {
    for (const labels of [false, true]) {
      await choose(page, rendering, labels);
      const found = await page.evaluate((names) => {
        const of = (id) => document.querySelector(`[data-testid="${CSS.escape(id)}"]`);
        return names.map((name) => {
          const math = of(`sym-${name}`);
          const matlab = of(`matlab-${name}`);
          return {
            name,
            mathml: math?.querySelector('math')?.textContent ?? null,
            latex: matlab?.previousElementSibling?.textContent ?? null,
            matlab: matlab?.textContent ?? null,
          };
        });
      }, ASKED);
      for (const f of found) {
        for (const form of ['mathml', 'latex', 'matlab']) {
          check(f[form], `free practice shows no ${form} for ${f.name} (${rendering}, labels ${labels})`);
          out.push({ step: f.name, what: `${f.name} ${form} ${rendering}${labels ? ' labels' : ''}`, text: f[form] });
        }
      }
    }
  }
  return out;
}

/** What the page holds as text: every text node, every attribute, every MathML element. */
async function pageText(page) {
  return page.evaluate(() => {
    const parts = [document.documentElement.textContent];
    for (const el of document.querySelectorAll('*')) {
      for (const a of el.attributes) parts.push(a.value);
      if (el.value) parts.push(el.value);
    }
    const maths = [...document.querySelectorAll('math')].map((m) => m.textContent);
    return { all: parts.join('\n'), maths };
  });
}

/** Fails if the page shows a solution of one of `hidden` (by step name). */
async function assertHidden(page, truth, hidden, when) {
  const { all, maths } = await pageText(page);
  const squashed = squash(all);
  const mathSet = new Set(maths.map(squash));
  for (const { step, what, text } of truth) {
    if (!hidden.includes(step)) continue;
    const t = squash(text);
    check(!squashed.includes(t), `${when}: the page shows ${what}: ${text.slice(0, 80)}`);
    check(!mathSet.has(t), `${when}: a MathML element shows ${what}`);
  }
  // Eq. (8) as the companion note writes it.
  check(!all.includes('cos(φ2+φ3)'), `${when}: the page writes r_1M out as eq. (8)`);
}

async function main() {
  const dist = await distFromArgs('node tests/e2e/integrity.mjs <dist directory>');
  await mkdir(artifacts, { recursive: true });
  const shipped = await readFile(path.join(repo, 'exercises', 'rr-paper.toml'), 'utf8');
  check(/^reveal = true$/m.test(shipped), 'exercises/rr-paper.toml no longer says reveal = true');
  const homework = shipped.replace(/^reveal = true$/m, 'reveal = false');
  const { server, url } = await serve(dist, { extra: { 'homework/rr-paper.toml': homework } });
  try {
    await withBrowser(async (context) => {
      const page = context.pages()[0] || (await context.newPage());
      const problems = watchProblems(page);

      // The solutions, from free practice on the same model.
      await page.goto(url, { waitUntil: 'load' });
      await page.getByTestId('sym-r_1M').waitFor({ state: 'attached', timeout: 20000 });
      const truth = await solutions(page);
      const r1m = truth.find((s) => s.what === 'r_1M matlab simplified');
      // Eq. (8): r_1M = (l2 + l3)·[cos(φ2 + φ3), sin(φ2 + φ3), 0, 1]ᵀ.
      check(
        /\(l2 ?\+ ?l3\)\*cos\(phi2 ?\+ ?phi3\)/.test(r1m.text) && /\(l2 ?\+ ?l3\)\*sin\(phi2 ?\+ ?phi3\)/.test(r1m.text),
        `free practice's simplified r_1M is not eq. (8): ${r1m.text}`,
      );
      console.log(`free practice: ${truth.length} renderings of the ${ASKED.length} asked steps`);

      // The homework.
      await page.goto(`${url}?exercise=homework/rr-paper.toml`, { waitUntil: 'load' });
      await page.getByTestId('wb-progress').waitFor({ timeout: 20000 });
      // v_1M is not asked: the Symbolic section is drawn when it is there.
      await page.getByTestId('sym-v_1M').waitFor({ state: 'attached', timeout: 10000 });
      check((await page.getByTestId('wb-reveal-step').count()) === 0, 'the homework offers to reveal a step');
      for (const rendering of RENDERINGS) {
        for (const labels of [false, true]) {
          await choose(page, rendering, labels);
          await assertHidden(page, truth, ASKED, `homework, ${rendering}, labels ${labels}`);
        }
      }
      const note = (await page.getByTestId('symbolic-hidden').textContent()).trim();
      check(ASKED.every((n) => note.includes(n)), `the Symbolic section does not name the steps it holds back: "${note}"`);
      console.log('homework: no asked step in any text, attribute or MathML element, in every rendering');

      await showPanel(page, 'exports');
      for (const id of ['export-matlab', 'export-python']) {
        check(await page.getByTestId(id).isDisabled(), `homework: ${id} is not disabled`);
      }
      const why = page.getByTestId('export-withheld');
      check(await why.isVisible(), 'homework: no line says why the scripts cannot be saved');
      console.log(`homework: export buttons disabled: "${(await why.textContent()).trim()}"`);
      await page.screenshot({ path: path.join(artifacts, 'integrity-homework.png'), fullPage: true });

      // T_12 answered correctly: its result may appear; the others stay hidden.
      const [, t12] = STEPS.find(([n]) => n === 'T_12');
      await openStep(page, 'T_12');
      for (let i = 0; i < t12.length; i++) {
        await page.getByLabel(cellLabel('T_12', t12.length, i), { exact: true }).fill(t12[i]);
      }
      await page.getByTestId('wb-check').click();
      await assertAccepted(page, 'T_12', 16);
      await page.getByTestId('sym-T_12').waitFor({ state: 'attached', timeout: 10000 });
      await choose(page, 'expanded', true);
      const { all } = await pageText(page);
      const t12Text = truth.find((s) => s.what === 'T_12 matlab expanded labels').text;
      check(squash(all).includes(squash(t12Text)), 'T_12 answered: the Symbolic section does not show it');
      const rest = ASKED.filter((n) => n !== 'T_12');
      for (const rendering of RENDERINGS) {
        for (const labels of [false, true]) {
          await choose(page, rendering, labels);
          await assertHidden(page, truth, rest, `T_12 answered, ${rendering}, labels ${labels}`);
        }
      }
      await showPanel(page, 'exports');
      check(await page.getByTestId('export-python').isDisabled(), 'T_12 answered: export is enabled with steps left');
      console.log('T_12 answered: it appears in the Symbolic section, the other five stay hidden');
      check(problems.length === 0, `problems:\n  ${problems.join('\n  ')}`);
    });
  } finally {
    server.close();
  }
}

run(main, 'integrity');
