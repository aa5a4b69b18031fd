// A record that sits on the pad before its climb, every 60 s with 10 m of
// noise: its rows put the release 4.8 s early, which on the default's 5 m/s
// climb leaves the truth itself 18.9 m from the record. The upload log gives
// the range the rows allow, and the comparison places the model's release in
// it, where the model's climb meets the record's; its note says so, and the
// truth then misses the record by the noise.
//
// The record (tests/fixtures/e2e/pad-release.csv) is the default flight for
// 3 h, released 922.6 s after the record's first row:
//   ascent example default --to d.json   (integration.stop_time_s 10800)
//   ascent synthesize d.json --noise 10 --interval 60 --seed 25 --until 10800 --pad 922.6 --out pad-release.csv
import { fileURLToPath } from 'node:url';
import { assertNoProblems, openPage, rmse, runCount, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'pad-release';
const record = fileURLToPath(new URL('../../fixtures/e2e/pad-release.csv', import.meta.url));

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const count = await runCount(page);
    await page.getByTestId('measured-upload').setInputFiles(record);
    await waitRunAfter(page, count);
    await page.getByTestId('metric-rmse-altitude').waitFor({ timeout: 15000 });
    const log = (await page.getByTestId('upload-log').textContent()) ?? '';
    assert.match(log, /release found 917\.789 s after its first row \(on the ground until then, at 1257\.64 m\); times count from it, and a comparison places the model's release from \d+(\.\d)? s before it to \d+(\.\d)? s after/, log);
    const notes = (await page.getByTestId('comparison-note').allTextContents()).join(' ');
    const placed = /the record's release, found from its pad rows, is placed (\d+(?:\.\d)?) s later \(\+- (\d+(?:\.\d)?) s\), where the model's climb meets the record's/.exec(notes);
    assert.ok(placed, notes);
    assert.ok(Math.abs(Number(placed[1]) - 4.8) <= 0.5, `placed ${placed[1]} s later, the truth 4.8 s`);
    const placedRmse = await rmse(page);
    assert.ok(placedRmse < 11, `the truth misses its record by ${placedRmse} m`);
    await page.screenshot({ path: `${screenshotDir}pad-release.png`, fullPage: false });
    console.log(`  placed ${placed[1]} s later (+- ${placed[2]} s): RMSE ${placedRmse} m`);
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
