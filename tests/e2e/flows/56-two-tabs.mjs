// Two tabs of one browser: tab A holds a measurement too large for the link
// (kept in localStorage), tab B edits its own scenario, and A's reload still
// restores A's measurement. B's save once overwrote the one stored state, and
// A's reload lost the measurement without a word. When storage no longer
// holds it, the reload says so in the upload log.
import { writeFileSync } from 'node:fs';
import { assertNoProblems, contextWithPages, runCount, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'two-tabs';

function largeFlight(file) {
  const rows = ['time_s,altitude_m'];
  for (let i = 0; i < 7000; ++i) {
    const t = i * 1.1;
    rows.push(`${t.toFixed(1)},${(1260 + Math.min(t, 6000) * 4.9 + Math.sin(i) * 9).toFixed(2)}`);
  }
  writeFileSync(file, `${rows.join('\n')}\n`);
}

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, problems, open: openAt } = await contextWithPages(browser);
  const open = () => openAt(baseUrl);
  try {
    const a = await open();
    const b = await open();
    const file = `${screenshotDir}two-tabs-flight.csv`;
    largeFlight(file);
    let count = await runCount(a);
    await a.getByTestId('measured-upload').setInputFiles(file);
    await waitRunAfter(a, count);
    await a.getByTestId('metric-rmse-altitude').waitFor({ timeout: 15000 });
    const rmse = await a.getByTestId('metric-rmse-altitude').textContent();
    assert.ok((await a.evaluate(() => location.hash.length)) <= 16000, 'the link carries the scenario only');

    // Tab B changes its scenario: it saves its own state.
    count = await runCount(b);
    const ballast = b.locator('input[name="load.ballast_mass_kg"]');
    await ballast.fill('120');
    await ballast.press('Enter');
    await waitRunAfter(b, count);

    await a.reload();
    await waitReady(a);
    await a.getByTestId('metric-rmse-altitude').waitFor({ timeout: 15000 });
    assert.equal(await a.getByTestId('metric-points').textContent(), '7000', "tab A's measurement after B's edit and A's reload");
    assert.equal(await a.getByTestId('metric-rmse-altitude').textContent(), rmse);
    assert.match((await a.getByTestId('upload-log').textContent()) ?? '', /measurement \(7000 points\) was restored/);
    assert.equal(await a.locator('input[name="load.ballast_mass_kg"]').inputValue(), '150', "tab A keeps its own scenario");
    // And B's reload keeps B's edit, with no measurement.
    await b.reload();
    await waitReady(b);
    assert.equal(await b.locator('input[name="load.ballast_mass_kg"]').inputValue(), '120');
    assert.equal(await b.getByTestId('metric-rmse-altitude').count(), 0, 'tab B has no measurement');

    // Storage that no longer holds it (cleared, or taken by other tabs' measurements): the log says so.
    await a.evaluate(() => {
      for (const key of Object.keys(localStorage)) if (key.startsWith('ascent.state.v1.measured')) localStorage.removeItem(key);
    });
    await a.reload();
    await waitReady(a);
    const lost = (await a.getByTestId('measured-not-restored').textContent()) ?? '';
    assert.match(lost, /two-tabs-flight\.csv, 7000 points.*could not be restored.*Upload the file again/, lost);
    await a.screenshot({ path: `${screenshotDir}two-tabs-lost.png` });
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
