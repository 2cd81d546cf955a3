// End-to-end test of the chain editor, in real (headless) Chromium.
//
//   trunk build --release && node tests/e2e/editor.mjs dist
//
// A student builds the paper's R-R (models/rr-paper.toml) FROM AN EMPTY CHAIN in the
// page's chain editor, by keyboard and by the fields' labels: T_12 = T_Z6(phi2),
// T_23 = T_Z6(phi3)·T_Z1(l2), r_3M = [l3, 0, 0], l2 = 0.4 m, l3 = 0.3 m, phi2 and phi3
// linear at 0.35 rad/s (labels q1, q2, a full turn each), t = 1:0.001:30. A mistyped
// argument is marked at its field with the column, and kept as typed. The live sketch
// draws three frames and M where eq. (8) puts it. "Use this chain" hands it to the page;
// the student then types the matrices of eqs. (4)-(7) in the workbench and sees every
// step accepted. The chain file downloaded is the chain. After a RELOAD the chain and the
// work are still there. Then l2 = 0.5 m, an arm no built-in model has: "Use this chain"
// moves the page's r_1M to eq. (8) with 0.8 m. Any console error or page error fails the test. Screenshots go
// to tests/e2e/artifacts/editor-*.png.

import { mkdir, readFile } from 'node:fs/promises';
import path from 'node:path';

import { STEPS, assertAccepted, cellLabel, openStep } from './paper_rr.mjs';
import { check, distFromArgs, problemCheck, repo, run, serve, text, waitForText, watchProblems, withBrowser } from './support.mjs';
import { showPanel } from './panels.mjs';

const artifacts = path.join(repo, 'tests', 'e2e', 'artifacts');

const NAME = 'my-rr';


async function waitForExact(page, testid, want, what, timeout = 10000) {
  try {
    await page.waitForFunction(
      ([id, w]) => document.querySelector(`[data-testid="${id}"]`)?.textContent.trim() === w,
      [testid, want],
      { timeout },
    );
  } catch {
    check(false, `${what}: [data-testid=${testid}] shows "${await text(page, testid).catch(() => '?')}", not exactly "${want}"`);
  }
}

/** The field labelled `label` in the editor (labels are exact: Playwright's match substrings). */
function field(page, label) {
  return page.getByTestId('chain-editor').getByLabel(label, { exact: true });
}

/** Types `value` into the field labelled `label` as a student does: click, select all, type. */
async function typeInto(page, label, value) {
  const f = field(page, label);
  await f.click();
  await page.keyboard.press('Control+A');
  await page.keyboard.type(value);
  const got = await f.inputValue();
  check(got === value, `${label}: typed "${value}", the field holds "${got}"`);
}

async function expectFocus(page, label, after) {
  const focused = await page.evaluate(() => document.activeElement?.getAttribute('aria-label'));
  check(focused === label, `after ${after} the focus is on "${focused}", not on "${label}"`);
}



/** Whether the page works on the student's chain: the workbench's first step is theirs. */
async function pageOnOwnChain(page) {
  return page.evaluate((name) => {
    const ed = document.querySelector('[data-testid="chain-editor"]');
    const select = document.querySelector('#model');
    const option = select?.selectedOptions?.[0]?.textContent || '';
    return Boolean(ed) && (option.includes('your chain') || option.includes(name));
  }, NAME);
}

/** Opens the editor's tab (its code is loaded when first shown: src/ui/lazy.rs). */
async function openEditor(page) {
  await page.getByTestId('tab-editor').waitFor({ timeout: 20000 });
  await showPanel(page, 'editor');
  await page.getByTestId('chain-editor').waitFor({ state: 'visible', timeout: 20000 });
  await page.getByTestId('chain-editor').scrollIntoViewIfNeeded();
}

/** Waits until the element labelled `label` has the focus, else fails saying what moved it. */
async function untilFocused(page, label, after) {
  await page
    .waitForFunction((l) => document.activeElement?.getAttribute('aria-label') === l, label, { timeout: 5000 })
    .catch(async () => {
      const now = await page.evaluate(() => document.activeElement?.getAttribute('aria-label') || document.activeElement?.tagName);
      throw new Error(`after ${after} the focus is on "${now}", not on "${label}"`);
    });
}

/** Waits until the model picker shows the student's own chain, else fails with `message`. */
async function untilOwnChain(page, message, timeout) {
  await page
    .waitForFunction(
      () => (document.querySelector('#model')?.selectedOptions?.[0]?.textContent || '').includes('your chain'),
      null,
      { timeout },
    )
    .catch(() => {
      throw new Error(message);
    });
}

