// Text typed in a field that the page cannot read as a value survives a
// reload of the tab (QA: "abc" typed as the ballast came back as 150 kg
// without a word, while a value the core refuses, -3 kg of payload, came
// back with its message). The field shows the text again with the page's
// message, the upload log says so, and once the field is fixed nothing is
// put back by the next reload.
import { assertFixedSurvivesReload, assertNoProblems, openPage, waitReady, waitStatus } from './_support.mjs';

export const name = 'reload-typed';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const ballast = page.locator('input[name="load.ballast_mass_kg"]');
    const error = page.locator('[data-error-for="load.ballast_mass_kg"]');
    await ballast.fill('abc');
    await ballast.press('Enter');
    await page.waitForFunction(() => document.querySelector('[data-error-for="load.ballast_mass_kg"]')?.textContent !== '');
    const message = await error.textContent();
    assert.match(await waitStatus(page, /^error: .*Ballast/), /^error: .*Ballast/);

    await page.reload();
    await waitReady(page);
    await page.waitForFunction(() => document.querySelector('[data-error-for="load.ballast_mass_kg"]')?.textContent !== '', undefined, { timeout: 10000 });
    assert.equal(await ballast.inputValue(), 'abc', 'the text typed is back in its field');
    assert.equal(await error.textContent(), message, 'with the same message');
    assert.equal(await ballast.getAttribute('aria-invalid'), 'true');
    const said = (await page.getByTestId('typed-restored').textContent()) ?? '';
    assert.match(said, /the text typed before the reload is back in its field, which the page cannot read: Ballast[^(]*\("abc"\); the flight uses the last value read/);
    assert.match(await waitStatus(page, /^error: .*Ballast/), /^error: .*Ballast/);
    await page.screenshot({ path: `${screenshotDir}reload-typed.png` });

    // Fixed, it is the scenario's value, and a reload puts nothing back.
    await assertFixedSurvivesReload(page, assert, ballast, error, '120');
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
