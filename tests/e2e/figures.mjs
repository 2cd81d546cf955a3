// End-to-end test of the figures, the 3D view and the player, in real (headless) Chromium.
//
//   trunk build --release && node tests/e2e/figures.mjs dist
//
// Serves the dist directory on 127.0.0.1 (a free port) and checks what a student sees:
// - rr-paper opens with the paper's Fig. 4, rtt-paper with Fig. 7; every chart of every
//   figure has pixels of its curve's colour inside its plot area (read back from the
//   canvas, not just "a canvas exists");
// - after setting t = 10, each marker is where the r_1M shown in the results (checked
//   against the paper's eqs. 8 and 17) falls in its chart, found by its red pixels;
// - moving t redraws only the markers over the axes and curves kept as images: the axes
//   and labels are all still there, and moving back gives the first picture, pixel for pixel;
// - Fig. 11, the velocity and the acceleration: at t = 10 each marker is where eq. (8)
//   and its derivatives put it (|r| = 0.7 m), and at t = 5 each curve passes its value;
// - the SVG export parses (DOMParser: <svg> with a path or polyline), the PNG export is a
//   PNG, the CSV export of rr-paper has a header and 29,001 rows, and every column of
//   its row at t = 10 is eq. (8) and its derivatives (of rtt-paper's, eqs. 17-19);
// - playing moves the time (past 10.2 s), pausing keeps it over 10 drawn frames, and the
//   tab being hidden stops it;
// - the 3D view draws the chain and turns with the standard views;
// - an invalid time grid shows its message beside the field and keeps the trajectory;
// - the workspace figure draws pixels in its 3D chart and its three projections.
// Any console error or page error fails the test. Screenshots of every figure and of the
// 3D view go to tests/e2e/artifacts/. playwright-core is taken from
// $CHAINLAB_TOOLS/node_modules (default: <repo>/.tools, see scripts/tools.sh).

import { mkdir, readFile } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { Failure, animationFrames, check, distFromArgs, problemCheck, serve, watchProblems, withBrowser } from './support.mjs';
import { showPanel } from './panels.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const artifacts = path.join(here, 'artifacts');

// The page prints 6 decimals.
const TOL = 1e-6;
// How far (pixels) a marker's red centre may be from where its value maps.
const MARKER_TOL = 2.5;
// The fewest pixels of its colour a chart's curve must have.
const MIN_CURVE_PIXELS = 150;
// The fewest pixels of text and axes a figure must have outside its plot areas.
const MIN_AXES_PIXELS = 1000;
const FIGURES = ['fig4', 'fig7', 'fig8', 'fig11', 'velocity', 'acceleration'];

/** r_1M of the paper's R-R as written, eq. (8): one link l2 + l3 = 0.7 m at 0.7 t. */
function rrPaper(t) {
  return [0.7 * Math.cos(0.7 * t), 0.7 * Math.sin(0.7 * t), 0];
}

/** r_1M of the paper's R-T-T, eq. (17). */
function rttPaper(t) {
  const [phi, eta, xi] = [0.35 * t, 0.1 * t, 0.1 * t];
  return [(0.5 + eta) * Math.cos(phi), (0.5 + eta) * Math.sin(phi), 0.3 + xi];
}

/** Every column of the trajectory CSV of rr-paper at t, from eq. (8) and its derivatives. */
function rrPaperColumns(t) {
  const [w, L] = [0.35, 0.7];
  const a = 2 * w * t;
  return {
    t,
    phi2: w * t, phi2_dot: w, phi2_ddot: 0,
    phi3: w * t, phi3_dot: w, phi3_ddot: 0,
    x1M: L * Math.cos(a), y1M: L * Math.sin(a), z1M: 0,
    vx1M: -L * 2 * w * Math.sin(a), vy1M: L * 2 * w * Math.cos(a), vz1M: 0,
    ax1M: -L * 4 * w * w * Math.cos(a), ay1M: -L * 4 * w * w * Math.sin(a), az1M: 0,
  };
}

