// End-to-end test of the workbench as a student uses it, in real (headless) Chromium:
//
//   trunk build --release && node tests/e2e/steps.mjs dist
//
// 1. Legible entries: at a device pixel ratio of 1, `q1_dot` typed in a cell shows its
//    underscore: the pixels it adds to `q1 dot` lie below the baseline of "dot".
// 2. A laptop (1366 × 768): the 31-character entry cos(q2)*cos(q1)-sin(q2)*sin(q1) is
//    wholly visible in its cell while focused, and on top; checked with Enter while
//    focused, its ✓ is in sight at the widened field's right edge (first and last column).
// 3. The best explanation: a transposed rotation gets one sentence for the step; its
//    wrong cells refer to it in one line that names them, their own diagnoses behind
//    "more".
// 4. Reveal: asked first ("revealing marks this step as revealed"); declining reveals
//    nothing; revealing one cell keeps the other cells' ✓, ✗ and lines; the cell shows an
//    eye (drawn, not an emoji); once the rest is fixed the step is "correct with revealed
//    cells".
// 5. The exercise's flow (rr-paper's exercise): hints opened survive a reload; after a
//    correct step "Next" and Enter go on (the focus in the next step's first cell); the
//    last step done shows the completion message with the score and what was revealed;
//    "Save my answers" asks for a name (no variants) and saves an answer file that
//    `chainlab grade` scores as the page did (4 of 6, T_13 and r_1M revealed).
// 6. Phones: at 360 px nothing is wider than the screen; at 390 × 844 (touch) a matrix is
//    one entry a line with its row and column, the ✓ marks inside the fields, every field
//    on screen, the feedback under the grid, and a focused long entry wholly visible.
// Screenshots go to tests/e2e/artifacts/steps-*.png.

import { execFileSync } from 'node:child_process';
import { mkdir, mkdtemp, readFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';

import { STEPS, cellLabel, openStep } from './paper_rr.mjs';
import { showPanel } from './panels.mjs';
import { check, distFromArgs, repo, run, serve, text, waitForText, watchProblems, withBrowser } from './support.mjs';

const artifacts = path.join(repo, 'tests', 'e2e', 'artifacts');
const T12 = STEPS[0][1];
const T13 = STEPS.find(([n]) => n === 'T_13')[1];
const LONG = 'cos(q2)*cos(q1)-sin(q2)*sin(q1)';

function cell(page, step, i, count = 16) {
  return page.getByLabel(cellLabel(step, count, i), { exact: true });
}

/** Fills the cells of the step shown with `texts` (without checking). */
async function fillStep(page, step, texts) {
  for (let i = 0; i < texts.length; i++) await cell(page, step, i, texts.length).fill(texts[i]);
}

/** The dark pixels of a PNG, as rows of '0'/'1', decoded by a canvas in a blank page. */
async function darkRows(scratch, png) {
  return scratch.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    const rows = [];
    for (let y = 0; y < c.height; y++) {
      let row = '';
      for (let x = 0; x < c.width; x++) {
        const i = (y * c.width + x) * 4;
        row += 0.299 * d[i] + 0.587 * d[i + 1] + 0.114 * d[i + 2] < 110 ? '1' : '0';
      }
      rows.push(row);
    }
    return rows;
  }, png.toString('base64'));
}

