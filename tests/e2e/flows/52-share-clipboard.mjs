// What Share link says stays said: a clipboard that refuses adds "Copy the
// link from the field." to the note that the measurement is too large for
// the link (it once replaced it).
import { writeFileSync } from 'node:fs';
import LZString from 'lz-string';
import { assertNoProblems, contextWithPages, runCount, shareNoteAfterRefusal, waitRunAfter } from './_support.mjs';

export const name = 'share-clipboard';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, problems, open } = await contextWithPages(browser, { refuseClipboard: true });
  const shareNote = shareNoteAfterRefusal;
  try {
    const page = await open(baseUrl);
    const scenario = JSON.parse(LZString.decompressFromEncodedURIComponent((await page.evaluate(() => location.hash)).replace(/^#v1=/, ''))).scenario;
    const rows = ['time_s,altitude_m', ...Array.from({ length: 7000 }, (_, i) => `${(i * 1.1).toFixed(1)},${(1260 + Math.min(i * 1.1, 6000) * 4.9 + Math.sin(i) * 9).toFixed(2)}`)];
    const file = `${screenshotDir}share-notes-flight.csv`;
    writeFileSync(file, `${rows.join('\n')}\n`);
    const count = await runCount(page);
    await page.getByTestId('measured-upload').setInputFiles(file);
    await waitRunAfter(page, count);
    const note = await shareNote(page);
    assert.match(note, /The measurement is too large for a link; the link carries the scenario only\. Copy the link from the field\./, note);
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
