// QA: a measured log refused because its altitude column names no unit was
// not read again when the unit was then chosen under "Altitude of logs
// without a unit": it had to be uploaded again. Choosing the unit reads the
// last log again in it (refused, or still loaded and read in the other
// unit); a log whose column names its unit, and one whose text the page no
// longer holds (after a reload), are not, and the log says why.
import { writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { assertNoProblems, logMatching, logText, openPage, rmse, runCount, uploadMeasured, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'measured-altitude-unit';
const example = fileURLToPath(new URL('../../../web/public/examples/measured-flight.csv', import.meta.url));

// Chooses the unit and waits for the run that reading the log again starts.
async function chooseAndWait(page, unit) {
  const count = await runCount(page);
  await page.getByTestId('altitude-unit').selectOption(unit);
  return waitRunAfter(page, count);
}

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    // Feet, the header naming no unit: 4134 ft is the default's 1260 m launch, 5 m/s climb.
    const feet = `${screenshotDir}feet-log.csv`;
    writeFileSync(feet, `time_s,altitude\n${Array.from({ length: 31 }, (_, i) => `${i * 30},${4134 + 492 * i}`).join('\n')}\n`);
    assert.equal(await page.getByTestId('altitude-unit').inputValue(), '', 'logs without a unit are refused by default');
    await page.getByTestId('measured-upload').setInputFiles(feet);
    let log = await logMatching(page, /without a unit/);
    assert.match(log, /feet-log\.csv: column "altitude" gives altitudes without a unit: .*, and the page reads it again/, log);
    assert.equal(await page.getByTestId('compared-record').count(), 0, 'nothing is compared with yet');

    // Metres (the wrong unit): read again at once, no second upload.
    let status = await chooseAndWait(page, 'm');
    assert.match(status, /^ready/, status);
    log = await logText(page);
    assert.match(log, /^feet-log\.csv: read again, its altitudes in metres \(the unit chosen\)feet-log\.csv: 31 measured points/, log);
    // Read as metres it starts 2874 m above the launch site.
    assert.match(log, /the record starts at 4134 m, 2874 m above launch\.elevation_m/, log);
    assert.equal(await page.getByTestId('compared-record').textContent(), 'Compared with feet-log.csv (31 measured points)');
    const asMetres = await rmse(page);

    // Feet: the loaded log is read again in its own unit, and fits the climb far better.
    status = await chooseAndWait(page, 'ft');
    assert.match(status, /^ready/, status);
    log = await logText(page);
    assert.match(log, /^feet-log\.csv: read again, its altitudes in feet \(the unit chosen\)feet-log\.csv: 31 measured points/, log);
    assert.doesNotMatch(log, /above launch\.elevation_m/, log);
    const asFeet = await rmse(page);
    assert.ok(asFeet < asMetres / 10, `RMSE ${asFeet} m in feet against ${asMetres} m in metres`);
    console.log(`  refused, then read again in metres (RMSE ${asMetres} m) and in feet (${asFeet} m)`);

    // A log that names its unit is not read again; the log says why.
    await uploadMeasured(page, example);
    let count = await runCount(page);
    await page.getByTestId('altitude-unit').selectOption('m');
    await page.getByTestId('unit-not-reread').waitFor({ timeout: 15000 });
    assert.equal(
      await page.getByTestId('unit-not-reread').textContent(),
      'measured-flight.csv is not read again: its altitude column names its unit, and the unit chosen is for logs whose altitude names none.',
    );
    assert.match(await logText(page), /^measured-flight\.csv: \d+ measured points/, 'the upload\'s own lines stay above');
    assert.equal(await runCount(page), count, 'no run');

    // After a reload the page holds the record but not its text: said so.
    await page.reload();
    await waitReady(page);
    count = await runCount(page);
    await page.getByTestId('altitude-unit').selectOption('ft');
    await page.getByTestId('unit-not-reread').waitFor({ timeout: 15000 });
    assert.match(
      (await page.getByTestId('unit-not-reread').textContent()) ?? '',
      /^measured-flight\.csv is not read again in feet: the page does not hold its text \(it was read before the page was reloaded, or came with a scenario or a deck\); upload it again to read it so/,
    );
    assert.equal(await runCount(page), count, 'no run');
    assert.match((await page.getByTestId('compared-record').textContent()) ?? '', /^Compared with measured-flight\.csv/);
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
