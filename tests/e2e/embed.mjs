// End-to-end test of the compact embed, in real (headless) Chromium.
//
//   trunk build --release && node scripts/postbuild.mjs dist && node tests/e2e/embed.mjs dist
//
// Every shipped exercise (exercises/*.toml), opened with `?embed=1` in a 1000 px wide
// frame, shows its statement, the workbench, the 3D view and the trajectory figure, and is
// at most 1,400 px tall (an exercise with [variants] for the student of the link), with
// nothing to pick another exercise or model, leave, share or package it (the host fixes
// it); `&show=numbers,figures` adds the numbers' tab and the figure picker. A course site
// (embed-example.html) hears a student complete the R-R exercise: `step-checked` after
// each Check (step, correct, revealed, progress) and `exercise-complete` with the score,
// without a reveal and with r_1M revealed. Screenshot: tests/e2e/artifacts/embed-rr-paper.png.

import { mkdir, readdir } from 'node:fs/promises';
import path from 'node:path';

import { STEPS, assertAccepted, cellLabel, openStep } from './paper_rr.mjs';
import { check, distFromArgs, repo, run, serve, waitForText, watchProblems, withBrowser } from './support.mjs';

const artifacts = path.join(repo, 'tests', 'e2e', 'artifacts');
const MAX_HEIGHT = 1400;

async function open(page, url, query) {
  await page.goto(`${url}?embed=1&${query}`, { waitUntil: 'load' });
  await page.getByTestId('wb-progress').waitFor({ timeout: 20000 });
  // The trajectory figure, or (an exercise that asks its numbers, reveal = false) the line
  // saying it is kept back until they are answered.
  await page.locator('canvas[id^="canvas-fig"], [data-testid^="figure-withheld-"]').first().waitFor({ timeout: 10000 });
  await page.locator('#scene').waitFor({ timeout: 10000 });
  await page.getByTestId('ex-statement').waitFor({ timeout: 10000 });
}

/** The messages the host page (embed-example.html) received, in order. */
function messages(page) {
  return page.evaluate(() => [...document.querySelectorAll('#log li')].map((li) => JSON.parse(li.textContent)));
}

/** Waits until the host has received `n` messages of `type`; returns them all. */
async function waitForMessages(page, type, n, what) {
  try {
    await page.waitForFunction(
      ([t, k]) => [...document.querySelectorAll('#log li')].filter((li) => JSON.parse(li.textContent).type === t).length >= k,
      [type, n],
      { timeout: 15000 },
    );
  } catch {
    const got = (await messages(page)).map((m) => m.type);
    check(false, `${what}: the host got ${got.join(', ') || 'nothing'}, not ${n} ${type}`);
  }
  return (await messages(page)).filter((m) => m.type === type);
}

/** Types the cells of a step of the paper's R-R into the framed page and checks it (Enter). */
async function typeStep(page, frame, name, cells) {
  await openStep(frame, name);
  await frame.getByLabel(cellLabel(name, cells.length, 0), { exact: true }).click();
  for (let i = 0; i < cells.length; i++) {
    await page.keyboard.press('Control+A');
    await page.keyboard.type(cells[i]);
    await page.keyboard.press(i + 1 < cells.length ? 'Tab' : 'Enter');
  }
}

/**
 * A course site (the shipped host page, embed-example.html) and a student who completes
 * the paper's R-R exercise in its frame: each Check posts `step-checked` with the step,
 * whether it is correct and revealed, and the progress; the last step done posts
 * `exercise-complete` with the score, 1 when every step is the student's own, 5/6 with
 * r_1M revealed (and r_1M named).
 */
