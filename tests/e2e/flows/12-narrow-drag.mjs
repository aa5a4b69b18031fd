// At 390 px (a phone), the power-sum drag terms table scrolls inside its own
// box like the controls table: it once pushed the page 45 px wider than the
// screen, with the Remove button off-screen.
import { assertNoProblems, openPage, runCount, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'narrow-drag';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl, { width: 390, height: 844 });
  try {
    await waitReady(page);
    const count = await runCount(page);
    await page.locator('[name="model.drag.kind"]').selectOption('power_sum');
    await waitRunAfter(page, count);
    await page.getByRole('button', { name: 'Add term' }).click();
    await page.getByRole('button', { name: 'Remove drag term 2' }).waitFor();
    const sizes = await page.evaluate(() => ({ viewport: document.documentElement.clientWidth, page: document.documentElement.scrollWidth }));
    assert.ok(sizes.page <= sizes.viewport, `at 390 px the page scrolls sideways: ${sizes.page} px wide in ${sizes.viewport}`);
    // The button is reachable: scrolled into view inside its box, it lies on screen.
    const remove = page.getByRole('button', { name: 'Remove drag term 2' });
    await remove.scrollIntoViewIfNeeded();
    const box = await remove.boundingBox();
    assert.ok(box && box.x >= 0 && box.x + box.width <= sizes.viewport, `Remove at ${box?.x}..${box && box.x + box.width}`);
    await page.screenshot({ path: `${screenshotDir}narrow-drag.png` });
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
