// One upload for every kind of file: a .FLY deck with its .RFV and .GAF
// (the deck's flight points become the measurement), then a scenario JSON,
// then a field log whose altitude names no unit.
import { writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { loadAscent } from '../../web/load-ascent.js';
import { assertNoProblems, openPage, rmse, runCount, waitReady, waitRunAfter, writeOtherDayLog } from './_support.mjs';

export const name = 'uploads';
const oracle = (f) => fileURLToPath(new URL(`../../fixtures/oracle/${f}`, import.meta.url));

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    let count = await runCount(page);
    await page.getByTestId('measured-upload').setInputFiles([oracle('findcd_c.fly'), oracle('cd_frv.rfv'), oracle('default.gaf')]);
    const status = await waitRunAfter(page, count);
    assert.match(status, /^ready/, status);
    const log = (await page.getByTestId('upload-log').textContent()) ?? '';
    assert.match(log, /findcd_c\.fly: deck imported/, log);
    // The companions applied are named, and the atmosphere by the deck's own name (it once read "deck.fly").
    assert.match(log, /with cd_frv\.rfv \(RFV\), default\.gaf \(GAF\) applied/, log);
    const source = (await page.getByTestId('sounding-source').textContent()) ?? '';
    assert.match(source, /^Sounding: findcd_c\.fly \(30-level sounding\)/, source);
    assert.match(await page.locator('select[name="model.drag.kind"]').inputValue(), /power_sum|constant|sphere/);
    const deckRmse = await rmse(page);
    assert.ok(Number.isFinite(deckRmse), `the deck's flight points are compared: ${deckRmse}`);
    console.log(`  deck: ${log.slice(0, 120)}; RMSE ${deckRmse} m`);
    await page.screenshot({ path: `${screenshotDir}deck.png`, fullPage: false });

    // A scenario JSON (the default with a heavier payload) replaces the scenario.
    const scenario = (await loadAscent()).defaultScenario();
    scenario.load.payload_mass_kg = 1234;
    const file = `${screenshotDir}upload-scenario.json`;
    writeFileSync(file, JSON.stringify(scenario));
    count = await runCount(page);
    await page.getByTestId('measured-upload').setInputFiles(file);
    await waitRunAfter(page, count);
    assert.equal(await page.locator('input[name="load.payload_mass_kg"]').inputValue(), '1234');

    // A field log whose altitude column names no unit is refused until the
    // unit is chosen, and choosing it reads the log again (it once had to be
    // uploaded again).
    const aprsLog = `${screenshotDir}aprs-log.csv`;
    const rows = ['time,altitude'];
    for (let i = 0; i <= 30; ++i) rows.push(`2026-09-15 20:${String(40 + Math.floor(i / 2)).padStart(2, '0')}:${i % 2 ? '30' : '00'},${1260 + 150 * i}`);
    writeFileSync(aprsLog, `${rows.join('\n')}\n`);
    await page.getByTestId('measured-upload').setInputFiles(aprsLog);
    await page.waitForFunction(() => /without a unit/.test(document.querySelector('[data-testid="upload-log"]')?.textContent ?? ''));
    const refused = (await page.getByTestId('upload-log').textContent()) ?? '';
    assert.match(refused, /Altitude of logs without a unit/, refused);
    assert.match(refused, /m or ft: choose the unit/, `no stray " : " where the CLI hint was: ${refused}`);
    count = await runCount(page);
    await page.getByTestId('altitude-unit').selectOption('m');
    await waitRunAfter(page, count);
    const accepted = (await page.getByTestId('upload-log').textContent()) ?? '';
    assert.match(accepted, /^aprs-log\.csv: read again, its altitudes in metres \(the unit chosen\)aprs-log\.csv: 31 measured points/, accepted);
    console.log(`  unit-less log: refused, then read in metres (${accepted.slice(0, 60)})`);
    assert.equal(await page.getByTestId('use-record-time').count(), 0, 'a log released at the scenario\'s time needs no offer');

    // A log from another day: the page offers to fly at its release time (the
    // sun of the scenario's day once went unremarked).
    const otherDay = `${screenshotDir}other-day.csv`;
    writeOtherDayLog(otherDay);
    count = await runCount(page);
    await page.getByTestId('measured-upload').setInputFiles(otherDay);
    await waitRunAfter(page, count);
    const offer = page.getByTestId('use-record-time');
    await offer.waitFor({ timeout: 5000 });
    // The record climbs at once from 14:05:00; the climb from rest fitted to
    // it (the default balloon takes seconds to reach its speed) puts the
    // release a few seconds before.
    const offered = /Fly at its release time, (\S+Z)/.exec((await offer.textContent()) ?? '')?.[1] ?? '';
    const early_s = (Date.parse('2022-08-22T14:05:00Z') - Date.parse(offered)) / 1000;
    assert.ok(early_s >= 0 && early_s <= 8, `release offered at ${offered}`);
    count = await runCount(page);
    await offer.click();
    assert.match(await waitRunAfter(page, count), /^ready/);
    assert.equal(await page.locator('input[name="launch.time_utc"]').inputValue(), offered);
    assert.match((await page.getByTestId('upload-log').textContent()) ?? '', new RegExp(`launch\\.time_utc set to ${offered}`));
    // Undo takes the time back, and the log says so and offers it again (it
    // used to go on saying the time was set).
    const setTime = await page.locator('input[name="launch.time_utc"]').inputValue();
    count = await runCount(page);
    await page.getByTestId('undo').click();
    assert.match(await waitRunAfter(page, count), /^ready/);
    assert.notEqual(await page.locator('input[name="launch.time_utc"]').inputValue(), setTime);
    const undone = (await page.getByTestId('upload-log').textContent()) ?? '';
    assert.match(undone, /undone: the launch is back at launch\.time_utc \d{4}-/, undone);
    assert.equal(await page.getByTestId('use-record-time').count(), 1, 'the offer is back after Undo');

    // Removing the record takes its offer with it, and the log says so (it
    // once went on listing its points, and the offer set the launch time from
    // a record no longer loaded); Undo brings both back.
    const offerCount = () => page.getByTestId('use-record-time').count();
    const logText = async () => (await page.getByTestId('upload-log').textContent()) ?? '';
    count = await runCount(page);
    await page.getByTestId('clear-measured').click();
    await waitRunAfter(page, count);
    assert.equal(await offerCount(), 0, 'no offer for a record removed');
    assert.match(await logText(), /^other-day\.csv \(\d+ measured points\) was removed: .*its release time is no longer offered; Undo brings it back$/, await logText());
    count = await runCount(page);
    await page.getByTestId('undo').click();
    await waitRunAfter(page, count);
    assert.match(await logText(), /^undone: the measurement is other-day\.csv \(\d+ measured points\) again/, await logText());
    assert.equal(await offerCount(), 1, 'the offer is back with its record');
    // A refused upload keeps the loaded record, and so its offer (it once took the offer away).
    const refusedFile = `${screenshotDir}refused-empty.csv`;
    writeFileSync(refusedFile, '');
    await page.getByTestId('measured-upload').setInputFiles(refusedFile);
    await page.getByTestId('upload-log').getByText(/refused-empty\.csv is empty/).waitFor({ timeout: 5000 });
    await page.getByTestId('use-record-time').waitFor({ timeout: 5000 });
    assert.equal(await offerCount(), 1, 'the offer stays with its record after a refused upload');
    // Undo past the upload: the log names the record before, and other-day.csv's offer goes.
    count = await runCount(page);
    await page.getByTestId('undo').click();
    await waitRunAfter(page, count);
    assert.match(await logText(), /^undone: the measurement is aprs-log\.csv \(31 measured points\) again$/, await logText());
    assert.equal(await offerCount(), 0, 'no offer from a record no longer loaded');
    assert.equal(await page.getByTestId('compared-record').textContent(), 'Compared with aprs-log.csv (31 measured points)');

    // Refusals name the file once ("empty.csv: empty.csv is empty" before), and a decimal comma is called one.
    const empty = `${screenshotDir}empty.csv`;
    writeFileSync(empty, '');
    const comma = `${screenshotDir}commadec.csv`;
    writeFileSync(comma, `time_s;altitude_m\n${Array.from({ length: 20 }, (_, i) => `${i * 60};${1254 + i * 300},5`).join('\n')}\n`);
    // The comparison shown is still aprs-log.csv's: the refusal says so, and the metrics name it.
    for (const [file, expected] of [
      [empty, /^empty\.csv is empty$/],
      [comma, /^commadec\.csv: has no usable rows \(line 2: no usable altitude: altitude_m "1254,5" is not a number \(allowed: from -1000 to 100000 m\)\); decimals take a point \(1254\.5\), not a comma$/],
    ]) {
      await page.evaluate(() => document.querySelector('[data-testid="upload-log"]').replaceChildren());
      await page.getByTestId('measured-upload').setInputFiles(file);
      await page.waitForFunction(() => (document.querySelector('[data-testid="upload-log"]')?.textContent ?? '') !== '', undefined, { timeout: 15000 });
      const said = await page.getByTestId('upload-log').locator('li').allTextContents();
      assert.match(said[0] ?? '', expected, said.join(' | '));
      const fileName = file.split('/').pop();
      assert.equal(said[1], `${fileName} was not loaded: the previous measurement, aprs-log.csv (31 points), is kept, and the comparison is with it`, said.join(' | '));
      assert.equal(await page.getByTestId('compared-record').textContent(), 'Compared with aprs-log.csv (31 measured points)');
    }
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
