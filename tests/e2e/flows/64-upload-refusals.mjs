// QA's uploads that went wrong without a word. A measured log with fewer
// than 5 points after release replaced the record loaded (the comparison
// then failed naming no file, and Diagnose errored); it is refused by name
// and the record stays. A .FLY deck without flight points removed the record
// ("deck imported" alone); it keeps it and says so. The sounding slot called
// a measured flight, a scenario, a deck and an empty file "not a sounding"
// with the list of formats; it says which slot takes each, and that the
// empty one is empty. A table without a station named "(file.csv)" in the
// Atmosphere panel; it names the file without brackets.
import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { assertNoProblems, logMatching, logText, openPage, runCount, uploadMeasured, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'upload-refusals';
const example = fileURLToPath(new URL('../../../web/public/examples/measured-flight.csv', import.meta.url));
const nightDeck = fileURLToPath(new URL('../../fixtures/oracle/night.fly', import.meta.url));

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    await uploadMeasured(page, example);
    const record = page.getByTestId('compared-record');
    await record.waitFor({ timeout: 15000 });
    const compared = (await record.textContent()) ?? '';
    assert.match(compared, /^Compared with measured-flight\.csv \(\d+ measured points\)$/, compared);

    // The header and three rows: refused by name, the record kept.
    const three = `${screenshotDir}three-rows.csv`;
    writeFileSync(three, `${readFileSync(example, 'utf8').split('\n').slice(0, 4).join('\n')}\n`);
    await page.getByTestId('measured-upload').setInputFiles(three);
    let log = await logMatching(page, /three-rows\.csv was not loaded/);
    assert.match(log, /three-rows\.csv: needs at least 5 points after release to compare \(got 3\)/, log);
    assert.match(log, /three-rows\.csv was not loaded: the previous measurement, measured-flight\.csv \(\d+ points\), is kept, and the comparison is with it/, log);
    assert.doesNotMatch(log, /comparison: measured/, log);
    assert.equal(await record.textContent(), compared, 'the comparison is still with the record loaded');
    assert.equal(await page.getByTestId('diagnose').isEnabled(), true);
    assert.match(await page.getByTestId('run-status').textContent() ?? '', /^ready/);

    // The sounding slot: another slot's file says which slot takes it.
    const slot = page.getByTestId('sounding-upload');
    const empty = `${screenshotDir}empty-sounding.csv`;
    writeFileSync(empty, '');
    const scenarioFile = `${screenshotDir}slot-scenario.json`;
    writeFileSync(scenarioFile, JSON.stringify({ format: 'ascent-scenario', version: 1 }));
    const takes = 'not a sounding: the "Measured flight, deck or files" upload takes it';
    for (const [file, said] of [
      [example, `measured-flight.csv: the sounding was not read: it is a measured flight (columns time_s, altitude_m), ${takes}`],
      [scenarioFile, `slot-scenario.json: the sounding was not read: it is a scenario (JSON), ${takes}`],
      [nightDeck, `night.fly: the sounding was not read: it is a seed deck (.FLY), ${takes}`],
      [empty, 'empty-sounding.csv: the sounding was not read: the file is empty'],
    ]) {
      await slot.setInputFiles(file);
      log = await logMatching(page, new RegExp(said.split(':')[0].replaceAll('.', '\\.')));
      assert.ok(log.startsWith(said), log);
      assert.doesNotMatch(log, /not a sounding this page reads/, log);
      const listed = (await page.getByTestId('sounding-warnings').textContent()) ?? '';
      assert.ok(listed.startsWith(said), listed);
    }
    await page.screenshot({ path: `${screenshotDir}upload-refusals-slot.png` });

    // A deck without flight points keeps the record, and says so.
    let count = await runCount(page);
    await page.getByTestId('measured-upload').setInputFiles(nightDeck);
    await waitRunAfter(page, count);
    log = await logText(page);
    assert.match(log, /^night\.fly: deck imported; it has no flight points, so the measurement, measured-flight\.csv \(\d+ points\), is kept, and the comparison is with it/, log);
    await record.waitFor({ timeout: 15000 });
    assert.equal(await record.textContent(), compared, 'the deck is compared with the record loaded');

    // A table without station information is named by its file alone.
    const table = `${screenshotDir}pdas_us1976_table_small_SI.csv`;
    writeFileSync(table, 'alt_km,T_K,p_Pa\n-0.5,291.4,107477\n0.0,288.1,101325\n1.0,281.7,89876\n2.0,275.2,79501\n5.0,255.7,54048\n10.0,223.3,26500\n');
    count = await runCount(page);
    await slot.setInputFiles(table);
    await waitRunAfter(page, count);
    const source = (await page.getByTestId('sounding-source').textContent()) ?? '';
    assert.match(source, /^Sounding: pdas_us1976_table_small_SI\.csv, plain_csv \(\d+ levels\)$/, source);
    assert.doesNotMatch(source, /\(\s*pdas/, source);
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
