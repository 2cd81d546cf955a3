// Two builds (or more) side by side, as a student's browser sees them:
// `node scripts/bench-ab.mjs <loads> <dist A> <dist B> ...`.
//
// On a shared or virtual machine the same build's medians drift by 50 ms and more between
// runs of scripts/bench-load.mjs; a change is measured here instead, with one cold load of
// each build in turn (free practice, then the exercise rr-paper), so that both see the
// same moments of the machine. Prints, per build, the median first input (as
// bench-load.mjs: the first workbench cell there and enabled, for the exercise its own,
// then the first task of input's priority) of free practice and of the exercise.
// Service workers are allowed (a first visit registers one), as bench-load.mjs allows
// them. A benchmark, never a test: results go into BENCHMARKS.md with machine and date.
import { serve, withBrowser } from '../tests/e2e/support.mjs';

const loads = Number(process.argv[2]);
const dists = process.argv.slice(3);
if (!(loads > 0) || dists.length === 0) {
  console.error('usage: node scripts/bench-ab.mjs <loads> <dist> [<dist> ...]');
  process.exit(2);
}
const FIRST_CELL = 'T_12 row 1 column 1';
const servers = await Promise.all(dists.map((d) => serve(d)));
const results = dists.map(() => ({ free: [], exercise: [] }));
try {
  for (let i = 0; i < loads; i++) {
    for (const [k, { url }] of servers.entries()) {
      for (const [kind, address] of [['free', ''], ['exercise', '?exercise=exercises/rr-paper.toml']]) {
        const taken = await withBrowser(
          async (context) => {
            const page = await context.newPage();
            await page.addInitScript(
              ([label, exercise]) => {
                new MutationObserver(() => {
                  const cell = document.querySelector(`input[aria-label="${label}"]`);
                  if (!cell || cell.disabled || window.__cell !== undefined) return;
                  if (exercise && !document.querySelector('[data-testid="ex-title"]')) return;
                  window.__cell = performance.now();
                  scheduler.postTask(() => {
                    window.__input = performance.now();
                  }, { priority: 'user-blocking' });
                }).observe(document, { childList: true, subtree: true, attributes: true });
              },
              [FIRST_CELL, kind === 'exercise'],
            );
            await page.goto(url + address);
            await page.waitForFunction(() => window.__input !== undefined, null, { timeout: 60000 });
            return page.evaluate(() => window.__input);
          },
          { viewport: { width: 1280, height: 800 } },
        );
        results[k][kind].push(taken);
      }
    }
  }
} finally {
  for (const s of servers) s.server.close();
}
const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const mid = Math.floor(s.length / 2);
  return s.length % 2 ? s[mid] : (s[mid - 1] + s[mid]) / 2;
};
for (const [k, dist] of dists.entries()) {
  const { free, exercise } = results[k];
  console.log(`${dist}: first input, free practice ${median(free).toFixed(0)} ms, exercise rr-paper ${median(exercise).toFixed(0)} ms (${loads} loads each)`);
}
