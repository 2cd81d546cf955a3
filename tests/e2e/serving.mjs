// The built page as a host serves it: `node tests/e2e/serving.mjs <dist>` after
// `trunk build --release && node scripts/postbuild.mjs dist`.
//
// Every text and wasm file has its .br and .gz copies (scripts/postbuild.mjs), and the
// server sends the one the browser accepts with Content-Encoding, else the file itself;
// each copy decodes to the file byte for byte. Then Chromium opens the page and the
// bytes it fetched over the wire on a first visit are counted (written to stdout, for
// BENCHMARKS.md), with the wasm arriving compressed; none of the parts loaded when first
// shown (the chain editor, the workspace, the scripts: src/ui/lazy.rs) is among them.
// Opening each panel fetches its part and the part works; a part that cannot be fetched
// shows a message and loads on "Try again". Screenshot:
// tests/e2e/artifacts/serving-part-failed.png.
import { request } from 'node:http';
import { mkdir, readdir, readFile } from 'node:fs/promises';
import path from 'node:path';
import { brotliDecompressSync, gunzipSync } from 'node:zlib';

import { partFiles } from '../../scripts/build/split.mjs';
import { showPanel } from './panels.mjs';
import { check, distFromArgs, repo, run, serve, watchProblems, withBrowser } from './support.mjs';