async function legibleUnderscore(page, context) {
  const field = cell(page, 'T_12', 0);
  const shot = async (value) => {
    await field.fill(value);
    await field.evaluate((el) => el.blur());
    return field.screenshot();
  };
  const dpr = await page.evaluate(() => window.devicePixelRatio);
  check(dpr === 1, `the legibility check needs a device pixel ratio of 1, not ${dpr}`);
  const withUnderscore = await shot('q1_dot');
  const withSpace = await shot('q1 dot');
  await field.fill('');
  const scratch = await context.newPage();
  const a = await darkRows(scratch, withUnderscore);
  const b = await darkRows(scratch, withSpace);
  await scratch.close();
  check(a.length === b.length && a[0].length === b[0].length, 'the two screenshots of the cell differ in size');
  const added = [];
  for (let y = 0; y < a.length; y++) {
    for (let x = 0; x < a[y].length; x++) if (a[y][x] === '1' && b[y][x] === '0') added.push([x, y]);
  }
  check(added.length >= 3, `q1_dot shows no underscore at a pixel ratio of 1 (${added.length} pixels more than "q1 dot"): the field cuts it off`);
  const right = Math.max(...added.map(([x]) => x));
  // The baseline: the lowest dark row of "dot", right of the underscore (no descenders).
  let baseline = -1;
  for (let y = 0; y < b.length; y++) {
    if (b[y].slice(right + 2).includes('1')) baseline = y;
  }
  check(baseline >= 0, 'no text "dot" found in the cell');
  const lowest = Math.max(...added.map(([, y]) => y));
  check(lowest > baseline, `the underscore's lowest pixel (row ${lowest}) is not below the baseline (row ${baseline})`);
  const width = right - Math.min(...added.map(([x]) => x)) + 1;
  check(width >= 5, `the underscore is only ${width} px wide`);
  console.log(`DPR 1: the underscore of q1_dot is drawn (${added.length} px, ${width} px wide, down to ${lowest - baseline} px below the baseline)`);
}

/** Whether the input's whole text is visible and the input is on top at its right end. */
async function wholeAndOnTop(input) {
  return input.evaluate((el) => {
    const r = el.getBoundingClientRect();
    const top = document.elementFromPoint(r.right - 4, r.top + r.height / 2);
    return {
      whole: el.scrollWidth <= el.clientWidth,
      scroll: el.scrollWidth,
      client: el.clientWidth,
      inside: r.left >= 0 && r.right <= window.innerWidth,
      onTop: top === el,
      right: r.right,
    };
  });
}

/**
 * Where the mark of the focused cell `i` is: inside the field's right padding (at the right
 * edge of the field as widened) and painted over it (the topmost element at its centre,
 * probed with the mark's box taking pointer events for the moment).
 */
async function focusedMark(page, i) {
  return page.evaluate((i) => {
    const input = document.querySelector(`input[data-cell="${i}"]`);
    const mark = document.querySelector(`[data-testid="wb-mark-${i}"]`);
    const edge = mark.parentElement;
    const f = input.getBoundingClientRect();
    const m = mark.getBoundingClientRect();
    edge.style.pointerEvents = 'auto';
    const top = document.elementFromPoint((m.left + m.right) / 2, (m.top + m.bottom) / 2);
    edge.style.pointerEvents = '';
    return {
      focused: document.activeElement === input,
      text: mark.textContent.trim(),
      atEdge: m.right <= f.right && m.right >= f.right - 24 && m.width > 0,
      onTop: top === mark || mark.contains(top),
      field: [f.left, f.right],
      mark: [m.left, m.right],
    };
  }, i);
}

async function laptop(page) {
  await page.setViewportSize({ width: 1366, height: 768 });
  await openStep(page, 'T_13');
  await fillStep(page, 'T_13', T13);
  const field = cell(page, 'T_13', 0);
  await field.fill(LONG);
  await field.evaluate((el) => el.blur());
  const before = await wholeAndOnTop(field);
  await field.focus();
  await page.keyboard.press('End');
  const after = await wholeAndOnTop(field);
  check(after.whole, `focused at 1366 × 768, the 31-character entry needs ${after.scroll} px in ${after.client}: it is cut`);
  check(after.inside, `focused, the entry runs off the screen (right edge ${after.right})`);
  check(after.onTop, 'focused, the entry is covered by another element');
  // Enter checks the step with the long entry focused and widened: its own ✓ is in sight
  // at the widened field's right edge, not under it.
  await page.keyboard.press('Enter');
  await waitForText(page, 'wb-summary', 'Correct: all 16 entries', 'T_13 checked with its first entry focused');
  const mark = await focusedMark(page, 0);
  check(
    mark.focused && mark.text === '✓' && mark.atEdge && mark.onTop,
    `the focused, widened cell's mark is not in sight at its right edge: ${JSON.stringify(mark)}`,
  );
  // The last column grows to the left, also within the screen.
  const last = cell(page, 'T_13', 7);
  await last.focus();
  const lastBox = await wholeAndOnTop(last);
  check(lastBox.whole && lastBox.inside && lastBox.onTop, `the focused 4th-column entry is not wholly visible: ${JSON.stringify(lastBox)}`);
  const lastMark = await focusedMark(page, 7);
  check(
    lastMark.focused && lastMark.text === '✓' && lastMark.atEdge && lastMark.onTop,
    `the focused 4th-column cell's mark is not in sight at its right edge: ${JSON.stringify(lastMark)}`,
  );
  await page.getByTestId('wb-step').screenshot({ path: path.join(artifacts, 'steps-1-laptop-focused.png') });
  console.log(`1366 × 768: "${LONG}" wholly visible when focused (${after.scroll} px; unfocused ${before.client} px wide)`);
}