/** Every column of the trajectory CSV of rtt-paper at t: eqs. (17)-(19). */
function rttPaperColumns(t) {
  const [w, v23, v34, d4, b] = [0.35, 0.1, 0.1, 0.5, 0.3];
  const [phi, xi, eta] = [w * t, v23 * t, v34 * t];
  const [c, s] = [Math.cos(phi), Math.sin(phi)];
  const rho = d4 + eta;
  return {
    t,
    phi12: phi, phi12_dot: w, phi12_ddot: 0,
    xi23: xi, xi23_dot: v23, xi23_ddot: 0,
    eta34: eta, eta34_dot: v34, eta34_ddot: 0,
    x1M: rho * c, y1M: rho * s, z1M: b + xi,
    vx1M: v34 * c - rho * w * s, vy1M: v34 * s + rho * w * c, vz1M: v23,
    ax1M: -2 * v34 * w * s - rho * w * w * c, ay1M: 2 * v34 * w * c - rho * w * w * s, az1M: 0,
  };
}

/** The CSV's row at time `t` (the grid's sample there), checked column by column. */
function checkCsvRow(what, body, t, columns) {
  const lines = body.trimEnd().split('\n');
  const header = lines[0].split(',');
  const row = lines.slice(1).map((l) => l.split(',').map(Number)).find((r) => Math.abs(r[0] - t) < 1e-9);
  check(row, `${what}: no row at t = ${t}`);
  const want = columns(row[0]);
  check(
    header.length === Object.keys(want).length && header.every((h) => h in want),
    `${what}: the columns are ${header.join(',')}, not ${Object.keys(want).join(',')}`,
  );
  header.forEach((h, i) => {
    check(Math.abs(row[i] - want[h]) <= 1e-9 * (1 + Math.abs(want[h])), `${what} at t = ${t}: ${h} = ${row[i]}, the paper gives ${want[h]}`);
  });
  console.log(`${what}: all ${header.length} columns at t = ${t} are the paper's`);
}

/** The figure's layout (data-layout of its canvas), waiting until it is drawn. */
async function layout(page, figure) {
  const handle = await page.waitForFunction(
    (id) => document.querySelector(`#canvas-${id}`)?.getAttribute('data-layout'),
    figure,
    { timeout: 10000 },
  );
  return JSON.parse(await handle.jsonValue());
}

/**
 * For each chart of the figure: the number of pixels of its curve's colour inside its plot
 * area (3 pixels in from the edges, which the axes draw), and the centre of the red marker
 * pixels near where the layout says the marker is.
 */
async function readCharts(page, figure) {
  return page.evaluate((id) => {
    const canvas = document.querySelector(`#canvas-${id}`);
    const layout = JSON.parse(canvas.getAttribute('data-layout'));
    const ctx = canvas.getContext('2d');
    const hex = (h) => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16));
    return layout.charts.map((chart) => {
      const [l, t, r, b] = chart.plot;
      const w = r - l - 6;
      const h = b - t - 6;
      const data = ctx.getImageData(l + 3, t + 3, w, h).data;
      const [cr, cg, cb] = hex(chart.colour);
      let curve = 0;
      for (let i = 0; i < data.length; i += 4) {
        const d = Math.hypot(data[i] - cr, data[i + 1] - cg, data[i + 2] - cb);
        if (d <= 40) curve++;
      }
      let marker = null;
      if (chart.marker) {
        const [mx, my] = chart.marker;
        const R = 9;
        const near = ctx.getImageData(mx - R, my - R, 2 * R + 1, 2 * R + 1).data;
        let n = 0;
        let sx = 0;
        let sy = 0;
        for (let y = 0; y <= 2 * R; y++) {
          for (let x = 0; x <= 2 * R; x++) {
            const i = 4 * (y * (2 * R + 1) + x);
            if (near[i] > 200 && near[i + 1] < 60 && near[i + 2] < 60) {
              n++;
              sx += x;
              sy += y;
            }
          }
        }
        if (n > 0) marker = { pixels: n, x: mx - R + sx / n, y: my - R + sy / n };
      }
      return { title: chart.title, kind: chart.kind, colour: chart.colour, curve, marker, chart };
    });
  }, figure);
}