async function useChain(page) {
  await page.getByTestId('ce-use').click();
  await page.waitForFunction(() => document.querySelector('[data-testid="wb-progress"]'), null, { timeout: 20000 });
  await page.getByTestId('chain-editor').waitFor({ state: 'attached', timeout: 20000 });
  await untilOwnChain(page, 'after "Use this chain" the model picker does not show "your chain"', 10000);
  check(await pageOnOwnChain(page), 'after "Use this chain" the page is not on the student\'s chain');
}

/**
 * An arm no built-in model has: the R-R just built with l2 = 0.5 m, so M turns on a circle
 * of l2 + l3 = 0.8 m (the paper's R-R and every other built-in differ). "Use this chain"
 * must put the page's numbers on it: r_1M at the time shown becomes eq. (8) with 0.8 m.
 */
async function useADifferentArm(page) {
  // The numbers are in the chain's panel, loaded when first shown.
  await showPanel(page, 'chain');
  const read = async () => [0, 1, 2].map(async (i) => Number(await text(page, `r_1M-${i}`)));
  const before = await Promise.all(await read());
  const t = Number(await text(page, 'results-t'));
  const old = [0.7 * Math.cos(0.7 * t), 0.7 * Math.sin(0.7 * t), 0];
  check(before.every((x, k) => Math.abs(x - old[k]) < 1e-6), `before the change r_1M at t = ${t} is ${before}, not eq. (8)'s ${old}`);
  await showPanel(page, 'editor');
  await typeInto(page, 'Parameter 1, value', '0.5');
  await waitForText(page, 'ce-status', '✓ This chain is valid', 'the arm with l2 = 0.5 m');
  await page.getByTestId('ce-use').click();
  const want = [0.8 * Math.cos(0.7 * t), 0.8 * Math.sin(0.7 * t), 0];
  try {
    await page.waitForFunction(
      (w) => w.every((x, k) => Math.abs(Number(document.querySelector(`[data-testid="r_1M-${k}"]`)?.textContent) - x) < 1e-6),
      want,
      { timeout: 20000 },
    );
  } catch {
    check(false, `after "Use this chain" with l2 = 0.5 m, r_1M at t = ${t} is ${await Promise.all(await read())}, not ${want}`);
  }
  console.log(`an arm no built-in has (l2 = 0.5 m): "Use this chain" moved r_1M at t = ${t} from [${before}] to [${want.map((x) => x.toFixed(6))}]`);
}

