// A ballast drop at the balloon's sunset, from the controls table: the
// trigger "sun" offers the balloon's sunset and sunrise and a delay after
// it; the drop holds the flight up, and one the flight never reaches is
// listed with the reason.
import { assertNoProblems, commitValue, openPage, runCount, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'sunset-ballast';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const summary = page.getByTestId('summary');
    const plain = (await summary.textContent()) ?? '';
    assert.match(plain, /landed after 6\.\d\d h/, plain);
    let n = await runCount(page);
    await page.getByRole('button', { name: 'Add ballast drop' }).click();
    await waitRunAfter(page, n);
    n = await runCount(page);
    await page.locator('select[name="controls[0].trigger"]').selectOption('sun');
    assert.match(await waitRunAfter(page, n), /^ready/);
    const sun = page.locator('select[name="controls[0].at_sun"]');
    const delay = page.locator('input[name="controls[0].delay_s"]');
    assert.equal(await sun.inputValue(), 'sunset');
    assert.equal(await delay.inputValue(), '0');
    // 60 kg at the sunset (4.72 h): the lighter balloon no longer lands by 8 h.
    assert.match(await commitValue(page, page.locator('input[name="controls[0].mass_kg"]'), '60'), /^ready/);
    const atSunset = (await summary.textContent()) ?? '';
    assert.match(atSunset, /stopped at 8\.00 h \(the stop time\) at \d+ m, descending/, atSunset);
    assert.ok(await page.getByTestId('controls-not-done').isHidden(), 'the drop was made');
    // Half an hour later, lower down: it ends lower still.
    assert.match(await commitValue(page, delay, '1800'), /^ready/);
    const later = (await summary.textContent()) ?? '';
    const endOf = (text) => Number(/at (\d+) m, descending/.exec(text)?.[1]);
    assert.ok(endOf(later) < endOf(atSunset), `${later} against ${atSunset}`);
    await page.getByTestId('controls-table').scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${screenshotDir}sunset-ballast.png`, fullPage: false });
    // The timeline under the summary: the balloon's sunset, then the drop half an hour on.
    const events = page.getByTestId('flight-events');
    await events.locator('summary').click();
    const rowOf = (kind) => events.locator(`tr[data-kind="${kind}"]`);
    const cells = async (kind) => (await rowOf(kind).first().locator('td').allTextContents()).join(' | ');
    assert.match(await cells('sunset'), /^4\.72 h \| 23554 m \| Sunset at the balloon: its direct sunlight ends$/, await cells('sunset'));
    assert.match(await cells('ballast_start'), /^5\.22 h \| \d+ m \| Ballast drop starts: drop 60 kg at 0\.5 kg\/s \(1800 s after the balloon's sunset\)$/, await cells('ballast_start'));
    // The float's fills and slacks in one row between the first fill and the last slack.
    assert.match(await cells('oscillation'), /^2\.\d\d h to 2\.\d\d h \| \d+ to \d+ m \| Envelope slack and full in turn, \d+ times/, await cells('oscillation'));
    await page.getByTestId('unit-toggle').click();
    assert.match(await cells('ballast_start'), /\| \d+ ft \| Ballast drop starts: drop 132\.277 lb at 1\.10231 lb\/s /, await cells('ballast_start'));
    await page.getByTestId('unit-toggle').click();
    await page.getByTestId('altitude-plot').scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${screenshotDir}sunset-ballast-events.png`, fullPage: false });
    // The afternoon flight sees no sunrise: not done, and why.
    n = await runCount(page);
    await sun.selectOption('sunrise');
    assert.match(await waitRunAfter(page, n), /^ready/);
    assert.equal((await summary.textContent()) ?? '', plain);
    const notDone = page.getByTestId('controls-not-done');
    await notDone.waitFor();
    assert.match(
      (await notDone.textContent()) ?? '',
      /Control 1 \(controls\[0\]\) was not carried out: the balloon saw no sunrise before the flight landed at \d+ s/,
    );
    // A delay beyond a day is refused under its cell, in the units shown.
    const refused = await commitValue(page, delay, '90000');
    assert.match(refused, /^error: controls\[0\]\.delay_s: /, refused);
    assert.match((await page.locator('[data-error-for="controls[0].delay_s"]').textContent()) ?? '', /86400/);
    // At each sunset: the drop says which, and the delay is held to half a day.
    assert.match(await commitValue(page, delay, '1800'), /^ready/);
    n = await runCount(page);
    await sun.selectOption('every sunset');
    assert.match(await waitRunAfter(page, n), /^ready/);
    assert.match(await cells('ballast_start'), /Ballast drop starts: drop 60 kg at 0\.5 kg\/s \(1800 s after the balloon's 1st sunset\)$/, await cells('ballast_start'));
    assert.equal((await summary.textContent()) ?? '', later);
    const halfDay = await commitValue(page, delay, '50000');
    assert.match(halfDay, /^error: controls\[0\]\.delay_s: /, halfDay);
    assert.match((await page.locator('[data-error-for="controls[0].delay_s"]').textContent()) ?? '', /43200/);
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