/** The figure's canvas as a PNG data URL (its exact pixels). */
function picture(page, figure) {
  return page.evaluate((id) => document.querySelector(`#canvas-${id}`).toDataURL(), figure);
}

/**
 * The number of dark grey pixels (the text and axes colour #333, anti-aliased) outside every
 * chart's plot area: titles, tick labels, axis labels and the axes themselves.
 */
function axesPixels(page, figure) {
  return page.evaluate((id) => {
    const canvas = document.querySelector(`#canvas-${id}`);
    const plots = JSON.parse(canvas.getAttribute('data-layout')).charts.map((c) => c.plot);
    const d = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
    let n = 0;
    for (let y = 0; y < canvas.height; y++) {
      for (let x = 0; x < canvas.width; x++) {
        if (plots.some(([l, t, r, b]) => x >= l && x < r && y >= t && y < b)) continue;
        const i = 4 * (y * canvas.width + x);
        const [r, g, b] = [d[i], d[i + 1], d[i + 2]];
        if (Math.max(r, g, b) < 160 && Math.abs(r - g) < 20 && Math.abs(g - b) < 20) n++;
      }
    }
    return n;
  }, figure);
}

/** Where the value (x, y) maps in a chart's plot area. */
function mapped(chart, x, y) {
  const [l, t, r, b] = chart.plot;
  const [x0, x1] = chart.x_range;
  const [y0, y1] = chart.y_range;
  return [l + ((x - x0) / (x1 - x0)) * (r - l), t + ((y1 - y) / (y1 - y0)) * (b - t)];
}

/**
 * How far (pixels) the curve of chart `index` of `figure` passes from the point (x, y) of
 * its plot: the distance to the nearest pixel of its colour around it (null if none
 * within 12 pixels).
 */
function curveDistance(page, figure, index, [x, y]) {
  return page.evaluate(
    ([id, k, px, py]) => {
      const canvas = document.querySelector(`#canvas-${id}`);
      const chart = JSON.parse(canvas.getAttribute('data-layout')).charts[k];
      const R = 12;
      const [x0, y0] = [Math.round(px) - R, Math.round(py) - R];
      const d = canvas.getContext('2d').getImageData(x0, y0, 2 * R + 1, 2 * R + 1).data;
      const c = [1, 3, 5].map((i) => parseInt(chart.colour.slice(i, i + 2), 16));
      let best = null;
      for (let i = 0; i < d.length; i += 4) {
        if (Math.hypot(d[i] - c[0], d[i + 1] - c[1], d[i + 2] - c[2]) > 40) continue;
        const [qx, qy] = [x0 + ((i / 4) % (2 * R + 1)), y0 + Math.floor(i / 4 / (2 * R + 1))];
        const dist = Math.hypot(qx - px, qy - py);
        if (best === null || dist < best) best = dist;
      }
      return best;
    },
    [figure, index, x, y],
  );
}