async function bestExplanation(page) {
  await openStep(page, 'T_12');
  const transposed = ['cos(q1)', 'sin(q1)', '0', '0', '-sin(q1)', 'cos(q1)', '0', '0', ...T12.slice(8)];
  await fillStep(page, 'T_12', transposed);
  await cell(page, 'T_12', 15).press('Enter');
  await waitForText(page, 'wb-summary', '14 of 16 entries correct', 'the transposed rotation');
  const finding = await text(page, 'wb-step-diagnoses');
  check(finding.split(/[.;]\s/).length === 1 && finding.endsWith('.'), `the step's finding is not one sentence: "${finding}"`);
  // The two cells refer to the step's finding in one line that names both.
  const line = await text(page, 'wb-explained');
  check(line.startsWith('Explained by the finding about the whole step: row 1, column 2, row 2, column 1'), `the cells do not refer to the step's finding in one line: "${line}"`);
  check(!line.includes(';'), `the line stacks diagnoses: "${line}"`);
  for (const i of [1, 4]) {
    check((await page.getByTestId(`wb-message-${i}`).count()) === 0, `cell ${i} has a line of its own besides the shared one`);
    const describedBy = await cell(page, 'T_12', i).getAttribute('aria-describedby');
    const said = await page.evaluate((ids) => ids.split(' ').map((id) => document.getElementById(id)?.textContent.trim()).join(' '), describedBy);
    check(said.includes('Explained by the finding about the whole step.'), `cell ${i} is described as "${said}"`);
  }
  // Their own diagnoses, on request, each with its place; the place goes to its cell.
  await page.getByTestId('wb-more-explained').locator('summary').click();
  const more = await text(page, 'wb-more-explained');
  check(/row 1, column 2: .*(sign|swapped|direction)/i.test(more), `"more" says "${more}"`);
  await page.getByTestId('wb-explained-at-4').click();
  check(await cell(page, 'T_12', 4).evaluate((e) => e === document.activeElement), 'the place in the shared line does not go to its cell');
  await page.getByTestId('wb-step').screenshot({ path: path.join(artifacts, 'steps-2-one-explanation.png') });
  console.log(`a transposed rotation: one sentence for the step ("${finding}"), the cells refer to it`);
}

