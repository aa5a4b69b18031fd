// A measured flight too large for the link (the hash drops it past 16000
// characters) is kept over a reload: localStorage holds it, and the page
// reads it there when the hash is one it wrote without the measurement.
// A synthetic 7000-point flight always; EOSS-340-23 (feet, no unit in its
// header) from ../shared/data when it is there.
import { existsSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { assertNoProblems, openPage, rmse, runCount, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'reload-measured';
const eoss = fileURLToPath(new URL('../../../../shared/data/eoss-latex-flights/EOSS-340-23.csv', import.meta.url));

function syntheticFlight(file) {
  const rows = ['time_s,altitude_m'];
  let seed = 7;
  const noise = () => ((seed = (seed * 16807) % 2147483647) / 2147483647 - 0.5) * 20;
  for (let i = 0; i < 7000; ++i) {
    const t = i * 1.1;
    rows.push(`${t.toFixed(1)},${(1260 + Math.min(t, 6000) * 4.9 + noise()).toFixed(2)}`);
  }
  writeFileSync(file, `${rows.join('\n')}\n`);
}

async function uploadAndReload(page, file, unit, assert, what) {
  if (unit) await page.getByTestId('altitude-unit').selectOption(unit);
  const count = await runCount(page);
  await page.getByTestId('measured-upload').setInputFiles(file);
  await waitRunAfter(page, count);
  // Hang guards, not speed targets: the comparison of 7,000 points after a
  // cold reload took 10 to 15 s with other work on the two cores.
  await page.getByTestId('metric-rmse-altitude').waitFor({ timeout: 45000 });
  const before = await rmse(page);
  const log = (await page.getByTestId('upload-log').textContent()) ?? '';
  const points = Number(/(\d+) measured points/.exec(log)?.[1]);
  assert.ok(points > 5000, `${what}: ${log.slice(0, 100)}`);
  // A pad log: the upload says where release was found (it once put t = 0 17 s into the pad time, silently).
  // EOSS-340 lifts off at about 161 s; fitted with the default zero-pressure
  // balloon's slower climb from rest, a latex balloon comes some 6 s early.
  if (what.startsWith('EOSS')) assert.match(log, /release found 1[45][0-9](\.\d+)? s after its first row \(on the ground until then/, log);
  // A latex burst is said to be one, above the metrics (its fall once counted as "ascent", without a word).
  const notes = await page.getByTestId('comparison-note').allTextContents();
  if (what.startsWith('EOSS')) assert.match(notes.join(' '), /tops out at \d+ m after \d+ s and falls \d+ m without floating/, notes.join(' '));
  else assert.deepEqual(notes, [], `${what}: no note`);
  const hash = await page.evaluate(() => location.hash);
  assert.ok(hash.length <= 16000, `${what}: the hash (${hash.length} characters) carries the scenario only`);
  await page.reload();
  await waitReady(page);
  await page.getByTestId('metric-rmse-altitude').waitFor({ timeout: 45000 });
  assert.equal(await rmse(page), before, `${what}: the same RMSE after the reload`);
  assert.equal(Number(await page.getByTestId('metric-points').textContent()) > 0, true);
  const restored = (await page.getByTestId('upload-log').textContent()) ?? '';
  assert.match(restored, new RegExp(`measurement \\(${points} points\\) was restored`), `${what}: "${restored}"`);
  // The unit chosen for logs without one is kept too (it once fell back to "refuse").
  if (unit) assert.equal(await page.getByTestId('altitude-unit').inputValue(), unit, `${what}: the altitude unit after the reload`);
  console.log(`  ${what}: ${points} points, hash ${hash.length} characters, RMSE ${before} m before and after the reload`);
}

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const file = `${screenshotDir}large-flight.csv`;
    syntheticFlight(file);
    await uploadAndReload(page, file, null, assert, 'synthetic');

    // Removing the measurement is remembered too: it does not come back.
    let count = await runCount(page);
    await page.getByTestId('clear-measured').click();
    await waitRunAfter(page, count);
    await page.reload();
    await waitReady(page);
    assert.equal(await page.getByTestId('metric-rmse-altitude').count(), 0, 'the removed measurement stays removed');

    // A measurement uploaded while the core refuses a value is kept too, with
    // the value as typed: the page once saved only after a run that succeeded.
    const payload = page.locator('input[name="load.payload_mass_kg"]');
    count = await runCount(page);
    await payload.fill('-5');
    await payload.press('Enter');
    assert.match(await waitRunAfter(page, count), /^error: .*load\.payload_mass_kg/);
    const small = `${screenshotDir}small-flight.csv`;
    writeFileSync(small, `time_s,altitude_m\n${Array.from({ length: 60 }, (_, i) => `${i * 60},${1260 + i * 290}`).join('\n')}\n`);
    await page.getByTestId('measured-upload').setInputFiles(small);
    await page.waitForFunction(() => /60 measured points/.test(document.querySelector('[data-testid="upload-log"]')?.textContent ?? ''), undefined, { timeout: 15000 });
    await page.reload();
    await page.waitForFunction(() => /^error/.test(document.querySelector('[data-testid="run-status"]')?.textContent ?? ''), undefined, { timeout: 30000 });
    assert.equal(await payload.inputValue(), '-5', 'the refused payload comes back as typed');
    count = await runCount(page);
    await payload.fill('800');
    await payload.press('Enter');
    await page.waitForFunction((n) => Number(document.querySelector('[data-testid="run-status"]')?.getAttribute('data-run-count') ?? '0') > n, count, { timeout: 30000 });
    await page.getByTestId('metric-rmse-altitude').waitFor({ timeout: 45000 });
    assert.equal(await page.getByTestId('metric-points').textContent(), '60', 'the measurement survived the reload');

    if (existsSync(eoss)) await uploadAndReload(page, eoss, 'ft', assert, 'EOSS-340-23');
    else console.log('  EOSS-340-23: skipped (../shared/data is absent)');
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
