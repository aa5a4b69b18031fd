// A share link pasted into a tab that already shows the page (a hashchange
// the page did not make) is opened as at load: the link's scenario is shown,
// the log says it replaced the earlier work, and Undo brings that back (it
// was once ignored: the page went on showing the earlier work under the
// link's address).
import { loadAscent } from '../../web/load-ascent.js';
import { assertNoProblems, openPage, runCount, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'pasted-link';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const stop = page.locator('input[name="integration.stop_time_s"]');
    const title = page.getByTestId('scenario-title');
    // The link: a scenario with its own title and a 4 h stop, made by the page's Share link.
    const scenario = (await loadAscent()).defaultScenario();
    scenario.title = 'The pasted flight';
    scenario.integration.stop_time_s = 14400;
    let count = await runCount(page);
    await page.getByTestId('measured-upload').setInputFiles({ name: 'pasted.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(scenario)) });
    assert.match(await waitRunAfter(page, count), /^ready/);
    await page.getByTestId('share-link').click();
    const link = await page.getByTestId('share-url').inputValue();
    assert.match(link, /#v\d+=/);
    // Other work in this tab.
    count = await runCount(page);
    await page.getByTestId('reset').click();
    assert.match(await waitRunAfter(page, count), /^ready/);
    count = await runCount(page);
    await stop.fill('7200');
    await stop.press('Enter');
    assert.match(await waitRunAfter(page, count), /^ready/);
    const ownTitle = (await title.textContent()) ?? '';
    assert.notEqual(ownTitle, 'The pasted flight');

    // The link pasted into the address bar of this tab.
    count = await runCount(page);
    await page.evaluate((hash) => { window.location.hash = hash; }, new URL(link).hash);
    assert.match(await waitRunAfter(page, count), /^ready: .*4\.00 h \(the stop time\)/);
    assert.equal(await stop.inputValue(), '14400', "the link's stop time is shown");
    assert.equal(await title.textContent(), 'The pasted flight', "the link's title is shown");
    const said = (await page.getByTestId('link-replaced-work').textContent()) ?? '';
    assert.match(said, /The link replaced your earlier work.*Undo brings it back/, said);
    await page.screenshot({ path: `${screenshotDir}pasted-link.png` });

    // Undo brings the earlier work back.
    count = await runCount(page);
    await page.getByTestId('undo').click();
    assert.match(await waitRunAfter(page, count), /^ready/);
    assert.equal(await stop.inputValue(), '7200');
    assert.equal(await title.textContent(), ownTitle);
    assert.match((await page.getByTestId('upload-log').textContent()) ?? '', /undone: your earlier work is back/);
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
