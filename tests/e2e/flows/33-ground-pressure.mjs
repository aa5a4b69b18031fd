// A ground pressure the core takes but that cannot be the launch site's
// (1013.25 hPa at a 1260 m site, 300 hPa) gets a warning next to the field
// that names the rule; the run goes ahead (QA: accepted without a word).
import { assertNoProblems, commitValue, openPage, waitReady } from './_support.mjs';

export const name = 'ground-pressure';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const set = (path, value) => commitValue(page, page.locator(`input[name="${path}"]`), value);
    const warning = page.locator('[data-note-for="launch.pressure_Pa"]');
    const shown = async () => ((await warning.isVisible()) ? ((await warning.textContent()) ?? '') : '');
    assert.equal(await shown(), '', 'no warning without a ground pressure');
    assert.match(await set('launch.pressure_Pa', '870'), /^ready/);
    assert.equal(await shown(), '', 'none for the pressure the site should have');

    assert.match(await set('launch.pressure_Pa', '1013.25'), /^ready: float/, 'the run goes ahead');
    assert.match(await shown(), /^1013\.25 hPa is a sea-level pressure; the 1962 US Standard Atmosphere gives 871 hPa at 1260 m \(this is 16 % more, and the page warns beyond 10 %\): check that this is the pressure at the launch site/);
    assert.match((await warning.getAttribute('class')) ?? '', /field-warning/);
    await page.locator('[data-field="launch.pressure_Pa"]').scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${screenshotDir}ground-pressure.png` });
    await page.getByTestId('unit-toggle').click();
    assert.match(await shown(), /^1013\.25 mb is a sea-level pressure; the 1962 US Standard Atmosphere gives 871 mb at 4134 ft/);
    await page.getByTestId('unit-toggle').click();
    // At a sea-level site, a sea-level pressure is right.
    assert.match(await set('launch.elevation_m', '0'), /^ready/);
    assert.equal(await shown(), '');
    assert.match(await set('launch.elevation_m', '1260'), /^ready/);
    assert.match(await shown(), /sea-level pressure/);

    assert.match(await set('launch.pressure_Pa', '300'), /^ready/);
    assert.match(await shown(), /^the 1962 US Standard Atmosphere gives 871 hPa at 1260 m; 300 hPa is 66 % less, and the page warns beyond 10 %/);
    // A pressure the core refuses has its refusal, not the warning too.
    assert.match(await set('launch.pressure_Pa', '200'), /^error: launch\.pressure_Pa/);
    assert.equal(await shown(), '', 'the refusal alone');
    assert.match(await set('launch.pressure_Pa', ''), /^ready/);
    assert.equal(await shown(), '', 'none once the pressure comes from the atmosphere');
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
