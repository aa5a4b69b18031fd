// Several values the core refuses are all marked at once, each beside its
// field and in the error summary (QA: the core named one refused value at a
// time, and a new one wiped out the mark of one still refused: the
// elevation's message went when the payload was refused too). Fixing one
// leaves the others marked.
import { assertNoProblems, openPage, waitReady } from './_support.mjs';

export const name = 'several-refused';

const paths = ['launch.elevation_m', 'balloon.film_thickness_m', 'load.payload_mass_kg'];

async function marked(page) {
  return page.evaluate(
    (all) => all.filter((p) => (document.querySelector(`[data-error-for="${p}"]`)?.textContent ?? '') !== ''),
    paths,
  );
}

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const commit = async (path, value, expected) => {
      const input = page.locator(`input[name="${path}"]`);
      await input.fill(value);
      await input.press('Enter');
      await page.waitForFunction(
        ({ all, n }) => all.filter((p) => (document.querySelector(`[data-error-for="${p}"]`)?.textContent ?? '') !== '').length === n,
        { all: paths, n: expected },
        { timeout: 15000 },
      );
    };
    await commit('launch.elevation_m', '9000', 1);
    await commit('balloon.film_thickness_m', '2000', 2);
    await commit('load.payload_mass_kg', '-5', 3);
    assert.deepEqual(await marked(page), paths, 'all three refused values are marked');
    for (const path of paths) assert.equal(await page.locator(`input[name="${path}"]`).getAttribute('aria-invalid'), 'true', path);
    assert.match(await page.getByTestId('error-summary').textContent() ?? '', /load\.payload_mass_kg: .*\(got -5 kg\)[\s\S]*launch\.elevation_m: .*6000 m[\s\S]*balloon\.film_thickness_m: .*1000 µm \(got 2000 µm\)/);
    assert.match((await page.locator('[data-error-for="launch.elevation_m"]').textContent()) ?? '', /must be between -500 m and 6000 m \(got 9000 m\)/);
    await page.screenshot({ path: `${screenshotDir}several-refused.png` });
    // The payload fixed: the other two stay marked.
    await commit('load.payload_mass_kg', '800', 2);
    assert.deepEqual(await marked(page), paths.slice(0, 2));
    await commit('launch.elevation_m', '1260', 1);
    await commit('balloon.film_thickness_m', '20.32', 0);
    await page.waitForFunction(() => /^ready/.test(document.querySelector('[data-testid="run-status"]')?.textContent ?? ''));
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
