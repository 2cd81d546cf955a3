// End-to-end test of the view column, in real (headless) Chromium.
//
//   trunk build --release && node scripts/postbuild.mjs dist && node tests/e2e/view.mjs dist
//
// On the paper's R-R: the l2 slider moves M (r_1M grows by what l2 grew, eq. 8); a wrong
// T_12 checked draws the student's frame in the 3D view (its pixels differ from the correct
// T_12's), a wrong r_1M a dashed curve in Fig. 4, which the toggle hides; Fig. 4's circle
// is round within 1 % by pixels. On the SCARA: the Fig. 4 caption names it (not the R-R),
// the column stands upright and the arm is level in the Front view (by pixels), no two
// frame labels overlap, θ1's slider is in degrees, and the model is still chosen after a
// reload. Screenshots: tests/e2e/artifacts/view-*.png.

import { mkdir } from 'node:fs/promises';
import path from 'node:path';

import { STEPS, cellLabel, openStep } from './paper_rr.mjs';
import { showPanel } from './panels.mjs';
import { check, distFromArgs, repo, run, serve, watchProblems, withBrowser } from './support.mjs';

const artifacts = path.join(repo, 'tests', 'e2e', 'artifacts');
/** The student's colour (plot::STUDENT, ui/scene.rs STUDENT). */
const PURPLE = [123, 31, 162];

/** How many pixels of `canvas` are within `tol` of `rgb` (optionally inside a box). */
async function countColour(page, selector, rgb, tol = 40, box = null) {
  return page.evaluate(
    ([sel, want, tol, box]) => {
      const c = document.querySelector(sel);
      const [x, y, w, h] = box || [0, 0, c.width, c.height];
      const d = c.getContext('2d').getImageData(x, y, w, h).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) {
        if (Math.abs(d[i] - want[0]) + Math.abs(d[i + 1] - want[1]) + Math.abs(d[i + 2] - want[2]) <= tol) n++;
      }
      return n;
    },
    [selector, rgb, tol, box],
  );
}

async function typeStep(page, name, cells) {
  await openStep(page, name);
  for (let i = 0; i < cells.length; i++) {
    await page.getByLabel(cellLabel(name, cells.length, i), { exact: true }).fill(cells[i]);
  }
  await page.getByLabel(cellLabel(name, cells.length, cells.length - 1), { exact: true }).press('Enter');
  await page.getByTestId('wb-summary').waitFor({ timeout: 5000 });
}

const sceneState = async (page) => JSON.parse(await page.locator('#scene').getAttribute('data-scene'));
const layout = async (page, id) => JSON.parse(await page.locator(`#canvas-${id}`).getAttribute('data-layout'));
const shownR = async (page) => {
  await showPanel(page, 'chain');
  const out = [];
  for (let i = 0; i < 3; i++) out.push(Number((await page.getByTestId(`r_1M-${i}`).textContent()).trim()));
  await showPanel(page, 'work');
  return out;
};

