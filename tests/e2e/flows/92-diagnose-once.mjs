// Diagnose runs one diagnosis at a time: its button is disabled while one
// runs, the status says "running…" until it ends, and the button comes back
// after a ranking, a cancel, an edit and the core's refusal (QA: a double
// click queued two full diagnoses; the first one's end said "ready: … —
// diagnosis: 25 effects ranked" under the second one's progress, its Add
// buttons still live, Cancel shown beside "ready").
import { assertNoProblems, openPage, runCount, statusText, waitReady, waitRunAfter, waitStatus } from './_support.mjs';

export const name = 'diagnose-once';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl, { width: 1280, height: 1000 });
  try {
    await waitReady(page);
    const count = await runCount(page);
    await page.getByTestId('load-example').click();
    await waitRunAfter(page, count);
    const diagnose = page.getByTestId('diagnose');
    const rows = page.getByTestId('effect-row');

    await diagnose.dblclick();
    assert.ok(await diagnose.isDisabled(), 'Diagnose is disabled while it runs');
    // Until the ranking: never "ready" while the worker fits, no rows under the progress.
    const seen = new Set();
    while ((await rows.count()) === 0) {
      // Read in one task: read one after the other, the status could be
      // taken before the first report and the progress after it (clean-clone
      // CI: "ready" under "single effects 1/25", the first fit within 200 ms).
      const [status, progress, disabled] = await page.evaluate(() => {
        const byTestId = (id) => document.querySelector(`[data-testid="${id}"]`);
        return [byTestId('run-status')?.textContent ?? '', byTestId('diagnosis-why')?.getAttribute('data-progress') ?? null, Boolean(byTestId('diagnose')?.disabled)];
      });
      if (progress) {
        assert.match(status, /^running… diagnose/, `status during "${progress}": "${status}"`);
        assert.ok(disabled, `Diagnose is disabled during "${progress}"`);
        seen.add(progress);
      }
      await page.waitForTimeout(100);
    }
    assert.ok(seen.size > 1, `the progress was seen (${[...seen].join(', ')})`);
    const ranked = await rows.count();
    assert.match(await statusText(page), new RegExp(`— diagnosis: ${ranked} effects ranked$`));
    assert.ok(!(await diagnose.isDisabled()), 'Diagnose is enabled after the ranking');
    // The double click's second click queued nothing: the ranking stays.
    await page.waitForTimeout(1500);
    assert.equal(await page.getByTestId('diagnosis-why').getAttribute('data-progress'), null, 'no second diagnosis runs');
    assert.equal(await rows.count(), ranked);
    assert.ok(!(await page.getByTestId('cancel').isVisible()), 'Cancel is hidden under "ready"');

    // Cancelled: the old rows went at the start, and the button comes back.
    await diagnose.click();
    assert.equal(await rows.count(), 0, 'the old ranking is cleared under a new run');
    await page.getByTestId('cancel').waitFor({ state: 'visible', timeout: 5000 });
    assert.ok(await diagnose.isDisabled());
    await page.getByTestId('cancel').click();
    await page.waitForFunction(() => /cancelled/.test(document.querySelector('[data-testid="diagnosis-why"]')?.textContent ?? ''), undefined, { timeout: 5000 });
    assert.ok(!(await diagnose.isDisabled()), 'Diagnose is enabled after a cancel');

    // An edit drops the diagnosis running, and the button comes back.
    await diagnose.click();
    assert.ok(await diagnose.isDisabled());
    const before = await runCount(page);
    const lift = page.locator('input[name="load.free_lift_fraction"]');
    await lift.fill('0.13');
    await lift.press('Enter');
    assert.match(await waitRunAfter(page, before), /^ready/);
    await page.waitForFunction(() => document.querySelector('[data-testid="diagnosis-why"]')?.getAttribute('data-discarded') === 'true', undefined, { timeout: 5000 });
    assert.ok(!(await diagnose.isDisabled()), 'Diagnose is enabled after an edit');

    // The core refuses the scenario: the diagnosis says so, and the button comes back.
    const gore = page.locator('input[name="balloon.gore_length_m"]');
    await gore.fill('0.5');
    await gore.press('Enter');
    await waitStatus(page, /^error: balloon\.gore_length_m/);
    await diagnose.click();
    await page.waitForFunction(() => /^error: /.test(document.querySelector('[data-testid="diagnosis-why"]')?.textContent ?? ''), undefined, { timeout: 10000 });
    assert.ok(!(await diagnose.isDisabled()), 'Diagnose is enabled after an error');
    await page.screenshot({ path: `${screenshotDir}diagnose-once.png`, fullPage: false });
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
