// The Stop time field's note: a scenario without integration.stop_time_s
// (a file, a link) runs to the core's default, and the note says so (it was
// once empty with no word while the flight stopped at 3 h); beside a value
// the page or the core refuses there is no hours note (QA: "= 720 h (30
// days)" beside a refusal of 2592001 s, "= 0 h" beside 0, the previous
// value's hours after "abc").
import { loadAscent } from '../../web/load-ascent.js';
import { assertNoProblems, openPage, runCount, waitCountedRun, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'stop-time-note';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const field = page.locator('input[name="integration.stop_time_s"]');
    const note = page.locator('[data-note-for="integration.stop_time_s"]');
    const error = page.locator('[data-error-for="integration.stop_time_s"]');
    const upload = async (mutate) => {
      const scenario = (await loadAscent()).defaultScenario();
      mutate(scenario);
      const count = await runCount(page);
      await page.getByTestId('measured-upload').setInputFiles({ name: 'scenario.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(scenario)) });
      // From a ready status: a refusal by the core is an outcome too.
      return waitRunAfter(page, count);
    };
    for (const [what, mutate] of [['missing', (s) => delete s.integration.stop_time_s], ['null', (s) => { s.integration.stop_time_s = null; }]]) {
      assert.match(await upload(mutate), /^ready/, what);
      assert.equal(await field.inputValue(), '', what);
      assert.equal(await note.textContent(), 'empty: the default, 10800 s = 3 h', what);
      assert.match((await page.getByTestId('summary').textContent()) ?? '', /3\.00 h \(the stop time\)/, what);
    }
    // A value the core refuses, from a file: its message, no hours.
    assert.match(await upload((s) => { s.integration.stop_time_s = 3e6; }), /^error/);
    assert.notEqual((await error.textContent()) ?? '', '');
    assert.equal(await note.textContent(), '', 'no hours beside the core refusal of 3e6 s');
    let count = await runCount(page);
    await field.fill('28800');
    await field.press('Enter');
    assert.match(await waitCountedRun(page, count), /^ready/);
    assert.equal(await note.textContent(), '= 8 h');
    // Values the page refuses: the message, and no hours beside it.
    for (const typed of ['2592001', '0', 'abc']) {
      await field.fill(typed);
      await field.press('Enter');
      await page.waitForFunction(() => document.querySelector('[data-error-for="integration.stop_time_s"]')?.textContent !== '', undefined, { timeout: 5000 });
      assert.equal(await note.textContent(), '', `no hours beside the refusal of ${typed}`);
      await field.fill('28800');
      await field.press('Enter');
      await page.waitForFunction(() => document.querySelector('[data-error-for="integration.stop_time_s"]')?.textContent === '');
      assert.equal(await note.textContent(), '= 8 h', `after ${typed}`);
    }
    await field.scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${screenshotDir}stop-time-note.png` });
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
