// An edit while a diagnosis or a drag inversion runs: the analysis is
// cancelled or dropped (it was for the scenario before the edit), the page
// says so, no rows of it appear and nothing of it can be added to the model.
import { assertNoProblems, openPage, rmse, runCount, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'stale-analysis';

const running = (page) =>
  page.waitForFunction(() => /^running/.test(document.querySelector('[data-testid="run-status"]')?.textContent ?? ''), undefined, { timeout: 5000 });

async function edit(page, field, value) {
  const count = await runCount(page);
  const input = page.locator(`input[name="${field}"]`);
  await input.fill(value);
  await input.press('Enter');
  return waitRunAfter(page, count);
}

export async function run({ browser, baseUrl, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const count = await runCount(page);
    await page.getByTestId('load-example').click();
    await waitRunAfter(page, count);
    await page.getByTestId('metric-rmse-altitude').waitFor();

    for (const [field, value] of [['load.free_lift_fraction', '0.10'], ['load.payload_mass_kg', '790']]) {
      await page.getByTestId('diagnose').click();
      await running(page);
      await page.waitForTimeout(200);
      const status = await edit(page, field, value);
      assert.match(status, /^ready/, `${field}: ${status}`);
      const why = page.getByTestId('diagnosis-why');
      await page.waitForFunction(() => /discarded/.test(document.querySelector('[data-testid="diagnosis-why"]')?.textContent ?? ''), undefined, { timeout: 60000 });
      assert.match((await why.textContent()) ?? '', /scenario changed/);
      // Long enough for the old diagnosis to have finished, had it kept running.
      await page.waitForTimeout(1500);
      assert.equal(await page.getByTestId('effect-row').count(), 0, `${field}: no rows of the old diagnosis`);
      console.log(`  ${field} = ${value} during the diagnosis: "${(await why.textContent())?.slice(0, 70)}…"`);
    }

    // The drag inversion, too.
    // (The inversion takes well under a second: the click and the edit go in one task.)
    const before = await runCount(page);
    await page.evaluate(() => {
      document.querySelector('[data-testid="invert-drag"]').click();
      const input = document.querySelector('input[name="load.payload_mass_kg"]');
      input.value = '780';
      input.dispatchEvent(new Event('change'));
    });
    await waitRunAfter(page, before);
    await page.waitForFunction(() => /discarded/.test(document.querySelector('[data-testid="inversion-note"]')?.textContent ?? ''), undefined, { timeout: 30000 });
    await page.waitForTimeout(1000);
    assert.equal(await page.getByTestId('inversion-table').locator('tbody tr').count(), 0, 'no intervals of the old inversion');

    // A diagnosis for the current scenario still works, and Add applies it to that scenario.
    await page.getByTestId('diagnose').click();
    await page.getByTestId('effect-row').first().waitFor({ timeout: 90000 });
    const first = await rmse(page);
    const count2 = await runCount(page);
    // A double click adds it once, and says nothing of a changed scenario.
    await page.getByTestId('effect-row').first().getByTestId('add-effect').dblclick();
    await waitRunAfter(page, count2);
    const after = await rmse(page);
    assert.ok(after < first, `adding the best effect lowers the RMSE: ${first} -> ${after}`);
    await page.waitForTimeout(300);
    const log = (await page.getByTestId('upload-log').textContent()) ?? '';
    assert.ok(!/was not added/.test(log), `the log: ${log}`);
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
