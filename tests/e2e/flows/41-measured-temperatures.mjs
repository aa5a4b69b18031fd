// A record with gas and film temperatures: they are drawn on the temperature
// plot (and the gas less the air at its own altitude on the superheat plot) as points,
// like the measured altitude, and their RMSE is in the metrics, in K and,
// in imperial units, in °F too (QA: the columns were read, never shown).
import { loadAscent } from '../../web/load-ascent.js';
import { assertNoProblems, openPage, runCount, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'measured-temperatures';

// The default flight every 2 min for 3 h, the gas 2 K warmer and the film 1 K colder.
async function record() {
  const ascent = await loadAscent();
  const run = ascent.simulate(ascent.defaultScenario(), { until_s: 3 * 3600, sample_interval_s: 120, diagnostics: false });
  const c = run.columns;
  const rows = ['time_s,altitude_m,gas_temperature_K,film_temperature_K'];
  for (let i = 0; i < c.time_s.length; ++i)
    if (c.time_s[i] % 120 === 0) rows.push(`${c.time_s[i]},${c.altitude_m[i].toFixed(2)},${(c.gas_temperature_K[i] + 2).toFixed(3)},${(c.film_temperature_K[i] - 1).toFixed(3)}`);
  return `${rows.join('\n')}\n`;
}

const legend = (page, id) => page.getByTestId(id).locator('.u-legend').innerText();

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const count = await runCount(page);
    await page.getByTestId('measured-upload').setInputFiles({ name: 'warm.csv', mimeType: 'text/csv', buffer: Buffer.from(await record()) });
    await waitRunAfter(page, count);
    await page.getByTestId('metric-rmse-gas-temperature').waitFor({ timeout: 15000 });
    const gas = Number(await page.getByTestId('metric-rmse-gas-temperature').textContent());
    const film = Number(await page.getByTestId('metric-rmse-film-temperature').textContent());
    assert.ok(Math.abs(gas - 2) < 0.2, `gas temperature RMSE ${gas} K`);
    assert.ok(Math.abs(film - 1) < 0.2, `film temperature RMSE ${film} K`);
    const metrics = (await page.getByTestId('metrics').innerText()).replace(/\s+/g, ' ');
    assert.match(metrics, /Gas temperature RMSE [\d.]+ K/, metrics);
    assert.match(await legend(page, 'temperature-plot'), /Measured gas \(K\)[\s\S]*Measured film \(K\)/);
    assert.match(await legend(page, 'superheat-plot'), /Measured gas − air at its altitude \(K\)/);
    await page.getByTestId('temperature-plot').scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${screenshotDir}measured-temperatures.png`, fullPage: false });

    await page.getByTestId('unit-toggle').click();
    const imperial = (await page.getByTestId('metrics').innerText()).replace(/\s+/g, ' ');
    assert.match(imperial, /Gas temperature RMSE [\d.]+ K \(3\.\d\d °F\)/, imperial);
    assert.match(await legend(page, 'temperature-plot'), /Measured gas \(°F\)/);
    assert.match(await legend(page, 'superheat-plot'), /Measured gas − air at its altitude \(°F\)/);
    console.log(`  gas ${gas} K, film ${film} K; ${imperial.match(/Gas temperature RMSE[^)]*\)/)?.[0]}`);
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
