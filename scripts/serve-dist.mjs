// Serves a built page statically: `node scripts/serve-dist.mjs <dist> [port]` (default
// 8080), on 127.0.0.1 only, until interrupted. The same server the end-to-end tests use.
import path from 'node:path';

import { serve } from '../tests/e2e/support.mjs';

const dist = path.resolve(process.argv[2] || 'dist');
const port = Number(process.argv[3] || 8080);
const { url } = await serve(dist, { port });
console.log(`Chainlab is served at ${url} (Ctrl-C stops it)`);
