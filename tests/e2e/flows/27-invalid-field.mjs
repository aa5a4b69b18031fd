// A value the page refuses itself (not a number, empty, 1e400) never leaves
// the last run looking current: the plots fade, the status and the error
// summary name the field and what it takes, a core message from before is
// replaced, and Share link refuses to share a scenario that differs from the form.
import { assertNoProblems, openPage, runCount, statusText, waitCountedRun, waitReady, waitRunAfter, hashScenario } from './_support.mjs';

export const name = 'invalid-field';

const stale = (page) => page.evaluate(() => document.body.classList.contains('stale'));
const opacity = (page) => page.evaluate(() => Number(getComputedStyle(document.querySelector('[data-testid="altitude-plot"]')).opacity));

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const payload = page.locator('input[name="load.payload_mass_kg"]');
    const summary = page.getByTestId('error-summary');
    for (const [typed, expected] of [['abc', /not a number/], ['', /empty/], ['1e400', /out of range/], ['Infinity', /out of range/]]) {
      await payload.fill(typed);
      await payload.press('Enter');
      await page.waitForFunction(() => /^error/.test(document.querySelector('[data-testid="run-status"]')?.textContent ?? ''), undefined, { timeout: 5000 });
      const status = await statusText(page);
      assert.match(status, /load\.payload_mass_kg/, `"${typed}": status "${status}"`);
      assert.match(status, expected, `"${typed}": status "${status}"`);
      assert.ok(await stale(page), `"${typed}": the results are marked stale`);
      assert.ok((await opacity(page)) < 0.9, `"${typed}": the plots are faded`);
      assert.ok(await summary.isVisible(), `"${typed}": the error summary is shown`);
      const text = (await summary.textContent()) ?? '';
      assert.match(text, /load\.payload_mass_kg/, `"${typed}": summary "${text}"`);
      assert.match(text, /0\.01 and 50000 kg/, `"${typed}": the summary says what is allowed: "${text}"`);
      assert.match((await page.locator('[data-error-for="load.payload_mass_kg"]').textContent()) ?? '', expected);
    }
    await page.screenshot({ path: `${screenshotDir}invalid-field.png`, fullPage: false });

    // Another edit runs, but the results stay stale while the payload is refused.
    let count = await runCount(page);
    const lift = page.locator('input[name="load.free_lift_fraction"]');
    await lift.fill('0.2');
    await lift.press('Enter');
    await waitCountedRun(page, count);
    assert.match(await statusText(page), /^error: load\.payload_mass_kg/, await statusText(page));
    assert.ok(await stale(page), 'still stale after another edit');
    assert.equal((await hashScenario(page)).load.free_lift_fraction, 0.2);

    // Share link refuses, naming the field.
    await page.getByTestId('share-link').click();
    const note = (await page.getByTestId('share-note').textContent()) ?? '';
    assert.match(note, /Not shared/, note);
    assert.match(note, /load\.payload_mass_kg/, note);
    assert.ok(!(await page.getByTestId('share-url').isVisible()), 'no link is offered');

    // Back to a number: a run, fresh results.
    count = await runCount(page);
    await payload.fill('790');
    await payload.press('Enter');
    assert.match(await waitCountedRun(page, count), /^ready/);
    assert.ok(!(await stale(page)));
    assert.ok(!(await summary.isVisible()), 'the error summary is hidden again');

    // Back to the very value the scenario holds: no edit, yet the page is valid again.
    await payload.fill('abc');
    await payload.press('Enter');
    await page.waitForFunction(() => /^error/.test(document.querySelector('[data-testid="run-status"]')?.textContent ?? ''));
    count = await runCount(page);
    await payload.fill('790');
    await payload.press('Enter');
    assert.match(await waitCountedRun(page, count), /^ready/);
    assert.ok(!(await stale(page)));

    // A core error (-5 kg), then abc: the status names the page's refusal, not the old -5 kg message.
    await payload.fill('-5');
    await payload.press('Enter');
    await page.waitForFunction(() => /^error/.test(document.querySelector('[data-testid="run-status"]')?.textContent ?? ''));
    const coreStatus = await statusText(page);
    await payload.fill('abc');
    await payload.press('Enter');
    await page.waitForFunction((before) => document.querySelector('[data-testid="run-status"]')?.textContent !== before, coreStatus, { timeout: 5000 });
    const status = await statusText(page);
    assert.match(status, /not a number/, status);
    assert.ok(!/got -5/.test(status), `the old core message is gone from the status: "${status}"`);

    // "Default scenario" replaces what was typed: the refusal goes with it
    // (the page once stayed in error, "abc" still in the box).
    await page.getByTestId('reset').click();
    await page.waitForFunction(() => /^ready/.test(document.querySelector('[data-testid="run-status"]')?.textContent ?? ''), undefined, { timeout: 30000 });
    assert.equal(await payload.inputValue(), '800');
    assert.ok(!(await stale(page)), 'fresh results after the reset');
    assert.ok(!(await summary.isVisible()), 'no error summary after the reset');

    // The core's range, in the units the field shows: -5 lb, not -2.26796 kg.
    await page.getByTestId('unit-toggle').click();
    count = await runCount(page);
    await payload.fill('-5');
    await payload.press('Enter');
    const imperial = await waitRunAfter(page, count);
    assert.match(imperial, /load\.payload_mass_kg.*\(got -5 lb\)/, imperial);
    assert.match((await page.locator('[data-error-for="load.payload_mass_kg"]').textContent()) ?? '', /0\.0220462 lb and 110231 lb \(got -5 lb\)/);

    // Toggled back, the core's message and the status follow the units (they kept lb).
    await page.getByTestId('unit-toggle').click();
    assert.match((await page.locator('[data-error-for="load.payload_mass_kg"]').textContent()) ?? '', /0\.01 kg and 50000 kg \(got -2\.26796 kg\)/);
    assert.match(await statusText(page), /^error: .*\(got -2\.26796 kg\)/, await statusText(page));
    // The box follows too: -5 lb is shown as kg (it once stayed "-5", to be read as -5 kg).
    assert.equal(await payload.inputValue(), '-2.2679619');

    // The page's refusal follows a unit toggle too: its range in lb.
    await payload.fill('abc');
    await payload.press('Enter');
    await page.waitForFunction(() => /not a number/.test(document.querySelector('[data-testid="run-status"]')?.textContent ?? ''), undefined, { timeout: 5000 });
    await page.getByTestId('unit-toggle').click();
    assert.match((await page.locator('[data-error-for="load.payload_mass_kg"]').textContent()) ?? '', /0\.022046226 and 110231\.13 lb/);
    assert.match(await statusText(page), /^error: .*load\.payload_mass_kg.*0\.022046226 and 110231\.13 lb/, await statusText(page));
    assert.equal(await payload.inputValue(), 'abc', 'the refused text stays in the box');
    count = await runCount(page);
    await payload.fill('1763.6981');
    await payload.press('Enter');
    assert.match(await waitCountedRun(page, count), /^ready/);

    // A refused table cell keeps its text and its refusal over a unit toggle
    // (the table is drawn again in the new units), with the range it takes.
    count = await runCount(page);
    await page.getByRole('button', { name: 'Add ballast drop' }).click();
    await waitCountedRun(page, count);
    const rate = page.locator('input[name="controls[0].rate_kgps"]');
    await rate.fill('fast');
    await rate.press('Enter');
    const rateError = page.locator('[data-error-for="controls[0].rate_kgps"]');
    assert.match((await rateError.textContent()) ?? '', /not a number: enter a number between 0 and 2204\.6226 lb\/s/);
    await page.getByTestId('unit-toggle').click();
    assert.equal(await rate.inputValue(), 'fast', 'the refused cell keeps its text');
    assert.match((await rateError.textContent()) ?? '', /between 0 and 1000 kg\/s/);
    assert.match(await statusText(page), /^error: .*controls\[0\]\.rate_kgps/, await statusText(page));
    assert.ok(await stale(page), 'still stale after the toggle');

    // Another row added keeps it too; removing the row above a refused cell
    // moves the refusal up with its row (both once went back to the old value).
    count = await runCount(page);
    await page.getByRole('button', { name: 'Add ballast drop' }).click();
    await waitCountedRun(page, count);
    assert.equal(await rate.inputValue(), 'fast', 'a row added keeps the refused cell');
    const mass1 = page.locator('input[name="controls[1].mass_kg"]');
    await mass1.fill('heavy');
    await mass1.press('Enter');
    count = await runCount(page);
    await page.getByRole('button', { name: 'Remove control 1' }).click();
    await waitCountedRun(page, count);
    assert.equal(await page.locator('input[name="controls[0].mass_kg"]').inputValue(), 'heavy', 'the refusal moved up with its row');
    assert.match((await page.locator('[data-error-for="controls[0].mass_kg"]').textContent()) ?? '', /not a number/);
    assert.equal(await page.locator('input[name="controls[1].mass_kg"]').count(), 0);
    assert.match(await statusText(page), /^error: .*controls\[0\]\.mass_kg/, await statusText(page));
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
