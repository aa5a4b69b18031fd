// QA: after a large measured upload the status read "ready" for a moment
// (the run before's words) before the comparison ran, then "running…
// compare": the engine goes idle between the calls the upload chains (the
// record's reading, the flight, the comparison), and each idle put the last
// outcome back. Every text the status takes from the upload to the
// comparison's result is recorded: none is "ready" but the last.
import { writeFileSync } from 'node:fs';
import { assertNoProblems, openPage, waitReady } from './_support.mjs';

export const name = 'upload-status';

// 50,000 rows, one every 0.216 s over 3 h: its reading and its comparison
// each take longer than the 200 ms after which the status says "running…".
function largeFlight(file) {
  const rows = ['time_s,altitude_m'];
  const n = 50000;
  for (let i = 0; i < n; ++i) {
    const t = (i * 10800) / n;
    rows.push(`${t.toFixed(3)},${(1260 + Math.min(t, 6000) * 4.9).toFixed(2)}`);
  }
  writeFileSync(file, `${rows.join('\n')}\n`);
}

// Starts recording every text the status takes.
async function recordStatus(page) {
  await page.evaluate(() => {
    const status = document.querySelector('[data-testid="run-status"]');
    const seen = [];
    window.__statusTexts = seen;
    new MutationObserver(() => seen.push(status.textContent ?? '')).observe(status, { childList: true, characterData: true, subtree: true });
  });
}

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const file = `${screenshotDir}status-large-flight.csv`;
    largeFlight(file);
    // Twice: onto no measurement, then over the record it loaded.
    for (const round of ['first upload', 'second upload']) {
      const count = Number((await page.getByTestId('run-status').getAttribute('data-run-count')) ?? '0');
      await recordStatus(page);
      await page.getByTestId('measured-upload').setInputFiles([]);
      await page.getByTestId('measured-upload').setInputFiles(file);
      await page.waitForFunction(
        (n) => Number(document.querySelector('[data-testid="run-status"]')?.getAttribute('data-run-count') ?? '0') > n,
        count,
        { timeout: 60000 },
      );
      await page.getByTestId('compared-record').waitFor({ timeout: 15000 });
      const texts = await page.evaluate(() => window.__statusTexts);
      console.log(`  ${round}: ${texts.map((t) => t.split(':')[0]).join(' → ')}`);
      assert.ok(texts.length > 0, `${round}: the status changed`);
      assert.match(texts.at(-1), /^ready: /, `${round}: it ends ready: ${texts.join(' | ')}`);
      const early = texts.slice(0, -1).filter((t) => /^ready/.test(t));
      assert.deepEqual(early, [], `${round}: "ready" before the comparison's result: ${texts.join(' | ')}`);
      assert.ok(texts.some((t) => /^running… /.test(t)), `${round}: the status said it was running: ${texts.join(' | ')}`);
      assert.match((await page.getByTestId('compared-record').textContent()) ?? '', /^Compared with status-large-flight\.csv \(50000 measured points\)$/);
    }
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
