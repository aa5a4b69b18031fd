// A ground pressure whose conversion to Pa overflows (1e308 hPa is 1e310
// Pa, Infinity) is refused as out of range, in hPa and in mb, and is never
// shared (QA: it ran silently as an empty field, "from the atmosphere", and
// the link carried launch.pressure_Pa: null). The fields without one fixed
// range say what the core takes (QA: "0 … or more" for a gore length whose
// 0.5 m the core then refused).
import { assertNoProblems, openPage, runCount, statusText, waitCountedRun, waitReady, hashScenario } from './_support.mjs';

export const name = 'overflowing-units';


export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const pressure = page.locator('input[name="launch.pressure_Pa"]');
    const error = page.locator('[data-error-for="launch.pressure_Pa"]');
    const refuse = async (typed, symbol) => {
      await pressure.fill(typed);
      await pressure.press('Enter');
      await page.waitForFunction(() => /^out of range/.test(document.querySelector('[data-error-for="launch.pressure_Pa"]')?.textContent ?? ''), undefined, { timeout: 5000 });
      assert.equal(await error.textContent(), `out of range: beyond the allowed range; enter a number between 300 and 1100 ${symbol}, or nothing for the atmosphere's pressure at the launch`, typed);
      assert.equal(await pressure.getAttribute('aria-invalid'), 'true', typed);
      const status = await statusText(page);
      assert.match(status, /^error: launch\.pressure_Pa \(Ground pressure\): out of range/, `${typed}: ${status}`);
      await page.getByTestId('share-link').click();
      const note = (await page.getByTestId('share-note').textContent()) ?? '';
      assert.match(note, /Not shared/, `${typed}: ${note}`);
      assert.match(note, /launch\.pressure_Pa/, `${typed}: ${note}`);
      assert.equal((await hashScenario(page)).launch.pressure_Pa, undefined, `${typed}: the saved scenario has no pressure`);
    };
    await refuse('1e308', 'hPa');
    await refuse('5e306', 'hPa');
    await page.getByTestId('unit-toggle').click();
    await refuse('1e308', 'mb');
    await page.screenshot({ path: `${screenshotDir}overflowing-units.png`, fullPage: false });

    // A pressure in range runs again.
    const count = await runCount(page);
    await pressure.fill('880');
    await pressure.press('Enter');
    assert.match(await waitCountedRun(page, count), /^ready/);
    assert.equal((await hashScenario(page)).launch.pressure_Pa, 88000);

    // What the fields without one fixed range take, in the units shown.
    const said = async (path, typed) => {
      const input = page.locator(`input[name="${path}"]`);
      await input.fill(typed);
      await input.press('Enter');
      await page.waitForFunction((p) => /^not a number/.test(document.querySelector(`[data-error-for="${p}"]`)?.textContent ?? ''), path, { timeout: 5000 });
      return page.locator(`[data-error-for="${path}"]`).textContent();
    };
    assert.equal(await said('balloon.gore_length_m', 'abc'), 'not a number: enter a number: 0 (derived from the other balloon values), or 3.2808399 to 3280.8399 ft');
    await page.getByTestId('unit-toggle').click();
    await page.waitForFunction(() => /or 1 to 1000 m$/.test(document.querySelector('[data-error-for="balloon.gore_length_m"]')?.textContent ?? ''), undefined, { timeout: 5000 });
    assert.equal(await said('balloon.design_sigma', 'x'), 'not a number: enter a number: 0 (the natural shape) to 1.25');
    assert.equal(await said('balloon.cap_length_m', 'x'), 'not a number: enter a number: 0 or more, up to 0.7 of the gore length');
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
