// A sounding upload replaces the standard atmosphere and the flight floats
// elsewhere; the standard atmosphere button goes back.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { assertNoProblems, openPage, runCount, waitCountedRun, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'sounding';
const fixture = fileURLToPath(new URL('../../fixtures/e2e/warm-wyoming.txt', import.meta.url));

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const before = await page.getByTestId('summary').textContent();
    let count = await runCount(page);
    await page.getByTestId('sounding-upload').setInputFiles(fixture);
    const status = await waitRunAfter(page, count);
    assert.match(status, /^ready/, status);
    const after = await page.getByTestId('summary').textContent();
    assert.notEqual(after, before, 'the float did not change with the sounding');
    assert.match((await page.getByTestId('sounding-source').textContent()) ?? '', /Sounding/);
    assert.ok((await page.getByTestId('sounding-plot').locator('canvas').count()) > 0);
    console.log(`  standard: "${before}"; warm sounding: "${after}"`);
    await page.getByTestId('sounding-plot').scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${screenshotDir}sounding.png`, fullPage: false });

    // A pasted sounding with a bad line: the line is listed by number.
    const pasted = readFileSync(fixture, 'utf8').replace('  500.0   5780   -8.9', '  500.0   5780   oops');
    await page.getByTestId('sounding-paste').fill(pasted);
    count = await runCount(page);
    await page.getByTestId('sounding-use').click();
    assert.match(await waitRunAfter(page, count), /^ready/);
    const warnings = (await page.getByTestId('sounding-warnings').textContent()) ?? '';
    console.log(`  pasted: "${await page.getByTestId('summary').textContent()}", ${warnings}`);
    assert.match(warnings, /line 12/, `warnings: "${warnings}"`);

    // The other formats through the one upload (classified by upload.ts).
    for (const file of ['wyoming_list.html', 'raob.csv', 'sounding.spc']) {
      count = await runCount(page);
      await page.getByTestId('measured-upload').setInputFiles(fileURLToPath(new URL(`../../fixtures/soundings/${file}`, import.meta.url)));
      const text = await waitRunAfter(page, count);
      console.log(`  ${file}: ${text}`);
      assert.match(text, /^ready/, `${file}: ${text}`);
    }

    // The seed's table gives no pressure: the reader's warnings stay listed
    // with the core's refusal (which once replaced them), and the refusal goes
    // once the ground pressure is given (it once stayed), to come back on Undo.
    const items = () => page.getByTestId('sounding-warnings').locator('li').allTextContents();
    await page.getByTestId('sounding-paste').fill(readFileSync(fileURLToPath(new URL('../../fixtures/soundings/seed.txt', import.meta.url)), 'utf8'));
    count = await runCount(page);
    await page.getByTestId('sounding-use').click();
    assert.match(await waitRunAfter(page, count), /^error: .*first level/);
    const read = (await page.getByTestId('upload-log').textContent()) ?? '';
    const warned = Number(/\(seed_table\), (\d+) warnings?/.exec(read)?.[1] ?? 0);
    assert.ok(warned > 0, read);
    let listed = await items();
    assert.equal(listed.length, warned + 1, listed.join(' | '));
    assert.match(listed[warned], /first level/, listed.join(' | '));
    const pressure = page.locator('input[name="launch.pressure_Pa"]');
    count = await runCount(page);
    await pressure.fill('870');
    await pressure.press('Enter');
    assert.match(await waitCountedRun(page, count), /^ready/);
    listed = await items();
    assert.equal(listed.length, warned, `the reader's warnings alone: ${listed.join(' | ')}`);
    assert.ok(!listed.some((w) => /first level/.test(w)), listed.join(' | '));
    count = await runCount(page);
    await page.getByTestId('undo').click();
    assert.match(await waitRunAfter(page, count), /^error: .*first level/);
    assert.equal((await items()).length, warned + 1);
    // A paste that is no sounding is listed first, and the reader's warnings
    // and the core's refusal of the sounding still in use stay (the paste's
    // message once replaced them).
    await page.getByTestId('sounding-paste').fill('no sounding here');
    await page.getByTestId('sounding-use').click();
    listed = await items();
    assert.equal(listed.length, warned + 2, listed.join(' | '));
    assert.match(listed[0], /the sounding was not read: .*the atmosphere in use is kept/, listed.join(' | '));

    count = await runCount(page);
    await page.getByTestId('standard-atmosphere').click();
    await waitRunAfter(page, count);
    assert.match((await page.getByTestId('sounding-source').textContent()) ?? '', /Standard Atmosphere/);
    assert.notEqual(await page.getByTestId('summary').textContent(), after, 'the standard atmosphere changes the float back');
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
