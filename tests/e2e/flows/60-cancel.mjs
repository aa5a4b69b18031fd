// Cancel stops a long call (the worker is replaced) and the page keeps
// working; the sun-position choice swaps the release time for the hour angle.
import { assertNoProblems, openPage, runCount, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'cancel';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl, { width: 800, height: 1000 });
  try {
    await waitReady(page);
    let count = await runCount(page);
    await page.getByTestId('load-example').click();
    await waitRunAfter(page, count);
    assert.match((await page.getByTestId('upload-log').textContent()) ?? '', /measured-flight\.csv: 405 measured points/);
    await page.getByTestId('diagnose').click();
    await page.getByTestId('cancel').waitFor({ state: 'visible', timeout: 5000 });
    await page.getByTestId('cancel').click();
    await page.waitForFunction(() => /cancelled/.test(document.querySelector('[data-testid="diagnosis-why"]')?.textContent ?? ''), undefined, { timeout: 5000 });
    assert.match((await page.getByTestId('run-status').textContent()) ?? '', /^ready/);
    assert.equal(await page.getByTestId('effect-row').count(), 0);

    // The new worker runs the next change.
    count = await runCount(page);
    await page.locator('select[name="sun_position"]').selectOption('hour_angle');
    assert.match(await waitRunAfter(page, count), /^ready/);
    assert.ok(await page.locator('input[name="launch.greenwich_hour_angle_deg"]').isVisible());
    assert.ok(!(await page.locator('input[name="launch.time_utc"]').isVisible()));
    count = await runCount(page);
    const gha = page.locator('input[name="launch.greenwich_hour_angle_deg"]');
    await gha.fill('45');
    await gha.press('Enter');
    assert.match(await waitRunAfter(page, count), /^ready/);
    count = await runCount(page);
    await page.locator('select[name="sun_position"]').selectOption('time');
    assert.match(await waitRunAfter(page, count), /^ready/);
    assert.equal(await page.locator('input[name="launch.time_utc"]').inputValue(), '2026-09-15T20:40:00Z');
    await page.screenshot({ path: `${screenshotDir}cancel-tablet.png`, fullPage: false });
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