async function main() {
  const dist = await distFromArgs('node tests/e2e/view.mjs <dist directory>');
  await mkdir(artifacts, { recursive: true });
  const { server, url } = await serve(dist);
  try {
    await withBrowser(
      async (context) => {
        const page = context.pages()[0] || (await context.newPage());
        const problems = watchProblems(page);
        await page.goto(url, { waitUntil: 'load' });
        await page.getByTestId('wb-progress').waitFor({ timeout: 20000 });
        await page.locator('#canvas-fig4').waitFor({ timeout: 10000 });
        await page.locator('#model').selectOption('rr-paper');
        await page.locator('#canvas-fig4[data-layout]').waitFor({ timeout: 10000 });

        // ---- Fig. 4 at equal scales: the R-R's circle is round by pixels ----
        const fig4 = await layout(page, 'fig4');
        const plane = fig4.charts.find((c) => c.kind === 'plane');
        check(plane, 'Fig. 4 has no y1M(x1M) chart');
        const hex = plane.colour.replace('#', '');
        const rgb = [0, 2, 4].map((i) => parseInt(hex.slice(i, i + 2), 16));
        const extent = await page.evaluate(
          ([p, rgb]) => {
            const c = document.querySelector('#canvas-fig4');
            const [l, t, r, b] = p;
            const d = c.getContext('2d').getImageData(l + 2, t + 2, r - l - 4, b - t - 4).data;
            const w = r - l - 4;
            let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
            for (let i = 0; i < d.length; i += 4) {
              if (Math.abs(d[i] - rgb[0]) + Math.abs(d[i + 1] - rgb[1]) + Math.abs(d[i + 2] - rgb[2]) > 60) continue;
              const k = i / 4;
              const [x, y] = [k % w, Math.floor(k / w)];
              x0 = Math.min(x0, x);
              x1 = Math.max(x1, x);
              y0 = Math.min(y0, y);
              y1 = Math.max(y1, y);
            }
            return [x1 - x0 + 1, y1 - y0 + 1];
          },
          [plane.plot, rgb],
        );
        const roundness = extent[0] / extent[1];
        check(Math.abs(roundness - 1) <= 0.01, `Fig. 4's circle is ${extent[0]} × ${extent[1]} px (${roundness.toFixed(3)}), not round within 1 %`);
        console.log(`Fig. 4: the R-R's circle is ${extent[0]} × ${extent[1]} px`);

        // ---- The l2 slider moves M: r_1M = (l2 + l3)·[cos, sin, 0] grows by Δl2 ----
        const rBefore = await shownR(page);
        const mBefore = (await sceneState(page)).m;
        const sliders = page.getByTestId('parameter-sliders');
        await sliders.waitFor({ timeout: 5000 });
        const l2 = await page.evaluate(() => {
          const rows = [...document.querySelectorAll('[data-testid="parameter-sliders"] tr')];
          return rows.findIndex((r) => r.querySelector('var')?.textContent === 'l2');
        });
        check(l2 >= 0, 'no slider for l2');
        const l2Before = Number(await page.getByTestId(`parameter-value-${l2}`).inputValue());
        await page.getByTestId(`parameter-${l2}`).fill(String(l2Before + 0.2));
        await page.waitForFunction(
          (i) => Number(document.querySelector(`[data-testid="parameter-value-${i}"]`).value) > 0,
          l2,
          { timeout: 5000 },
        );
        const l2After = Number(await page.getByTestId(`parameter-value-${l2}`).inputValue());
        check(Math.abs(l2After - l2Before - 0.2) < 0.01, `the l2 field shows ${l2After} after moving the slider from ${l2Before} by 0.2`);
        const rAfter = await shownR(page);
        const grown = Math.hypot(...rAfter) - Math.hypot(...rBefore);
        check(Math.abs(grown - (l2After - l2Before)) < 1e-4, `r_1M grew by ${grown}, l2 by ${l2After - l2Before} (eq. 8)`);
        const mAfter = (await sceneState(page)).m;
        check(Math.hypot(mAfter[0] - mBefore[0], mAfter[1] - mBefore[1]) > 3, 'M did not move in the 3D view with l2');
        // A typed value too; a word is refused beside the field, the value kept.
        await page.getByTestId(`parameter-value-${l2}`).fill('zero');
        await page.locator(`#parameter-message-${l2}`).waitFor({ timeout: 5000 });
        check((await page.locator(`#parameter-message-${l2}`).textContent()).includes('not a number'), 'a word in the l2 field is not refused');
        await page.getByTestId('parameters-reset').click();
        await page.waitForFunction(
          ([i, v]) => Number(document.querySelector(`[data-testid="parameter-value-${i}"]`).value) === v,
          [l2, l2Before],
          { timeout: 5000 },
        );
        const rReset = await shownR(page);
        check(rReset.every((v, i) => Math.abs(v - rBefore[i]) < 1e-9), `Reset does not give back r_1M = [${rBefore}] (shows [${rReset}])`);
        await page.locator('#scene').screenshot({ path: path.join(artifacts, 'view-l2-slider.png') });
        console.log(`l2 slider: l2 ${l2Before} → ${l2After} moved M by ${grown.toFixed(6)} m (eq. 8); Reset gives it back`);

        // ---- The student's T_12 drawn: a wrong one puts its frame elsewhere ----
        // Nothing typed yet: nothing to draw and nothing said about it (the view was drawn:
        // M moved above).
        const blankNote = (await page.getByTestId('answer-note').textContent()).trim();
        check(blankNote === '', `an empty T_12 is already talked about: "${blankNote}"`);
        await page.getByTestId('wb-labels').check();
        const [, t12] = STEPS.find(([n]) => n === 'T_12');
        const scenePixels = () => page.evaluate(() => document.querySelector('#scene').toDataURL());
        await typeStep(page, 'T_12', t12);
        await page.waitForFunction(() => JSON.parse(document.querySelector('#scene').dataset.scene).ghost !== null, null, { timeout: 5000 });
        const right = await scenePixels();
        const rightGhost = (await sceneState(page)).ghost;
        const wrong = [...t12];
        wrong[3] = '0.5'; // a translation along x that the R-R's T_12 does not have
        await typeStep(page, 'T_12', wrong);
        await page.waitForFunction(
          (g) => {
            const s = JSON.parse(document.querySelector('#scene').dataset.scene);
            return s.ghost && Math.hypot(s.ghost[0] - g[0], s.ghost[1] - g[1]) > 5;
          },
          rightGhost,
          { timeout: 5000 },
        );
        check((await scenePixels()) !== right, 'the wrong T_12 draws the same 3D view as the right one');
        check((await countColour(page, '#scene', PURPLE)) > 20, 'no frame of the student in the 3D view');
        await page.locator('#scene').screenshot({ path: path.join(artifacts, 'view-wrong-t12.png') });
        console.log('the student\'s T_12: a wrong one draws "your T_12" away from the right one');

        // ---- The student's r_1M: a dashed curve in Fig. 4 (and in the 3D view) ----
        check((await countColour(page, '#canvas-fig4', PURPLE)) === 0, 'Fig. 4 shows a student curve before r_1M is typed');
        await typeStep(page, 'r_1M', ['l2*cos(q1+q2)', 'l2*sin(q1+q2)', '0', '1']);
        await page.waitForFunction(
          (want) => {
            const c = document.querySelector('#canvas-fig4');
            const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
            let n = 0;
            for (let i = 0; i < d.length; i += 4) {
              if (Math.abs(d[i] - want[0]) + Math.abs(d[i + 1] - want[1]) + Math.abs(d[i + 2] - want[2]) <= 40) n++;
            }
            return n > 200;
          },
          PURPLE,
          { timeout: 10000 },
        );
        check((await sceneState(page)).student_trace > 10, 'the student\'s r_1M is not drawn in the 3D view');
        await page.locator('#canvas-fig4').screenshot({ path: path.join(artifacts, 'view-wrong-r1m-fig4.png') });
        // An entry that does not read: skipped, with a note; the drawing does not break.
        await typeStep(page, 'r_1M', ['l2*cos(q1+', 'l2*sin(q1+q2)', '0', '1']);
        await page.waitForFunction(() => document.querySelector('[data-testid="answer-note"]').textContent.includes('row 1'), null, { timeout: 5000 });
        check((await countColour(page, '#canvas-fig4', PURPLE)) === 0, 'an unreadable entry still draws a curve');
        await typeStep(page, 'r_1M', ['l2*cos(q1+q2)', 'l2*sin(q1+q2)', '0', '1']);
        await page.getByTestId('show-answer').uncheck();
        await page.waitForFunction(
          () => {
            const c = document.querySelector('#canvas-fig4');
            const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
            for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - 123) + Math.abs(d[i + 1] - 31) + Math.abs(d[i + 2] - 162) <= 40) return false;
            return true;
          },
          null,
          { timeout: 5000 },
        );
        await page.getByTestId('show-answer').check();
        // Opened large, Fig. 4 draws the same dashed answer (the SVG's purple strokes).
        await page.getByTestId('enlarge-fig4').click();
        await page.waitForFunction(() => document.querySelector('[data-testid="zoom-fig4"]')?.open && document.querySelector('[data-testid="zoom-fig4"] svg'));
        const purpleStrokes = () => page.evaluate(() => document.querySelectorAll('[data-testid="zoom-fig4"] svg [stroke="#7B1FA2"]').length);
        check((await purpleStrokes()) > 10, `the enlarged Fig. 4 does not draw the student's r_1M (${await purpleStrokes()} dashes)`);
        await page.getByTestId('zoom-fig4').screenshot({ path: path.join(artifacts, 'view-fig4-enlarged-answer.png') });
        await page.getByTestId('show-answer').evaluate((c) => c.click());
        await page.waitForFunction(() => document.querySelectorAll('[data-testid="zoom-fig4"] svg [stroke="#7B1FA2"]').length === 0, null, { timeout: 5000 });
        await page.getByTestId('show-answer').evaluate((c) => c.click());
        await page.waitForFunction(() => document.querySelectorAll('[data-testid="zoom-fig4"] svg [stroke="#7B1FA2"]').length > 10, null, { timeout: 5000 });
        await page.keyboard.press('Escape');
        await page.waitForFunction(() => !document.querySelector('[data-testid="zoom-fig4"]').open);
        console.log('the student\'s r_1M: dashed in Fig. 4 and the 3D view; an unreadable entry is named; the toggle hides it; the enlarged Fig. 4 draws it too');

        // ---- The SCARA: caption, column and arm, labels, degrees, remembered ----
        await page.locator('#model').selectOption('scara');
        await page.waitForFunction(() => document.querySelector('#model').value === 'scara', null, { timeout: 10000 });
        await page.getByTestId('show-fig4').check();
        await page.locator('[data-testid="figure-fig4"] figcaption').waitFor({ timeout: 10000 });
        const caption = await page.locator('[data-testid="figure-fig4"] figcaption').textContent();
        check(caption.includes('SCARA') && !caption.includes('R-R '), `the SCARA's Fig. 4 caption: "${caption}"`);
        const theta1 = await page.locator('label[for="joint-0"]').textContent();
        check(theta1.includes('[deg]'), `θ1's slider is labelled "${theta1}", not in degrees`);
        await page.getByTestId('by-hand').check();
        check(Number(await page.locator('#joint-0').getAttribute('max')) === 132, 'θ1\'s slider does not run to 132°');
        await page.locator('#joint-0').fill('40');
        const before = JSON.stringify((await sceneState(page)).view);
        await page.getByTestId('view-front').click();
        await page.waitForFunction((b) => JSON.stringify(JSON.parse(document.querySelector('#scene').dataset.scene).view) !== b, before, { timeout: 5000 });
        const front = await sceneState(page);
        const [o1, o2] = front.origins;
        await page.locator('#scene').screenshot({ path: path.join(artifacts, 'view-scara-front.png') });
        const LINK = [31, 78, 121];
        // The column: link pixels straight up from O1 (beside the z1 axis drawn over it);
        // the arm: link pixels along the row of O2 from above O1 to O2.
        const span = Math.round(o1[1] - o2[1]) - 14;
        // (a pixel wholly inside the 6 px link and off the 2 px axis drawn along it)
        const column = await countColour(page, '#scene', LINK, 60, [Math.ceil(o1[0] + 1), Math.round(o2[1]) + 7, 1, span]);
        check(span > 20 && column >= 0.8 * span, `the SCARA's column is not upright in the Front view (${column} of ${span} px)`);
        const [xa, xb] = [Math.min(o1[0], o2[0]) + 6, Math.max(o1[0], o2[0]) - 6];
        const arm = await countColour(page, '#scene', LINK, 60, [Math.round(xa), Math.ceil(o2[1] + 1), Math.round(xb - xa), 1]);
        // (frame axes and labels drawn over the arm take a few of its pixels)
        check(xb - xa > 20 && arm >= 0.7 * (xb - xa), `the SCARA's arm is not level in the Front view (${arm} of ${Math.round(xb - xa)} px)`);
        const boxes = front.labels.map(([t, [x, y]]) => [x - 3.5 * t.length - 1, y - 7, x + 3.5 * t.length + 1, y + 7, t]);
        for (let i = 0; i < boxes.length; i++) {
          for (let j = i + 1; j < boxes.length; j++) {
            const [a, b] = [boxes[i], boxes[j]];
            check(!(a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]), `frame labels ${a[4]} and ${b[4]} overlap`);
          }
        }
        // ---- A figure opened large: its labels as tall as the page's text ----
        const shownScale = await page.locator('#canvas-fig4').evaluate((c) => c.clientWidth / c.width);
        // Playing, so that the open figure must follow the time.
        await page.getByTestId('play').click();
        await page.getByTestId('enlarge-fig4').click();
        const zoom = page.getByTestId('zoom-fig4');
        await page.waitForFunction(() => document.querySelector('[data-testid="zoom-fig4"]')?.open && document.querySelector('[data-testid="zoom-fig4"] svg'));
        const tick = await zoom.evaluate((d) => {
          const texts = [...d.querySelectorAll('svg text')];
          const label = texts.find((e) => /^-?\d+(\.\d+)?$/.test(e.textContent.trim()));
          return { count: texts.length, height: label ? label.getBoundingClientRect().height : 0, titles: texts.map((e) => e.textContent).join('|') };
        });
        check(tick.titles.includes('x1M = x1M(t)'), `the enlarged Fig. 4 is not Fig. 4: ${tick.titles.slice(0, 200)}`);
        check(tick.height >= 11, `an enlarged tick label is ${tick.height.toFixed(1)} px tall (on the page's canvas about ${(11 * shownScale).toFixed(1)} px)`);
        const focusedClose = await page.evaluate(() => document.activeElement?.dataset.testid);
        check(focusedClose === 'zoom-close-fig4', `the open dialog's focus is on ${focusedClose}, not its Close button`);
        // It follows the time: the markers move while it is open.
        const markupBefore = await zoom.locator('.figure-zoom-picture').innerHTML();
        await page.waitForFunction(
          (before) => document.querySelector('[data-testid="zoom-fig4"] .figure-zoom-picture').innerHTML !== before,
          markupBefore,
          { timeout: 5000 },
        );
        await page.getByTestId('zoom-fig4').screenshot({ path: path.join(artifacts, 'view-fig4-enlarged.png') });
        await page.keyboard.press('Escape');
        await page.waitForFunction(() => !document.querySelector('[data-testid="zoom-fig4"]').open);
        const back = await page.evaluate(() => document.activeElement?.dataset.testid);
        check(back === 'enlarge-fig4', `closed, the focus is on ${back}, not the Enlarge button`);
        await page.getByTestId('play').click();
        check(markupBefore.length > 1000, 'the enlarged figure is empty');
        console.log(`Fig. 4 enlarged: tick labels ${tick.height.toFixed(1)} px tall (${(11 * shownScale).toFixed(1)} px on the page); Escape closes, focus back`);

        await page.reload({ waitUntil: 'load' });
        await page.getByTestId('wb-progress').waitFor({ timeout: 20000 });
        check((await page.locator('#model').inputValue()) === 'scara', 'the SCARA is forgotten on reload');
        console.log(`SCARA: caption names it; column upright (${column}/${span} px), arm level (${arm} px) in the Front view; ${boxes.length} labels apart; θ1 in degrees; remembered`);
        check(problems.length === 0, `problems:\n  ${problems.join('\n  ')}`);
      },
      { viewport: { width: 1280, height: 800 } },
    );
  } finally {
    server.close();
  }
}

run(main, 'view');
