// A core message goes once its field's text has changed: a gore length of
// 2000 m refused by the core, then "x" typed in its place (refused by the
// page), then a stop altitude below the launch. The status no longer quotes
// "(got 2000 m)", in either units, and says that the other fields are checked
// once the text is fixed (QA: it quoted the 2000 m the field no longer held,
// and the stop altitude got no word). A core message about a field whose
// text is unchanged stays in the status beside the page's refusal.
import { assertNoProblems, hashScenario, openPage, statusText, waitReady, waitStatus } from './_support.mjs';

export const name = 'stale-core-message';

// The scenario the page holds once the run it started has been saved.
async function savedWith(page, test) {
  for (let i = 0; i < 100; i += 1) {
    if (test(await hashScenario(page)) && !/^running/.test(await statusText(page))) return;
    await page.waitForTimeout(100);
  }
  throw new Error('the edit was not saved');
}

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const input = (path) => page.locator(`input[name="${path}"]`);
    const message = (path) => page.locator(`[data-error-for="${path}"]`).textContent();
    const put = async (path, value) => {
      await input(path).fill(value);
      await input(path).press('Enter');
    };
    const checkedLater = /the other fields are checked once that text is fixed$/;

    await put('balloon.gore_length_m', '2000');
    await waitStatus(page, /got 2000 m/);
    await put('balloon.gore_length_m', 'x');
    let status = await waitStatus(page, /not a number/);
    assert.doesNotMatch(status, /got 2000/, status);
    assert.match(status, checkedLater, status);

    await put('integration.stop_altitude_m', '1000');
    await savedWith(page, (s) => s.integration.stop_altitude_m === 1000);
    status = await statusText(page);
    assert.match(status, /^error: balloon\.gore_length_m \(Gore length\): not a number/, status);
    assert.doesNotMatch(status, /got 2000/, status);
    assert.match(status, checkedLater, status);
    assert.match((await message('balloon.gore_length_m')) ?? '', /^not a number/);
    assert.equal(await message('integration.stop_altitude_m'), '', 'the core has not checked the stop altitude');
    assert.doesNotMatch((await page.getByTestId('error-summary').textContent()) ?? '', /got 2000/);

    await page.getByTestId('unit-toggle').click();
    status = await waitStatus(page, / ft /);
    assert.doesNotMatch(status, /got 6561/, status);
    assert.match(status, checkedLater, status);

    // The gore length fixed: the core checks the stop altitude.
    await put('balloon.gore_length_m', '0');
    status = await waitStatus(page, /stop_altitude_m: must be above the launch elevation/);
    assert.match((await message('integration.stop_altitude_m')) ?? '', /must be above the launch elevation/);

    // Text refused in another field leaves that message standing, in the status too.
    await put('load.payload_mass_kg', 'abc');
    status = await waitStatus(page, /load\.payload_mass_kg \(Payload\): not a number/);
    assert.match(status, /the results shown are for the previous value; integration\.stop_altitude_m: must be above the launch elevation/, status);
    assert.match((await message('integration.stop_altitude_m')) ?? '', /must be above the launch elevation/);
    await page.screenshot({ path: `${screenshotDir}stale-core-message.png` });
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