async function main() {
  const dist = await distFromArgs('node tests/e2e/figures.mjs <dist directory>');
  await mkdir(artifacts, { recursive: true });

  const { server, url } = await serve(dist);
  try {
    await withBrowser(async (context) => {
      const page = context.pages()[0] || (await context.newPage());
      const noProblems = problemCheck(watchProblems(page));

      await page.goto(url, { waitUntil: 'load' });
      const select = page.getByLabel('Model');
      await select.waitFor({ timeout: 20000 });
      const field = page.getByLabel('t [s]', { exact: true });
      // The numbers (results-t, r_1M) are in the chain's panel, loaded when first shown.
      await showPanel(page, 'chain');

      /** Sets t by typing and waits until the results show it. */
      const setTime = async (t) => {
        await field.fill(String(t));
        await page.waitForFunction(
          (want) => Number(document.querySelector('[data-testid="results-t"]')?.textContent) === want,
          t,
          { timeout: 5000 },
        );
      };
      const shownR = async () => {
        const out = [];
        for (let i = 0; i < 3; i++) out.push(Number((await page.getByTestId(`r_1M-${i}`).textContent()).trim()));
        return out;
      };
      const checked = (figure) => page.getByTestId(`show-${figure}`).isChecked();

      /** Every chart of `figure` shows its curve; screenshot of the canvas. */
      const checkCurves = async (model, figure) => {
        await layout(page, figure);
        const charts = await readCharts(page, figure);
        for (const c of charts) {
          check(
            c.curve >= MIN_CURVE_PIXELS,
            `${model} ${figure} "${c.title}": only ${c.curve} pixels of the curve colour ${c.colour} in the plot area`,
          );
        }
        await page.getByTestId(`canvas-${figure}`).screenshot({ path: path.join(artifacts, `figure-${model}-${figure}.png`) });
        console.log(`${model} ${figure}: ${charts.map((c) => `"${c.title}" ${c.curve} px`).join(', ')}`);
        return charts;
      };

      /** Each marker's red centre is where the shown values map in its chart. */
      const checkMarkers = (model, charts, values) => {
        charts.forEach((c, i) => {
          if (!values[i]) return;
          const [ex, ey] = mapped(c.chart, ...values[i]);
          check(c.marker, `${model} "${c.title}": no red marker near ${c.chart.marker}`);
          const off = Math.hypot(c.marker.x - ex, c.marker.y - ey);
          check(
            off <= MARKER_TOL,
            `${model} "${c.title}": the marker is at (${c.marker.x.toFixed(1)}, ${c.marker.y.toFixed(1)}), ` +
              `the shown values (${values[i].map((v) => v.toFixed(6))}) map to (${ex.toFixed(1)}, ${ey.toFixed(1)})`,
          );
        });
      };

      // ---- rr-paper: Fig. 4 by default ----
      check((await select.inputValue()) === 'rr-paper', 'the default model is not rr-paper');
      check(await checked('fig4'), 'Fig. 4 is not shown for rr-paper');
      check(!(await checked('fig7')), 'Fig. 7 is shown for rr-paper');
      check((await page.locator('canvas[id^=canvas-]:not(#canvas-workspace)').count()) === 1, 'more than one figure shown by default');
      await checkCurves('rr-paper', 'fig4');
      const startAxes = await axesPixels(page, 'fig4');
      check(startAxes >= MIN_AXES_PIXELS, `rr-paper fig4: only ${startAxes} pixels of text and axes outside the plot areas`);

      await setTime(10);
      let r = await shownR();
      rrPaper(10).forEach((v, i) => check(Math.abs(r[i] - v) <= TOL, `rr-paper r_1M[${i}] = ${r[i]}, eq. (8) gives ${v}`));
      let charts = await readCharts(page, 'fig4');
      checkMarkers('rr-paper', charts, [[r[0], r[1]], [10, r[0]], [10, r[1]]]);
      console.log(`rr-paper t = 10: r_1M = [${r}], markers where they belong`);

      // Moving t redraws only the markers, over the axes and curves the figure keeps as
      // images: the axes are all still there, and moving back gives the very same picture.
      const picture10 = await picture(page, 'fig4');
      const axes10 = await axesPixels(page, 'fig4');
      await setTime(15);
      const moved = await page
        .waitForFunction(([id, old]) => document.querySelector(`#canvas-${id}`).toDataURL() !== old, ['fig4', picture10], {
          timeout: 5000,
        })
        .then(() => true, () => false);
      check(moved, 'rr-paper fig4: the picture did not change when t moved to 15');
      const axes15 = await axesPixels(page, 'fig4');
      check(axes15 === axes10, `rr-paper fig4: ${axes15} pixels of axes and labels at t = 15, ${axes10} at t = 10`);
      await setTime(10);
      const back = await page
        .waitForFunction(([id, want]) => document.querySelector(`#canvas-${id}`).toDataURL() === want, ['fig4', picture10], {
          timeout: 5000,
        })
        .then(() => true, () => false);
      check(back, 'rr-paper fig4: back at t = 10 the picture differs from the one drawn there before');
      checkMarkers('rr-paper back at t = 10', await readCharts(page, 'fig4'), [[r[0], r[1]], [10, r[0]], [10, r[1]]]);
      console.log(`rr-paper fig4: t moved 10 → 15 → 10: axes and labels kept (${axes10} px), the same picture again`);

      // Exports.
      const download = async (testid) => {
        const [d] = await Promise.all([page.waitForEvent('download', { timeout: 15000 }), page.getByTestId(testid).click()]);
        const file = await d.path();
        return { name: d.suggestedFilename(), body: await readFile(file) };
      };
      const svg = await download('svg-fig4');
      check(svg.name === 'rr-paper-fig4.svg', `the SVG is saved as ${svg.name}`);
      const parsed = await page.evaluate((text) => {
        const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
        return {
          root: doc.documentElement.nodeName,
          error: doc.getElementsByTagName('parsererror').length,
          lines: doc.querySelectorAll('path, polyline').length,
          text: doc.documentElement.textContent,
        };
      }, svg.body.toString('utf8'));
      check(parsed.root === 'svg' && parsed.error === 0, `the SVG does not parse: root ${parsed.root}, ${parsed.error} errors`);
      check(parsed.lines >= 3, `the SVG has ${parsed.lines} paths/polylines`);
      check(parsed.text.includes('Trajectory y1M = y1M(x1M)') && parsed.text.includes('t [s]'), 'the SVG lacks the titles or labels');
      const png = await download('png-fig4');
      check(png.name === 'rr-paper-fig4.png', `the PNG is saved as ${png.name}`);
      check(png.body.subarray(1, 4).toString('latin1') === 'PNG', 'the PNG export is not a PNG');
      const csv = await download('save-csv');
      check(csv.name === 'rr-paper-trajectory.csv', `the CSV is saved as ${csv.name}`);
      const rows = csv.body.toString('utf8').trimEnd().split('\n');
      check(rows.length === 29002, `the CSV has ${rows.length} lines, not a header + 29,001 rows`);
      check(rows[0].startsWith('t,'), `the CSV header is "${rows[0]}"`);
      check(Number(rows[1].split(',')[0]) === 1 && Number(rows[29001].split(',')[0]) === 30, 'the CSV does not run from t = 1 to 30');
      checkCsvRow("the page's CSV of rr-paper", csv.body.toString('utf8'), 10, rrPaperColumns);
      console.log(`exports: ${svg.name} (${parsed.lines} paths), ${png.name}, ${csv.name} (${rows.length - 1} rows)`);

      // Every figure of rr-paper.
      for (const f of FIGURES.filter((f) => f !== 'fig4')) await page.getByTestId(`show-${f}`).check();
      for (const f of FIGURES) await checkCurves('rr-paper', f);
      // Fig. 11, the velocity and the acceleration at t = 10: each marker where eq. (8)
      // and its derivatives put it (|r| = l2 + l3 = 0.7 m, |v| = 0.49 m/s, |a| = 0.343 m/s²),
      // and each curve, at t = 5, drawn through the value there.
      {
        const at = (t) => {
          const c = rrPaperColumns(t);
          return {
            fig11: [c.x1M, c.y1M, c.z1M, 0.7],
            velocity: [c.vx1M, c.vy1M, c.vz1M, 0.49],
            acceleration: [c.ax1M, c.ay1M, c.az1M, 0.343],
          };
        };
        const now = at(10);
        const then = at(5);
        for (const f of ['fig11', 'velocity', 'acceleration']) {
          const got = await readCharts(page, f);
          checkMarkers(`rr-paper ${f}`, got, now[f].map((v) => [10, v]));
          for (const [k, v] of then[f].entries()) {
            const where = mapped(got[k].chart, 5, v);
            const off = await curveDistance(page, f, k, where);
            check(
              off !== null && off <= MARKER_TOL,
              `rr-paper ${f} "${got[k].title}": the curve passes ${off?.toFixed(1)} px from (5, ${v.toFixed(6)}), at (${where.map((z) => z.toFixed(1))})`,
            );
          }
        }
        console.log('rr-paper t = 10: the markers of Fig. 11, velocity and acceleration where eq. (8) puts them; their curves through t = 5');
      }

      // ---- rtt-paper: Fig. 7 by default ----
      await showPanel(page, 'work');
      await select.selectOption('rtt-paper');
      await showPanel(page, 'chain');
      await page.waitForFunction(
        () => document.querySelector('[data-testid="model-title"]')?.textContent.includes('R-T-T'),
        null,
        { timeout: 5000 },
      );
      check(await checked('fig7'), 'Fig. 7 is not shown for rtt-paper');
      check(!(await checked('fig4')), 'Fig. 4 is still shown for rtt-paper');
      await setTime(10);
      r = await shownR();
      rttPaper(10).forEach((v, i) => check(Math.abs(r[i] - v) <= TOL, `rtt-paper r_1M[${i}] = ${r[i]}, eq. (17) gives ${v}`));
      charts = await checkCurves('rtt-paper', 'fig7');
      check(charts[0].kind === 'space' && charts[0].marker, 'the 3D trajectory has no marker');
      checkMarkers('rtt-paper', charts, [null, [10, r[0]], [10, r[1]], [10, r[2]]]);
      for (const f of FIGURES.filter((f) => f !== 'fig7')) await page.getByTestId(`show-${f}`).check();
      for (const f of FIGURES) await checkCurves('rtt-paper', f);
      charts = await readCharts(page, 'fig8');
      checkMarkers('rtt-paper', charts, [[r[0], r[1]], [r[0], r[2]], [r[1], r[2]]]);
      console.log(`rtt-paper t = 10: r_1M = [${r}], markers where they belong`);
      {
        const rtt = await download('save-csv');
        check(rtt.name === 'rtt-paper-trajectory.csv', `the CSV is saved as ${rtt.name}`);
        checkCsvRow("the page's CSV of rtt-paper", rtt.body.toString('utf8'), 10, rttPaperColumns);
      }
      for (const f of FIGURES.filter((f) => f !== 'fig7')) await page.getByTestId(`show-${f}`).uncheck();

      // ---- The player: a second of play moves t, and everything follows ----
      const play = page.getByTestId('play');
      const isPlaying = async () => (await play.getAttribute('aria-pressed')) === 'true';
      const markerBefore = (await layout(page, 'fig7')).charts[1].marker;
      await play.click();
      check(await isPlaying(), 'Play does not play');
      await page.waitForFunction(() => Number(document.querySelector('#t')?.value) > 10.2, null, { timeout: 15000 });
      await play.click();
      check(!(await isPlaying()), 'Pause does not pause');
      const tPlayed = Number(await field.inputValue());
      check(tPlayed > 10.2 && tPlayed < 30, `after playing past 10.2 and pausing, t is ${tPlayed}`);
      await page.waitForFunction(
        (want) => Number(document.querySelector('[data-testid="results-t"]')?.textContent) === want,
        tPlayed,
        { timeout: 5000 },
      );
      r = await shownR();
      rttPaper(tPlayed).forEach((v, i) => check(Math.abs(r[i] - v) <= TOL, `after play: r_1M[${i}] = ${r[i]}, eq. (17) gives ${v}`));
      charts = await readCharts(page, 'fig7');
      check(JSON.stringify(charts[1].chart.marker) !== JSON.stringify(markerBefore), 'the marker did not move while playing');
      checkMarkers('rtt-paper after play', charts, [null, [tPlayed, r[0]], [tPlayed, r[1]], [tPlayed, r[2]]]);
      await animationFrames(page, 10);
      check(Number(await field.inputValue()) === tPlayed, 'the time moves while paused (10 frames drawn)');
      console.log(`player: playing took t from 10 to ${tPlayed}; r_1M and the markers follow; paused, it stays`);

      // A hidden tab stops the player.
      await play.click();
      await page.evaluate(() => {
        Object.defineProperty(document, 'hidden', { value: true, configurable: true });
        document.dispatchEvent(new Event('visibilitychange', { bubbles: true }));
      });
      await page.waitForFunction(() => document.querySelector('[data-testid="play"]').getAttribute('aria-pressed') === 'false', null, {
        timeout: 5000,
      });
      await page.evaluate(() => delete document.hidden);
      console.log('player: hiding the tab pauses it');

      // ---- The 3D view ----
      const scene = page.getByTestId('scene');
      const sceneState = async () => JSON.parse(await scene.getAttribute('data-scene'));
      const colours = async () =>
        page.evaluate(() => {
          const c = document.querySelector('#scene');
          const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
          const near = (i, [r, g, b]) => Math.hypot(d[i] - r, d[i + 1] - g, d[i + 2] - b) <= 40;
          const counts = { x: 0, y: 0, z: 0, link: 0, trace: 0 };
          for (let i = 0; i < d.length; i += 4) {
            if (near(i, [214, 39, 40])) counts.x++;
            else if (near(i, [44, 160, 44])) counts.y++;
            else if (near(i, [31, 95, 214])) counts.z++;
            else if (near(i, [31, 78, 121])) counts.link++;
            else if (near(i, [255, 127, 14])) counts.trace++;
          }
          return counts;
        });
      await setTime(10);
      r = await shownR();
      for (const view of ['3d', 'top', 'front', 'side']) {
        await page.getByTestId(`view-${view}`).click();
        const state = await sceneState();
        const counts = await colours();
        for (const [what, n] of Object.entries(counts)) {
          check(n >= 20, `3D view ${view}: only ${n} pixels of ${what}`);
        }
        const [mx, my] = state.m;
        const [ox, oy] = state.origins[0];
        const [a, b] = { '3d': [null, null], top: [r[0], r[1]], front: [r[0], r[2]], side: [r[1], r[2]] }[view];
        if (a !== null) {
          const scale = Math.hypot(mx - ox, my - oy) / Math.hypot(a, b);
          check(
            Math.abs(mx - ox - scale * a) < 1 && Math.abs(my - oy + scale * b) < 1,
            `${view} view: M is drawn at (${mx - ox}, ${my - oy}) from the base; r_1M shows (${a}, ${b})`,
          );
        }
        await scene.screenshot({ path: path.join(artifacts, `scene-rtt-paper-${view}.png`) });
        console.log(`3D view ${view}: ${JSON.stringify(counts)}`);
      }
      // Dragging turns the view.
      await page.getByTestId('view-reset').click();
      const before = (await sceneState()).view;
      const box = await scene.boundingBox();
      await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
      await page.mouse.down();
      await page.mouse.move(box.x + box.width / 2 + 80, box.y + box.height / 2 + 30, { steps: 5 });
      await page.mouse.up();
      const after = (await sceneState()).view;
      check(after[0] !== before[0] && after[1] !== before[1], `dragging did not turn the view: ${before} → ${after}`);
      await scene.screenshot({ path: path.join(artifacts, 'scene-rtt-paper-dragged.png') });
      console.log(`3D view: dragging turned (yaw, pitch) from (${before[0].toFixed(2)}, ${before[1].toFixed(2)}) to (${after[0].toFixed(2)}, ${after[1].toFixed(2)})`);
      // Joints by hand: the pose follows the slider, the markers go.
      await page.getByTestId('by-hand').check();
      const mBefore = (await sceneState()).m;
      await page.locator('#joint-0').fill('2');
      // (a range input rounds to its step: within 0.02 of 2)
      await page.waitForFunction(() => Math.abs(Number(document.querySelector('[data-testid="q-0"]')?.textContent) - 2) < 0.02, null, {
        timeout: 5000,
      });
      const mAfter = (await sceneState()).m;
      check(Math.hypot(mAfter[0] - mBefore[0], mAfter[1] - mBefore[1]) > 3, 'moving the φ12 slider did not move M in the 3D view');
      r = await shownR();
      const value = async (i) => Number((await page.getByTestId(`joint-value-${i}`).textContent()).trim());
      // φ12 exactly as the slider holds it; ξ23 and η34 untouched: their values at t = 10.
      const [phi, xi, eta] = [Number(await page.locator('#joint-0').inputValue()), await value(1), await value(2)];
      check(xi === 1 && eta === 1, `the untouched joints show ${xi}, ${eta}, not their values at t = 10`);
      const expected = [(0.5 + eta) * Math.cos(phi), (0.5 + eta) * Math.sin(phi), 0.3 + xi];
      expected.forEach((v, i) => check(Math.abs(r[i] - v) <= TOL, `by hand: r_1M[${i}] = ${r[i]}, eq. (17) gives ${v}`));
      check((await layout(page, 'fig7')).charts.every((c) => c.marker === null), 'markers are shown for a pose set by hand');
      await scene.screenshot({ path: path.join(artifacts, 'scene-rtt-paper-by-hand.png') });
      console.log(`joints by hand: φ12 = ${phi}, ξ23 = ${xi}, η34 = ${eta} put M at r_1M = [${r}] (eq. 17)`);
      await page.getByTestId('by-hand').uncheck();
      await page.screenshot({ path: path.join(artifacts, 'figures-page.png'), fullPage: true });

      // ---- The time grid: an invalid grid keeps the text and says why, beside the field ----
      const summaryBefore = await page.getByTestId('trajectory-summary').textContent();
      const dtField = page.locator('#grid-dt');
      for (const [text, message] of [
        ['0', 'the time step dt must be positive'],
        ['0.000000001', 'at most 10000000 are allowed'],
      ]) {
        await dtField.fill(text);
        await page.waitForFunction(
          (want) => document.querySelector('[data-testid="grid-dt-message"]')?.textContent.includes(want),
          message,
          { timeout: 5000 },
        );
        check((await dtField.inputValue()) === text, `the grid field dt does not keep "${text}"`);
        check(
          (await page.getByTestId('trajectory-summary').textContent()) === summaryBefore,
          `an invalid grid (dt = ${text}) changed the trajectory`,
        );
      }
      await page.getByTestId('grid-reset').click();
      console.log('time grid: dt = 0 and a grid of 10^9 samples are refused beside the field; the figures keep their trajectory');

      // ---- The workspace (the paper's "effector handling space") ----
      await showPanel(page, 'workspace');
      await page.getByTestId('workspace-compute').click();
      await page.waitForFunction(
        () => document.querySelector('[data-testid="workspace-status"]')?.textContent.startsWith('Done'),
        null,
        { timeout: 60000 },
      );
      const workspace = await checkCurves('rtt-paper', 'workspace');
      check(workspace.length === 4 && workspace[0].kind === 'space', 'the workspace figure does not have its 3D chart and 3 projections');
      const wsPng = await download('png-workspace');
      check(wsPng.name === 'rtt-paper-workspace.png' && wsPng.body.subarray(1, 4).toString('latin1') === 'PNG', 'the workspace PNG export');
      const wsSvg = await download('svg-workspace');
      check(wsSvg.body.toString('utf8').includes('Workspace of point M'), 'the workspace SVG export lacks its title');

      noProblems('during the test');
      console.log('e2e figures: all checks passed');
    }, { launch: { acceptDownloads: true } });
  } finally {
    server.close();
  }
}

main().catch((e) => {
  const message = e instanceof Failure ? e.message : e.stack || String(e);
  console.error(`e2e FAILED: ${message}`);
  process.exit(1);
});
