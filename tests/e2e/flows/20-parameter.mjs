// Changing the free lift re-runs the flight without a reload; the unit
// toggle shows imperial values; both survive a reload.
import LZString from 'lz-string';
import { assertNoProblems, openPage, runCount, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'parameter';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const before = await page.getByTestId('summary').textContent();
    const count = await runCount(page);
    const input = page.locator('input[name="load.free_lift_fraction"]');
    await input.fill('0.2');
    await input.dispatchEvent('change');
    const status = await waitRunAfter(page, count);
    assert.match(status, /^ready/, status);
    const after = await page.getByTestId('summary').textContent();
    assert.notEqual(after, before, 'the summary did not change');
    const ms = Number(await page.getByTestId('run-status').getAttribute('data-run-ms'));
    assert.ok(ms > 0, 'data-run-ms is set');
    console.log(`  free lift 0.12 -> 0.2: "${before}" -> "${after}" (${ms} ms)`);

    // An effect from the catalog, edited, then removed.
    let n = await runCount(page);
    await page.getByTestId('effect-catalog').selectOption('drag.scale');
    await page.getByRole('button', { name: 'Add effect' }).click();
    await waitRunAfter(page, n);
    const factor = page.locator('input[name="model.effects[0].params.factor"]');
    assert.equal(await factor.inputValue(), '1');
    n = await runCount(page);
    await factor.fill('2');
    await factor.press('Enter');
    assert.match(await waitRunAfter(page, n), /^ready/);
    const doubled = await page.getByTestId('summary').textContent();
    assert.notEqual(doubled, after, 'doubling the drag changes the flight');
    n = await runCount(page);
    await page.getByRole('button', { name: 'Remove effect drag.scale' }).click();
    await waitRunAfter(page, n);
    assert.equal(await page.getByTestId('summary').textContent(), after);
    console.log(`  drag x2: "${doubled}"`);

    // A ballast drop at an altitude, from the controls table.
    n = await runCount(page);
    await page.getByRole('button', { name: 'Add ballast drop' }).click();
    await waitRunAfter(page, n);
    n = await runCount(page);
    await page.locator('select[name="controls[0].trigger"]').selectOption('altitude');
    assert.match(await waitRunAfter(page, n), /^ready/);
    const at = page.locator('input[name="controls[0].at_altitude_m"]');
    assert.equal(await at.inputValue(), '20000');
    n = await runCount(page);
    await at.fill('15000');
    await at.press('Enter');
    assert.match(await waitRunAfter(page, n), /^ready/);
    await page.getByTestId('controls-table').scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${screenshotDir}controls.png`, fullPage: false });
    n = await runCount(page);
    await page.getByRole('button', { name: 'Remove control 1' }).click();
    await waitRunAfter(page, n);
    assert.equal(await page.getByTestId('summary').textContent(), after);

    // Imperial units: the payload shows in lb, the scenario stays SI.
    await page.getByTestId('unit-toggle').click();
    const payload = page.locator('input[name="load.payload_mass_kg"]');
    const lb = Number(await payload.inputValue());
    assert.ok(Math.abs(lb - 800 / 0.45359237) < 0.01, `800 kg shows as ${lb} lb`);
    assert.match((await page.locator('label[for]', { has: page.locator('.unit') }).filter({ hasText: 'Payload' }).textContent()) ?? '', /lb/);
    assert.match((await page.getByTestId('run-status').textContent()) ?? '', / ft after/);
    await page.screenshot({ path: `${screenshotDir}imperial.png`, fullPage: false });
    // The shown value typed again keeps the SI value: 1763.6981 lb once came
    // back as 800.0000011 kg, a run and a different share link.
    const runs = await runCount(page);
    const shown = await payload.inputValue();
    await payload.fill(shown);
    await payload.press('Enter');
    await page.waitForTimeout(600);  // past the input's 400 ms pause
    assert.equal(await runCount(page), runs, `"${shown}" lb typed again ran the flight`);
    const held = JSON.parse(LZString.decompressFromEncodedURIComponent((await page.evaluate(() => location.hash)).replace(/^#v1=/, '')));
    assert.equal(held.scenario.load.payload_mass_kg, 800);

    // A reload keeps the entries and the units (hash and localStorage).
    await page.reload();
    await waitReady(page);
    assert.match((await page.getByTestId('summary').textContent()) ?? '', / ft /, 'the reload lost the units');
    await page.getByTestId('unit-toggle').click();
    assert.equal(await page.getByTestId('summary').textContent(), after, 'the reload lost the change');
    assert.equal(await page.locator('input[name="load.free_lift_fraction"]').inputValue(), '0.2');
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
