// A scenario (uploaded, or in a link) with null or other non-objects in
// controls, model.effects or the drag terms: the form shows each such entry
// as malformed, with the core's message at it, the results fade, and the
// entry can be removed. The page's own code once threw ("Cannot read
// properties of null", "e.terms.forEach is not a function"), left the last
// run on screen looking current with "scenario loaded" in the upload log,
// and a link holding one bricked the page on every reload.
import { writeFileSync } from 'node:fs';
import LZString from 'lz-string';
import { assertNoProblems, openPage, runCount, statusText, waitCountedRun, waitReady } from './_support.mjs';

export const name = 'malformed-entries';

const stale = (page) => page.evaluate(() => document.body.classList.contains('stale'));
const errorStatus = (page, pattern) =>
  page.waitForFunction((source) => new RegExp(source).test(document.querySelector('[data-testid="run-status"]')?.textContent ?? ''), pattern.source, { timeout: 15000 });

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const first = await openPage(browser, baseUrl);
  let scenario;
  try {
    const { page, problems } = first;
    await waitReady(page);
    scenario = JSON.parse(LZString.decompressFromEncodedURIComponent((await page.evaluate(() => location.hash)).replace(/^#v1=/, ''))).scenario;
    const file = `${screenshotDir}controls-null.json`;
    writeFileSync(file, JSON.stringify({ ...scenario, controls: [null] }));
    await page.getByTestId('measured-upload').setInputFiles(file);
    await errorStatus(page, /^error: controls\[0\]: must be a JSON object/);
    assert.ok(await stale(page), 'the results are marked stale');
    assert.match((await page.getByTestId('upload-refused').textContent()) ?? '', /controls\[0\]: must be a JSON object/);
    assert.match((await page.getByTestId('error-summary').textContent()) ?? '', /controls\[0\]/);
    const slot = page.locator('.field-error[data-error-for="controls[0]"]');
    assert.match((await slot.textContent()) ?? '', /must be a JSON object/, 'the message sits at the entry');
    assert.match((await page.getByTestId('controls-table').textContent()) ?? '', /controls\[0\] is not a control \(it holds null\)/);
    await page.screenshot({ path: `${screenshotDir}malformed-control.png` });
    const count = await runCount(page);
    await page.getByRole('button', { name: 'Remove control 1' }).click();
    assert.match(await waitCountedRun(page, count), /^ready/);
    assertNoProblems(assert, problems);
  } finally {
    await first.context.close();
  }

  // A link with a null effect and drag terms that are not a list: usable, and again after a reload.
  const broken = { ...scenario, model: { ...scenario.model, effects: [null], drag: { kind: 'power_sum', terms: 5 } } };
  const url = `${baseUrl}#v1=${LZString.compressToEncodedURIComponent(JSON.stringify({ scenario: broken }))}`;
  const second = await openPage(browser, baseUrl, { url });
  try {
    const { page, problems } = second;
    await errorStatus(page, /^error: model\.drag\.terms: /);
    await page.reload();
    await errorStatus(page, /^error: model\.drag\.terms: /);
    assert.ok(await stale(page));
    assert.match((await page.getByTestId('model-effects').textContent()) ?? '', /model\.effects\[0\] is not an effect \(it holds null\)/);
    assert.match((await page.locator('.drag-detail').textContent()) ?? '', /model\.drag\.terms is not a list of terms \(it holds 5\)/);
    await page.getByRole('button', { name: 'Add term' }).click();
    await errorStatus(page, /^error: model\.effects\[0\]: must be a JSON object/);
    assert.match((await page.locator('.field-error[data-error-for="model.effects[0]"]').textContent()) ?? '', /must be a JSON object/);
    const count = await runCount(page);
    await page.getByRole('button', { name: 'Remove effect 1' }).click();
    assert.match(await waitCountedRun(page, count), /^ready/, await statusText(page));
    assert.ok(!(await stale(page)));
    assertNoProblems(assert, problems);
  } finally {
    await second.context.close();
  }
}
