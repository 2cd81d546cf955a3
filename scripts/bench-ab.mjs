// Two builds (or more) side by side, as a student's browser sees them:
// `node scripts/bench-ab.mjs <loads> <dist A> <dist B> ...`.
//
// On a shared or virtual machine the same build's medians drift by 50 ms and more between
// runs of scripts/bench-load.mjs; a change is measured here instead, with one cold load of
// each build in turn (free practice, then the exercise rr-paper: bench-load.mjs's own
// load), so that both see the same moments of the machine. Prints, per build, the median
// first input of free practice and of the exercise. A benchmark, never a test: results go
// into BENCHMARKS.md with machine and date.
import { resolve } from 'node:path';

import { serve } from '../tests/e2e/support.mjs';
import { coldLoad } from './bench-load.mjs';

const loads = Number(process.argv[2]);
const dists = process.argv.slice(3).map((d) => resolve(d));
if (!(loads > 0) || dists.length === 0) {
  console.error('usage: node scripts/bench-ab.mjs <loads> <dist> [<dist> ...]');
  process.exit(2);
}
const servers = await Promise.all(dists.map((d) => serve(d)));
const results = dists.map(() => ({ free: [], exercise: [] }));
try {
  for (let i = 0; i < loads; i++) {
    for (const [k, { url }] of servers.entries()) {
      results[k].free.push((await coldLoad(url, false)).firstInput);
      results[k].exercise.push((await coldLoad(`${url}?exercise=exercises/rr-paper.toml`, true)).firstInput);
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
