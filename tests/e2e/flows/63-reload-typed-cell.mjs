// Text typed in a table cell (the drag coefficient, in the drag model's
// table) that the page cannot read survives a reload of the tab, as a
// field's text does (flow 61): the cell shows it again with its message,
// and the upload log names it. A refused cell's text had come back as the
// last value read.
import { assertFixedSurvivesReload, assertNoProblems, openPage, waitReady, waitStatus } from './_support.mjs';

export const name = 'reload-typed-cell';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const path = 'model.drag.drag_coefficient';
    const cell = page.locator(`input[name="${path}"]`);
    const error = page.locator(`[data-error-for="${path}"]`);
    const refused = (p) => document.querySelector(`[data-error-for="${p}"]`)?.textContent !== '';
    await cell.fill('0,8');
    await cell.press('Enter');
    await page.waitForFunction(refused, path);
    const message = (await error.textContent()) ?? '';
    assert.match(message, /not a number/);
    assert.match(await waitStatus(page, /^error: .*Drag coefficient/), /^error: .*Drag coefficient/);

    await page.reload();
    await waitReady(page);
    await page.waitForFunction(refused, path, { timeout: 10000 });
    assert.equal(await cell.inputValue(), '0,8', 'the text typed is back in its cell');
    assert.equal(await error.textContent(), message, 'with the same message');
    assert.equal(await cell.getAttribute('aria-invalid'), 'true');
    const said = (await page.getByTestId('typed-restored').textContent()) ?? '';
    assert.match(said, /back in its field, which the page cannot read: Drag coefficient \("0,8"\); the flight uses the last value read/);
    await page.screenshot({ path: `${screenshotDir}reload-typed-cell.png` });

    // Fixed, it is the scenario's value, and a reload puts nothing back.
    await assertFixedSurvivesReload(page, assert, cell, error, '0.8');
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
