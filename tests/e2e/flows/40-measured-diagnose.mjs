// The example measured flight: compare, diagnose (the hidden effect is drag
// depending on the Froude number), add it, and the altitude RMSE falls.
import { fileURLToPath } from 'node:url';
import { assertNoProblems, openPage, rmse, runCount, uploadMeasured, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'measured-diagnose';
const example = fileURLToPath(new URL('../../../web/public/examples/measured-flight.csv', import.meta.url));

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    await uploadMeasured(page, example);
    await page.getByTestId('metric-rmse-altitude').waitFor({ timeout: 15000 });
    const first = await rmse(page);
    assert.ok(Number.isFinite(first) && first > 50, `the default model misses the example by ${first} m`);
    assert.ok((await page.getByTestId('residual-plot').locator('canvas').count()) > 0, 'the residual plot is drawn');
    await page.getByTestId('altitude-plot').scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${screenshotDir}measured.png`, fullPage: false });

    await page.getByTestId('diagnose').click();
    // The diagnosis takes seconds: run-status says so and offers Cancel.
    await page.waitForFunction(() => /^running/.test(document.querySelector('[data-testid="run-status"]')?.textContent ?? ''), undefined, { timeout: 5000 });
    assert.ok(await page.getByTestId('cancel').isVisible(), 'Cancel is offered while the diagnosis runs');
    // And the panel says how far it has come (it once said only "Fitting every catalog effect…" for seconds).
    await page.waitForFunction(() => /^single effects \d+\/\d+$|^pairs \d+\/\d+$/.test(document.querySelector('[data-testid="diagnosis-why"]')?.getAttribute('data-progress') ?? ''), undefined, { timeout: 10000 });
    assert.match((await page.getByTestId('diagnosis-why').textContent()) ?? '', /^Fitting every catalog effect to the measurement: (\d+ of \d+ single effects fitted|the single effects fitted; pairs of effects, \d+ of \d+ tried so far)…$/);
    await page.getByTestId('effect-row').first().waitFor({ timeout: 60000 });
    assert.equal(await page.getByTestId('diagnosis-why').getAttribute('data-progress'), null, 'no progress once the diagnosis is shown');
    assert.match((await page.getByTestId('run-status').textContent()) ?? '', /^ready/);
    const rows = page.getByTestId('effect-row');
    const ids = await rows.evaluateAll((els) => els.map((e) => e.getAttribute('data-effect-id')));
    assert.equal(ids[0], 'drag.froude', `the ranking: ${ids.join(', ')}`);
    // A fit that does not improve (gas_leak here) has nothing to add: its
    // Add is disabled (it once applied the fit's starting point).
    const unchanged = rows.filter({ hasText: 'reduction 0.0 %' });
    assert.ok((await unchanged.count()) > 0, 'the example has fits that do not improve');
    for (const disabled of await unchanged.getByTestId('add-effect').evaluateAll((els) => els.map((e) => e.disabled))) assert.equal(disabled, true);
    assert.equal(await rows.first().getByTestId('add-effect').isDisabled(), false);
    // A fitted value is written as a measurement: its error to two significant
    // digits and the value to the same place (it was "0.300579 ± 0.000196982").
    const froude = (await rows.first().locator('.effect-params li').first().textContent()) ?? '';
    const written = froude.match(/^froude_exponent = (-?\d+(?:\.(\d+))?) ± (\d+(?:\.(\d+))?)$/);
    assert.ok(written, froude);
    assert.equal((written[2] ?? '').length, (written[4] ?? '').length, `the value and its error to one decimal place: ${froude}`);
    assert.match(written[3].replace('.', '').replace(/^0+/, ''), /^\d\d?$/, `the error to two significant digits: ${froude}`);
    await page.getByTestId('effect-list').scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${screenshotDir}diagnosis.png`, fullPage: false });

    // Added from the keyboard, the focus goes to Undo (it once fell to the page's body).
    let count = await runCount(page);
    await rows.first().getByTestId('add-effect').focus();
    await page.keyboard.press('Enter');
    await waitRunAfter(page, count);
    assert.equal(await page.evaluate(() => document.activeElement?.getAttribute('data-testid')), 'undo', 'the focus is on Undo after Add');
    const after = await rmse(page);
    assert.ok(after < first, `RMSE ${first} -> ${after}`);
    assert.ok(after < 30, `the Froude effect explains the flight: RMSE ${after} m`);
    assert.match((await page.getByTestId('rmse-change').textContent()) ?? '', /→/);
    assert.ok((await page.getByTestId('model-effects').textContent())?.includes('drag.froude'));
    console.log(`  altitude RMSE ${first} m -> ${after} m after adding drag.froude`);

    // In imperial units the metrics give feet as well; the RMSE hook stays metres (a contract).
    await page.getByTestId('unit-toggle').click();
    const metrics = (await page.getByTestId('metrics').textContent()) ?? '';
    assert.match(metrics, /Altitude RMSE[\d.]+ m \(\d+ ft\)/, metrics);
    assert.equal(await rmse(page), after, 'metric-rmse-altitude is metres in either unit system');
    assert.match((await page.getByTestId('rmse-change').textContent()) ?? '', / m → [\d.]+ m \(\d+ → \d+ ft\)/);
    // So do the segments and the spans beyond 3× the noise (they once stayed in m and m/s).
    const segments = (await page.getByTestId('segments').innerText()).replace(/\s+/g, ' ');
    assert.match(segments, /RMSE \(ft\) Mean error \(ft\) Rate RMSE \(ft\/min\)/, segments);
    assert.doesNotMatch(segments, /\((m|m\/s)\)|\d m\)/, segments);
    await page.getByTestId('unit-toggle').click();
    await page.getByTestId('altitude-plot').scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${screenshotDir}effect-added.png`, fullPage: false });

    // Undo goes back to the model without the effect.
    count = await runCount(page);
    await page.getByTestId('undo').click();
    await waitRunAfter(page, count);
    assert.equal(await rmse(page), first, 'undo restores the first RMSE');

    // The drag inversion fills its table.
    await page.getByTestId('invert-drag').click();
    await page.getByTestId('inversion-table').locator('tbody tr').first().waitFor({ timeout: 30000 });
    console.log(`  drag inversion: ${await page.getByTestId('inversion-table').locator('tbody tr').count()} intervals; ${await page.getByTestId('inversion-note').textContent()}`);
    // Its notes are sentences (the core's note once ran into the fit's: "(float) Fit (").
    assert.match((await page.getByTestId('inversion-note').textContent()) ?? '', /\)\. Fit \(/);
    await page.getByTestId('inversion-note').scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${screenshotDir}inversion.png`, fullPage: false });
    // At 1024 x 768 the CD charts wrap instead of running off the right edge.
    await page.setViewportSize({ width: 1024, height: 768 });
    await page.waitForTimeout(300);
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
    assert.ok(overflow <= 0, `the page scrolls sideways by ${overflow} px at 1024 px`);
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