async function reveal(page) {
  await openStep(page, 'T_12');
  const texts = [...T12];
  texts[4] = 'cos(q1)';
  texts[1] = 'sin(q1)*2';
  await fillStep(page, 'T_12', texts);
  await cell(page, 'T_12', 15).press('Enter');
  await waitForText(page, 'wb-summary', '14 of 16 entries correct', 'T_12 with two wrong cells');
  const line4 = await text(page, 'wb-message-4');
  // Declined: nothing changes.
  await cell(page, 'T_12', 1).focus();
  let asked = '';
  page.once('dialog', (d) => {
    asked = d.message();
    d.dismiss();
  });
  await page.getByTestId('wb-reveal-cell').click();
  check(asked.includes('Revealing marks this step as revealed'), `reveal did not ask first (asked "${asked}")`);
  check((await cell(page, 'T_12', 1).inputValue()) === 'sin(q1)*2', 'declining the question revealed the cell anyway');
  // Accepted: that cell only; the other cells keep their marks and lines.
  page.once('dialog', (d) => d.accept());
  await page.getByTestId('wb-reveal-cell').click();
  await page.waitForFunction(() => document.querySelector('[data-testid="wb-mark-1"]')?.textContent.trim() === '✓');
  check((await cell(page, 'T_12', 1).inputValue()) === '-sin(q1)', 'the revealed cell does not hold the solution');
  check((await text(page, 'wb-mark-4')) === '✗', 'revealing one cell wiped the ✗ of another');
  check((await text(page, 'wb-message-4')) === line4, `revealing one cell changed another cell's line: "${await text(page, 'wb-message-4')}"`);
  for (const i of [0, 2, 3, 5, 10, 15]) check((await text(page, `wb-mark-${i}`)) === '✓', `cell ${i + 1} lost its ✓`);
  const eye = await page.getByTestId('wb-eye-1').locator('svg').boundingBox();
  check(eye && eye.width >= 10 && eye.height >= 6, `the revealed cell's eye is not drawn: ${JSON.stringify(eye)}`);
  await waitForText(page, 'wb-message-1', 'Revealed', "the revealed cell's line");
  check((await page.getByTestId('wb-go-T_12').getAttribute('data-status')) === 'not correct yet', 'a revealed cell made the step done');
  await page.getByTestId('wb-step').screenshot({ path: path.join(artifacts, 'steps-3-one-cell-revealed.png') });
  // The rest fixed: done, with the revealed cell.
  await cell(page, 'T_12', 4).fill(T12[4]);
  await cell(page, 'T_12', 4).press('Enter');
  await waitForText(page, 'wb-summary', 'Correct: all 16 entries', 'T_12 fixed');
  await page.waitForFunction(
    () => document.querySelector('[data-testid="wb-go-T_12"]')?.getAttribute('data-status') === 'correct with revealed cells',
  );
  const listEye = await page.getByTestId('wb-go-T_12').locator('svg').boundingBox();
  check(listEye && listEye.width >= 10, 'the list of steps draws no eye for a step with a revealed cell');
  console.log('reveal: asked first, one cell filled, the other marks kept, an eye drawn, the rest still counts');
}

