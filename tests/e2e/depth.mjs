// End-to-end test of the checker's deeper feedback on the page, in real (headless) Chromium.
//
//   trunk build --release && node tests/e2e/depth.mjs dist
//
// On the paper's R-R arm (rr-paper) with the joints' labels: a T_12 with its rotation
// transposed (wrong), then a T_13 multiplied correctly from it: T_13 is its own state in
// the list of steps (≈ "consistent", not ✗) and its summary says "Consistent with your
// T_12."; the finding names T_12. Then T_12 typed with the statement's display name φ2 is
// accepted; an unknown symbol (ψ1) makes its cell unreadable with how to write it, not ✗,
// and the step says nothing about the rotation block; the velocity without the chain
// rule's factor is diagnosed on its cell; in Slovak and Ukrainian that slip and the
// position given for the velocity are said in the reader's language, as the catalogue
// writes them. A textbook's r_1M (l2·cos q1 + l3·cos(q1 + q2): T_23's two matrices the
// other way round) is named as that product. Any console or page error fails the test.
// Screenshots: tests/e2e/artifacts/depth-*.png at 1280×800 and 390×844.

import { mkdir, readFile } from 'node:fs/promises';
import path from 'node:path';

import { STEPS, assertAccepted, cellLabel, openStep } from './paper_rr.mjs';
import { check, distFromArgs, repo, run, serve, text, waitForText, watchProblems, withBrowser } from './support.mjs';

const artifacts = path.join(repo, 'tests', 'e2e', 'artifacts');

const LAST_ROWS = ['0', '0', '1', '0', '0', '0', '0', '1'];
const T12_TRANSPOSED = ['cos(q1)', 'sin(q1)', '0', '0', '-sin(q1)', 'cos(q1)', '0', '0', ...LAST_ROWS];
// T_13 = (the transposed T_12)·T_23: the angle q1 − q2.
const T13_FROM_WRONG = [
  'cos(q1-q2)', 'sin(q1-q2)', '0', 'l2*cos(q1-q2)',
  '-sin(q1-q2)', 'cos(q1-q2)', '0', '-l2*sin(q1-q2)',
  ...LAST_ROWS,
];

async function fill(page, name, cells) {
  await openStep(page, name);
  for (let i = 0; i < cells.length; i++) {
    await page.getByLabel(cellLabel(name, cells.length, i), { exact: true }).fill(cells[i]);
  }
  await page.getByLabel(cellLabel(name, cells.length, cells.length - 1), { exact: true }).press('Enter');
}

async function status(page, name) {
  return page.getByTestId(`wb-go-${name}`).getAttribute('data-status');
}

/** The `one` (or only) form of `key` in the catalogue section `depth` of `language`. */
async function catalogued(language, key) {
  const file = await readFile(path.join(repo, 'src', 'i18n', language, 'depth.toml'), 'utf8');
  const line = file.split('\n').find((l) => l.startsWith(`${key} = `));
  if (!line) throw new Error(`no ${key} in src/i18n/${language}/depth.toml`);
  return line.match(/(?:one = )?"([^"]*)"/)[1];
}

/** The page writes a diagnosis as a sentence: its first letter upper case. */
const sentence = (s) => s.charAt(0).toUpperCase() + s.slice(1);

/** In Slovak and Ukrainian the page says the derivative slips in the reader's language. */
async function inOtherLanguages(context, url) {
  for (const language of ['sk', 'uk']) {
    const page = await context.newPage();
    const problems = watchProblems(page);
    await page.setViewportSize({ width: 1280, height: 800 });
    await page.goto(`${url}?lang=${language}`, { waitUntil: 'load' });
    await page.getByTestId('wb-progress').waitFor({ timeout: 20000 });
    await page.getByTestId('wb-labels').check();
    const said = [];
    for (const [cells, key, fill_in] of [
      [['-(l2+l3)*sin(q1+q2)', '(l2+l3)*(q1_dot+q2_dot)*cos(q1+q2)', '0', '0'], 'chain_factor_missing', { factors: '(q1_dot + q2_dot)' }],
      [['(l2+l3)*cos(q1+q2)', '(l2+l3)*sin(q1+q2)', '0', '0'], 'not_differentiated', { step: 'r_1M' }],
    ]) {
      let expected = await catalogued(language, key);
      for (const [name, value] of Object.entries(fill_in)) expected = expected.replace(`{${name}}`, value);
      // The cells' labels are in the reader's language: found by their place instead.
      await openStep(page, 'v_1M');
      const inputs = page.getByTestId(/^wb-cell-\d+$/).locator('input');
      for (let i = 0; i < cells.length; i++) await inputs.nth(i).fill(cells[i]);
      await inputs.nth(cells.length - 1).press('Enter');
      // Said of the whole step when it explains the entries (then they refer to it), else
      // of the entry.
      const where = key === 'not_differentiated' ? 'wb-step-diagnoses' : 'wb-message-0';
      await waitForText(page, where, sentence(expected), `${language}: v_1M with ${key}`);
      if (key === 'not_differentiated') await page.getByTestId('wb-explained').waitFor();
      said.push(sentence(expected));
    }
    await page.locator('section.workbench').screenshot({ path: path.join(artifacts, `depth-4-${language}.png`) });
    check(problems.length === 0, `in ${language}:\n  ${problems.join('\n  ')}`);
    console.log(`${language}: ${said.map((s) => `"${s}"`).join(', ')}`);
    await page.close();
  }
}

