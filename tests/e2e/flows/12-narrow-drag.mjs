// At 390 px (a phone), the power-sum drag terms table scrolls inside its own
// box like the controls table: it once pushed the page 45 px wider than the
// screen, with the Remove button off-screen. The core's refusal of a term
// shows under the term's row.
import { assertNoProblems, openPage, runCount, waitCountedRun, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'narrow-drag';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl, { width: 390, height: 844 });
  try {
    await waitReady(page);
    const count = await runCount(page);
    await page.locator('[name="model.drag.kind"]').selectOption('power_sum');
    await waitRunAfter(page, count);
    await page.getByRole('button', { name: 'Add term' }).click();
    await page.getByRole('button', { name: 'Remove drag term 2' }).waitFor();
    const sizes = await page.evaluate(() => ({ viewport: document.documentElement.clientWidth, page: document.documentElement.scrollWidth }));
    assert.ok(sizes.page <= sizes.viewport, `at 390 px the page scrolls sideways: ${sizes.page} px wide in ${sizes.viewport}`);
    // The button is reachable: scrolled into view inside its box, it lies on screen.
    const remove = page.getByRole('button', { name: 'Remove drag term 2' });
    await remove.scrollIntoViewIfNeeded();
    const box = await remove.boundingBox();
    assert.ok(box && box.x >= 0 && box.x + box.width <= sizes.viewport, `Remove at ${box?.x}..${box && box.x + box.width}`);

    // The core's refusal of a term sits under its row, the cells it is about
    // marked (it once showed in the status and the summary alone), and goes
    // when the term is fixed; so does a refusal of the terms' sum.
    const cellError = (path) => page.locator(`[data-error-for="${path}"]`);
    const invalid = (path) => page.locator(`input[name="${path}"]`).getAttribute('aria-invalid');
    for (const [path, value, where, message, marked] of [
      ['model.drag.terms[0].reynolds_exponent', '-2', 'model.drag.terms[0]', /its drag must grow at least as fast as the speed.*\(got 0\)/, ['model.drag.terms[0].reynolds_exponent', 'model.drag.terms[0].froude_exponent']],
      ['model.drag.terms[0].coefficient', '-0.6', 'model.drag.terms', /sum to a negative drag coefficient/, ['model.drag.terms[0].coefficient', 'model.drag.terms[1].coefficient']],
    ]) {
      const input = page.locator(`input[name="${path}"]`);
      const before = await input.inputValue();
      let count = await runCount(page);
      await input.fill(value);
      await input.press('Enter');
      assert.match(await waitRunAfter(page, count), /^error/);
      assert.match((await cellError(where).textContent()) ?? '', message, `${where}: ${await cellError(where).textContent()}`);
      assert.ok(await cellError(where).isVisible(), `${where}'s message is shown`);
      for (const cell of marked) assert.equal(await invalid(cell), 'true', `${cell} is marked`);
      const wide = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
      assert.ok(wide <= 0, `the message widens the page by ${wide} px`);
      if (where === 'model.drag.terms[0]') await page.screenshot({ path: `${screenshotDir}drag-term-refused.png` });
      count = await runCount(page);
      await input.fill(before);
      await input.press('Enter');
      assert.match(await waitCountedRun(page, count), /^ready/);
      assert.equal((await cellError(where).textContent()) ?? '', '', `${where}'s message goes`);
      for (const cell of marked) assert.equal(await invalid(cell), null, `${cell} is no longer marked`);
    }
    await page.screenshot({ path: `${screenshotDir}narrow-drag.png` });
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
