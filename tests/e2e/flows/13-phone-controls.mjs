// At 375 px (a small phone), adding controls and drag terms never makes the
// page scroll sideways: the tables' visually hidden labels (absolutely
// positioned) stay inside their scroll box (QA: 18 px too wide after one
// ballast drop, from the label of the rate cell).
import { assertNoProblems, openPage, runCount, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'phone-controls';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl, { width: 375, height: 800 });
  try {
    await waitReady(page);
    const width = () => page.evaluate(() => document.documentElement.scrollWidth);
    assert.ok((await width()) <= 375, `the default page is ${await width()} px wide`);
    for (const action of ['Add ballast drop', 'Add valve opening']) {
      const count = await runCount(page);
      await page.getByRole('button', { name: action }).click();
      await waitRunAfter(page, count);
      const wide = await width();
      assert.ok(wide <= 375, `after "${action}" the page is ${wide} px wide in 375`);
    }
    const count = await runCount(page);
    await page.locator('[name="controls[0].trigger"]').selectOption('altitude');
    await waitRunAfter(page, count);
    assert.ok((await width()) <= 375, `with a control at an altitude the page is ${await width()} px wide`);
    const drag = await runCount(page);
    await page.locator('[name="model.drag.kind"]').selectOption('power_sum');
    await waitRunAfter(page, drag);
    await page.getByRole('button', { name: 'Add term' }).click();
    await page.getByRole('button', { name: 'Remove drag term 2' }).waitFor();
    assert.ok((await width()) <= 375, `with two drag terms the page is ${await width()} px wide`);
    await page.getByTestId('controls-table').scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${screenshotDir}phone-controls.png` });
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
