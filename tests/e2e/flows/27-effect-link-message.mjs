// A link whose effect parameter the core refuses (venting_energy's
// flow_work_factor = 5) has the core's message under the cell, which is
// marked aria-invalid, and both stay once the catalog has arrived (the list
// was drawn again when it came, after the message was written, and the
// refusal was in the status only).
import { loadAscent } from '../../web/load-ascent.js';
import { assertNoProblems, openPage, runCount, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'effect-link-message';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const maker = await openPage(browser, baseUrl);
  const scenario = (await loadAscent()).defaultScenario();
  scenario.model.effects = [{ id: 'venting_energy', params: { flow_work_factor: 5 } }];
  let link;
  try {
    await waitReady(maker.page);
    const count = await runCount(maker.page);
    await maker.page.getByTestId('measured-upload').setInputFiles({ name: 'refused.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(scenario)) });
    assert.match(await waitRunAfter(maker.page, count), /^error: model\.effects\[0\]\.params\.flow_work_factor/);
    await maker.page.getByTestId('share-link').click();
    link = await maker.page.getByTestId('share-url').inputValue();
  } finally {
    await maker.context.close();
  }

  const { context, page, problems } = await openPage(browser, baseUrl, { url: link });
  try {
    assert.match(await waitReady(page), /^error: model\.effects\[0\]\.params\.flow_work_factor/);
    // The catalog has come (its menu is filled), after the run's refusal.
    await page.waitForFunction(() => document.querySelectorAll('[data-testid="effect-catalog"] option').length > 0);
    await page.waitForTimeout(300);
    const cell = page.locator('input[name="model.effects[0].params.flow_work_factor"]');
    const message = page.locator('[data-error-for="model.effects[0].params.flow_work_factor"]');
    assert.equal(await cell.inputValue(), '5');
    assert.match((await message.textContent()) ?? '', /flow_work_factor/, 'the message is under the cell');
    assert.equal(await cell.getAttribute('aria-invalid'), 'true', 'the cell is marked');
    const title = (await page.locator('[data-effect-id="venting_energy"] .effect-head span').first().textContent()) ?? '';
    assert.notEqual(title, 'venting_energy', "the effect has the catalog's title");
    await page.getByTestId('model-effects').scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${screenshotDir}effect-link-message.png` });
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
