// Text the page refused ("abc" in Payload) goes when a new scenario sets its
// field: a link pasted into the tab, a scenario file, a sounding that moves
// the launch. The field shows the new value, with no message, the status and
// Share link follow the scenario, and the log names the text dropped (QA: the
// link's flight ran while Payload still showed "abc", with no message, and
// Share shared the link's 700 kg; an upload's status said the results were
// for the previous value). Undo brings the earlier work back, and the text
// with it (it once dropped the text for good).
import { fileURLToPath } from 'node:url';
import { loadAscent } from '../../web/load-ascent.js';
import { assertNoProblems, hashScenario, logText, openPage, refuseText, runCount, statusText, waitCountedRun, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'typed-replaced';

const wyoming = fileURLToPath(new URL('../../fixtures/soundings/wyoming_list.html', import.meta.url));

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const payload = page.locator('input[name="load.payload_mass_kg"]');
    const payloadError = page.locator('[data-error-for="load.payload_mass_kg"]');
    const refuse = (input, text) => refuseText(page, input, text);
    const uploadScenario = async (name, mutate) => {
      const scenario = (await loadAscent()).defaultScenario();
      mutate(scenario);
      const count = await runCount(page);
      await page.getByTestId('measured-upload').setInputFiles({ name, mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(scenario)) });
      return waitCountedRun(page, count);
    };
    const assertShows = async (value, what) => {
      assert.equal(await payload.inputValue(), value, what);
      assert.equal(await payload.getAttribute('aria-invalid'), null, what);
      assert.equal(await payloadError.textContent(), '', what);
    };

    // The link: a 700 kg payload, made by the page's Share link; then the default again.
    assert.match(await uploadScenario('linked.json', (s) => { s.title = 'The linked flight'; s.load.payload_mass_kg = 700; }), /^ready/);
    await page.getByTestId('share-link').click();
    const link = await page.getByTestId('share-url').inputValue();
    let count = await runCount(page);
    await page.getByTestId('reset').click();
    assert.match(await waitCountedRun(page, count), /^ready/);

    // "abc" typed and refused, the focus still in the field; the link pasted.
    await refuse(payload, 'abc');
    count = await runCount(page);
    await page.evaluate((hash) => { window.location.hash = hash; }, new URL(link).hash);
    const linked = await waitCountedRun(page, count);
    assert.match(linked, /^ready/, linked);
    await assertShows('700', "the link's payload");
    const said = (await page.getByTestId('link-replaced-work').textContent()) ?? '';
    assert.match(said, /^The link replaced your earlier work \(".*"\) and the unreadable text typed in Payload \("abc"\); Undo brings them back\./, said);
    assert.ok(!(await page.getByTestId('error-summary').isVisible()), 'no error summary');
    await page.getByTestId('share-link').click();
    assert.equal(await page.getByTestId('share-note').textContent(), 'Link copied.');
    assert.equal((await hashScenario(page)).load.payload_mass_kg, 700);
    await page.screenshot({ path: `${screenshotDir}typed-replaced-link.png` });

    // Undo brings the earlier work back, and "abc" in Payload, refused again.
    count = await runCount(page);
    await page.getByTestId('undo').click();
    assert.match(await waitCountedRun(page, count), /^error: load\.payload_mass_kg \(Payload\): not a number/);
    assert.equal(await payload.inputValue(), 'abc');
    assert.equal(await payload.getAttribute('aria-invalid'), 'true');
    assert.match(await logText(page), /^undone: your earlier work is backundone: the unreadable text typed in Payload \("abc"\) is back in its field$/);

    // A scenario file uploaded over "abc" in Payload and "fast" in a control's
    // rate, whose table the file draws the same (the cell is not drawn again).
    count = await runCount(page);
    await page.getByRole('button', { name: 'Add ballast drop' }).click();
    await waitCountedRun(page, count);
    const rate = page.locator('input[name="controls[0].rate_kgps"]');
    await refuse(rate, 'fast');
    await refuse(payload, 'abc');
    const uploaded = await uploadScenario('sc650.json', (s) => {
      s.load.payload_mass_kg = 650;
      s.controls = [{ kind: 'ballast', at_time_s: 3600, mass_kg: 20, rate_kgps: 0.5 }];
    });
    assert.match(uploaded, /^ready/, uploaded);
    await assertShows('650', "the file's payload");
    assert.equal(await rate.inputValue(), '0.5');
    assert.equal(await rate.getAttribute('aria-invalid'), null);
    assert.equal(await page.locator('[data-error-for="controls[0].rate_kgps"]').textContent(), '');
    assert.match(await logText(page), /the upload replaced the unreadable texts typed in Payload \("abc"\), Control 1 rate \("fast"\): their fields show the value uploaded; Undo brings them back/);
    await page.reload();
    assert.match(await waitReady(page), /^ready/);
    await assertShows('650', 'after a reload');
    assert.equal(await page.getByTestId('typed-restored').count(), 0);

    // A sounding that moves the launch to its station over "abc" in Latitude.
    const latitude = page.locator('input[name="launch.latitude_deg"]');
    await refuse(latitude, 'abc');
    count = await runCount(page);
    await page.getByTestId('measured-upload').setInputFiles(wyoming);
    assert.match(await waitCountedRun(page, count), /^ready/, await statusText(page));
    assert.equal(await latitude.inputValue(), '40.5');
    assert.equal(await latitude.getAttribute('aria-invalid'), null);
    assert.match(await logText(page), /the sounding replaced the unreadable text typed in Latitude \("abc"\): its field shows the launch's new value; Undo brings it back/);

    // A full load of the link in this tab shows the link's payload too.
    await refuse(payload, 'abc');
    await page.goto('about:blank');
    await page.goto(link);
    assert.match(await waitRunAfter(page, 0), /^ready/);
    await assertShows('700', 'the link loaded in the tab');

    // The same link pasted again over "abc" in Payload, with imperial units
    // shown (else its hash would be the page's own, which it ignores): it
    // changes nothing else, but takes the text, and Undo brings it back (it
    // once made no step for it).
    await page.getByTestId('unit-toggle').click();
    await refuse(payload, 'abc');
    count = await runCount(page);
    await page.evaluate((hash) => { window.location.hash = hash; }, new URL(link).hash);
    assert.match(await waitCountedRun(page, count), /^ready/);
    await assertShows('700', 'the same link again');
    assert.equal(
      await page.getByTestId('typed-dropped').textContent(),
      'The link replaced the unreadable text typed in Payload ("abc") with its value; Undo brings it back.',
    );
    count = await runCount(page);
    await page.getByTestId('undo').click();
    assert.match(await waitCountedRun(page, count), /^error: load\.payload_mass_kg \(Payload\): not a number/);
    assert.equal(await payload.inputValue(), 'abc');
    assert.equal(await payload.getAttribute('aria-invalid'), 'true');
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