async function flow(page, url) {
  await page.goto(`${url}?exercise=exercises/rr-paper.toml`, { waitUntil: 'load' });
  await waitForText(page, 'wb-progress', '0 of 6 steps correct', "the exercise's steps");
  await openStep(page, 'T_12');
  await page.getByTestId('wb-hint').click();
  await page.getByTestId('wb-hint').click();
  await page.waitForFunction(() => document.querySelectorAll('[data-testid="wb-hints"] li').length === 2);
  await page.reload({ waitUntil: 'load' });
  await waitForText(page, 'wb-progress', '0 of 6 steps correct', 'after the reload');
  await openStep(page, 'T_12');
  await page.waitForFunction(() => document.querySelectorAll('[data-testid="wb-hints"] li').length === 2, null, { timeout: 5000 }).catch(() => {
    check(false, 'the hints opened are gone after a reload');
  });
  console.log('hints: two opened, still open after a reload');

  // T_12 correct; Enter again goes on, the focus in T_23[1]'s first cell.
  await fillStep(page, 'T_12', T12);
  await cell(page, 'T_12', 15).press('Enter');
  await waitForText(page, 'wb-summary', 'Correct: all 16 entries', 'T_12');
  await waitForText(page, 'wb-next', 'Next: T_23[1]', 'the Next button after T_12');
  await cell(page, 'T_12', 15).press('Enter');
  await page.waitForFunction(() => document.activeElement?.getAttribute('aria-label') === 'T_23[1] row 1 column 1', null, { timeout: 5000 }).catch(() => {
    check(false, 'Enter on a correct step did not move on to T_23[1] with the focus in its first cell');
  });
  for (const name of ['T_23[1]', 'T_23[2]', 'T_23']) {
    const cells = STEPS.find(([n]) => n === name)[1];
    await fillStep(page, name, cells);
    await cell(page, name, 15).press('Enter');
    await waitForText(page, 'wb-summary', 'Correct: all 16 entries', name);
    await page.getByTestId('wb-next').click();
  }
  // T_13 with one cell revealed, r_1M revealed whole.
  await page.waitForFunction(() => document.querySelector('[data-testid="wb-go-T_13"]')?.getAttribute('aria-current') === 'step');
  await cell(page, 'T_13', 0).focus();
  page.once('dialog', (d) => d.accept());
  await page.getByTestId('wb-reveal-cell').click();
  await page.waitForFunction(() => document.querySelector('[data-testid="wb-eye-0"]'));
  for (let i = 1; i < 16; i++) await cell(page, 'T_13', i).fill(T13[i]);
  await cell(page, 'T_13', 15).press('Enter');
  await waitForText(page, 'wb-summary', 'Correct: all 16 entries', 'T_13 with a revealed cell');
  await page.getByTestId('wb-next').click();
  await page.waitForFunction(() => document.querySelector('[data-testid="wb-go-r_1M"]')?.getAttribute('aria-current') === 'step');
  page.once('dialog', (d) => d.accept());
  await page.getByTestId('wb-reveal-step').click();
  await waitForText(page, 'wb-complete', 'Exercise complete', 'the completion message');
  const done = await text(page, 'wb-complete');
  check(done.includes('Score: 4 of 6 steps done wholly by you (67 %).'), `the completion message gives no score: "${done}"`);
  check(
    done.includes('Revealed: T_13 (1 cell: row 1, column 1) and r_1M (the whole step).'),
    `the completion message does not say what was revealed: "${done}"`,
  );
  check((await page.getByTestId('wb-next').count()) === 0, 'a "Next" is offered with every step done');
  await page.locator('section.workbench').screenshot({ path: path.join(artifacts, 'steps-4-complete.png') });
  console.log(`flow: Next and Enter move on; "${done}"`);
  await handIn(page);
}

/** "Save my answers" of an exercise without variants asks for a name; `chainlab grade`
 * of the saved file gives the score the page gave. */
async function handIn(page) {
  page.once('dialog', (d) => d.accept('Jana Nováková'));
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('wb-hand-in').click()]);
  check(download.suggestedFilename() === 'answers-Jana-Nováková.toml', `the answers are saved as ${download.suggestedFilename()}`);
  const dir = await mkdtemp(path.join(tmpdir(), 'chainlab-steps-'));
  try {
    const file = path.join(dir, 'answers.toml');
    await download.saveAs(file);
    const saved = await readFile(file, 'utf8');
    check(saved.includes('student = "Jana Nováková"'), `the saved file does not name the student:\n${saved}`);
    const out = execFileSync(
      'cargo',
      ['run', '--quiet', '--bin', 'chainlab', '--', 'grade', 'exercises/rr-paper.toml', file, '--format', 'json'],
      { cwd: repo, encoding: 'utf8' },
    );
    const [jana] = JSON.parse(out).students;
    check(jana.student === 'Jana Nováková', `graded as ${jana.student}`);
    check(Math.abs(jana.score - 4 / 6) < 1e-9, `the grader's score is ${jana.score}, the page's 4 of 6`);
    const revealed = jana.steps.filter((s) => s.status === 'revealed').map((s) => s.step);
    check(JSON.stringify(revealed) === '["T_13","r_1M"]', `the grader's revealed steps: ${revealed}`);
  } finally {
    await rm(dir, { recursive: true, force: true });
  }
  await waitForText(page, 'wb-hand-in-status', 'Saved as answers-Jana-Nováková.toml', 'the saved answers');
  console.log('hand-in: asked for a name, saved, graded by chainlab grade with the page\'s score (4 of 6)');
}

