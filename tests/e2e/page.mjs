// End-to-end test of the built page in real (headless) Chromium.
//
//   trunk build --release && node tests/e2e/page.mjs dist
//
// Serves the dist directory itself on 127.0.0.1 (a free port), opens the page, picks the
// paper's R-T-T manipulator (rtt-paper), sets t and checks the r_1M and v_1M shown against
// the paper's eqs. (17) and (18); then types an invalid time and checks that the message
// appears and the text stays. Any console error or page error fails the test.
// Screenshots go to tests/e2e/artifacts/. playwright-core is taken from
// $CHAINLAB_TOOLS/node_modules (default: <repo>/.tools, see scripts/tools.sh).

import { mkdir } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { Failure, animationFrames, check, distFromArgs, problemCheck, serve, watchProblems, withBrowser } from './support.mjs';
import { showPanel } from './panels.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const artifacts = path.join(here, 'artifacts');

// The paper's R-T-T data (eqs. 15-18 and Fig. 6): d4 = 0.5 m, b = 0.3 m,
// phi12 = 0.35 t, xi23 = eta34 = 0.1 t.
const D4 = 0.5;
const B = 0.3;
const OMEGA = 0.35;
const V = 0.1;
const DECIMALS = 6;
// The page prints 6 decimals: half a unit in the last place of rounding, plus 1e-6.
const TOL = 1e-6;

/** r_1M by eq. (17). */
function r1m(t) {
  const phi = OMEGA * t;
  const eta = V * t;
  const xi = V * t;
  return [(D4 + eta) * Math.cos(phi), (D4 + eta) * Math.sin(phi), B + xi];
}

/** v_1M by eq. (18). */
function v1m(t) {
  const phi = OMEGA * t;
  const eta = V * t;
  const [phiDot, etaDot, xiDot] = [OMEGA, V, V];
  return [
    etaDot * Math.cos(phi) - (D4 + eta) * phiDot * Math.sin(phi),
    etaDot * Math.sin(phi) + (D4 + eta) * phiDot * Math.cos(phi),
    xiDot,
  ];
}

async function main() {
  const dist = await distFromArgs('node tests/e2e/page.mjs <dist directory>');
  await mkdir(artifacts, { recursive: true });

  const { server, url } = await serve(dist);
  try {
    await withBrowser(async (context) => {
      const page = context.pages()[0] || (await context.newPage());
      const noProblems = problemCheck(watchProblems(page));

      await page.goto(url, { waitUntil: 'load' });
      check((await page.title()) === 'Chainlab', `the title is "${await page.title()}", not "Chainlab"`);
      const select = page.getByLabel('Model');
      await select.waitFor({ timeout: 20000 });
      check((await select.inputValue()) === 'rr-paper', 'the default model is not rr-paper');
      await page.screenshot({ path: path.join(artifacts, '01-default.png'), fullPage: true });
      noProblems('after loading the page');

      await select.selectOption('rtt-paper');
      // The model's title and its numbers are in the chain's panel (its code is loaded
      // when the panel is first shown: src/ui/lazy.rs).
      await showPanel(page, 'chain');
      const title = page.getByTestId('model-title');
      await page.waitForFunction(
        () => document.querySelector('[data-testid="model-title"]')?.textContent.includes('R-T-T'),
        null,
        { timeout: 5000 },
      );
      console.log(`model: ${await title.textContent()}`);
      for (const label of ['T_12', 'T_23', 'T_34', 'T_13', 'T_14']) {
        check((await page.locator(`table.matrix caption`, { hasText: label }).count()) === 1, `no matrix captioned ${label}`);
      }

      const field = page.getByLabel('t [s]', { exact: true });
      const slider = page.locator('#t-range');
      const read = async (name) => {
        const out = [];
        for (let i = 0; i < 3; i++) {
          const text = (await page.getByTestId(`${name}-${i}`).textContent()).trim();
          check(/^-?\d+\.\d{6}$/.test(text), `${name}-${i} shows "${text}", not a number with ${DECIMALS} decimals`);
          check(text !== '-0.000000', `${name}-${i} shows -0.000000`);
          out.push(Number(text));
        }
        return out;
      };
      const compare = (name, shown, expected, t) => {
        for (let i = 0; i < 3; i++) {
          const err = Math.abs(shown[i] - expected[i]);
          check(
            err <= TOL,
            `at t = ${t}: ${name}[${i}] shows ${shown[i]}, the paper's formula gives ${expected[i].toFixed(9)} (off by ${err.toExponential(2)})`,
          );
        }
      };

      for (const t of [2.5, 17]) {
        await field.fill(String(t));
        await page.waitForFunction(
          (want) => Number(document.querySelector('[data-testid="results-t"]')?.textContent) === want,
          t,
          { timeout: 5000 },
        );
        check((await field.inputValue()) === String(t), `the field shows "${await field.inputValue()}" after typing ${t}`);
        check(Number(await slider.inputValue()) === t, `the slider is at ${await slider.inputValue()}, not ${t}`);
        check((await page.getByTestId('t-message').textContent()).trim() === '', 'a message is shown for a valid time');
        const r = await read('r_1M');
        const v = await read('v_1M');
        compare('r_1M (eq. 17)', r, r1m(t), t);
        compare('v_1M (eq. 18)', v, v1m(t), t);
        console.log(`t = ${t}: r_1M = [${r.join(', ')}], v_1M = [${v.join(', ')}]: match eqs. (17), (18)`);
        await page.screenshot({ path: path.join(artifacts, `02-rtt-t${t}.png`), fullPage: true });
      }

      // The slider drives the field.
      await slider.fill('3');
      await page.waitForFunction(() => document.querySelector('#t')?.value === '3', null, { timeout: 5000 });
      compare('r_1M (eq. 17) after the slider', await read('r_1M'), r1m(3), 3);

      // Invalid text: a message next to the field, the text kept, the last results kept.
      await field.fill('abc');
      const message = page.getByTestId('t-message');
      await page.waitForFunction(
        () => document.querySelector('[data-testid="t-message"]')?.textContent.trim().length > 0,
        null,
        { timeout: 5000 },
      );
      const messageText = (await message.textContent()).trim();
      check(messageText.includes('abc') && messageText.includes('not a number'), `unexpected message: "${messageText}"`);
      await animationFrames(page, 10);
      check((await field.inputValue()) === 'abc', `the field now shows "${await field.inputValue()}", not the typed "abc"`);
      check((await field.getAttribute('aria-invalid')) === 'true', 'the field is not marked aria-invalid');
      compare('r_1M (eq. 17) while the text is invalid', await read('r_1M'), r1m(3), 3);
      console.log(`invalid time: message "${messageText}", text kept`);
      await page.screenshot({ path: path.join(artifacts, '03-invalid-time.png'), fullPage: true });

      noProblems('during the test');
      console.log('e2e: all checks passed');
    });
  } finally {
    server.close();
  }
}

main().catch((e) => {
  const message = e instanceof Failure ? e.message : e.stack || String(e);
  console.error(`e2e FAILED: ${message}`);
  process.exit(1);
});
