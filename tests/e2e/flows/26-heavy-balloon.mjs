// A balloon too heavy to rise (negative free lift): the core lands it at
// release (one or two rows, a constant altitude). The page must neither
// freeze nor throw (uPlot's tick loop on a zero-width range), and the summary
// says it landed at release because it is too heavy. Typed, and from an
// uploaded scenario JSON.
import { writeFileSync } from 'node:fs';
import { loadAscent } from '../../web/load-ascent.js';
import { assertNoProblems, openPage, runCount, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'heavy-balloon';

async function assertLandedAtRelease(page, assert, what) {
  const summary = (await page.getByTestId('summary').textContent()) ?? '';
  assert.match(summary, /landed at release/, `${what}: summary "${summary}"`);
  assert.match(summary, /too heavy to rise/, `${what}: summary "${summary}"`);
  assert.match(summary, /negative/, `${what}: summary "${summary}"`);
  const status = (await page.getByTestId('run-status').textContent()) ?? '';
  assert.match(status, /^ready: landed at release/, `${what}: status "${status}"`);
  // The main thread answers at once (no tick loop left running).
  const started = Date.now();
  await page.evaluate(() => 1);
  assert.ok(Date.now() - started < 1000, `${what}: the page answers in ${Date.now() - started} ms`);
  for (const id of ['altitude-plot', 'rate-plot', 'rate-altitude-plot', 'temperature-plot', 'volume-plot', 'reynolds-plot'])
    assert.ok((await page.getByTestId(id).locator('canvas').count()) > 0, `${what}: ${id} is drawn`);
}

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    for (const stabilization of ['600', '0']) {
      let count = await runCount(page);
      const stab = page.locator('input[name="launch.stabilization_s"]');
      if ((await stab.inputValue()) !== stabilization) {
        await stab.fill(stabilization);
        await stab.press('Enter');
        await waitRunAfter(page, count);
      }
      count = await runCount(page);
      const lift = page.locator('input[name="load.free_lift_fraction"]');
      await lift.fill('0.12');
      await lift.press('Enter');
      await page.waitForTimeout(100);
      count = await runCount(page);
      const started = Date.now();
      await lift.fill('-0.2');
      await lift.press('Enter');
      await waitRunAfter(page, count);
      const took = Date.now() - started;
      assert.ok(took < 8000, `free lift -0.2 with stabilisation ${stabilization} s took ${took} ms`);
      await assertLandedAtRelease(page, assert, `typed, stabilisation ${stabilization} s`);
      console.log(`  free lift -0.2, stabilisation ${stabilization} s: "${await page.getByTestId('summary').textContent()}" in ${took} ms`);
    }
    await page.screenshot({ path: `${screenshotDir}heavy-balloon.png`, fullPage: false });

    // The same from an uploaded scenario JSON.
    await page.goto(baseUrl);
    await waitReady(page);
    const scenario = (await loadAscent()).defaultScenario();
    scenario.load.free_lift_fraction = -0.2;
    const file = `${screenshotDir}heavy-scenario.json`;
    writeFileSync(file, JSON.stringify(scenario));
    const count = await runCount(page);
    await page.getByTestId('measured-upload').setInputFiles(file);
    await waitRunAfter(page, count);
    await assertLandedAtRelease(page, assert, 'uploaded JSON');
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
