// A measured flight whose crew dropped ballast just after the balloon's
// sunset, a drop the scenario does not list: the diagnosis finds it as a
// ballast drop at the sunset, and "Add as a control at the sunset" puts it
// into the controls as a command at the sun (not as an effect); the RMSE
// falls as it does with the effect, and Undo takes it out again.
//
// The record (tests/fixtures/e2e/sunset-drop.csv) is the default flight with
// 60 kg dropped 120 s after its sunset, 10 m of noise, a row a minute, 6 h:
//   ascent example default --to d.json
//   ascent synthesize d.json --effect ballast_drop:drop_mass_kg=60,drop_time_s=17121 \
//     --noise 10 --interval 60 --until 21600 --seed 7 --out sunset-drop.csv
import { fileURLToPath } from 'node:url';
import { assertNoProblems, openPage, rmse, runCount, uploadMeasured, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'sunset-drop-control';
const record = fileURLToPath(new URL('../../fixtures/e2e/sunset-drop.csv', import.meta.url));

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    await uploadMeasured(page, record);
    await page.getByTestId('metric-rmse-altitude').waitFor({ timeout: 15000 });
    const first = await rmse(page);
    assert.ok(first > 300, `the model without the drop misses the record by ${first} m`);

    await page.getByTestId('diagnose').click();
    await page.getByTestId('effect-row').first().waitFor({ timeout: 90000 });
    const top = page.getByTestId('effect-row').first();
    assert.equal(await top.getAttribute('data-effect-id'), 'ballast_drop');
    const why = (await top.locator('.effect-why').textContent()) ?? '';
    assert.match(why, /s after the balloon's sunset in the nominal flight \(17001 s\): a drop at sunset, which a control at the sun describes: \{"kind":"ballast","at_sun":"sunset",/, why);
    // Only the sunset's drop offers it.
    assert.equal(await page.getByTestId('add-sun-control').count(), 1);
    const asControl = top.getByTestId('add-sun-control');
    assert.equal((await asControl.textContent()) ?? '', 'Add as a control at the sunset');

    let count = await runCount(page);
    await asControl.focus();
    await page.keyboard.press('Enter');
    await waitRunAfter(page, count);
    assert.equal(await page.evaluate(() => document.activeElement?.getAttribute('data-testid')), 'undo', 'the focus is on Undo after Add');
    const after = await rmse(page);
    assert.ok(after < 30, `the drop at the sunset explains the record: RMSE ${first} -> ${after} m`);
    assert.match((await page.getByTestId('rmse-change').textContent()) ?? '', /→/);
    // A control at the sun in the table, and no effect in the model.
    assert.equal(await page.locator('select[name="controls[0].trigger"]').inputValue(), 'sun');
    assert.equal(await page.locator('select[name="controls[0].at_sun"]').inputValue(), 'sunset');
    const delay = Number(await page.locator('input[name="controls[0].delay_s"]').inputValue());
    assert.ok(Math.abs(delay - 120) <= 60, `the drop ${delay} s after the sunset`);
    assert.ok(Math.abs(Number(await page.locator('input[name="controls[0].mass_kg"]').inputValue()) - 60) <= 3);
    assert.doesNotMatch((await page.getByTestId('model-effects').textContent()) ?? '', /ballast_drop/);
    const events = page.getByTestId('flight-events');
    await events.locator('summary').click();
    assert.match((await events.locator('tr[data-kind="ballast_start"]').first().textContent()) ?? '', /s after the balloon's sunset\)/);
    await page.getByTestId('controls-table').scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${screenshotDir}sunset-drop-control.png`, fullPage: false });

    count = await runCount(page);
    await page.getByTestId('undo').click();
    await waitRunAfter(page, count);
    assert.equal(await rmse(page), first, 'undo takes the control out');
    assert.equal(await page.locator('select[name="controls[0].trigger"]').count(), 0);
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