async function main() {
  const dist = await distFromArgs('node tests/e2e/depth.mjs <dist directory>');
  await mkdir(artifacts, { recursive: true });
  const { server, url } = await serve(dist);
  try {
    await withBrowser(async (context) => {
      const page = context.pages()[0] || (await context.newPage());
      const problems = watchProblems(page);
      await page.setViewportSize({ width: 1280, height: 800 });
      await page.goto(url, { waitUntil: 'load' });
      await page.getByTestId('wb-progress').waitFor({ timeout: 20000 });
      await page.getByTestId('wb-labels').check();

      // Error carried forward: T_13 from the student's own wrong T_12.
      await fill(page, 'T_12', T12_TRANSPOSED);
      await waitForText(page, 'wb-summary', '14 of 16', 'T_12 with its rotation transposed');
      check((await status(page, 'T_12')) === 'not correct yet', `T_12 is "${await status(page, 'T_12')}"`);
      await fill(page, 'T_23', STEPS.find(([n]) => n === 'T_23')[1]);
      await assertAccepted(page, 'T_23', 16);
      await fill(page, 'T_13', T13_FROM_WRONG);
      await waitForText(page, 'wb-summary', 'Consistent with your T_12.', 'T_13 from the wrong T_12');
      const summaryClass = await page.getByTestId('wb-summary').getAttribute('class');
      check(summaryClass.includes('wb-consistent'), `T_13's summary is drawn as "${summaryClass}", not as consistent`);
      await waitForText(page, 'wb-step-diagnoses', 'Follows correctly from your T_12, which is wrong.', 'T_13 names T_12');
      check((await status(page, 'T_13')) === 'consistent', `T_13 is "${await status(page, 'T_13')}" in the list, not consistent`);
      const icon = ((await page.getByTestId('wb-go-T_13').locator('.wb-icon').textContent()) || '').trim();
      check(icon === '≈', `T_13's icon is "${icon}", not ≈`);
      await page.locator('section.workbench').screenshot({ path: path.join(artifacts, 'depth-1-consistent.png') });
      console.log('T_13 from the wrong T_12: ≈ "Consistent with your T_12."');

      // The statement's names: φ2 is accepted; ψ1 is unreadable, with how to write it.
      const withPhi = [...STEPS[0][1]];
      withPhi[0] = 'cos(φ2)';
      await fill(page, 'T_12', withPhi);
      await assertAccepted(page, 'T_12', 16);
      console.log('T_12 with cos(φ2): accepted');
      const withPsi = [...STEPS[0][1]];
      withPsi[0] = 'cos(ψ1)';
      await fill(page, 'T_12', withPsi);
      await waitForText(page, 'wb-message-0', "'ψ1' is not a symbol of this chain", 'the cell with ψ1');
      const mark = await text(page, 'wb-mark-0');
      check(mark !== '✗' && mark !== '✓', `the cell with ψ1 is marked "${mark}", as if it were read`);
      const findings = await text(page, 'wb-step-diagnoses');
      check(!findings.includes('rotation'), `with ψ1 unread the step still claims "${findings}"`);
      console.log(`cos(ψ1): "${await text(page, 'wb-message-0')}", no claim about the rotation block`);

      // The velocity without the chain rule's factor, on its cell.
      await fill(page, 'v_1M', ['-(l2+l3)*sin(q1+q2)', '(l2+l3)*(q1_dot+q2_dot)*cos(q1+q2)', '0', '0']);
      await waitForText(
        page,
        'wb-message-0',
        'The factor (q1_dot + q2_dot) of the chain rule is missing',
        'v_1M without the chain rule',
      );
      await page.locator('section.workbench').screenshot({ path: path.join(artifacts, 'depth-2-chain-rule.png') });
      console.log('v_1M without (q1_dot + q2_dot): said on its cell');

      // A textbook's R-R translates before it turns: its r_1M is the paper's product
      // with T_23's two matrices the other way round, and the step says which.
      await fill(page, 'r_1M', ['l2*cos(q1) + l3*cos(q1+q2)', 'l2*sin(q1) + l3*sin(q1+q2)', '0', '1']);
      await waitForText(
        page,
        'wb-step-diagnoses',
        'This is T_12·T_Z1(l2)·T_Z6(q2)·r_3M: the order of the product is reversed.',
        "a textbook's r_1M",
      );
      await page.locator('section.workbench').screenshot({ path: path.join(artifacts, 'depth-5-within-t23.png') });
      console.log(`a textbook's r_1M: "${await text(page, 'wb-step-diagnoses')}"`);
      await page.setViewportSize({ width: 390, height: 844 });
      await page.locator('section.workbench').screenshot({ path: path.join(artifacts, 'depth-3-phone.png') });

      check(problems.length === 0, `during the test:\n  ${problems.join('\n  ')}`);
      await inOtherLanguages(context, url);
      console.log('depth e2e: all checks passed');
    });
  } finally {
    server.close();
  }
}

run(main, 'depth e2e');
