// The .br and .gz copies of a built page's files, as real hosts serve them (nginx's
// brotli_static/gzip_static; docs/hosting.md). Called by scripts/postbuild.mjs, last.
import { readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { extname, join } from 'node:path';
import { brotliCompressSync, constants, gzipSync } from 'node:zlib';

const COMPRESSIBLE = new Set(['.html', '.js', '.mjs', '.wasm', '.css', '.svg', '.json', '.webmanifest', '.toml', '.txt']);

/** Every file under `dir`, recursively. */
export function files(dir) {
  return readdirSync(dir).flatMap((name) => {
    const full = join(dir, name);
    return statSync(full).isDirectory() ? files(full) : [full];
  });
}

/** Writes `<file>.br` and `<file>.gz` beside every compressible file of `dist`. */
export function writeCompressed(dist) {
  let plain = 0;
  let brotli = 0;
  let written = 0;
  for (const path of files(dist)) {
    if (!COMPRESSIBLE.has(extname(path))) continue;
    const body = readFileSync(path);
    const br = brotliCompressSync(body, {
      params: {
        [constants.BROTLI_PARAM_QUALITY]: constants.BROTLI_MAX_QUALITY,
        [constants.BROTLI_PARAM_SIZE_HINT]: body.length,
      },
    });
    const gz = gzipSync(body, { level: 9 });
    // A copy that saves nothing is not written: the host then sends the file itself.
    if (br.length < body.length) writeFileSync(`${path}.br`, br);
    if (gz.length < body.length) writeFileSync(`${path}.gz`, gz);
    plain += body.length;
    brotli += Math.min(br.length, body.length);
    written += 1;
  }
  console.log(`postbuild.mjs: .br and .gz beside ${written} files (${plain} B; ${brotli} B with brotli)`);
}
