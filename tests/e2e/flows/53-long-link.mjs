// A scenario whose own link is over the 16,000-character limit (a long
// sounding) is warned about when shared, with the link's length and what
// makes it long: a 50,000-level sounding once gave a 720,832-character link
// and "Link copied.". The warning stays when the clipboard refuses.
import LZString from 'lz-string';
import { assertNoProblems, contextWithPages, shareNoteAfterRefusal } from './_support.mjs';

export const name = 'long-link';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, problems, open } = await contextWithPages(browser, { refuseClipboard: true });
  const shareNote = shareNoteAfterRefusal;
  try {
    const page = await open(baseUrl);
    const scenario = JSON.parse(LZString.decompressFromEncodedURIComponent((await page.evaluate(() => location.hash)).replace(/^#v1=/, ''))).scenario;
    await page.close();
    // A scenario whose own link is too long: a 3,000-level sounding.
    const levels = Array.from({ length: 3000 }, (_, i) => [1260 + i * 10, 288.15 - Math.min(i * 10, 11000) * 0.0065 + Math.sin(i) * 0.37]);
    const long = { ...scenario, atmosphere: { kind: 'sounding', levels, first_level_pressure_Pa: 87000, tropopause: 'wmo' } };
    const url = `${baseUrl}#v1=${LZString.compressToEncodedURIComponent(JSON.stringify({ scenario: long }))}`;
    const second = await open(url);
    const warned = await shareNote(second);
    const length = (await second.getByTestId('share-url').inputValue()).length;
    assert.ok(length > 16000, `the link is ${length} characters`);
    assert.match(warned, new RegExp(`The link is ${length.toLocaleString('en-US')} characters long, over the 16,000`), warned);
    assert.match(warned, /the sounding \(atmosphere\.levels, 3,000 levels\): \d+ % of the scenario/, warned);
    assert.match(warned, /Copy the link from the field\./, warned);
    await second.screenshot({ path: `${screenshotDir}share-too-long.png` });
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