async function courseSite(url, reveal) {
  await withBrowser(
    async (context) => {
      const page = context.pages()[0] || (await context.newPage());
      const problems = watchProblems(page);
      page.on('dialog', (d) => d.accept());
      await page.goto(`${url}embed-example.html`, { waitUntil: 'load' });
      await page.frameLocator('#chainlab').getByTestId('wb-progress').waitFor({ timeout: 20000 });
      const frame = page.frames().find((f) => f.url().includes('embed=1'));
      check(frame, 'the host page has no Chainlab frame');
      await waitForText(frame, 'wb-progress', '0 of 6 steps correct', 'the exercise in the frame');

      // A wrong T_12 first: checked, not correct, nothing counted.
      const [, t12] = STEPS[0];
      await typeStep(page, frame, 'T_12', t12.map((c, i) => (i === 1 ? 'sin(q1)' : c)));
      let checked = await waitForMessages(page, 'step-checked', 1, 'a wrong T_12');
      const wrong = checked[0];
      check(
        wrong.step === 'T_12' && wrong.correct === false && wrong.revealed === false &&
          JSON.stringify(wrong.progress) === JSON.stringify({ correct: 0, revealed: 0, total: 6 }),
        `a wrong T_12 posts ${JSON.stringify(wrong)}`,
      );
      const own = reveal ? STEPS.slice(0, 5) : STEPS;
      for (const [k, [name, cells]] of own.entries()) {
        await typeStep(page, frame, name, cells);
        await assertAccepted(frame, name, cells.length);
        checked = await waitForMessages(page, 'step-checked', k + 2, name);
        const m = checked[k + 1];
        check(
          m.step === name && m.correct === true && m.revealed === false && m.exercise.startsWith('exercise:') &&
            JSON.stringify(m.progress) === JSON.stringify({ correct: k + 1, revealed: 0, total: 6 }),
          `${name} correct posts ${JSON.stringify(m)}`,
        );
      }
      if (reveal) {
        await openStep(frame, 'r_1M');
        await frame.getByTestId('wb-reveal-step').click();
        checked = await waitForMessages(page, 'step-checked', 7, 'r_1M revealed');
        const m = checked[6];
        check(
          m.step === 'r_1M' && m.correct === true && m.revealed === true &&
            JSON.stringify(m.progress) === JSON.stringify({ correct: 5, revealed: 1, total: 6 }),
          `r_1M revealed posts ${JSON.stringify(m)}`,
        );
      }
      const [done] = await waitForMessages(page, 'exercise-complete', 1, 'the last step');
      const want = reveal
        ? { score: 5 / 6, correct: 5, total: 6, revealed: ['r_1M'] }
        : { score: 1, correct: 6, total: 6, revealed: [] };
      check(
        Math.abs(done.score - want.score) < 1e-12 && done.correct === want.correct && done.total === want.total &&
          JSON.stringify(done.revealed) === JSON.stringify(want.revealed) && done.exercise === checked[0].exercise,
        `exercise-complete is ${JSON.stringify(done)}, not ${JSON.stringify(want)}`,
      );
      check((await messages(page)).filter((m) => m.type === 'exercise-complete').length === 1, 'exercise-complete posted twice');
      await waitForText(page, 'score', reveal ? 'Complete: score 83 % (revealed: r_1M)' : 'Complete: score 100 %', 'the host page');
      check(problems.length === 0, `problems:\n  ${problems.join('\n  ')}`);
      console.log(`course site: ${checked.length} step-checked, then exercise-complete ${JSON.stringify(done)}`);
    },
    { viewport: { width: 1280, height: 800 } },
  );
}

async function main() {
  const dist = await distFromArgs('node tests/e2e/embed.mjs <dist directory>');
  await mkdir(artifacts, { recursive: true });
  const names = (await readdir(path.join(repo, 'exercises'))).filter((n) => n.endsWith('.toml')).sort();
  check(names.length >= 6, `only ${names.length} shipped exercises found`);
  const { server, url } = await serve(dist);
  try {
    await withBrowser(
      async (context) => {
        const page = context.pages()[0] || (await context.newPage());
        const problems = watchProblems(page);
        for (const name of names) {
          // The student's id from the link: an exercise with [variants] asks for it otherwise.
          await open(page, url, `exercise=exercises/${name}&student=embed-test`);
          const height = await page.evaluate(() => document.documentElement.scrollHeight);
          check(height <= MAX_HEIGHT, `embedded ${name} is ${height} px tall at 1000 px wide (at most ${MAX_HEIGHT})`);
          check((await page.locator('[role=tablist]').count()) === 0, `embedded ${name} shows tabs nobody asked for`);
          check((await page.getByTestId('show-fig4').count()) === 0, `embedded ${name} shows the figure picker`);
          // The host fixes the exercise: nothing to pick another, leave it, share or package it.
          for (const id of ['ex-pick', 'ex-leave', 'ex-link', 'ex-copy', 'ex-scorm', 'tab-editor']) {
            check((await page.getByTestId(id).count()) === 0, `embedded ${name} shows [data-testid=${id}]`);
          }
          check((await page.locator('#model').count()) === 0, `embedded ${name} shows the Model select`);
          if (name === 'rr-paper.toml') await page.screenshot({ path: path.join(artifacts, 'embed-rr-paper.png'), fullPage: true });
          console.log(`embed ${name}: ${height} px tall`);
        }
        await open(page, url, 'exercise=exercises/rr-paper.toml&show=numbers,figures');
        await page.getByTestId('tab-chain').click();
        // The panel's part is fetched when the tab is first clicked (src/ui/lazy.rs).
        await page.getByTestId('results-t').waitFor({ timeout: 20000 });
        check(await page.getByTestId('show-fig4').isVisible(), 'show=figures: no figure picker');
        check((await page.getByTestId('tab-symbolic').count()) === 0, 'show=numbers,figures also shows Symbolic');
        console.log('embed with show=numbers,figures: the numbers tab and the figure picker');
        check(problems.length === 0, `problems:\n  ${problems.join('\n  ')}`);
      },
      { viewport: { width: 1000, height: 800 } },
    );
    await courseSite(url, false);
    await courseSite(url, true);
  } finally {
    server.close();
  }
}

run(main, 'embed');
