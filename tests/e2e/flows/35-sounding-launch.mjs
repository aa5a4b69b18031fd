// A sounding keeps the launch elevation the user typed when it reaches down
// to it; a table without station information never moves the launch; and
// every launch field a sounding does change is named in the upload log,
// from what to what. Synthetic tables always; the standard-atmosphere tables
// and the Camborne sounding from ../shared/data when it is there.
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { assertNoProblems, openPage, runCount, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'sounding-launch';
const shared = (f) => fileURLToPath(new URL(`../../../../shared/data/${f}`, import.meta.url));
const standard1962 = (h) => (h < 11000 ? 288.15 - 0.0065 * h : h < 20000 ? 216.65 : 216.65 + 0.001 * (h - 20000));

function table(file, from_m) {
  const rows = ['height_m,temperature_K,pressure_Pa'];
  for (let h = from_m; h <= 40000; h += 1000) rows.push(`${h},${standard1962(h).toFixed(2)},${(101325 * Math.exp(-h / 7400)).toFixed(0)}`);
  writeFileSync(file, `${rows.join('\n')}\n`);
}

const value = (page, field) => page.locator(`input[name="${field}"]`).inputValue();

async function upload(page, file) {
  const count = await runCount(page);
  await page.getByTestId('measured-upload').setInputFiles(file);
  const status = await waitRunAfter(page, count);
  return { status, log: (await page.getByTestId('upload-log').textContent()) ?? '' };
}

async function keepsLaunch(page, file, assert, what) {
  const before = { elevation: await value(page, 'launch.elevation_m'), lat: await value(page, 'launch.latitude_deg'), lon: await value(page, 'launch.longitude_deg') };
  const { status, log } = await upload(page, file);
  assert.match(status, /^ready/, `${what}: ${status}`);
  assert.equal(await value(page, 'launch.elevation_m'), before.elevation, `${what}: the elevation stays (${log})`);
  assert.equal(await value(page, 'launch.latitude_deg'), before.lat, `${what}: the latitude stays`);
  assert.equal(await value(page, 'launch.longitude_deg'), before.lon, `${what}: the longitude stays`);
  assert.match(log, /launch is unchanged/, `${what}: ${log}`);
  console.log(`  ${what}: ${status.slice(0, 60)}; ${log.slice(0, 110)}`);
}

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const elevation = page.locator('input[name="launch.elevation_m"]');
    let count = await runCount(page);
    await elevation.fill('1260');
    await elevation.press('Enter');
    await page.waitForTimeout(200);

    // Tables without a station, from below ground and from sea level.
    for (const from of [-2000, 0]) {
      const file = `${screenshotDir}table-from-${from}.csv`;
      table(file, from);
      await keepsLaunch(page, file, assert, `table from ${from} m`);
    }
    for (const f of ['icao1993_doc7488_table_points.csv', 'pdas_us1976_table_-2to86km_2km_SI.csv', 'ussa1976_table1_points_quoted.csv']) {
      const file = shared(`standard-atmosphere-tables/${f}`);
      if (existsSync(file)) await keepsLaunch(page, file, assert, f);
      else console.log(`  ${f}: skipped (../shared/data is absent)`);
    }
    // Below sea level the table keeps a level under the launch, as deep as
    // -2,500 m (135 kPa): the core once refused first-level pressures above 110 kPa.
    count = await runCount(page);
    await elevation.fill('-100');
    await elevation.press('Enter');
    await waitRunAfter(page, count);
    for (const f of ['icao1993_doc7488_table_points.csv', 'pdas_us1976_table_-2to86km_2km_SI.csv']) {
      const file = shared(`standard-atmosphere-tables/${f}`);
      if (existsSync(file)) await keepsLaunch(page, file, assert, `${f} under a launch at -100 m`);
    }
    count = await runCount(page);
    await elevation.fill('1260');
    await elevation.press('Enter');
    await waitRunAfter(page, count);

    // A station sounding above the launch moves the elevation up to it, and says so.
    count = await runCount(page);
    await elevation.fill('100');
    await elevation.press('Enter');
    await waitRunAfter(page, count);
    const wyoming = fileURLToPath(new URL('../../fixtures/soundings/wyoming_list.html', import.meta.url));
    const moved = await upload(page, wyoming);
    assert.match(moved.status, /^ready/, moved.status);
    assert.equal(await value(page, "launch.elevation_m"), "180", moved.log + " / " + moved.status + " / " + (await page.getByTestId("error-summary").textContent()));
    assert.match(moved.log, /launch\.elevation_m: 100 m → 180 m/, moved.log);
    assert.match(moved.log, /launch\.latitude_deg: 34\.47 ° → 40\.5 °/, moved.log);
    assert.match(moved.log, /launch\.site/, moved.log);
    assert.match(await page.locator('input[name="launch.site"]').inputValue(), /sounding's station/);
    console.log(`  station sounding: ${moved.log.slice(0, 200)}`);

    // The same station put at Albuquerque, 226 km from Fort Sumner, reaching
    // down to the launch: the launch site's own sounding, so the launch stays
    // where it is, and the log says how far the station is.
    await page.getByTestId('reset').click();
    await page.waitForTimeout(500);
    await waitReady(page);
    const nearby = `${screenshotDir}wyoming_nearby.html`;
    writeFileSync(
      nearby,
      readFileSync(wyoming, 'utf8')
        .replace(/Station latitude: 40\.50/, 'Station latitude: 35.04')
        .replace(/Station longitude: -105\.25/, 'Station longitude: -106.62'),
    );
    const near = await upload(page, nearby);
    assert.match(near.status, /^ready/, near.status);
    assert.equal(await value(page, 'launch.latitude_deg'), '34.47', near.log);
    assert.equal(await value(page, 'launch.longitude_deg'), '-104.24', near.log);
    assert.equal(await value(page, 'launch.elevation_m'), '1260', near.log);
    assert.equal(await page.locator('input[name="launch.site"]').inputValue(), 'Fort Sumner, NM (CSBF)');
    assert.match(near.log, /station .*TST.* is 226 km from the launch site: the launch stays there/, near.log);
    console.log(`  nearby station: ${near.log.slice(0, 200)}`);
    // Starting above the launch, as Albuquerque's 1619 m over Fort Sumner's
    // 1260 m: the launch stays too, and the core carries the first layer down to it.
    count = await runCount(page);
    await elevation.fill('100');
    await elevation.press('Enter');
    await waitRunAfter(page, count);
    const under = await upload(page, nearby);
    assert.match(under.status, /^ready: float/, under.status);
    assert.equal(await value(page, 'launch.elevation_m'), '100', under.log);
    assert.equal(await value(page, 'launch.latitude_deg'), '34.47', under.log);
    assert.match(under.log, /is 226 km from the launch site: the launch stays there, 80 m below the sounding's first level/, under.log);

    const camborne = shared('astra-wyoming-camborne/Camborne_03808_2012-06-22_12Z_TEXT-LIST.txt');
    if (existsSync(camborne)) {
      await page.getByTestId('reset').click();
      await page.waitForTimeout(500);
      await waitReady(page);
      const { status, log } = await upload(page, camborne);
      assert.match(status, /^ready/, status);
      assert.equal(await value(page, 'launch.elevation_m'), '1260', 'Camborne reaches down to 88 m: the elevation stays');
      // ... and the log says so, with how far above the station's ground it lies (QA: kept without a word).
      assert.match(log, /launch\.elevation_m kept at 1260 m, 1172 m above the sounding's first level \(88 m\): set it to the station's if the balloon is launched there/, log);
      assert.match(log, /launch\.latitude_deg: 34\.47 ° → 50\.22 °/, log);
      assert.match(log, /launch\.longitude_deg: .* → -5\.32 °/, log);
      assert.match(log, /launch\.site: "Fort Sumner, NM \(CSBF\)" → /, log);
      // Its sounding is of 2012, the release of 2026: the log says so.
      assert.match(log, /the sounding was made at 2012-06-22T12:00(:00)?Z?, 5198\.4 days before the release time/, log);
      // The release time stays 20:40 UTC, which at Camborne's longitude is
      // after dark: the balloon stalls near 17 km, and the sun line says why.
      const sun = (await page.getByTestId('sun-note').textContent()) ?? '';
      assert.match(sun, /^Released at night, 20:2\d local solar time, the sun \d+\.\d° below the horizon \(the release time is UTC\)/, sun);
      console.log(`  Camborne: ${log.slice(0, 240)}`);
    } else console.log('  Camborne: skipped (../shared/data is absent)');
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
