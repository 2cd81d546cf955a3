// The paper's R-R arm as a student types it in the workbench, eqs. (4)-(7), and the
// steps' shared moves: shared by tests/e2e/workbench.mjs and tests/e2e/editor.mjs.

import { check, text, waitForText } from './support.mjs';
import { showPanel } from './panels.mjs';

const ROT = (q) => [`cos(${q})`, `-sin(${q})`, '0', '0', `sin(${q})`, `cos(${q})`, '0', '0'];
const LAST_ROWS = ['0', '0', '1', '0', '0', '0', '0', '1'];

/** Eqs. (4)-(7), as the student types them (the paper's MATLAB names, Fig. 2a). */
export const STEPS = [
  // eq. (4): T_12 = T_Z6(q1)
  ['T_12', [...ROT('q1'), ...LAST_ROWS]],
  // eq. (5): T_23 = T_Z6(q2)·T_Z1(l2), its two matrices and their product
  ['T_23[1]', [...ROT('q2'), ...LAST_ROWS]],
  ['T_23[2]', ['1', '0', '0', 'l2', '0', '1', '0', '0', ...LAST_ROWS]],
  [
    'T_23',
    ['cos(q2)', '-sin(q2)', '0', 'cos(q2)*l2', 'sin(q2)', 'cos(q2)', '0', 'sin(q2)*l2', ...LAST_ROWS],
  ],
  // eq. (7) and Fig. 3: T_13 = T_12·T_23
  [
    'T_13',
    [
      'cos(q1)*cos(q2)-sin(q1)*sin(q2)',
      '-cos(q1)*sin(q2)-sin(q1)*cos(q2)',
      '0',
      'cos(q1)*cos(q2)*l2-sin(q1)*sin(q2)*l2',
      'sin(q1)*cos(q2)+cos(q1)*sin(q2)',
      'cos(q1)*cos(q2)-sin(q1)*sin(q2)',
      '0',
      'sin(q1)*cos(q2)*l2+cos(q1)*sin(q2)*l2',
      ...LAST_ROWS,
    ],
  ],
  // eq. (7)/(8): r_1M = T_13·r_3M
  [
    'r_1M',
    [
      '(cos(q1)*cos(q2)-sin(q1)*sin(q2))*l3+cos(q1)*cos(q2)*l2-sin(q1)*sin(q2)*l2',
      '(sin(q1)*cos(q2)+cos(q1)*sin(q2))*l3+sin(q1)*cos(q2)*l2+cos(q1)*sin(q2)*l2',
      '0',
      '1',
    ],
  ],
];

/** The aria-label of cell i of a step. */
export function cellLabel(step, count, i) {
  return count === 16
    ? `${step} row ${Math.floor(i / 4) + 1} column ${(i % 4) + 1}`
    : `${step} row ${i + 1}`;
}

export async function openStep(page, name) {
  await showPanel(page, 'work');
  await page.getByTestId(`wb-go-${name}`).click();
  await page.waitForFunction(
    (n) => document.querySelector(`[data-testid="wb-go-${CSS.escape(n)}"]`)?.getAttribute('aria-current') === 'step',
    name,
    { timeout: 5000 },
  );
}

/** Waits until step `name` (of `count` cells) is accepted: every cell ✓, the step correct. */
export async function assertAccepted(page, name, count) {
  await waitForText(page, 'wb-summary', `Correct: all ${count} entries`, `${name} is not accepted`);
  for (let i = 0; i < count; i++) {
    const mark = await text(page, `wb-mark-${i}`);
    check(mark === '✓', `${name} cell ${i + 1} is marked "${mark}", not ✓`);
  }
  const status = await page.getByTestId(`wb-go-${name}`).getAttribute('data-status');
  check(status === 'correct', `${name} is "${status}" in the list of steps, not "correct"`);
  check((await page.getByTestId('wb-result').count()) === 1, `${name}: no symbolic result beside the grid`);
}
