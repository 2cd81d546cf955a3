// Runs the in-browser bench page (index.html?bench) of a built dist/ in headless
// Chromium and prints its results as JSON, for BENCHMARKS.md.
//
//   trunk build --release && node scripts/bench-browser.mjs dist

import { distFromArgs, serve, withBrowser, check, run } from '../tests/e2e/support.mjs';

async function main() {
  const dist = await distFromArgs('node scripts/bench-browser.mjs <dist directory>');
  const { server, url } = await serve(dist);
  try {
    await withBrowser(async (context) => {
      const page = await context.newPage();
      const errors = [];
      page.on('pageerror', (e) => errors.push(e.message));
      page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
      await page.goto(`${url}?bench`);
      await page.waitForFunction(() => document.querySelector('#bench-json')?.textContent.trim().length > 0, null, {
        timeout: 300_000,
      });
      check(errors.length === 0, `errors on the bench page: ${errors.join(' | ')}`);
      const json = await page.textContent('#bench-json');
      const version = await context.browser()?.version?.();
      console.log(JSON.stringify({ browser: version || 'chromium', results: JSON.parse(json) }, null, 2));
    });
  } finally {
    server.close();
  }
}

run(main, 'bench-browser');
