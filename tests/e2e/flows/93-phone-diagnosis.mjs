// At 375 px (a small phone) a diagnosis, a pair's long id among it, and the
// drag inversion never make the page scroll sideways, in SI or imperial
// units (QA: drag.fractional_volume+convection.gas_film made the document
// 382 px wide).
import { assertNoProblems, openPage, runCount, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'phone-diagnosis';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl, { width: 375, height: 800 });
  try {
    await waitReady(page);
    const count = await runCount(page);
    await page.getByTestId('load-example').click();
    await waitRunAfter(page, count);
    await page.getByTestId('diagnose').click();
    await page.getByTestId('effect-row').first().waitFor({ timeout: 90000 });
    await page.getByTestId('invert-drag').click();
    await page.getByTestId('inversion-table').locator('tr').first().waitFor({ timeout: 30000 });
    // The example's ranking has no pair: the last row is given the QA's
    // record's pair id, as long as any the catalog's pairs make.
    await page.locator('[data-testid="effect-row"] code').last().evaluate((code) => (code.textContent = 'drag.fractional_volume+convection.gas_film'));
    for (const units of ['si', 'imperial']) {
      if (units === 'imperial') await page.getByTestId('unit-toggle').click();
      const width = await page.evaluate(() => document.documentElement.scrollWidth);
      assert.ok(width <= 375, `${units}: the page is ${width} px wide in 375`);
      const past = await page.evaluate(() =>
        [...document.querySelectorAll('[data-testid="analysis"] *')]
          .filter((e) => e.getBoundingClientRect().right > 376 && !e.closest('[data-testid="segments"], .scroll, .scroll-x'))
          .map((e) => `${e.tagName.toLowerCase()} "${(e.textContent ?? '').slice(0, 40)}"`),
      );
      assert.deepEqual(past, [], `${units}: past the right edge`);
    }
    await page.locator('[data-testid="effect-row"] code', { hasText: '+' }).first().scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${screenshotDir}phone-diagnosis.png` });
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
