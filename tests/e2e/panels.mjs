// The page's panels (tabs): opening the one that holds a part before a test uses it.

/**
 * Opens the panel `name` (`symbolic`, `exports`, `figures`, …) if the page shows its parts
 * in tabs: clicks its tab and waits until it is selected. A page without that tab shows
 * the part inline, and nothing is done.
 */
export async function showPanel(page, name) {
  const tab = page.getByTestId(`tab-${name}`);
  if ((await tab.count()) === 0) return;
  if ((await tab.getAttribute('aria-selected')) !== 'true') await tab.click();
  await page.waitForFunction(
    (n) => document.querySelector(`[data-testid="tab-${n}"]`)?.getAttribute('aria-selected') === 'true',
    name,
    { timeout: 5000 },
  );
}
