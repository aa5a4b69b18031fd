// A controls-table cell the core refuses (a drop larger than the ballast)
// keeps the core's message under it across unit toggles, in the units shown,
// and is marked aria-invalid, as a scalar field is; the status and the error
// summary follow the units too (QA: the message was lost at the first
// toggle, the status stayed in kg, and the cell was never marked).
import { assertNoProblems, openPage, runCount, statusText, waitCountedRun, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'cell-core-message';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    let count = await runCount(page);
    await page.getByRole('button', { name: 'Add ballast drop' }).click();
    await waitRunAfter(page, count);
    const mass = page.locator('input[name="controls[0].mass_kg"]');
    const message = page.locator('[data-error-for="controls[0].mass_kg"]');
    const summary = page.getByTestId('error-summary');
    count = await runCount(page);
    await mass.fill('500');
    await mass.press('Enter');
    assert.match(await waitRunAfter(page, count), /^error: controls\[0\]\.mass_kg: .*150 kg \(got 500 kg\)/);
    const check = async (what, amounts, value) => {
      const text = (await message.textContent()) ?? '';
      assert.match(text, amounts, `${what}: the cell's message "${text}"`);
      assert.equal(await mass.getAttribute('aria-invalid'), 'true', `${what}: the cell is marked invalid`);
      assert.match(await statusText(page), amounts, `${what}: status "${await statusText(page)}"`);
      assert.match((await summary.textContent()) ?? '', amounts, `${what}: the error summary`);
      assert.equal(await mass.inputValue(), value, `${what}: the cell shows the value refused, in the units shown`);
    };
    await check('SI', /load\.ballast_mass_kg = 150 kg \(got 500 kg\)/, '500');
    await page.getByTestId('unit-toggle').click();
    await check('imperial', /load\.ballast_mass_kg = 330\.693 lb \(got 1102\.31 lb\)/, '1102.3113');
    await page.getByTestId('controls-table').scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${screenshotDir}cell-core-message.png`, fullPage: false });
    await page.getByTestId('unit-toggle').click();
    await check('SI again', /load\.ballast_mass_kg = 150 kg \(got 500 kg\)/, '500');

    // A value the core takes clears the message and the mark.
    count = await runCount(page);
    await mass.fill('20');
    await mass.press('Enter');
    // From the error shown, the next counted run (waitRunAfter would return the error already there).
    assert.match(await waitCountedRun(page, count), /^ready/);
    assert.equal((await message.textContent()) ?? '', '');
    assert.equal(await mass.getAttribute('aria-invalid'), null, 'the mark goes with the message');

    // No ballast on board for the 20 kg drop: the refusal lands on the cell, in lb after a toggle.
    count = await runCount(page);
    const ballast = page.locator('input[name="load.ballast_mass_kg"]');
    await ballast.fill('0');
    await ballast.press('Enter');
    await waitRunAfter(page, count);
    await page.getByTestId('unit-toggle').click();
    await check('no ballast, imperial', /load\.ballast_mass_kg = 0 lb \(got 44\.0925 lb\)/, '44.092452');
    console.log(`  ${(await message.textContent())?.slice(0, 100)}`);
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
