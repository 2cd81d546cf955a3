// The page offline, in real (headless) Chromium: `node tests/e2e/offline.mjs <dist>`
// after `trunk build --release && node scripts/postbuild.mjs dist`.
//
// A student opens the page (its service worker keeps the build), checks T_12; the
// server then goes away (stopped, not emulated: every request fails), and a reload still
// opens the page, with the work, and the next step is checked offline. Back online
// after a new build, one reload shows the new build and its worker replaces the old
// one's cache (one cache left, the new build's, holding the new page). Offline, the
// page is also switched to Slovak and reloaded (its messages are fetched files, kept by
// the worker). The student's
// work survives all of it. The manifest makes the page installable (Chromium's
// own installability check). Screenshot: tests/e2e/artifacts/offline.png.
import { cp, mkdir, mkdtemp, readFile, rm, symlink, unlink, writeFile } from 'node:fs/promises';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import path from 'node:path';

import { writeCompressed } from '../../scripts/build/compress.mjs';
import { writeOffline } from '../../scripts/build/offline.mjs';
import { showPanel } from './panels.mjs';
import { STEPS, assertAccepted, cellLabel, openStep } from './paper_rr.mjs';
import { check, distFromArgs, repo, run, serve, waitForText, withBrowser } from './support.mjs';

const artifacts = path.join(repo, 'tests', 'e2e', 'artifacts');

function freePort() {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const { port } = s.address();
      s.close(() => resolve(port));
    });
  });
}

/** Serves `site` on `port` until `stop()`, which drops every open connection too. */
async function online(site, port) {
  const { server, url } = await serve(site, { port });
  return {
    url,
    stop: () =>
      new Promise((resolve) => {
        server.close(() => resolve());
        server.closeAllConnections();
      }),
  };
}

async function typeStep(page, name) {
  const cells = STEPS.find(([n]) => n === name)[1];
  await openStep(page, name);
  await page.getByLabel(cellLabel(name, cells.length, 0), { exact: true }).click();
  for (let i = 0; i < cells.length; i++) {
    await page.keyboard.type(cells[i]);
    await page.keyboard.press(i + 1 < cells.length ? 'Tab' : 'Enter');
  }
  await assertAccepted(page, name, cells.length);
}

async function cacheNames(page) {
  return page.evaluate(() => caches.keys());
}

