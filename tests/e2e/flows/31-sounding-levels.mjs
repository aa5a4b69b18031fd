// A long sounding is thinned for the core: the upload log says how many of
// its levels were kept and why, and counts the levels added above its top,
// to the number the Atmosphere panel shows (QA: "sounding: 256 levels" in
// the log, "(199 levels)" in the panel, and no word of the thinning).
import { assertNoProblems, openPage, runCount, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'sounding-levels';

export async function run({ browser, baseUrl, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const rows = ['height_m,pressure_hPa,temperature_K'];
    for (let i = 0; i < 256; ++i) {
      const z = 1260 + i * 100;
      rows.push(`${z},${(1013.25 * Math.exp(-z / 7500)).toFixed(2)},${(288.15 - 0.0065 * Math.min(z, 11000)).toFixed(2)}`);
    }
    const count = await runCount(page);
    await page.getByTestId('sounding-upload').setInputFiles({ name: 'long.csv', mimeType: 'text/csv', buffer: Buffer.from(`${rows.join('\n')}\n`) });
    assert.match(await waitRunAfter(page, count), /^ready/);
    const log = (await page.getByTestId('upload-log').innerText()).replace(/\n/g, ' | ');
    const panel = (await page.getByTestId('sounding-source').textContent()) ?? '';
    const shown = Number(/\((\d+) levels\)/.exec(panel)?.[1]);
    assert.match(log, /long\.csv: sounding: 256 levels \(plain_csv\)/, log);
    assert.match(log, new RegExp(`\\d+ of its 256 levels kept: thinned evenly to fit the 200 levels the page gives the core, the lowest, the top and the coldest always among them; \\d+ levels? added above its top, blending into the 1962 standard atmosphere within 5 km: ${shown} levels in the atmosphere`), `${log} || ${panel}`);
    console.log(`  ${panel}; ${log.slice(0, 240)}`);
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
