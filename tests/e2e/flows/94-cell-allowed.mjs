// A table cell whose text is not a number says what the core takes there,
// not "a finite number" (QA): a ballast drop's mass up to the ballast on
// board (which follows the load), a valve opening's duration up to 30 days,
// and an effect parameter's catalog range in its unit.
import { assertNoProblems, commitValue, openPage, runCount, waitCountedRun, waitReady } from './_support.mjs';

export const name = 'cell-allowed';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const said = async (path, typed) => {
      const input = page.locator(`input[name="${path}"]`);
      await input.fill(typed);
      await input.press('Enter');
      await page.waitForFunction((p) => /^(not a number|empty)/.test(document.querySelector(`[data-error-for="${p}"]`)?.textContent ?? ''), path, { timeout: 5000 });
      assert.equal(await input.getAttribute('aria-invalid'), 'true', path);
      return page.locator(`[data-error-for="${path}"]`).textContent();
    };

    let count = await runCount(page);
    await page.getByRole('button', { name: 'Add ballast drop' }).click();
    await waitCountedRun(page, count);
    assert.equal(await said('controls[0].mass_kg', 'abc'), 'not a number: enter a number: above 0 kg and at most the ballast on board, 150 kg');

    // The ballast on board follows the load, without the table being drawn again.
    count = await runCount(page);
    await commitValue(page, page.locator('input[name="load.ballast_mass_kg"]'), '120');
    await waitCountedRun(page, count);
    assert.equal(await said('controls[0].mass_kg', 'x'), 'not a number: enter a number: above 0 kg and at most the ballast on board, 120 kg');

    count = await runCount(page);
    await page.getByRole('button', { name: 'Add valve opening' }).click();
    await waitCountedRun(page, count);
    assert.equal(await said('controls[1].duration_s', ''), 'empty: enter a number: above 0 s and at most 2592000 s');

    count = await runCount(page);
    await page.getByTestId('effect-catalog').selectOption('gas_leak');
    await page.getByRole('button', { name: 'Add effect' }).click();
    await waitCountedRun(page, count);
    assert.equal(await said('model.effects[0].params.leak_fraction_per_hour', 'two'), 'not a number: enter a number: from 0 1/h to 0.5 1/h (fraction of the gas lost per hour)');
    await page.screenshot({ path: `${screenshotDir}cell-allowed.png`, fullPage: false });
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
