// The built page as a host serves it: `node tests/e2e/serving.mjs <dist>` after
// `trunk build --release && node scripts/postbuild.mjs dist`.
//
// Every text and wasm file has its .br and .gz copies (scripts/postbuild.mjs), and the
// server sends the one the browser accepts with Content-Encoding, else the file itself;
// each copy decodes to the file byte for byte. Then Chromium opens the page and the
// bytes it fetched over the wire on a first visit are counted (written to stdout, for
// BENCHMARKS.md), with the wasm arriving compressed.
import { request } from 'node:http';
import { readdir, readFile } from 'node:fs/promises';
import path from 'node:path';
import { brotliDecompressSync, gunzipSync } from 'node:zlib';

import { check, distFromArgs, run, serve, watchProblems, withBrowser } from './support.mjs';

function get(url, acceptEncoding) {
  return new Promise((resolve, reject) => {
    const headers = acceptEncoding === null ? {} : { 'accept-encoding': acceptEncoding };
    request(url, { headers }, (res) => {
      const chunks = [];
      res.on('data', (c) => chunks.push(c));
      res.on('end', () => resolve({ status: res.statusCode, headers: res.headers, body: Buffer.concat(chunks) }));
      res.on('error', reject);
    })
      .on('error', reject)
      .end();
  });
}

async function main() {
  const dist = await distFromArgs('node tests/e2e/serving.mjs <dist>');
  const names = await readdir(dist);
  const wasm = names.find((n) => /^chainlab-web-[0-9a-f]+_bg\.wasm$/.test(n));
  const js = names.find((n) => /^chainlab-web-[0-9a-f]+\.js$/.test(n));
  const css = names.find((n) => /^style-[0-9a-f]+\.css$/.test(n));
  check(wasm && js && css, `${dist} lacks Trunk's wasm, js or css: ${names.join(', ')}`);
  for (const name of ['index.html', wasm, js, css]) {
    for (const suffix of ['.br', '.gz']) {
      check(names.includes(name + suffix), `postbuild.mjs wrote no ${name}${suffix}`);
    }
  }

  const { server, url } = await serve(dist);
  try {
    for (const name of ['index.html', wasm, js, css, 'exercises/rr-paper.toml']) {
      const original = await readFile(path.join(dist, name));
      const cases = [
        ['gzip, deflate, br, zstd', 'br', brotliDecompressSync],
        ['gzip', 'gzip', gunzipSync],
        [null, undefined, (b) => b],
        ['identity', undefined, (b) => b],
      ];
      for (const [accept, encoding, decode] of cases) {
        const res = await get(url + name, accept);
        check(res.status === 200, `${name} with Accept-Encoding ${accept}: HTTP ${res.status}`);
        check(
          res.headers['content-encoding'] === encoding,
          `${name} with Accept-Encoding ${accept}: Content-Encoding ${res.headers['content-encoding']}, not ${encoding}`,
        );
        check(/accept-encoding/i.test(res.headers.vary || ''), `${name}: no Vary: Accept-Encoding`);
        check(decode(res.body).equals(original), `${name} (${encoding || 'identity'}) does not decode to the file`);
        if (encoding) {
          check(res.body.length < original.length, `${name}: the ${encoding} copy is not smaller`);
        }
      }
    }

    await withBrowser(async (context) => {
      const page = await context.newPage();
      const problems = watchProblems(page);
      await page.goto(url, { waitUntil: 'load' });
      await page.getByTestId('wb-check').first().waitFor({ timeout: 20000 });
      const sizes = await page.evaluate(() => {
        const entries = [...performance.getEntriesByType('navigation'), ...performance.getEntriesByType('resource')];
        return entries.map((e) => ({
          name: e.name.split('/').pop() || 'index.html',
          transfer: e.transferSize,
          encoded: e.encodedBodySize,
          decoded: e.decodedBodySize,
        }));
      });
      const wasmEntry = sizes.find((s) => s.name === wasm);
      check(wasmEntry, `the page did not fetch ${wasm}: ${JSON.stringify(sizes)}`);
      check(
        wasmEntry.encoded > 0 && wasmEntry.encoded < wasmEntry.decoded / 2,
        `the wasm did not arrive compressed: ${JSON.stringify(wasmEntry)}`,
      );
      check(problems.length === 0, `problems on the page:\n${problems.join('\n')}`);
      const total = sizes.reduce((sum, s) => sum + s.transfer, 0);
      for (const s of sizes) console.log(`  ${s.name}: ${s.transfer} B over the wire (${s.decoded} B decoded)`);
      console.log(`serving.mjs: a first visit fetched ${total} B over the wire`);
    });
  } finally {
    server.close();
  }
  console.log('serving.mjs: every copy decodes to its file; the page loads compressed');
}

run(main, 'serving.mjs');
