// A share link made with a measured flight too large to carry: the sender is
// told, and so is whoever opens the link in another browser (QA: the
// receiver saw the scenario alone, with no word that a record was left out).
import { assertNoProblems, openPage, runCount, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'link-left-out';

function bigFlight() {
  const rows = ['time_s,altitude_m'];
  let seed = 11;
  const noise = () => ((seed = (seed * 16807) % 2147483647) / 2147483647 - 0.5) * 20;
  for (let i = 0; i < 7000; ++i) {
    const t = i * 1.1;
    rows.push(`${t.toFixed(1)},${(1260 + Math.min(t, 6000) * 4.9 + noise()).toFixed(2)}`);
  }
  return `${rows.join('\n')}\n`;
}

export async function run({ browser, baseUrl, assert }) {
  const sender = await openPage(browser, baseUrl);
  let receiver = null;
  try {
    const page = sender.page;
    await waitReady(page);
    const count = await runCount(page);
    await page.getByTestId('measured-upload').setInputFiles({ name: 'big-flight.csv', mimeType: 'text/csv', buffer: Buffer.from(bigFlight()) });
    await waitRunAfter(page, count);
    await page.getByTestId('metric-rmse-altitude').waitFor({ timeout: 15000 });
    await page.getByTestId('share-link').click();
    assert.match((await page.getByTestId('share-note').textContent()) ?? '', /too large for a link; the link carries the scenario only/);
    const url = await page.getByTestId('share-url').inputValue();
    // The sender's own page says nothing new about it.
    assert.equal(await page.getByTestId('measured-left-out').count(), 0);

    receiver = await openPage(browser, baseUrl, { url });
    assert.match(await waitReady(receiver.page), /^ready/);
    const note = receiver.page.getByTestId('measured-left-out');
    assert.match(
      (await note.textContent()) ?? '',
      /^The link was made with a measured flight \(big-flight\.csv, 7,000 points\) too large for a link: it carries the scenario only\. Upload the record to compare with it\.$/,
    );
    assert.match((await receiver.page.getByTestId('metrics').textContent()) ?? '', /Load a measured flight/);
    console.log(`  link of ${url.length} characters: ${await note.textContent()}`);
    assertNoProblems(assert, sender.problems);
    assertNoProblems(assert, receiver.problems);
  } finally {
    await sender.context.close();
    await receiver?.context.close();
  }
}
