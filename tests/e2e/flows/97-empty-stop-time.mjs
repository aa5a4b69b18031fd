// A Stop time field emptied by hand is the core's default, 3 h, as an empty
// one from a file or a link is: the flight stops there, the note says so, and
// the link and the storage carry no stop time (QA: the typed empty field was
// refused, "empty: enter a number between 1 and 2592000 s"). Text that is
// not a number is still refused, and the message says empty is allowed.
import LZString from 'lz-string';
import { assertNoProblems, commitValue, hashScenario, openPage, waitReady, waitStatus } from './_support.mjs';

export const name = 'empty-stop-time';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const field = page.locator('input[name="integration.stop_time_s"]');
    const note = page.locator('[data-note-for="integration.stop_time_s"]');
    const error = page.locator('[data-error-for="integration.stop_time_s"]');
    const assertDefault = async (what) => {
      assert.equal(await field.inputValue(), '', what);
      assert.equal(await field.getAttribute('aria-invalid'), null, what);
      assert.equal(await error.textContent(), '', what);
      assert.equal(await note.textContent(), 'empty: the default, 10800 s = 3 h', what);
      assert.match((await page.getByTestId('summary').textContent()) ?? '', /at 3\.00 h \(the stop time\)/, what);
    };

    const status = await commitValue(page, field, '');
    assert.match(status, /^ready: .*3\.00 h \(the stop time\)/, status);
    await assertDefault('typed empty');
    assert.ok(!('stop_time_s' in (await hashScenario(page)).integration), 'the hash carries no stop time');
    await page.getByTestId('share-link').click();
    const link = await page.getByTestId('share-url').inputValue();
    const shared = JSON.parse(LZString.decompressFromEncodedURIComponent(new URL(link).hash.replace(/^#v1=/, ''))).scenario;
    assert.ok(!('stop_time_s' in shared.integration), 'the link carries no stop time');
    const stored = await page.evaluate(() => JSON.parse(localStorage.getItem('ascent.state.v1') ?? 'null'));
    assert.ok(stored && !('stop_time_s' in stored.state.scenario.integration), 'the storage carries no stop time');
    await page.reload();
    assert.match(await waitReady(page), /^ready/);
    await assertDefault('after a reload');
    assert.equal(await page.getByTestId('typed-restored').count(), 0);

    // Refused text says that empty is allowed.
    const allowed = 'enter a number between 1 and 2592000 s, or nothing for the default 3 h';
    for (const [typed, said] of [['abc', `not a number: ${allowed}`], ['1e400', `out of range: beyond the allowed range; ${allowed}`]]) {
      await field.fill(typed);
      await field.press('Enter');
      await waitStatus(page, /^error: integration\.stop_time_s/);
      assert.equal(await error.textContent(), said, typed);
    }
    await page.screenshot({ path: `${screenshotDir}empty-stop-time.png` });
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