const artifacts = path.join(repo, 'tests', 'e2e', 'artifacts');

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
  await mkdir(artifacts, { recursive: true });
  const names = await readdir(dist);
  const wasm = names.find((n) => /^chainlab-web-[0-9a-f]+_bg\.wasm$/.test(n));
  const js = names.find((n) => /^chainlab-web-[0-9a-f]+\.js$/.test(n));
  const css = names.find((n) => /^style-[0-9a-f]+\.css$/.test(n));
  check(wasm && js && css, `${dist} lacks Trunk's wasm, js or css: ${names.join(', ')}`);
  // The parts loaded when first shown (scripts/build/split.mjs, src/ui/lazy.rs).
  const loader = names.find((n) => /^__wasm_split-[0-9a-f]{16}\.js$/.test(n));
  const parts = names.filter((n) => /^(split|chunk)_\w+-[0-9a-f]{16}\.wasm$/.test(n));
  const part = (name) => parts.find((n) => n.startsWith(`split_${name}-`));
  check(
    loader && ['editor_part', 'workspace_part', 'exports_part', 'checker_part', 'hand_in_part', 'api_part', 'lms_part', 'bench_part', 'chain_part', 'figure_files_part', 'reader_part', 'symbolic_part', 'readers_part', 'catalogue_reader'].every(part),
    `${dist} is not split (build with \`trunk build --release --features split\`): ${names.join(', ')}`,
  );
  for (const name of ['index.html', wasm, js, css, loader, ...parts]) {
    for (const suffix of ['.br', '.gz']) {
      check(names.includes(name + suffix), `postbuild.mjs wrote no ${name}${suffix}`);
    }
  }

  const { server, url } = await serve(dist);
  try {
    for (const name of ['index.html', wasm, js, css, loader, part('editor_part'), 'exercises/rr-paper.toml']) {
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
      check(sizes.some((s) => s.name === loader), `the page did not fetch ${loader}`);
      const early = sizes.filter((s) => parts.includes(s.name));
      check(early.length === 0, `the first visit fetched parts loaded when shown: ${JSON.stringify(early)}`);
      // Free practice reads no exercise: no shipped file is fetched, and the reader's part not.
      const exercises = sizes.filter((s) => s.name.endsWith('.toml'));
      check(exercises.length === 0, `the first visit fetched exercise files: ${JSON.stringify(exercises)}`);

      const fetched = () =>
        page.evaluate(() => performance.getEntriesByType('resource').map((e) => ({ name: e.name.split('/').pop(), encoded: e.encodedBodySize, decoded: e.decodedBodySize })));
      // The first Check fetches the checker's part, and checks what was typed.
      const cell = page.locator('[data-testid="wb-cell-0"] input');
      await cell.fill('cos(q1)');
      await page.getByTestId('wb-check').first().click();
      await page.getByTestId('wb-summary').waitFor({ timeout: 20000 });
      check(await page.getByTestId('wb-verdict-0').textContent() !== '', 'the typed entry has no verdict after the first check');
      check((await cell.inputValue()) === 'cos(q1)', `the typed entry became "${await cell.inputValue()}"`);
      const afterCheck = await fetched();
      check(afterCheck.some((s) => s.name === part('checker_part')), `the first check did not fetch the checker: ${JSON.stringify(afterCheck.map((s) => s.name))}`);
      check(!afterCheck.some((s) => s.name === part('editor_part')), 'the first check fetched the editor');
      check(!afterCheck.some((s) => s.name === part('chain_part')), "the first check fetched the chain's panel");

      // The chain and its numbers: fetched when its panel is first shown, at the time shown.
      await showPanel(page, 'chain');
      await page.getByTestId('model-title').waitFor({ timeout: 20000 });
      const afterChain = await fetched();
      const chainPart = afterChain.find((s) => s.name === part('chain_part'));
      check(chainPart && chainPart.encoded > 0 && chainPart.encoded < chainPart.decoded, `the chain panel's part was not fetched compressed: ${JSON.stringify(afterChain)}`);
      check(
        Number(await page.getByTestId('results-t').textContent()) === Number(await page.getByLabel('t [s]', { exact: true }).inputValue()),
        "the chain's panel does not show the numbers at the time shown",
      );

      // The figures' files (SVG, the enlarged figure, CSV): fetched at the first Enlarge or
      // save, not with the canvases.
      check(!afterChain.some((s) => s.name === part('figure_files_part')), "the figures' files were fetched before any Enlarge or save");
      await page.getByTestId('enlarge-fig4').click();
      await page.waitForFunction(() => document.querySelector('[data-testid="zoom-fig4"]')?.open && document.querySelector('[data-testid="zoom-fig4"] svg'), null, {
        timeout: 20000,
      });
      const afterZoom = await fetched();
      check(afterZoom.some((s) => s.name === part('figure_files_part')), `the first Enlarge did not fetch the figures' files: ${JSON.stringify(afterZoom.map((s) => s.name))}`);
      await page.keyboard.press('Escape');
      await page.waitForFunction(() => !document.querySelector('[data-testid="zoom-fig4"]').open);

      // Opening a panel fetches its part (compressed), and only that.
      await showPanel(page, 'editor');
      await page.getByTestId('chain-editor').waitFor({ timeout: 20000 });
      const afterEditor = await fetched();
      const editor = afterEditor.find((s) => s.name === part('editor_part'));
      check(editor && editor.encoded > 0 && editor.encoded < editor.decoded, `the editor's part was not fetched compressed: ${JSON.stringify(afterEditor)}`);
      check(
        !afterEditor.some((s) => s.name === part('workspace_part') || s.name === part('exports_part')),
        `opening the editor fetched another panel's part: ${JSON.stringify(afterEditor)}`,
      );
      await showPanel(page, 'workspace');
      await page.getByTestId('workspace-compute').click();
      await page.getByTestId('workspace-progress').waitFor({ timeout: 20000 });
      await showPanel(page, 'exports');
      await page.getByTestId('export-python').waitFor({ timeout: 20000 });
      check(problems.length === 0, `problems opening the parts:\n${problems.join('\n')}`);
      console.log(`serving.mjs: the checker fetched at the first Check; the editor, the workspace and the scripts when first shown (${parts.length} modules)`);

      // Work stored: the next visit fetches the readers of stored work (not the first
      // visit's: it had none) before the page is mounted, and goes on with the work.
      await page.reload({ waitUntil: 'load' });
      await page.getByTestId('tab-work').waitFor({ timeout: 20000 });
      await showPanel(page, 'work');
      await page.getByTestId('wb-check').first().waitFor({ timeout: 20000 });
      check((await cell.inputValue()) === 'cos(q1)', `the stored entry became "${await cell.inputValue()}" on the next visit`);
      const nextVisit = await fetched();
      check(nextVisit.some((s) => s.name === part('readers_part')), `the next visit did not fetch the readers: ${JSON.stringify(nextVisit.map((s) => s.name))}`);
      check(problems.length === 0, `problems on the next visit:\n${problems.join('\n')}`);
      console.log('serving.mjs: the next visit fetched the readers of stored work and went on with it');
    },
    // Without the service worker: its background precache of the parts would otherwise
    // answer the editor's fetch from its cache, uncompressed (offline.mjs tests it).
    { launch: { serviceWorkers: 'block' } });

    // A solution asked for before any check: the checker's part (which multiplies the
    // chain out) comes, and the focused cell gets the solution; the Symbolic panel's part
    // is fetched only when that panel is shown.
    await withBrowser(async (context) => {
      const page = await context.newPage();
      const problems = watchProblems(page);
      await page.goto(url, { waitUntil: 'load' });
      const first = page.locator('[data-testid="wb-cell-0"] input');
      await first.waitFor({ timeout: 20000 });
      await first.focus();
      page.once('dialog', (d) => d.accept());
      await page.getByTestId('wb-reveal-cell').click();
      await page.waitForFunction(() => document.querySelector('[data-testid="wb-cell-0"] input').value !== '', null, { timeout: 20000 });
      // (cos(phi2) by the joint's name, cos(q1) by its label)
      check(/^cos\((phi2|q1)\)$/.test(await first.inputValue()), `the revealed T_12[1,1] is "${await first.inputValue()}"`);
      const names = () => page.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name.split('/').pop()));
      check((await names()).includes(part('checker_part')), 'a Reveal before any check did not fetch the checker');
      check(!(await names()).includes(part('symbolic_part')), 'the Symbolic panel\'s part was fetched before the panel was shown');
      await showPanel(page, 'symbolic');
      await page.getByTestId('sym-r_1M').waitFor({ state: 'attached', timeout: 20000 });
      check((await names()).includes(part('symbolic_part')), 'the Symbolic panel showed without its part');
      check(problems.length === 0, `problems revealing first:\n${problems.join('\n')}`);
      console.log('serving.mjs: a Reveal before any check fetches the checker and fills the cell; Symbolic\'s part comes with its panel');
    });

    // An exercise's first visit: index.html asks for the exercise's file at once, and
    // fetches and compiles the reader's part (with the chunks it needs) while the main
    // module comes; the page takes those (each file fetched once), so the reader is there
    // when the module has started.
    const readerFiles = partFiles(await readFile(path.join(dist, loader), 'utf8'), 'reader_part');
    const shell = await readFile(path.join(dist, 'index.html'), 'utf8');
    check(readerFiles.includes(part('reader_part')) && readerFiles.length > 1, `the reader's files: ${JSON.stringify(readerFiles)}`);
    check(shell.includes(`var files = ${JSON.stringify(readerFiles)};`), "index.html does not name the reader's files");
    await withBrowser(
      async (context) => {
        const page = await context.newPage();
        const problems = watchProblems(page);
        const events = [];
        const name = (r) => new URL(r.url()).pathname.split('/').pop();
        page.on('request', (r) => events.push(['sent', name(r)]));
        page.on('requestfinished', (r) => events.push(['finished', name(r)]));
        await page.goto(`${url}?exercise=exercises/rr-paper.toml`, { waitUntil: 'load' });
        await page.getByTestId('ex-title').waitFor({ timeout: 20000 });
        await page.locator('[data-testid="wb-cell-0"] input').waitFor({ timeout: 20000 });
        const wasmDone = events.findIndex(([what, n]) => what === 'finished' && n === wasm);
        check(wasmDone > 0, `the main wasm was not fetched: ${JSON.stringify(events)}`);
        for (const file of [...readerFiles, 'rr-paper.toml']) {
          const sent = events.flatMap(([what, n], i) => (what === 'sent' && n === file ? [i] : []));
          check(sent.length === 1, `${file} was asked for ${sent.length} times`);
          check(sent[0] < wasmDone, `${file} was asked for only after the main wasm had come`);
        }
        check(problems.length === 0, `problems opening the exercise:\n${problems.join('\n')}`);
        console.log(`serving.mjs: an exercise's first visit asks for its file and the reader's ${readerFiles.length} files beside the main module, once each`);
      },
      { launch: { serviceWorkers: 'block' } },
    );

    // The exercise's address while the reader's part cannot be fetched (offline before
    // the page was ever loaded): said in place of the exercise, with "Try again", which
    // opens it once the network is back.
    await withBrowser(
      async (context) => {
        const page = await context.newPage();
        const problems = watchProblems(page);
        const READER = new RegExp(`/(${readerFiles.map((f) => f.replace(/[.]/g, '\\.')).join('|')})$`);
        let refused = 0;
        await context.route(READER, (route) => {
          refused += 1;
          return route.abort('internetdisconnected');
        });
        await page.goto(`${url}?exercise=exercises/rr-paper.toml`, { waitUntil: 'load' });
        const error = page.getByTestId('ex-error');
        await error.waitFor({ timeout: 20000 });
        check(refused > 0, "the reader's files were not asked for");
        check(/could not be loaded/.test(await error.textContent()), `the message: ${await error.textContent()}`);
        check((await page.getByTestId('ex-title').count()) === 0, 'an exercise opened without its reader');
        await page.screenshot({ path: path.join(artifacts, 'serving-address-reader-failed.png') });
        await context.unroute(READER);
        await page.getByTestId('ex-retry').click();
        await page.getByTestId('ex-title').waitFor({ timeout: 20000 });
        await page.locator('[data-testid="wb-cell-0"] input').waitFor({ timeout: 20000 });
        check((await page.getByTestId('ex-error').count()) === 0, 'the message stayed after the exercise opened');
        const unexpected = problems.filter((p) => !/split_|chunk_|Failed to load|TypeError: Failed to fetch|ERR_INTERNET_DISCONNECTED/.test(p));
        check(unexpected.length === 0, `problems besides the refused reader:\n${unexpected.join('\n')}`);
        console.log(`serving.mjs: an exercise's address without its reader says so (${refused} refused), and opens on "Try again"`);
      },
      { launch: { serviceWorkers: 'block' } },
    );

    // The bench page is a part too: it mounts and makes its cases (scripts/bench-browser.mjs
    // runs them; here they are only made, not timed).
    await withBrowser(async (context) => {
      const page = await context.newPage();
      const problems = watchProblems(page);
      await page.goto(`${url}?bench&only=${encodeURIComponent('play frame')}&go=event`);
      await page.waitForFunction(() => document.querySelector('#bench-state')?.textContent.includes('Ready'), null, { timeout: 60000 });
      check(problems.length === 0, `problems on the bench page:\n${problems.join('\n')}`);
      console.log('serving.mjs: the bench page mounts from its part');
    });

    // A part that cannot be fetched: a message and "Try again", the workbench untouched;
    // shown again once the network is back, it loads.
    await withBrowser(
      async (context) => {
        const page = await context.newPage();
        const problems = watchProblems(page);
        const PARTS = /\/(split|chunk)_\w+-[0-9a-f]{16}\.wasm$/;
        let refused = 0;
        let onRefusal = () => {};
        await context.route(PARTS, (route) => {
          refused += 1;
          onRefusal();
          return route.abort('internetdisconnected');
        });
        await page.goto(url, { waitUntil: 'load' });
        await page.getByTestId('wb-check').first().waitFor({ timeout: 20000 });
        await page.getByTestId('tab-workspace').click();
        const failed = page.locator('[data-testid="panel-workspace"] .lazy-failed[role="alert"]');
        await failed.waitFor({ timeout: 20000 });
        check(refused > 0, 'no part was asked for');
        check(/could not be loaded/.test(await failed.textContent()), `the message: ${await failed.textContent()}`);
        await page.screenshot({ path: path.join(artifacts, 'serving-part-failed.png') });
        const again = new Promise((resolve) => {
          onRefusal = resolve;
        });
        await failed.getByRole('button').click();
        await again;
        await failed.waitFor({ timeout: 20000 });
        await page.getByTestId('tab-work').click();
        await page.getByTestId('wb-check').first().waitFor({ timeout: 5000 });
        // The checker that cannot be fetched: said, with "Try again"; what was typed stays.
        const cell = page.locator('[data-testid="wb-cell-0"] input');
        await cell.fill('cos(q1)');
        await page.getByTestId('wb-check').first().click();
        const checkerFailed = page.getByTestId('wb-checker-failed');
        await checkerFailed.waitFor({ timeout: 20000 });
        check(/could not be loaded/.test(await checkerFailed.textContent()), `the checker's message: ${await checkerFailed.textContent()}`);
        check((await cell.inputValue()) === 'cos(q1)', `the typed entry became "${await cell.inputValue()}"`);
        await page.screenshot({ path: path.join(artifacts, 'serving-checker-failed.png') });
        // Enlarge without the figures' files: said in the dialog, with "Try again".
        await page.getByTestId('enlarge-fig4').click();
        const zoomFailed = page.locator('[data-testid="zoom-fig4"] .lazy-failed[role="alert"]');
        await zoomFailed.waitFor({ timeout: 20000 });
        check(/could not be loaded/.test(await zoomFailed.textContent()), `the enlarged figure's message: ${await zoomFailed.textContent()}`);
        await page.screenshot({ path: path.join(artifacts, 'serving-zoom-failed.png') });
        await context.unroute(PARTS);
        await zoomFailed.getByRole('button').click();
        await page.locator('[data-testid="zoom-fig4"] svg').first().waitFor({ timeout: 20000 });
        await page.keyboard.press('Escape');
        await page.waitForFunction(() => !document.querySelector('[data-testid="zoom-fig4"]').open);
        await checkerFailed.getByRole('button').click();
        await page.getByTestId('wb-summary').waitFor({ timeout: 20000 });
        check((await cell.inputValue()) === 'cos(q1)', `the typed entry became "${await cell.inputValue()}" after the check`);
        check((await checkerFailed.count()) === 0, 'the checker\'s message stayed after it loaded');
        await page.getByTestId('tab-workspace').click();
        await page.getByTestId('workspace-compute').waitFor({ timeout: 20000 });
        // The refused fetches are the only problems: the page itself raised none.
        const unexpected = problems.filter((p) => !/split_|chunk_|Failed to load|TypeError: Failed to fetch|ERR_INTERNET_DISCONNECTED/.test(p));
        check(unexpected.length === 0, `problems besides the refused parts:\n${unexpected.join('\n')}`);
        console.log(`serving.mjs: a part that cannot be fetched says so (${refused} refused), and loads when shown again; so does the checker at a Check, the typed entry kept`);
      },
      { launch: { serviceWorkers: 'block' } },
    );

    // "Work on" a shipped exercise while the reader's part cannot be fetched: "Loading…",
    // then the message and "Try again" in place, the page and what was typed as they were;
    // back online, "Try again" opens it (its file fetched from exercises/, the reader's
    // part with it).
    await withBrowser(
      async (context) => {
        const page = await context.newPage();
        const problems = watchProblems(page);
        const PARTS = /\/(split|chunk)_\w+-[0-9a-f]{16}\.wasm$/;
        await context.route(PARTS, (route) => route.abort('internetdisconnected'));
        await page.goto(url, { waitUntil: 'load' });
        const cell = page.locator('[data-testid="wb-cell-0"] input');
        await cell.first().waitFor({ timeout: 20000 });
        await cell.fill('cos(q1)');
        await page.getByTestId('ex-pick').selectOption('rtt-paper');
        const failed = page.getByTestId('ex-load-failed');
        await failed.waitFor({ timeout: 20000 });
        check(/could not be loaded/.test(await failed.textContent()), `the message: ${await failed.textContent()}`);
        check((await page.getByTestId('ex-title').count()) === 0, 'an exercise opened without its reader');
        check((await cell.inputValue()) === 'cos(q1)', `the typed entry became "${await cell.inputValue()}"`);
        await page.screenshot({ path: path.join(artifacts, 'serving-reader-failed.png') });
        await context.unroute(PARTS);
        await failed.getByRole('button').click();
        await page.getByTestId('ex-title').waitFor({ timeout: 20000 });
        check(/R-T-T/.test(await page.getByTestId('ex-title').textContent()), `the exercise opened: ${await page.getByTestId('ex-title').textContent()}`);
        check((await failed.count()) === 0, 'the message stayed after the exercise opened');
        const names = await page.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name.split('/').pop()));
        check(names.includes('rtt-paper.toml') && names.includes(part('reader_part')), `opening it fetched: ${JSON.stringify(names)}`);
        const unexpected = problems.filter((p) => !/split_|chunk_|Failed to load|TypeError: Failed to fetch|ERR_INTERNET_DISCONNECTED/.test(p));
        check(unexpected.length === 0, `problems besides the refused parts:\n${unexpected.join('\n')}`);
        console.log('serving.mjs: a shipped exercise picked while its reader cannot be fetched says so, keeps what was typed, and opens on "Try again"');
      },
      { launch: { serviceWorkers: 'block' } },
    );
  } finally {
    server.close();
  }
  console.log('serving.mjs: every copy decodes to its file; the page loads compressed');
}

run(main, 'serving.mjs');
