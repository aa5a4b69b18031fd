// Adding an effect from the catalog menu changes nothing until a parameter is
// edited, also for the two effects whose nominal values are the scenario's
// readings: on a scenario with model.readings "seed", venting_energy's
// flow_work_factor is -1 and reflected_solar_at_night's factor 1 (the catalog
// fetched at load is the default scenario's, and adding them at its values,
// +1 and 0, once changed the flight at once).
import { loadAscent } from '../../web/load-ascent.js';
import { assertNoProblems, openPage, runCount, waitReady, waitRunAfter } from './_support.mjs';

export const name = 'effect-nominal';

export async function run({ browser, baseUrl, screenshotDir, assert }) {
  const { context, page, problems } = await openPage(browser, baseUrl);
  try {
    await waitReady(page);
    const scenario = (await loadAscent()).defaultScenario();
    scenario.title = 'Seed readings';
    scenario.model.readings = { ...scenario.model.readings, venting_energy: 'seed', reflected_solar_at_night: 'seed' };
    let count = await runCount(page);
    await page.getByTestId('measured-upload').setInputFiles({ name: 'seed.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(scenario)) });
    assert.match(await waitRunAfter(page, count), /^ready/);
    const summary = page.getByTestId('summary');
    const before = (await summary.textContent()) ?? '';
    const expected = { venting_energy: ['flow_work_factor', '-1'], reflected_solar_at_night: ['night_reflected_factor', '1'] };
    for (const [id, [param, nominal]] of Object.entries(expected)) {
      await page.getByTestId('effect-catalog').selectOption(id);
      count = await runCount(page);
      await page.getByRole('button', { name: 'Add effect' }).click();
      assert.match(await waitRunAfter(page, count), /^ready/);
      const input = page.locator(`[data-effect-id="${id}"] input[name="model.effects[${id === 'venting_energy' ? 0 : 1}].params.${param}"]`);
      assert.equal((await summary.textContent()) ?? '', before, `adding ${id} changed nothing`);
      assert.equal(await input.inputValue(), nominal, `${id} ${param} at the scenario's reading`);
    }
    // The albedo's nominal is the model's own, with its effects applied: with
    // an albedo of 0.4 already in the model, another starts at 0.4, not at the
    // latitude model's 0.3 (60 deg), and adding it changes nothing.
    const cloudy = (await loadAscent()).defaultScenario();
    cloudy.title = 'Cloud deck';
    cloudy.launch.latitude_deg = 60;
    cloudy.model.effects = [{ id: 'albedo', params: { albedo: 0.4 } }];
    count = await runCount(page);
    await page.getByTestId('measured-upload').setInputFiles({ name: 'cloudy.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(cloudy)) });
    assert.match(await waitRunAfter(page, count), /^ready/);
    const cloudyBefore = (await summary.textContent()) ?? '';
    await page.getByTestId('effect-catalog').selectOption('albedo');
    count = await runCount(page);
    await page.getByRole('button', { name: 'Add effect' }).click();
    assert.match(await waitRunAfter(page, count), /^ready/);
    const second = page.locator('[data-effect-id="albedo"] input[name="model.effects[1].params.albedo"]');
    assert.equal(await second.inputValue(), '0.4', 'the second albedo at the model\'s own');
    assert.equal((await summary.textContent()) ?? '', cloudyBefore, 'adding the albedo again changed nothing');
    // While the core refuses a field (a negative payload), the catalog is the
    // default scenario's with this one's latitude and effects: a third albedo
    // also starts at 0.4.
    const payload = page.locator('input[name="load.payload_mass_kg"]');
    await payload.fill('-5');
    await payload.dispatchEvent('change');
    await page.locator('[data-error-for="load.payload_mass_kg"]').filter({ hasText: /\S/ }).waitFor({ timeout: 15000 });
    await page.getByTestId('effect-catalog').selectOption('albedo');
    await page.getByRole('button', { name: 'Add effect' }).click();
    const third = page.locator('[data-effect-id="albedo"] input[name="model.effects[2].params.albedo"]');
    await third.waitFor({ timeout: 15000 });
    assert.equal(await third.inputValue(), '0.4', 'the third albedo, added while the payload is refused, at the model\'s own');
    await page.getByTestId('model-effects').scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${screenshotDir}effect-nominal.png` });
    assertNoProblems(assert, problems);
  } finally {
    await context.close();
  }
}