async function main() {
  const dist = await distFromArgs('node tests/e2e/offline.mjs <dist directory>');
  await mkdir(artifacts, { recursive: true });
  const work = await mkdtemp(path.join(tmpdir(), 'chainlab-offline-'));
  const [first, second, site] = ['first', 'second', 'site'].map((n) => path.join(work, n));
  try {
    await cp(dist, first, { recursive: true });
    await symlink(first, site);
    const port = await freePort();
    let host = await online(site, port);
    await withBrowser(async (context) => {
      const page = context.pages()[0] || (await context.newPage());
      const problems = [];
      page.on('pageerror', (err) => problems.push(`page error: ${err.message}`));
      page.on('console', (msg) => {
        if (msg.type() === 'error') problems.push(`console error: ${msg.text()}`);
      });

      // The worker is registered once the page is built (its install fetches the whole
      // build, which would compete with the first screen).
      await page.addInitScript(() => {
        const register = ServiceWorkerContainer.prototype.register;
        ServiceWorkerContainer.prototype.register = function (...args) {
          window.__busyAtRegister = document.querySelector('main.app')?.getAttribute('aria-busy');
          return register.apply(this, args);
        };
      });
      await page.goto(host.url, { waitUntil: 'load' });
      await waitForText(page, 'wb-progress', '0 of 8 steps correct', 'a fresh page');
      await page.waitForFunction(() => navigator.serviceWorker?.controller != null, null, { timeout: 30000 });
      const busy = await page.evaluate(() => window.__busyAtRegister);
      check(busy === 'false', `the worker was registered while the page was being built (aria-busy ${busy})`);
      const firstCaches = await cacheNames(page);
      check(firstCaches.length === 1 && firstCaches[0].startsWith('chainlab-'), `caches after the first visit: ${firstCaches}`);
      await page.getByTestId('wb-labels').check();
      await typeStep(page, 'T_12');
      await waitForText(page, 'wb-progress', '1 of 8 steps correct', 'T_12 checked online');
      console.log(`online: the worker keeps the build (${firstCaches[0]}); T_12 checked`);

      await host.stop();
      await page.reload({ waitUntil: 'load' });
      await waitForText(page, 'wb-progress', '1 of 8 steps correct', 'the page reloaded with the server gone', 20000);
      await typeStep(page, 'T_23[1]');
      await waitForText(page, 'wb-progress', '2 of 8 steps correct', 'T_23[1] checked offline');
      await page.screenshot({ path: path.join(artifacts, 'offline.png') });
      check(problems.length === 0, `problems while offline:\n  ${problems.join('\n  ')}`);
      console.log('offline: the page reopened with the work, and T_23[1] was checked');
      // The parts loaded when first shown (src/ui/lazy.rs), never opened online: the
      // worker kept their modules with the build.
      for (const [panel, testid] of [['chain', 'model-title'], ['editor', 'chain-editor'], ['workspace', 'workspace-compute'], ['exports', 'export-python']]) {
        await showPanel(page, panel);
        await page.getByTestId(testid).first().waitFor({ timeout: 20000 });
      }
      await showPanel(page, 'work');
      check(problems.length === 0, `problems opening the lazy parts offline:\n  ${problems.join('\n  ')}`);
      console.log('offline: the chain and its numbers, the chain editor, the workspace and the scripts open from the kept build');

      // An exercise offline: its address (the exercise file and the reader's part come
      // from the kept build), then another one picked in "Work on" (fetched from
      // exercises/ through the worker).
      {
        const other = await context.newPage();
        other.on('pageerror', (err) => problems.push(`page error (exercise): ${err.message}`));
        await other.goto(`${host.url}?exercise=exercises/rtt-paper.toml`, { waitUntil: 'load' });
        await other.getByTestId('ex-title').waitFor({ timeout: 20000 });
        const title = await other.getByTestId('ex-title').textContent();
        await other.getByTestId('ex-pick').selectOption('rr-paper');
        await other.waitForFunction((t) => document.querySelector('[data-testid="ex-title"]')?.textContent !== t, title, { timeout: 20000 });
        await other.locator('[data-testid="wb-cell-0"] input').waitFor({ timeout: 20000 });
        const errors = await other.getByTestId('ex-error').allTextContents();
        check(errors.length === 0, `an exercise offline: ${errors.join('; ')}`);
        await other.close();
        check(problems.length === 0, `problems opening exercises offline:\n  ${problems.join('\n  ')}`);
        console.log("offline: an exercise's address opens from the kept build, and another exercise picked in \"Work on\"");
      }

      // Slovak offline: its messages are files beside the page (not in the wasm), kept
      // by the worker with the build.
      const language = page.locator('[data-testid="language"]');
      const shownIn = (code, what) =>
        page.waitForFunction((c) => document.documentElement.lang === c, code, { timeout: 20000 }).catch(() => {
          throw new Error(`${what}: the page is not shown in ${code} (lang="${code}")`);
        });
      await language.selectOption('sk');
      await shownIn('sk', 'Slovak chosen offline');
      await waitForText(page, 'wb-progress', '2 z 8 krokov správne', 'the progress in Slovak, offline');
      await page.reload({ waitUntil: 'load' });
      await shownIn('sk', 'reloaded offline in Slovak');
      await waitForText(page, 'wb-progress', '2 z 8 krokov správne', 'the work after an offline reload in Slovak', 20000);
      await language.selectOption('en');
      await shownIn('en', 'English chosen again');
      check(problems.length === 0, `problems offline in Slovak:\n  ${problems.join('\n  ')}`);
      console.log('offline: chosen and reloaded in Slovak (its messages kept by the worker), then English again');

      // A new build: another index.html, so another worker and cache.
      await cp(first, second, { recursive: true });
      const index = path.join(second, 'index.html');
      const html = await readFile(index, 'utf8');
      await writeFile(index, html.replace('</head>', '<meta name="chainlab-test-build" content="second" />\n</head>'));
      const version = writeOffline(second);
      writeCompressed(second);
      await unlink(site);
      await symlink(second, site);
      host = await online(site, port);
      await page.reload({ waitUntil: 'load' });
      const build = () =>
        page.evaluate(() => document.querySelector('meta[name=chainlab-test-build]')?.content || 'first');
      check((await build()) === 'second', `after one reload online the page is the ${await build()} build`);
      await waitForText(page, 'wb-progress', '2 of 8 steps correct', 'the work on the new build');
      // The new build's worker has taken over (activated): its cache, holding the new
      // page, is the only one left.
      await page.waitForFunction(
        async (v) => {
          const registration = await navigator.serviceWorker.getRegistration();
          if (registration?.active?.state !== 'activated' || registration.waiting || registration.installing) return false;
          const keys = await caches.keys();
          if (keys.length !== 1 || keys[0] !== `chainlab-${v}`) return false;
          const copy = await (await caches.open(keys[0])).match(new URL('index.html', location.href).href);
          return copy != null && (await copy.text()).includes('chainlab-test-build');
        },
        version,
        { timeout: 30000, polling: 250 },
      );
      console.log(`online again: one reload shows the new build; only its cache is left (chainlab-${version})`);

      check(problems.length === 0, `problems:\n  ${problems.join('\n  ')}`);
      const cdp = await context.newCDPSession(page);
      const { installabilityErrors } = await cdp.send('Page.getInstallabilityErrors');
      check(
        installabilityErrors.length === 0,
        `Chromium finds the page not installable: ${JSON.stringify(installabilityErrors)}`,
      );
      console.log('the manifest and worker make the page installable');
      await host.stop();
    });
  } finally {
    await rm(work, { recursive: true, force: true });
  }
  console.log('offline.mjs: the page works offline and updates to a new build after one reload');
}

run(main, 'offline.mjs');
