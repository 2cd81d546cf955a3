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
//
// Then a numeric homework (reveal = false) on the same model asks r_1M@2.5 and v_1M@2.5,
// its answer key from `chainlab variant`: at t = 2.5 s no text, attribute or field holds
// those numbers (as the numbers panel writes them, or to 4 significant digits); the
// panel shows dashes for r_1M and v_1M, the position and velocity figures are kept back
// with a note (no canvas, so no drawn curve nor marker layout), the trajectory's CSV is
// not offered and says why, and the export scripts are disabled. r_1M@2.5 answered: the
// panel shows the key's r_1M, Fig. 4 is drawn, v_1M and its figure and the CSV stay
// kept back. v_1M@2.5 answered: the CSV is offered, and its row at t = 2.5 holds the key.
// Screenshot: tests/e2e/artifacts/integrity-numeric.png.

import { execFileSync } from 'node:child_process';
import { mkdir, mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';

import { STEPS, assertAccepted, cellLabel, openStep } from './paper_rr.mjs';
import { check, distFromArgs, repo, run, serve, text, watchProblems, withBrowser } from './support.mjs';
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

/** The numeric homework: r_1M and v_1M of the paper's R-R at 2.5 s, not revealable. */
const NUMERIC = `chainlab-exercise = 1
title = "R-R: the numbers of M at 2.5 s"
model = "rr-paper"
steps = ["r_1M@2.5", "v_1M@2.5"]
reveal = false
statement = "Give r_1M and v_1M at t = 2.5 s, to 4 significant digits."
`;

/** The numeric homework's answer key, from the command line. */
async function numericKey() {
  const dir = await mkdtemp(path.join(tmpdir(), 'chainlab-integrity-'));
  try {
    const file = path.join(dir, 'numeric.toml');
    await writeFile(file, NUMERIC);
    const out = execFileSync(
      'cargo',
      ['run', '--quiet', '--bin', 'chainlab', '--', 'variant', file, '--student', 'anyone', '--format', 'json'],
      { cwd: repo, encoding: 'utf8' },
    );
    return JSON.parse(out).key;
  } finally {
    await rm(dir, { recursive: true, force: true });
  }
}

/** Types `numbers` into the grid of numeric step `name` and checks it. */
async function answerNumbers(page, name, numbers) {
  await showPanel(page, 'work');
  await page.getByTestId(`wb-go-${name}`).click();
  for (let i = 0; i < numbers.length; i++) {
    await page.getByTestId(`wb-cell-${i}`).locator('input').fill(String(numbers[i]));
  }
  await page.getByTestId('wb-check').click();
  await page.waitForFunction(
    (n) => document.querySelector(`[data-testid="wb-go-${CSS.escape(n)}"]`)?.dataset.status === 'correct',
    name,
    { timeout: 10000 },
  );
}

/** Fails if the page holds any of `numbers` as the panel writes them or to 4 digits. */
async function assertNumbersHidden(page, numbers, when) {
  const { all } = await pageText(page);
  for (const x of numbers) {
    if (Math.abs(x) < 1e-9 || x === 1) continue; // 0 and the homogeneous 1 say nothing
    for (const form of [x.toFixed(6), x.toPrecision(4)]) {
      const at = all.indexOf(form);
      check(at < 0, `${when}: the page holds ${form}, an entry of the answer: …${all.slice(Math.max(0, at - 120), at + 40)}…`);
    }
  }
}

/** The numeric homework: nothing of r_1M or v_1M at 2.5 s until each is answered. */
async function numericHomework(page, url, key) {
  const r = key['r_1M@2.5'];
  const v = key['v_1M@2.5'];
  check(r?.length === 4 && v?.length === 4, `the key has no r_1M@2.5 and v_1M@2.5: ${JSON.stringify(key)}`);
  await page.goto(`${url}?exercise=homework/numeric.toml`, { waitUntil: 'load' });
  await page.getByTestId('wb-progress').waitFor({ timeout: 20000 });
  // The numbers panel, loaded when first shown: what it keeps back is checked below.
  await showPanel(page, 'chain');
  const field = page.getByLabel('t [s]', { exact: true });
  await field.fill('2.5');
  await page.waitForFunction(() => Number(document.querySelector('[data-testid="results-t"]')?.textContent) === 2.5, null, {
    timeout: 5000,
  });
  await page.getByTestId('show-velocity').check();
  await page.getByTestId('figure-withheld-velocity').waitFor({ timeout: 5000 });
  await page.getByTestId('figure-withheld-fig4').waitFor({ timeout: 5000 });
  for (const id of ['fig4', 'velocity']) {
    check((await page.getByTestId(`canvas-${id}`).count()) === 0, `the homework draws ${id} while its numbers are asked`);
  }
  check(
    (await page.evaluate(() => document.querySelectorAll('[data-layout]').length)) === 0,
    'a figure on the homework page carries a layout (its markers and ranges)',
  );
  check((await text(page, 'r_1M-0')) === '—' && (await text(page, 'v_1M-0')) === '—', 'the numbers panel shows r_1M or v_1M');
  check(await page.getByTestId('save-csv').isDisabled(), 'the trajectory CSV is offered while r_1M@2.5 is unanswered');
  check(await page.getByTestId('csv-withheld').isVisible(), 'no line says why the CSV cannot be saved');
  await assertNumbersHidden(page, [...r, ...v], 'numeric homework at 2.5 s');
  await showPanel(page, 'exports');
  check(await page.getByTestId('export-python').isDisabled(), 'numeric homework: the scripts can be saved');
  await page.screenshot({ path: path.join(artifacts, 'integrity-numeric.png'), fullPage: true });
  console.log('numeric homework: at 2.5 s no r_1M or v_1M on the page, figures, CSV and scripts kept back');

  await answerNumbers(page, 'r_1M@2.5', r.map((x) => x.toPrecision(6)));
  await page.getByTestId('canvas-fig4').waitFor({ timeout: 10000 });
  await page.waitForFunction(() => document.querySelector('[data-testid="canvas-fig4"]')?.hasAttribute('data-layout'), null, {
    timeout: 10000,
  });
  check((await text(page, 'r_1M-0')) === r[0].toFixed(6), `r_1M@2.5 answered: the panel's x1M is not the key's ${r[0]}`);
  check((await text(page, 'v_1M-0')) === '—', 'r_1M@2.5 answered: v_1M is shown while v_1M@2.5 is not');
  check((await page.getByTestId('figure-withheld-velocity').count()) === 1, 'r_1M@2.5 answered: the velocity figure is drawn');
  check(await page.getByTestId('save-csv').isDisabled(), 'r_1M@2.5 answered: the CSV is offered while v_1M@2.5 is not');
  await assertNumbersHidden(page, v, 'r_1M@2.5 answered');
  console.log('r_1M@2.5 answered: its numbers and Fig. 4 appear, v_1M and the CSV stay kept back');

  await answerNumbers(page, 'v_1M@2.5', v.map((x) => x.toPrecision(6)));
  await page.getByTestId('canvas-velocity').waitFor({ timeout: 10000 });
  const save = page.getByTestId('save-csv');
  await page.waitForFunction(() => !document.querySelector('[data-testid="save-csv"]')?.disabled, null, { timeout: 5000 });
  const [download] = await Promise.all([page.waitForEvent('download'), save.click()]);
  const csv = (await readFile(await download.path(), 'utf8')).trim().split('\n');
  const header = csv[0].split(',');
  const row = csv.map((l) => l.split(',').map(Number)).find((cells) => cells[0] === 2.5);
  check(row, 'the CSV has no row at t = 2.5');
  for (const [i, name] of ['x1M', 'y1M', 'vx1M', 'vy1M'].entries()) {
    const want = i < 2 ? r[i] : v[i - 2];
    const got = row[header.indexOf(name)];
    check(Math.abs(got - want) < 1e-9, `the CSV's ${name} at 2.5 s is ${got}, the key's ${want}`);
  }
  console.log('v_1M@2.5 answered: the CSV is offered and its row at 2.5 s is the key');
}

async function main() {
  const dist = await distFromArgs('node tests/e2e/integrity.mjs <dist directory>');
  await mkdir(artifacts, { recursive: true });
  const shipped = await readFile(path.join(repo, 'exercises', 'rr-paper.toml'), 'utf8');
  check(/^reveal = true$/m.test(shipped), 'exercises/rr-paper.toml no longer says reveal = true');
  const homework = shipped.replace(/^reveal = true$/m, 'reveal = false');
  const key = await numericKey();
  const { server, url } = await serve(dist, { extra: { 'homework/rr-paper.toml': homework, 'homework/numeric.toml': NUMERIC } });
  try {
    await withBrowser(async (context) => {
      const page = context.pages()[0] || (await context.newPage());
      const problems = watchProblems(page);

      // The solutions, from free practice on the same model.
      await page.goto(url, { waitUntil: 'load' });
      // The Symbolic panel's code comes when it is first shown.
      await showPanel(page, 'symbolic');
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
      await showPanel(page, 'symbolic');
      await page.getByTestId('sym-v_1M').waitFor({ state: 'attached', timeout: 10000 });
      await showPanel(page, 'work');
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

      await numericHomework(page, url, key);
      check(problems.length === 0, `problems:\n  ${problems.join('\n  ')}`);
    }, { launch: { acceptDownloads: true } });
  } finally {
    server.close();
  }
}

run(main, 'integrity');