async function main() {
  const dist = await distFromArgs('node tests/e2e/editor.mjs <dist directory>');
  await mkdir(artifacts, { recursive: true });
  const { server, url } = await serve(dist);
  try {
    await withBrowser(
      async (context) => {
        const page = context.pages()[0] || (await context.newPage());
        const problems = watchProblems(page);
        const noProblems = problemCheck(problems);
        let asked = '';
        page.on('dialog', (dialog) => {
          asked = dialog.message();
          dialog.accept();
        });

        await page.goto(url, { waitUntil: 'load' });
        await openEditor(page);
        const editor = page.getByTestId('chain-editor');

        // From nothing: "Start from" an empty chain (the editor asks first: it holds the
        // page's chain).
        await editor.getByLabel('Start from', { exact: true }).selectOption('empty');
        await page.getByTestId('ce-start').click();
        await waitForText(page, 'ce-status', '✗ 1 problem', 'an empty chain');
        await waitForText(page, 'ce-error-members', 'at least one transform', 'an empty chain');
        check(asked.startsWith('Start again'), `replacing the chain did not ask first (asked "${asked}")`);
        check((await editor.locator('.ce-member').count()) === 0, 'the empty chain has members');
        await typeInto(page, 'Chain name', NAME);
        await editor.getByLabel('Chain title', { exact: true }).fill('My R-R, as in the paper');

        // T_12 = T_Z6(phi2): the new member's list has the focus; pick by keyboard.
        await page.getByTestId('ce-add-member').click();
        await untilFocused(page, 'T_12, matrix 1', '"+ member"');
        await expectFocus(page, 'T_12, matrix 1', '"+ member"');
        const kinds = await field(page, 'T_12, matrix 1').locator('option').allTextContents();
        check(
          kinds.join('|') === 'T_Z1 translate x|T_Z2 translate y|T_Z3 translate z|T_Z4 rotate x|T_Z5 rotate y|T_Z6 rotate z',
          `the list of matrices reads ${kinds.join(', ')}`,
        );
        const tooltip = await field(page, 'T_12, matrix 1').locator('option', { hasText: 'T_Z6 rotate z' }).getAttribute('title');
        check(tooltip && tooltip.includes('cos(φ)  -sin(φ)'), `T_Z6's option does not show its matrix: "${tooltip}"`);
        await field(page, 'T_12, matrix 1').selectOption('T_Z6');
        await typeInto(page, 'T_12, matrix 1, argument', 'phi2');

        // T_23 = T_Z6(phi3)·T_Z1(l2), with a slip first: "l2 +" is marked at its column.
        await page.getByTestId('ce-add-member').click();
        await field(page, 'T_23, matrix 1').selectOption('T_Z6');
        await typeInto(page, 'T_23, matrix 1, argument', 'phi3');
        await page.getByTestId('ce-member-1-add-op').click();
        await field(page, 'T_23, matrix 2').selectOption('T_Z1');
        await typeInto(page, 'T_23, matrix 2, argument', 'l2 +');
        await waitForText(page, 'ce-error-members[1].ops[1]', "column 5: expected a number or a name after '+'", 'a half-typed argument');
        check(
          (await field(page, 'T_23, matrix 2, argument').getAttribute('aria-invalid')) === 'true',
          'the bad argument is not marked invalid',
        );
        await page.getByTestId('ce-member-1').screenshot({ path: path.join(artifacts, 'editor-1-error-at-its-field.png') });
        check((await field(page, 'T_23, matrix 2, argument').inputValue()) === 'l2 +', 'the bad argument was not kept as typed');
        await field(page, 'T_23, matrix 2, argument').press('Backspace');
        await field(page, 'T_23, matrix 2, argument').press('Backspace');
        await waitForExact(page, 'ce-member-1-formula', 'T_Z6(phi3)·T_Z1(l2)', 'T_23');
        // Now it reads, and says what is missing: the parameter l2.
        await waitForText(page, 'ce-error-members[1].ops[1]', "column 1: unknown symbol 'l2'", 'the mended argument');
        console.log('T_12, T_23 typed; a half-typed argument was marked at column 5 and kept');

        // r_3M = [l3, 0, 0].
        await typeInto(page, 'Point M, x', 'l3');
        await waitForText(page, 'ce-error-point[0]', "unknown symbol 'l3'", 'M before its parameter exists');

        // Parameters, in metres.
        for (const [i, name, value] of [[1, 'l2', '0.4'], [2, 'l3', '0.3']]) {
          await page.getByTestId('ce-add-parameter').click();
          await untilFocused(page, `Parameter ${i}, name`, '"+ parameter"');
          await expectFocus(page, `Parameter ${i}, name`, '"+ parameter"');
          await page.keyboard.type(name);
          await page.keyboard.press('Tab');
          await page.keyboard.type(value);
          check((await field(page, `Parameter ${i}, value`).inputValue()) === value, `parameter ${name}: Tab did not lead to its value`);
          await field(page, `Parameter ${i}, unit`).selectOption('m');
        }
        // Joints: linear laws at 0.35 rad/s, labels q1, q2 (the paper's MATLAB), a full turn.
        for (const [i, name, label] of [[1, 'phi2', 'q1'], [2, 'phi3', 'q2']]) {
          await page.getByTestId('ce-add-joint').click();
          await untilFocused(page, `Joint ${i}, name`, '"+ joint"');
          await expectFocus(page, `Joint ${i}, name`, '"+ joint"');
          await page.keyboard.type(name);
          await page.keyboard.press('Tab');
          await page.keyboard.type(label);
          await field(page, `Joint ${i}, unit`).selectOption('rad');
          await field(page, `Joint ${i}, motion law`).selectOption('linear');
          await typeInto(page, `Joint ${i}, q0`, '0');
          await typeInto(page, `Joint ${i}, ω`, '0.35');
          await typeInto(page, `Joint ${i}, range min`, '-3.141592653589793');
          await typeInto(page, `Joint ${i}, range max`, '3.141592653589793');
        }
        await typeInto(page, 'Time grid, t0', '1');
        await typeInto(page, 'Time grid, dt', '0.001');
        await typeInto(page, 'Time grid, t1', '30');
        await waitForText(page, 'ce-status', '✓ This chain is valid: 3 members (T_12, T_23), 2 joints', 'the R-R built');
        check((await page.getByTestId('ce-problems').locator('li').count()) === 0, 'problems are listed for a valid chain');

        // The sketch: three frames, M at eq. (8) for t = 1: (l2 + l3)·[cos 0.7, sin 0.7, 0].
        const sketch = page.getByTestId('ce-sketch');
        check((await sketch.getAttribute('data-frames')) === '3', `the sketch draws ${await sketch.getAttribute('data-frames')} frames, not 3`);
        const m = ((await sketch.getAttribute('data-m')) || '').split(',').map(Number);
        const want = [0.7 * Math.cos(0.7), 0.7 * Math.sin(0.7), 0];
        check(m.length === 3 && m.every((x, k) => Math.abs(x - want[k]) < 1e-6), `the sketch's M is ${m}, not ${want}`);
        const inked = await sketch.evaluate((c) => {
          const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
          let n = 0;
          for (let k = 0; k < d.length; k += 4) if (d[k] < 200 || d[k + 1] < 200 || d[k + 2] < 200) n++;
          return n;
        });
        check(inked > 500, `the sketch is nearly blank (${inked} dark pixels)`);
        await editor.screenshot({ path: path.join(artifacts, 'editor-2-rr-built.png') });
        console.log(`the R-R built from nothing; the sketch draws 3 frames and M at (${m.map((x) => x.toFixed(4)).join(', ')})`);

        // The chain file.
        const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('ce-download').click()]);
        check(download.suggestedFilename() === `${NAME}.toml`, `the file is named ${download.suggestedFilename()}`);
        const file = await readFile(await download.path(), 'utf8');
        for (const want of ['chainlab = 1', `name = "${NAME}"`, 'ops = ["T_Z6(phi2)"]', 'ops = ["T_Z6(phi3)", "T_Z1(l2)"]', 'l2 = { value = 0.4, unit = "m" }', 'motion = { law = "linear", q0 = 0.0, omega = 0.35 }']) {
          check(file.includes(want), `the chain file has no ${want}:\n${file}`);
        }
        console.log('the chain file holds the chain');
        noProblems('while building the chain');

        // "Use this chain": the whole page works on it.
        await useChain(page);
        await waitForText(page, 'wb-progress', '0 of 8 steps correct', 'the workbench on the new chain', 20000);
        await showPanel(page, 'work');
        await page.getByTestId('wb-labels').check();
        for (const [name, cells] of STEPS) {
          await openStep(page, name);
          await page.getByLabel(cellLabel(name, cells.length, 0), { exact: true }).click();
          for (let i = 0; i < cells.length; i++) {
            await page.keyboard.type(cells[i]);
            await page.keyboard.press(i + 1 < cells.length ? 'Tab' : 'Enter');
          }
          await assertAccepted(page, name, cells.length);
          console.log(`${name}: typed ${cells.length} cells, every one ✓`);
        }
        await waitForText(page, 'wb-progress', '6 of 8 steps correct', 'after eqs. (4)-(7)');
        await page.locator('section.workbench').screenshot({ path: path.join(artifacts, 'editor-3-workbench-on-own-chain.png') });
        noProblems('while working on the chain');

        // A reload loses nothing: the chain as typed, and (on the chain) the work.
        await page.reload({ waitUntil: 'load' });
        await openEditor(page);
        await waitForText(page, 'ce-status', '✓ This chain is valid: 3 members', 'the editor after the reload');
        check((await field(page, 'Chain name').inputValue()) === NAME, 'the chain name is lost on reload');
        await waitForExact(page, 'ce-member-1-formula', 'T_Z6(phi3)·T_Z1(l2)', 'T_23 after the reload');
        check((await field(page, 'Parameter 1, value').inputValue()) === '0.4', 'l2 is lost on reload');
        check((await field(page, 'Joint 2, label').inputValue()) === 'q2', 'the label q2 is lost on reload');
        await untilOwnChain(page, 'after the reload the model picker does not show "your chain"', 20000);
        check(await pageOnOwnChain(page), 'after the reload the page is not back on the student\'s chain');
        await waitForText(page, 'wb-progress', '6 of 8 steps correct', 'the work after the reload', 20000);
        await openStep(page, 'T_13');
        await assertAccepted(page, 'T_13', 16);
        await showPanel(page, 'editor');
        await editor.screenshot({ path: path.join(artifacts, 'editor-4-after-reload.png') });
        console.log('reload: the chain as typed and the work on it are still there');

        await useADifferentArm(page);

        noProblems('during the test');
        console.log('editor e2e: all checks passed');
      },
      { launch: { acceptDownloads: true } },
    );
  } finally {
    server.close();
  }
}

run(main, 'editor e2e');
