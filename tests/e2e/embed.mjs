// End-to-end test of the compact embed, in real (headless) Chromium.
//
//   trunk build --release && node scripts/postbuild.mjs dist && node tests/e2e/embed.mjs dist
//
// Every shipped exercise (exercises/*.toml), opened with `?embed=1` in a 1000 px wide
// frame, shows its statement, the workbench, the 3D view and the trajectory figure, and is
// at most 1,400 px tall (an exercise with [variants] for the student of the link), with
// nothing to pick another exercise or model, leave, share or package it (the host fixes
// it); `&show=numbers,figures` adds the numbers' tab and the figure picker. Screenshot: tests/e2e/artifacts/embed-rr-paper.png.

import { mkdir, readdir } from 'node:fs/promises';
import path from 'node:path';

import { check, distFromArgs, repo, run, serve, watchProblems, withBrowser } from './support.mjs';

const artifacts = path.join(repo, 'tests', 'e2e', 'artifacts');
const MAX_HEIGHT = 1400;

async function open(page, url, query) {
  await page.goto(`${url}?embed=1&${query}`, { waitUntil: 'load' });
  await page.getByTestId('wb-progress').waitFor({ timeout: 20000 });
  await page.locator('canvas[id^="canvas-fig"]').first().waitFor({ timeout: 10000 });
  await page.locator('#scene').waitFor({ timeout: 10000 });
  await page.getByTestId('ex-statement').waitFor({ timeout: 10000 });
}

async function main() {
  const dist = await distFromArgs('node tests/e2e/embed.mjs <dist directory>');
  await mkdir(artifacts, { recursive: true });
  const names = (await readdir(path.join(repo, 'exercises'))).filter((n) => n.endsWith('.toml')).sort();
  check(names.length >= 6, `only ${names.length} shipped exercises found`);
  const { server, url } = await serve(dist);
  try {
    await withBrowser(
      async (context) => {
        const page = context.pages()[0] || (await context.newPage());
        const problems = watchProblems(page);
        for (const name of names) {
          // The student's id from the link: an exercise with [variants] asks for it otherwise.
          await open(page, url, `exercise=exercises/${name}&student=embed-test`);
          const height = await page.evaluate(() => document.documentElement.scrollHeight);
          check(height <= MAX_HEIGHT, `embedded ${name} is ${height} px tall at 1000 px wide (at most ${MAX_HEIGHT})`);
          check((await page.locator('[role=tablist]').count()) === 0, `embedded ${name} shows tabs nobody asked for`);
          check((await page.getByTestId('show-fig4').count()) === 0, `embedded ${name} shows the figure picker`);
          // The host fixes the exercise: nothing to pick another, leave it, share or package it.
          for (const id of ['ex-pick', 'ex-leave', 'ex-link', 'ex-copy', 'ex-scorm', 'tab-editor']) {
            check((await page.getByTestId(id).count()) === 0, `embedded ${name} shows [data-testid=${id}]`);
          }
          check((await page.locator('#model').count()) === 0, `embedded ${name} shows the Model select`);
          if (name === 'rr-paper.toml') await page.screenshot({ path: path.join(artifacts, 'embed-rr-paper.png'), fullPage: true });
          console.log(`embed ${name}: ${height} px tall`);
        }
        await open(page, url, 'exercise=exercises/rr-paper.toml&show=numbers,figures');
        await page.getByTestId('tab-chain').click();
        await page.getByTestId('results-t').waitFor({ timeout: 5000 });
        check(await page.getByTestId('show-fig4').isVisible(), 'show=figures: no figure picker');
        check((await page.getByTestId('tab-symbolic').count()) === 0, 'show=numbers,figures also shows Symbolic');
        console.log('embed with show=numbers,figures: the numbers tab and the figure picker');
        check(problems.length === 0, `problems:\n  ${problems.join('\n  ')}`);
      },
      { viewport: { width: 1000, height: 800 } },
    );
  } finally {
    server.close();
  }
}

run(main, 'embed');
