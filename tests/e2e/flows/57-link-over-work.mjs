// A link opened over other work saved in this browser: the link's scenario
// is shown, the log says the earlier work was replaced, Undo brings it back,
// and the saved work is left alone until the link's scenario is changed (it
// once was replaced at once, with no warning and no undo).
import { assertNoProblems, contextWithPages, openPage, runCount, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'link-over-work';

async function set(page, field, value) {
  const count = await runCount(page);
  const input = page.locator(`input[name="${field}"]`);
  await input.fill(value);
  await input.press('Enter');
  await waitRunAfter(page, count);
}

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  // A colleague's link, made in another browser.
  const other = await openPage(browser, baseUrl);
  await waitReady(other.page);
  await set(other.page, 'load.payload_mass_kg', '900');
  const link = other.page.url();
  await other.context.close();

  const { context, problems, open } = await contextWithPages(browser);
  try {
    let page = await open(baseUrl);
    await set(page, 'load.payload_mass_kg', '777');
    await set(page, 'launch.site', 'My own work');
    await page.close();

    page = await open(link);
    const payload = page.locator('input[name="load.payload_mass_kg"]');
    assert.equal(await payload.inputValue(), '900', "the link's scenario is shown");
    const said = (await page.getByTestId('link-replaced-work').textContent()) ?? '';
    assert.match(said, /The link replaced your earlier work.*Undo brings it back/, said);
    assert.equal(await page.getByTestId('undo').isEnabled(), true);
    await page.screenshot({ path: `${screenshotDir}link-over-work.png` });
    // The saved work is still what a bare address opens.
    const bare = await open(baseUrl);
    assert.equal(await bare.locator('input[name="load.payload_mass_kg"]').inputValue(), '777', 'the link did not overwrite the saved work');
    await bare.close();
    // Undo brings the earlier work back into this tab.
    const count = await runCount(page);
    await page.getByTestId('undo').click();
    await waitRunAfter(page, count);
    assert.equal(await payload.inputValue(), '777');
    assert.equal(await page.locator('input[name="launch.site"]').inputValue(), 'My own work');
    assert.match((await page.getByTestId('upload-log').textContent()) ?? '', /undone: your earlier work is back/);
    // A reload of one's own work says nothing of links.
    await page.reload();
    await waitReady(page);
    assert.equal(await page.getByTestId('link-replaced-work').count(), 0);
    assert.equal(await payload.inputValue(), '777');
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
