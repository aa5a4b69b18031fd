// The sun's position at release comes from the release time or from the hour
// angle with the declination. Clearing the one in use is an error that names
// it; it once flew silently at GHA 0 (noon at Greenwich), declination 0.
// Switching to the angles starts from those of the release time.
import { assertNoProblems, openPage, runCount, statusText, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'sun-position';

const waitStatus = (page, pattern) =>
  page.waitForFunction((source) => new RegExp(source).test(document.querySelector('[data-testid="run-status"]')?.textContent ?? ''),
    pattern.source, { timeout: 30000 });
const stale = (page) => page.evaluate(() => document.body.classList.contains('stale'));

export async function run({ browser, baseUrl, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const time = page.locator('input[name="launch.time_utc"]');
    const released = await time.inputValue();
    let count = await runCount(page);
    await time.fill('');
    await time.press('Enter');
    let status = await waitRunAfter(page, count);
    assert.match(status, /^error: .*launch\.time_utc/, status);
    assert.match(status, /greenwich_hour_angle_deg with declination_deg/, status);
    assert.ok(await stale(page), 'the results of the last run are marked stale');

    await time.fill(released);
    await time.press('Enter');
    await waitStatus(page, /^ready/);

    // Switching to the angles fills them from the release time just flown,
    // so the sun at release stays the same (it once started at GHA 0,
    // declination 0): the same float. Later on, the angles' declination stays
    // at release while the calendar's moves on: the landing 6.7 h on is
    // seconds apart.
    const flight = (text) => /^ready: (float \d+ m after [\d.]+ h), landed after ([\d.]+) h/.exec(text);
    const byTime = flight(await statusText(page));
    assert.ok(byTime, await statusText(page));
    count = await runCount(page);
    const sun = page.locator('select[name="sun_position"]');
    await sun.selectOption('hour_angle');
    const byAngles = flight(await waitRunAfter(page, count));
    assert.ok(byAngles, await statusText(page));
    assert.equal(byAngles[1], byTime[1]);
    assert.ok(Math.abs(Number(byAngles[2]) - Number(byTime[2])) <= 0.01, `landed after ${byTime[2]} h and ${byAngles[2]} h`);
    const angles = await Promise.all(['greenwich_hour_angle_deg', 'declination_deg'].map(
      (name) => page.locator(`input[name="launch.${name}"]`).inputValue().then(Number)));
    assert.ok(angles[0] > 0 && angles[0] < 360 && angles[1] !== 0, `angles of the release time: ${angles}`);

    // By the angles: clearing the hour angle keeps the pair in view and names it.
    for (const [field, value] of [['launch.greenwich_hour_angle_deg', '45'], ['launch.declination_deg', '3']]) {
      count = await runCount(page);
      await page.locator(`input[name="${field}"]`).fill(value);
      await page.locator(`input[name="${field}"]`).press('Enter');
      assert.match(await waitRunAfter(page, count), /^ready/);
    }
    const gha = page.locator('input[name="launch.greenwich_hour_angle_deg"]');
    count = await runCount(page);
    await gha.fill('');
    await gha.press('Enter');
    status = await waitRunAfter(page, count);
    assert.match(status, /^error: .*launch\.greenwich_hour_angle_deg/, status);
    assert.equal(await sun.inputValue(), 'hour_angle');
    assert.ok(await gha.isVisible(), 'the cleared hour angle stays in view');
    assert.ok(!(await time.isVisible()), 'the release time stays hidden');

    await gha.fill('45');
    await gha.press('Enter');
    await waitStatus(page, /^ready/);
    assert.ok(!(await stale(page)));
    assert.match(await statusText(page), /^ready/);
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