async function phone(url) {
  await withBrowser(
    async (context) => {
      const page = context.pages()[0] || (await context.newPage());
      const problems = watchProblems(page);
      await page.goto(`${url}?exercise=exercises/rr-paper.toml`, { waitUntil: 'load' });
      await waitForText(page, 'wb-progress', '0 of 6 steps correct', 'the exercise on a phone');
      await showPanel(page, 'work');
      const texts = [...T12];
      texts[4] = 'cos(q1)';
      await fillStep(page, 'T_12', texts);
      await cell(page, 'T_12', 15).press('Enter');
      await waitForText(page, 'wb-summary', '15 of 16 entries correct', 'T_12 on a phone');
      for (const width of [390, 360]) {
        await page.setViewportSize({ width, height: 844 });
        const over = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
        check(over <= 0, `at ${width} px the page is ${over} px wider than the screen`);
      }
      await page.setViewportSize({ width: 390, height: 844 });
      const boxes = await page.evaluate(() =>
        [...Array(16).keys()].map((i) => {
          const input = document.querySelector(`input[data-cell="${i}"]`).getBoundingClientRect();
          const mark = document.querySelector(`[data-testid="wb-mark-${i}"]`).getBoundingClientRect();
          const pos = document.querySelector(`[data-testid="wb-cell-${i}"] .wb-pos`).getBoundingClientRect();
          return { left: input.left, right: input.right, width: input.width, mark: mark.right, markLeft: mark.left, label: pos.width };
        }),
      );
      for (const [i, b] of boxes.entries()) {
        check(b.left >= 0 && b.right <= 390, `on a 390 px phone cell ${i + 1} is off screen: ${JSON.stringify(b)}`);
        check(b.mark <= b.right && b.markLeft >= b.left, `cell ${i + 1}'s mark is outside its field: ${JSON.stringify(b)}`);
        check(b.width >= 200, `on a phone cell ${i + 1} is only ${b.width} px wide: not one entry a line`);
        check(b.label > 0, `on a phone cell ${i + 1} shows no row and column`);
      }
      const gridBottom = (await page.getByTestId('wb-grid').boundingBox()).y + (await page.getByTestId('wb-grid').boundingBox()).height;
      const lineTop = (await page.getByTestId('wb-message-4').boundingBox()).y;
      check(lineTop >= gridBottom, `the feedback (top ${lineTop}) is not under the grid (bottom ${gridBottom})`);
      await page.getByTestId('wb-step').screenshot({ path: path.join(artifacts, 'steps-5-phone.png') });
      // A long entry, focused, is wholly visible on the phone too.
      await openStep(page, 'T_13');
      const field = cell(page, 'T_13', 0);
      await field.fill(LONG);
      await field.focus();
      const seen = await wholeAndOnTop(field);
      check(seen.whole && seen.inside && seen.onTop, `on a phone the focused 31-character entry is not wholly visible: ${JSON.stringify(seen)}`);
      await page.screenshot({ path: path.join(artifacts, 'steps-6-phone-focused.png') });
      check(problems.length === 0, `on the phone:\n  ${problems.join('\n  ')}`);
      console.log('phone: 360 px without horizontal scroll; 390 px one entry a line, marks inside, feedback under the grid');
    },
    { viewport: { width: 390, height: 844 }, launch: { isMobile: true, hasTouch: true, deviceScaleFactor: 3 } },
  );
}

async function main() {
  const dist = await distFromArgs('node tests/e2e/steps.mjs <dist directory>');
  await mkdir(artifacts, { recursive: true });
  const { server, url } = await serve(dist);
  try {
    await withBrowser(
      async (context) => {
        const page = context.pages()[0] || (await context.newPage());
        const problems = watchProblems(page);
        await page.goto(url, { waitUntil: 'load' });
        await page.getByTestId('wb-progress').waitFor({ timeout: 20000 });
        await showPanel(page, 'work');
        await page.getByTestId('wb-labels').check();
        await openStep(page, 'T_12');
        await legibleUnderscore(page, context);
        await laptop(page);
        await bestExplanation(page);
        await reveal(page);
        await flow(page, url);
        check(problems.length === 0, `problems:\n  ${problems.join('\n  ')}`);
      },
      { viewport: { width: 1280, height: 800 }, launch: { deviceScaleFactor: 1 } },
    );
    await phone(url);
    console.log('steps e2e: all checks passed');
  } finally {
    server.close();
  }
}

run(main, 'steps e2e');
