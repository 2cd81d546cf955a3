// First visit, as a student's browser sees it: `node scripts/bench-load.mjs dist [loads]`
// after `trunk build --release && node scripts/postbuild.mjs dist`.
//
// Each load is cold: a fresh browser profile (no HTTP cache, no service worker), the page
// served compressed as scripts/serve.sh serves it (tests/e2e/support.mjs), at 1280×800.
// For the free-practice page and an exercise it reports, as the median of the loads:
// - first contentful paint (the static shell of www/index.html, else the page);
// - when the first workbench cell is in the document and enabled (measured from the
//   navigation's start, by a MutationObserver installed before the page's own scripts
//   run); for the exercise, the exercise's own cell (its title shown beside it), not the
//   free practice's that a page might show while it fetches the exercise;
// - when that cell takes input: the first moment after it is there at which the main
//   thread runs a task of input's priority (`scheduler.postTask`, 'user-blocking'), that
//   is after the page's synchronous start and every effect it queued; the cell is then
//   typed into and must hold what was typed;
// - when the rest of the page is built (`main.app` no longer `aria-busy`), and that what
//   was typed is still there then;
// - the bytes over the wire (the transfer sizes of every resource of the load);
// - how much of what was shown moved until then (the layout shifts' sum, as CLS; the
//   largest of the loads).
// A benchmark, never a test: nothing here fails on a slow machine. Results go into
// BENCHMARKS.md with the machine and the date.
//
// `--trace=<file>` instead records one cold load of the free-practice page (with
// `--exercise`, of the exercise rr-paper) with Chromium's
// tracing (the timeline, V8's wasm compiles, a CPU profile) into <file>, a trace to open
// in DevTools' Performance panel or ui.perfetto.dev, and prints where the main thread's
// time went from the navigation to the first input. The CPU profile names the wasm's
// functions when the wasm keeps its name section (wasm-bindgen's output before wasm-opt);
// it slows the page down: CHAINLAB_TRACE_CPU=0 leaves it out, for the timeline's own
// figures. CHAINLAB_TRACE_EXTRA=fonts,blink adds trace categories.

import { writeFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';

import { distFromArgs, serve, withBrowser, run } from '../tests/e2e/support.mjs';

const FIRST_CELL = 'T_12 row 1 column 1';

function median(xs) {
  const s = [...xs].sort((a, b) => a - b);
  const mid = Math.floor(s.length / 2);
  return s.length % 2 ? s[mid] : (s[mid - 1] + s[mid]) / 2;
}

const TRACE_CATEGORIES = [
  'devtools.timeline',
  'disabled-by-default-devtools.timeline',
  'blink.user_timing',
  'loading',
  'v8',
  'v8.execute',
  'v8.wasm',
  'disabled-by-default-v8.wasm.detailed',
  'disabled-by-default-v8.compile',
  ...(process.env.CHAINLAB_TRACE_CPU === '0' ? [] : ['disabled-by-default-v8.cpu_profiler']),
  'toplevel',
  ...(process.env.CHAINLAB_TRACE_EXTRA || '').split(',').filter(Boolean),
];

/**
 * One cold load of `address`: FCP, first input, bytes; with `trace`, the trace's events
 * (scripts/bench-ab.mjs compares builds with it).
 */
export async function coldLoad(address, exercise, trace = false) {
  return withBrowser(
    async (context) => {
      const page = await context.newPage();
      const events = [];
      const cdp = trace ? await context.newCDPSession(page) : null;
      if (cdp) {
        cdp.on('Tracing.dataCollected', ({ value }) => events.push(...value));
        await cdp.send('Tracing.start', {
          transferMode: 'ReportEvents',
          traceConfig: { includedCategories: TRACE_CATEGORIES, recordMode: 'recordAsMuchAsPossible' },
        });
      }
      await page.addInitScript(
        ([label, exercise]) => {
          const seen = () => {
            const cell = document.querySelector(`input[aria-label="${label}"]`);
            if (!cell || cell.disabled || window.__firstCell !== undefined) return false;
            if (exercise && !document.querySelector('[data-testid="ex-title"]')) return false;
            window.__firstCell = performance.now();
            performance.mark('chainlab:first-cell');
            scheduler.postTask(
              () => {
                window.__inputTaken = performance.now();
                performance.mark('chainlab:input-taken');
              },
              { priority: 'user-blocking' },
            );
            return true;
          };
          // How much of what was shown moved (layout shifts, as Core Web Vitals' CLS, not
          // counting those right after an input), until the page is built.
          window.__shifts = 0;
          new PerformanceObserver((list) => {
            for (const e of list.getEntries()) if (!e.hadRecentInput && window.__built === undefined) window.__shifts += e.value;
          }).observe({ type: 'layout-shift', buffered: true });
          new MutationObserver((_, observer) => {
            if (seen()) observer.disconnect();
          }).observe(document, { childList: true, subtree: true, attributes: true });
          // The rest of the page (the view, the panels behind their tabs) built after it.
          new MutationObserver((_, observer) => {
            if (document.querySelector('main.app[aria-busy="false"]')) {
              window.__built = performance.now();
              observer.disconnect();
            }
          }).observe(document, { childList: true, subtree: true, attributes: true });
        },
        [FIRST_CELL, exercise],
      );
      await page.goto(address, { waitUntil: 'load' });
      const cell = page.getByLabel(FIRST_CELL, { exact: true });
      await cell.waitFor({ timeout: 60000 });
      await page.waitForFunction(() => window.__inputTaken !== undefined, null, { timeout: 60000 });
      if (cdp) {
        const done = new Promise((resolve) => cdp.once('Tracing.tracingComplete', resolve));
        await cdp.send('Tracing.end');
        await done;
        return { events };
      }
      // It takes input: what is typed is there.
      await cell.fill('cos(q1)');
      if ((await cell.inputValue()) !== 'cos(q1)') throw new Error('the first cell did not take input');
      await page.waitForLoadState('networkidle');
      // What was typed before the rest of the page was built is still there.
      if (await page.locator('main.app[aria-busy]').count()) {
        await page.locator('main.app[aria-busy="false"]').waitFor({ timeout: 60000 });
      }
      if ((await cell.inputValue()) !== 'cos(q1)') throw new Error('what was typed into the first cell was lost');
      return page.evaluate(() => {
        const fcp = performance.getEntriesByName('first-contentful-paint')[0];
        const resources = performance.getEntriesByType('resource');
        const nav = performance.getEntriesByType('navigation')[0];
        const bytes = resources.reduce((sum, r) => sum + (r.transferSize || 0), nav ? nav.transferSize : 0);
        return { fcp: fcp ? fcp.startTime : NaN, firstCell: window.__firstCell, firstInput: window.__inputTaken, built: window.__built, bytes, shifts: window.__shifts };
      });
    },
    { viewport: { width: 1280, height: 800 } },
  );
}

/**
 * Where the renderer's main thread spent the time from the navigation's start to the
 * first input, by the trace's event names: each event's own time (its duration less its
 * children's on the same thread), the largest first; and the wasm compiles off it.
 */
function traceSummary(events) {
  const mark = (name) => events.find((e) => e.name === name && e.cat.includes('blink.user_timing'));
  const threadName = new Map();
  for (const e of events) if (e.ph === 'M' && e.name === 'thread_name') threadName.set(`${e.pid}:${e.tid}`, e.args.name);
  const inputTaken = mark('chainlab:input-taken');
  const firstCell = mark('chainlab:first-cell');
  if (!inputTaken) return 'no chainlab:input-taken mark in the trace';
  const main = `${inputTaken.pid}:${inputTaken.tid}`;
  const navStart = events.find((e) => e.name === 'navigationStart' && `${e.pid}:${e.tid}` === main) || events.find((e) => e.name === 'navigationStart');
  const t0 = navStart ? navStart.ts : Math.min(...events.filter((e) => e.ts > 0).map((e) => e.ts));
  const end = inputTaken.ts;
  const ms = (us) => (us / 1000).toFixed(1);
  // Complete events of the main thread (B/E pairs folded into X), nested by time.
  const spans = [];
  const open = new Map();
  for (const e of events) {
    const key = `${e.pid}:${e.tid}`;
    if (e.ph === 'X') spans.push({ name: e.name, ts: e.ts, dur: e.dur || 0, key });
    else if (e.ph === 'B') open.set(`${key}:${e.name}`, e);
    else if (e.ph === 'E') {
      const b = open.get(`${key}:${e.name}`);
      if (b) spans.push({ name: e.name, ts: b.ts, dur: e.ts - b.ts, key });
    }
  }
  const own = new Map();
  const onMain = spans.filter((s) => s.key === main && s.ts < end && s.ts + s.dur > t0).sort((a, b) => a.ts - b.ts || b.dur - a.dur);
  const stack = [];
  for (const s of onMain) {
    while (stack.length && stack[stack.length - 1].ts + stack[stack.length - 1].dur <= s.ts) stack.pop();
    const clipped = Math.min(s.ts + s.dur, end) - Math.max(s.ts, t0);
    own.set(s.name, (own.get(s.name) || 0) + clipped);
    if (stack.length) {
      const p = stack[stack.length - 1];
      own.set(p.name, (own.get(p.name) || 0) - clipped);
    }
    stack.push(s);
  }
  const lines = [...own].sort((a, b) => b[1] - a[1]).slice(0, 30).map(([n, d]) => `  ${ms(d).padStart(7)} ms  ${n}`);
  const offMain = new Map();
  for (const s of spans) {
    if (s.key === main || s.ts > end || !/wasm|compile/i.test(s.name)) continue;
    const k = `${threadName.get(s.key) || s.key}: ${s.name}`;
    offMain.set(k, (offMain.get(k) || 0) + s.dur);
  }
  const off = [...offMain].sort((a, b) => b[1] - a[1]).slice(0, 15).map(([n, d]) => `  ${ms(d).padStart(7)} ms  ${n}`);
  // V8 compiles a wasm function at its first call (Liftoff), on the main thread.
  const lazy = (until) => {
    const compiles = events.filter((e) => e.name === 'wasm.CompileBaseline' && `${e.pid}:${e.tid}` === main && e.ts >= t0 && e.ts < until);
    const bytes = compiles.reduce((sum, e) => sum + (e.args?.bodySize || 0), 0);
    return `${compiles.length} functions, ${bytes} B of code`;
  };
  const wasmResponse = events.find((e) => e.name === 'ResourceFinish' && events.some((s) => s.name === 'ResourceSendRequest' && s.args?.data?.requestId === e.args?.data?.requestId && /_bg\.wasm/.test(s.args?.data?.url || '')));
  return [
    `first cell ${firstCell ? ms(firstCell.ts - t0) : '?'} ms, input taken ${ms(end - t0)} ms after the navigation's start` +
      (wasmResponse ? `; the wasm's response finished at ${ms(wasmResponse.ts - t0)} ms` : ''),
    `wasm functions compiled lazily before the first cell: ${firstCell ? lazy(firstCell.ts) : '?'}; before the first input: ${lazy(end)}`,
    'main thread, own time by event, navigation → first input:',
    ...lines,
    'wasm and compile events off the main thread (until the first input):',
    ...off,
  ].join('\n');
}

async function main() {
  const dist = await distFromArgs('node scripts/bench-load.mjs <dist directory> [loads] [--trace=<file> [--exercise]]');
  const traceFile = process.argv.find((a) => a.startsWith('--trace='))?.slice('--trace='.length);
  const loads = Number(process.argv.slice(3).find((a) => !a.startsWith('--')) || 10);
  const { server, url } = await serve(dist);
  if (traceFile) {
    try {
      const exercise = process.argv.includes('--exercise');
      const address = exercise ? `${url}?exercise=exercises/rr-paper.toml` : url;
      const { events } = await coldLoad(address, exercise, true);
      writeFileSync(traceFile, JSON.stringify({ traceEvents: events }));
      console.log(traceSummary(events));
    } finally {
      server.close();
    }
    return;
  }
  try {
    const results = {};
    for (const [name, address, exercise] of [
      ['free practice', url, false],
      ['exercise rr-paper', `${url}?exercise=exercises/rr-paper.toml`, true],
    ]) {
      const runs = [];
      for (let i = 0; i < loads; i++) runs.push(await coldLoad(address, exercise));
      const round = (x) => Math.round(x * 10) / 10;
      results[name] = {
        loads,
        fcp_ms: round(median(runs.map((r) => r.fcp))),
        first_cell_ms: round(median(runs.map((r) => r.firstCell))),
        first_input_ms: round(median(runs.map((r) => r.firstInput))),
        built_ms: round(median(runs.map((r) => r.built ?? NaN))),
        bytes: median(runs.map((r) => r.bytes)),
        layout_shift_max: Math.max(...runs.map((r) => Math.round(r.shifts * 1e4) / 1e4)),
        fcp_all: runs.map((r) => round(r.fcp)),
        first_cell_all: runs.map((r) => round(r.firstCell)),
        first_input_all: runs.map((r) => round(r.firstInput)),
      };
      console.error(`${name}: ${JSON.stringify(results[name])}`);
    }
    console.log(JSON.stringify(results, null, 2));
  } finally {
    server.close();
  }
}

if (import.meta.url === pathToFileURL(process.argv[1]).href) run(main, 'bench-load');
