// The page opens, runs the default flight in the worker and plots it.
import { assertNoProblems, openPage, waitReady } from './_support.mjs';

export const name = 'default';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    const status = await waitReady(page);
    assert.match(status, /^ready: float \d+ m after [\d.]+ h/, `run-status says "${status}"`);
    assert.equal(await page.title(), 'Ascent');
    // Under the summary, the sun at release and the balloon's sunset on its way down.
    const sun = (await page.getByTestId('sun-note').textContent()) ?? '';
    assert.match(sun, /^Released by day, 13:48 local solar time, the sun 49\.6° up; sunset at the balloon after 4\.7\d h, at 2\d{4} m\. The balloon's night is shaded on the plots against time\.$/, sun);
    for (const plot of ['altitude-plot', 'temperature-plot', 'rate-plot', 'volume-plot', 'heat-plot', 'sounding-plot'])
      assert.ok((await page.getByTestId(plot).locator('canvas').count()) > 0, `${plot} has no canvas`);
    assert.equal(await page.getByTestId('run-status').getAttribute('data-run-count'), '1');
    // Every input has a label.
    const unlabelled = await page.evaluate(() =>
      [...document.querySelectorAll('input, select, textarea')]
        .filter((el) => el.type !== 'hidden' && !el.hidden && !(el.labels && el.labels.length) && !el.getAttribute('aria-label'))
        .map((el) => el.name || el.id || el.outerHTML.slice(0, 60)),
    );
    assert.deepEqual(unlabelled, [], `inputs without a label: ${unlabelled.join(', ')}`);
    await page.screenshot({ path: `${screenshotDir}default.png`, fullPage: true });
    // Exports: the trajectory as CSV, a chart as PNG.
    const [csv] = await Promise.all([page.waitForEvent('download'), page.getByTestId('download-csv').click()]);
    assert.equal(csv.suggestedFilename(), 'trajectory.csv');
    const [png] = await Promise.all([
      page.waitForEvent('download'),
      page.getByRole('button', { name: 'Download Altitude as PNG' }).click(),
    ]);
    assert.equal(png.suggestedFilename(), 'altitude.png');
    const { readFile } = await import('node:fs/promises');
    const csvText = await readFile(await csv.path(), 'utf8');
    // The CLI's column names (a contract): "velocity_mps (m/s)" once carried its unit twice.
    const header = csvText.split('\n')[0];
    assert.match(header, /^time_s,phase,altitude_m,velocity_mps,gas_temperature_K,/);
    assert.doesNotMatch(header, /[ ()]/, header);
    // In imperial units the download is in the units shown, each converted column named by its unit.
    await page.getByTestId('unit-toggle').click();
    const [imperialCsv] = await Promise.all([page.waitForEvent('download'), page.getByTestId('download-csv').click()]);
    assert.equal(imperialCsv.suggestedFilename(), 'trajectory-imperial.csv');
    const imperialHeader = (await readFile(await imperialCsv.path(), 'utf8')).split('\n')[0];
    assert.match(imperialHeader, /^time_s,phase,altitude_ft,velocity_ftpmin,gas_temperature_F,/, imperialHeader);
    assert.match((await page.getByTestId('sun-note').textContent()) ?? '', /, at 7\d{4} ft\. /);
    await page.getByTestId('unit-toggle').click();
    // Zoom by dragging over the altitude plot, then double-click to reset.
    const over = page.getByTestId('altitude-plot').locator('.u-over');
    const box = await over.boundingBox();
    await page.mouse.move(box.x + box.width * 0.2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.5, box.y + box.height / 2);
    await page.mouse.up();
    await over.dblclick();
    // A tablet: the layout stacks.
    await page.setViewportSize({ width: 800, height: 1100 });
    await page.waitForTimeout(300);
    const widths = await page.evaluate(() => {
      const aside = document.querySelector('aside').getBoundingClientRect();
      const main = document.querySelector('main').getBoundingClientRect();
      return { asideBottom: aside.bottom, mainTop: main.top, overflow: document.documentElement.scrollWidth - window.innerWidth };
    });
    assert.ok(widths.mainTop >= widths.asideBottom - 1, 'at 800 px the results sit below the inputs');
    assert.ok(widths.overflow <= 0, `at 800 px the page scrolls sideways by ${widths.overflow} px`);
    await page.screenshot({ path: `${screenshotDir}tablet.png` });
    assertNoProblems(assert, problems);
    console.log(`  ${status}`);
  } finally {
    await context.close();
  }
}
