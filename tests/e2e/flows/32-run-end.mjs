// The stop time and the stop altitude are in the form (QA: the 8 h stop time
// was hidden and cut flights without a word; a stop altitude from a file
// could be neither seen nor cleared). The summary says how the run ended;
// a record longer than the flight has the comparison's model drawn on past
// the flight's end, and a note says so; the core's refusals sit under the fields.
import { loadAscent } from '../../web/load-ascent.js';
import { assertNoProblems, commitValue, openPage, runCount, statusText, waitCountedRun, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'run-end';

// The default flight's altitude every 5 min for 6.5 h.
async function record() {
  const ascent = await loadAscent();
  const run = ascent.simulate(ascent.defaultScenario(), { sample_interval_s: 300, diagnostics: false });
  const rows = ['time_s,altitude_m'];
  run.columns.time_s.forEach((t, i) => {
    if (t >= 0 && t <= 6.5 * 3600 && t % 300 === 0) rows.push(`${t},${run.columns.altitude_m[i].toFixed(2)}`);
  });
  return `${rows.join('\n')}\n`;
}

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const summary = page.getByTestId('summary');
    const stopTime = page.locator('input[name="integration.stop_time_s"]');
    const stopAltitude = page.locator('input[name="integration.stop_altitude_m"]');
    const set = (input, value) => commitValue(page, input, value);
    assert.equal(await stopTime.inputValue(), '28800');
    assert.equal(await stopAltitude.inputValue(), '');
    assert.equal(await page.locator('[data-note-for="integration.stop_time_s"]').textContent(), '= 8 h');

    assert.match(await set(stopTime, '18000'), /^ready: float \d+ m after 2\.\d\d h; stopped at 5\.00 h \(the stop time\) at \d+ m, descending/);
    assert.match((await summary.textContent()) ?? '', /stopped at 5\.00 h \(the stop time\) at \d+ m, descending$/);
    assert.equal(await page.locator('[data-note-for="integration.stop_time_s"]').textContent(), '= 5 h');

    // A 6.5 h record against the 5 h stop: the comparison flies on, the altitude plot shows it and says so.
    let count = await runCount(page);
    await page.getByTestId('measured-upload').setInputFiles({ name: 'long.csv', mimeType: 'text/csv', buffer: Buffer.from(await record()) });
    await waitRunAfter(page, count);
    await page.getByTestId('metric-rmse-altitude').waitFor({ timeout: 15000 });
    const note = page.getByTestId('altitude-note');
    assert.ok(await note.isVisible(), 'the altitude plot has a note');
    assert.match(
      (await note.textContent()) ?? '',
      /^The model flight stops at 5\.00 h \(the stop time\); the comparison flies it on to the record's end at 6\.50 h \(dashed\)/,
    );
    assert.match(await page.getByTestId('altitude-plot').locator('.u-legend').innerText(), /Model in the comparison \(m\)/);
    const rmse = Number(await page.getByTestId('metric-rmse-altitude').textContent());
    assert.ok(rmse < 20, `the comparison flies the whole record: RMSE ${rmse} m`);
    await page.getByTestId('altitude-plot').scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${screenshotDir}run-end.png` });
    // With the stop time past the record, no note.
    await set(stopTime, '28800');
    assert.ok(!(await note.isVisible()), 'no note once the flight covers the record');
    count = await runCount(page);
    await page.getByTestId('clear-measured').click();
    await waitRunAfter(page, count);

    // The stop altitude, in the units shown; cleared, the flight runs on.
    assert.match(await set(stopAltitude, '20000'), /^ready: stopped at the stop altitude, 20000 m, after 1\.\d\d h/);
    await page.getByTestId('unit-toggle').click();
    assert.equal(await stopAltitude.inputValue(), '65616.798');
    assert.match((await summary.textContent()) ?? '', /^stopped at the stop altitude, 65617 ft, after 1\.\d\d h$/);
    await page.getByTestId('unit-toggle').click();
    assert.match(await set(stopAltitude, ''), /^ready: float \d+ m after 2\.\d\d h, landed after 6\.\d\d h/);

    // The core's refusals sit under the fields and mark them.
    assert.match(await set(stopTime, '0.5'), /^error: integration\.stop_time_s: must be between 1 s and 2592000 s \(got 0\.5 s\)/);
    assert.match((await page.locator('[data-error-for="integration.stop_time_s"]').textContent()) ?? '', /between 1 s and 2592000 s/);
    assert.equal(await stopTime.getAttribute('aria-invalid'), 'true');
    assert.match(await set(stopTime, '28800'), /^ready/);

    // A scenario file's stop altitude is shown, and can be cleared; one the core refuses is said under the field.
    const scenario = (await loadAscent()).defaultScenario();
    for (const [value, expected] of [[15000, /^ready: stopped at the stop altitude, 15000 m/], ['high', /^error: integration\.stop_altitude_m: /]]) {
      count = await runCount(page);
      const file = { ...scenario, integration: { ...scenario.integration, stop_altitude_m: value } };
      await page.getByTestId('measured-upload').setInputFiles({ name: 'stop.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(file)) });
      assert.match(await waitRunAfter(page, count), expected, await statusText(page));
    }
    assert.match((await page.locator('[data-error-for="integration.stop_altitude_m"]').textContent()) ?? '', /must be a number/);
    assert.equal(await stopAltitude.getAttribute('aria-invalid'), 'true');
    assert.match(await set(stopAltitude, ''), /^ready: float/);
    assert.equal(await stopAltitude.getAttribute('aria-invalid'), null);
    // At or below the launch it would stop the flight at release: the core refuses it (QA: it ended at 0 s unsaid).
    assert.match(await set(stopAltitude, '500'), /^error: integration\.stop_altitude_m: must be above the launch elevation, launch\.elevation_m = 1260 m \(got 500 m\)/);
    assert.match((await page.locator('[data-error-for="integration.stop_altitude_m"]').textContent()) ?? '', /must be above the launch elevation/);
    assert.match(await set(stopAltitude, ''), /^ready: float/);

    // Controls the flight never reaches are listed under the summary (QA: a drop at 40 km
    // on a balloon that floats at 32 km ran without a word).
    const notDone = page.getByTestId('controls-not-done');
    assert.ok(!(await notDone.isVisible()), 'no list while every control is carried out');
    count = await runCount(page);
    const high = { ...scenario, controls: [{ kind: 'ballast', at_altitude_m: 40000, mass_kg: 20 }] };
    await page.getByTestId('measured-upload').setInputFiles({ name: 'high.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(high)) });
    assert.match(await waitRunAfter(page, count), /^ready/, await statusText(page));
    assert.ok(await notDone.isVisible(), 'the control that never happened is listed');
    assert.match(
      (await notDone.textContent()) ?? '',
      /^Control 1 \(controls\[0\]\) was not carried out: the balloon never rose through 40000 m \(highest 32\d{3} m\)$/,
    );
    await page.getByTestId('unit-toggle').click();
    assert.match((await notDone.textContent()) ?? '', /never rose through 131234 ft \(highest 10\d{4} ft\)$/, 'whole feet, as the summary has them');
    await page.getByTestId('unit-toggle').click();

    // A flight the model fails on is drawn up to the failure, not faded
    // behind the last good run (which lost the failed flight): a drag that
    // pins the balloon at VL ends in the event storm 75 s after release.
    count = await runCount(page);
    const steep = { ...scenario, model: { ...scenario.model, drag: { kind: 'power_sum', terms: [{ coefficient: 1, reynolds_exponent: 2.5, froude_exponent: -1, fractional_volume_exponent: 0.05 }] } } };
    await page.getByTestId('measured-upload').setInputFiles({ name: 'steep.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(steep)) });
    assert.match(
      await waitRunAfter(page, count),
      /^error: the film-air convection switched .*model\.drag.*; no float, highest 1\d{3} m; the model failed after 7\d s, at 1\d{3} m: the flight is drawn up to there$/,
    );
    assert.match((await summary.textContent()) ?? '', /the model failed after 7\d s, at 1\d{3} m: the flight is drawn up to there$/);
    assert.ok(!(await page.evaluate(() => document.body.classList.contains('stale'))), 'the failed flight is not faded');
    await page.getByTestId('upload-refused').waitFor({ timeout: 15000 });
    assert.match((await page.getByTestId('upload-refused').last().textContent()) ?? '', /The flight is drawn up to the failure; fix the field or Undo\.$/);
    // The trajectory downloaded is the flight up to the failure.
    const [csv] = await Promise.all([page.waitForEvent('download'), page.getByTestId('download-csv').click()]);
    const { readFile } = await import('node:fs/promises');
    const rows = (await readFile(await csv.path(), 'utf8')).trim().split('\n');
    const lastTime_s = Number(rows[rows.length - 1].split(',')[0]);
    assert.ok(rows.length > 30 && lastTime_s > 60 && lastTime_s < 80, `${rows.length} rows up to ${lastTime_s} s`);
    console.log(`  model failure: ${rows.length - 1} rows up to ${lastTime_s.toFixed(1)} s; ${await summary.textContent()}`);
    count = await runCount(page);
    await page.getByTestId('undo').click();
    assert.match(await waitCountedRun(page, count), /^ready/, await statusText(page));

    // With a record, the failed flight is compared with it up to the
    // failure: a 30-minute record every 10 s has 8 points before it.
    const time_s = Array.from({ length: 180 }, (_, i) => 10 * i);
    const recorded = { ...steep, measured: { source: 'steep-record', time_s, altitude_m: time_s.map((t) => 1260 + 5 * t) } };
    count = await runCount(page);
    await page.getByTestId('measured-upload').setInputFiles({ name: 'recorded.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(recorded)) });
    assert.match(await waitRunAfter(page, count), /^error: the film-air convection switched .*: the flight is drawn up to there$/);
    await page.getByTestId('metric-points').filter({ hasText: /^8$/ }).waitFor({ timeout: 15000 });
    const notes = await page.getByTestId('comparison-note').allTextContents();
    assert.ok(
      notes.some((n) => /the model failed after 7\d s, at 1\d{3} m: compared over the 8 points up to there; the record's 172 points after it are not/.test(n)),
      notes.join(' | '),
    );
    console.log(`  compared up to the failure: ${notes.at(-1)}`);
    await page.getByTestId('diagnose').click();
    await page.getByTestId('diagnosis-why').filter({ hasText: /the nominal model fails 7\d s after release, before the record's end/ }).waitFor({ timeout: 30000 });
    count = await runCount(page);
    await page.getByTestId('undo').click();
    assert.match(await waitCountedRun(page, count), /^ready/, await statusText(page));

    console.log(`  ${await summary.textContent()}`);
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
