// Text the page refused ("abc" in Payload, "fast" in a control's rate) is
// never dropped without a word by Reset, Undo, another drag model, "Fly at
// its release time" or "Sun position from" (QA: Reset and Undo emptied it silently, where a link
// named it; a table cell drawn no more took its text with it): the log
// names each text replaced, by its field's label, and Undo brings back the
// text the step it takes back held, refused again as it was. Text Undo
// replaces is named (there is no Redo); the same text in the same field
// stays as it is.
import { assertNoProblems, commitValue, logText, openPage, refuseText, runCount, waitCountedRun, waitReady, writeOtherDayLog } from './_support.mjs';

export const name = 'reset-undo-typed';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const payload = page.locator('input[name="load.payload_mass_kg"]');
    const payloadError = page.locator('[data-error-for="load.payload_mass_kg"]');
    const rate = page.locator('input[name="controls[0].rate_kgps"]');
    const refuse = (input, text) => refuseText(page, input, text);
    const click = async (testid) => {
      const count = await runCount(page);
      await page.getByTestId(testid).click();
      return waitCountedRun(page, count);
    };
    const assertRefused = async (input, value, what) => {
      assert.equal(await input.inputValue(), value, what);
      assert.equal(await input.getAttribute('aria-invalid'), 'true', what);
    };
    const defaultPayload = await payload.inputValue();

    // Reset over "abc" in Payload and "fast" in the rate of a control the
    // default scenario does not have: both named, the fields at the default.
    let count = await runCount(page);
    await page.getByRole('button', { name: 'Add ballast drop' }).click();
    assert.match(await waitCountedRun(page, count), /^ready/);
    await refuse(rate, 'fast');
    await refuse(payload, 'abc');
    const reset = await click('reset');
    assert.match(reset, /^ready/, reset);
    assert.equal(await payload.inputValue(), defaultPayload);
    assert.equal(await payload.getAttribute('aria-invalid'), null);
    assert.equal(await payloadError.textContent(), '');
    assert.equal(await rate.count(), 0, 'the default scenario has no control');
    assert.ok(!(await page.getByTestId('error-summary').isVisible()), 'no error summary');
    assert.equal(
      await page.getByTestId('typed-dropped').textContent(),
      'Reset to the default scenario replaced the unreadable texts typed in Payload ("abc"), Control 1 rate ("fast"); Undo brings them back',
    );

    // Undo: the control, and both texts back in their fields, refused again.
    const undone = await click('undo');
    assert.match(undone, /^error: load\.payload_mass_kg \(Payload\): not a number.*controls\[0\]\.rate_kgps \(Control 1 rate\): not a number/, undone);
    await assertRefused(payload, 'abc', 'Payload after Undo');
    await assertRefused(rate, 'fast', 'the rate after Undo');
    assert.equal(
      await page.getByTestId('typed-back').textContent(),
      'undone: the unreadable texts typed in Payload ("abc"), Control 1 rate ("fast") are back in their fields',
    );
    // An edit elsewhere, then Undo: the text typed before the edit stays, unnamed.
    assert.match(await commitValue(page, page.locator('input[name="load.ballast_mass_kg"]'), '120'), /^error: .*not a number/);
    const before = await logText(page);
    assert.match(await click('undo'), /^error: .*not a number/);
    await assertRefused(payload, 'abc', 'Payload after undoing another edit');
    await assertRefused(rate, 'fast', 'the rate after undoing another edit');
    assert.equal(await logText(page), before, 'nothing replaced, nothing said');

    // Undo past the control's addition (a step with no text typed): both
    // texts go, and the log names them.
    const past = await click('undo');
    assert.match(past, /^ready/, past);
    assert.equal(await payload.inputValue(), defaultPayload);
    assert.equal(await payload.getAttribute('aria-invalid'), null);
    assert.equal(await rate.count(), 0);
    assert.equal(await page.getByTestId('typed-dropped').textContent(), 'Undo replaced the unreadable texts typed in Payload ("abc"), Control 1 rate ("fast")');
    assert.equal(await page.getByTestId('typed-back').count(), 0);
    await page.screenshot({ path: `${screenshotDir}reset-undo-typed.png` });

    // Another drag model over "abc" in the constant model's coefficient: its
    // cell goes, and the log names the text; Undo brings both back.
    const drag = page.locator('select[name="model.drag.kind"]');
    const coefficient = page.locator('input[name="model.drag.drag_coefficient"]');
    assert.equal(await drag.inputValue(), 'constant');
    await refuse(coefficient, 'abc');
    count = await runCount(page);
    await drag.selectOption('sphere');
    assert.match(await waitCountedRun(page, count), /^ready/);
    assert.equal(await coefficient.count(), 0);
    assert.equal(await page.getByTestId('typed-dropped').textContent(), 'The change to model.drag replaced the unreadable text typed in Drag coefficient ("abc"); Undo brings it back');
    assert.match(await click('undo'), /^error: model\.drag\.drag_coefficient \(Drag coefficient\): not a number/);
    await assertRefused(coefficient, 'abc', 'the coefficient after Undo');
    assert.equal(await page.getByTestId('typed-back').textContent(), 'undone: the unreadable text typed in Drag coefficient ("abc") is back in its field');
    assert.match(await commitValue(page, coefficient, '0.5'), /^ready/);

    // "Fly at its release time" over "abc" in the hour angle it replaces
    // (the field would hide with the text still refused in it); Undo brings both back.
    count = await runCount(page);
    await page.locator('select[name="sun_position"]').selectOption('hour_angle');
    assert.match(await waitCountedRun(page, count), /^ready/);
    const hourAngle = page.locator('input[name="launch.greenwich_hour_angle_deg"]');
    await refuse(hourAngle, 'abc');
    const otherDay = `${screenshotDir}reset-undo-other-day.csv`;
    writeOtherDayLog(otherDay);
    count = await runCount(page);
    await page.getByTestId('measured-upload').setInputFiles(otherDay);
    await waitCountedRun(page, count);
    const offer = page.getByTestId('use-record-time');
    await offer.waitFor({ timeout: 5000 });
    const flown = await click('use-record-time');
    assert.match(flown, /^ready/, flown);
    assert.equal(await hourAngle.getAttribute('aria-invalid'), null);
    assert.match(await logText(page), /the release time replaced the unreadable text typed in Greenwich hour angle \("abc"\); Undo brings it back$/, await logText(page));
    assert.match(await click('undo'), /^error: launch\.greenwich_hour_angle_deg \(Greenwich hour angle\): not a number/);
    await assertRefused(hourAngle, 'abc', 'the hour angle after Undo');
    assert.match(await logText(page), /^undone: the launch is back at hour angle .*undone: the unreadable text typed in Greenwich hour angle \("abc"\) is back in its field$/, await logText(page));
    // A reload keeps it, as it keeps any refused text (Undo's text is kept for it too).
    await page.reload();
    assert.match(await waitCountedRun(page, 0), /^error: launch\.greenwich_hour_angle_deg/);
    await assertRefused(hourAngle, 'abc', 'the hour angle after a reload');
    assert.equal(await page.getByTestId('typed-restored').count(), 1);

    // "Sun position from" the release time over "abc" in the hour angle it
    // hides: named, the status no longer names a field out of view, and
    // Undo brings the angles and the text back.
    count = await runCount(page);
    await page.locator('select[name="sun_position"]').selectOption('time');
    const switched = await waitCountedRun(page, count);
    assert.match(switched, /^ready/, switched);
    assert.equal(await hourAngle.isVisible(), false, 'the hour angle is hidden');
    assert.equal(await hourAngle.getAttribute('aria-invalid'), null);
    assert.equal(
      await page.getByTestId('typed-dropped').textContent(),
      'The choice of "Sun position from" replaced the unreadable text typed in Greenwich hour angle ("abc"); Undo brings it back',
    );
    assert.match(await click('undo'), /^error: launch\.greenwich_hour_angle_deg \(Greenwich hour angle\): not a number/);
    assert.equal(await hourAngle.isVisible(), true, 'the hour angle is shown again');
    await assertRefused(hourAngle, 'abc', 'the hour angle after undoing the switch');
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
