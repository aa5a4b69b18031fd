// Regressions from the page's QA pass (measured temperatures, the stop time
// and altitude, core messages in table cells, the launch pressure, share
// links without their record, the sounding's levels, the inversion's note,
// the segments in imperial units, the status between an upload's calls), on
// the pure parts of the page and against the real module.
import { existsSync, readFileSync } from 'node:fs';
import LZString from 'lz-string';
import { beforeAll, describe, expect, it } from 'vitest';
import { loadAscent } from './load-ascent.js';
import { exceedanceText, segmentTable, sentences } from '../../web/src/app/analysis';
import { altitudeChart, columnAt, modelEndNote, modelPastEnd, superheatChart, temperatureChart } from '../../web/src/app/charts';
import { defaultStopTime_s, groundPressureNote, percentBeyond, stopTimeNote } from '../../web/src/app/field-notes';
import { messageInDisplayUnits } from '../../web/src/lib/units';
import { geopotentialFromGeometric_m, levelsNote, parseSounding, soundingForLaunch, usStandard1962Pressure_Pa, type Sounding } from '../../web/src/lib/sounding';
import { allFields, type NumberField } from '../../web/src/app/fields';
import { readNumber } from '../../web/src/app/numbers';
import { numberProblem } from '../../web/src/app/validity';
import { describeAboveAtmosphere, describeSummary, RunStatus } from '../../web/src/app/status';
import { chooseRestored } from '../../web/src/app/persistence';
import { decodeShare, encodeShare } from '../../web/src/lib/share';
import type { MeasuredFlight, ScenarioDocument } from '../../web/src/engine/types';
import type { AscentModule, SimulationSuccess } from '../../web/src/generated/ascent.mjs';

let ascent: AscentModule;
let scenario: ScenarioDocument;
const clone = <T>(x: T): T => JSON.parse(JSON.stringify(x)) as T;

beforeAll(async () => {
  ascent = (await loadAscent()) as AscentModule;
  scenario = ascent.defaultScenario();
});

// A record of the default flight every 5 min for 3 h, its gas 2 K warmer
// and its film 1 K colder than the model's, one gas reading missing.
function warmRecord(run: SimulationSuccess): MeasuredFlight {
  const c = run.columns;
  const times = Array.from({ length: 37 }, (_, i) => i * 300);
  const at = (column: Float64Array, t: number) => columnAt(c.time_s, column, t) as number;
  const gas: (number | null)[] = times.map((t) => at(c.gas_temperature_K, t) + 2);
  gas[5] = null;
  return {
    source: 'warm.csv',
    time_s: times,
    altitude_m: times.map((t) => at(c.altitude_m, t)),
    gas_temperature_K: gas as number[],
    film_temperature_K: times.map((t) => at(c.film_temperature_K, t) - 1),
  };
}

describe('measured gas and film temperatures', () => {
  it('are drawn on the temperature plot and, as gas less the air at the record\'s altitude, on the superheat plot', () => {
    const run = ascent.simulate(scenario, { until_s: 3 * 3600 }) as SimulationSuccess;
    const measured = warmRecord(run);
    const chart = temperatureChart(run, 'si', measured);
    const labels = chart.tables.flatMap((t) => t.series.map((s) => s.label));
    expect(labels).toEqual(['Gas (K)', 'Film (K)', 'Air (K)', 'Measured gas (K)', 'Measured film (K)']);
    const gas = chart.tables[1]!;
    expect(gas.series[0]!.points).toBe(true);
    expect(Array.from(gas.x)).toEqual(measured.time_s.map((t) => t / 3600));
    expect(gas.series[0]!.values[5]).toBeNull();
    expect(gas.series[0]!.values[3]).toBeCloseTo(measured.gas_temperature_K![3]!, 9);
    // In imperial units, in °F.
    const imperial = temperatureChart(run, 'imperial', measured);
    expect(imperial.tables[1]!.series[0]!.label).toBe('Measured gas (°F)');
    expect(imperial.tables[1]!.series[0]!.values[3]).toBeCloseTo((measured.gas_temperature_K![3]! - 273.15) * 1.8 + 32, 9);
    // Without a record, or one without temperatures, the model alone.
    expect(temperatureChart(run, 'si').tables).toHaveLength(1);
    expect(temperatureChart(run, 'si', { time_s: [0, 60], altitude_m: [1260, 1500] }).tables).toHaveLength(1);

    // The record's superheat is the comparison's: its gas less the air at
    // its own altitude, here the model's, so the model's own superheat 2 K up.
    const compared = ascent.compare(scenario, measured);
    expect(compared.ok).toBe(true);
    if (!compared.ok) return;
    expect(superheatChart(run, 'si')!.tables).toHaveLength(1);
    const superheat = superheatChart(run, 'si', compared.result)!;
    expect(superheat.tables).toHaveLength(2);
    const points = superheat.tables[1]!.series[0]!;
    expect(points.label).toBe('Measured gas − air at its altitude (K)');
    const at3600 = compared.result.series.time_s.indexOf(3600);
    const model = columnAt(run.columns.time_s, run.columns.superheat_K as Float64Array, 3600) as number;
    expect(points.values[at3600]).toBeCloseTo(model + 2, 3);
    expect(points.values[compared.result.series.time_s.indexOf(1500)]).toBeNull();  // the missing reading
    expect(superheatChart(run, 'imperial', compared.result)!.tables[1]!.series[0]!.values[at3600]).toBeCloseTo((model + 2) * 1.8, 3);
  });
  it("have the comparison's RMSE, which the page shows", () => {
    const run = ascent.simulate(scenario, { until_s: 3 * 3600 }) as SimulationSuccess;
    const compared = ascent.compare(scenario, warmRecord(run));
    expect(compared.ok).toBe(true);
    if (!compared.ok) return;
    expect(compared.result.metrics.rmse_gas_temperature_K).toBeCloseTo(2, 1);
    expect(compared.result.metrics.rmse_film_temperature_K).toBeCloseTo(1, 1);
  });
  it('interpolates a column, and gives none outside the flight', () => {
    const t = Float64Array.from([0, 10, 20]);
    const v = Float64Array.from([1, 2, 4]);
    expect(columnAt(t, v, 5)).toBe(1.5);
    expect(columnAt(t, v, 15)).toBe(3);
    expect(columnAt(t, v, 20)).toBe(4);
    expect(columnAt(t, v, 21)).toBeNull();
    expect(columnAt(t, v, -1)).toBeNull();
  });
});

describe('the end of the run', () => {
  const flown = (stop_s: number, extra: Record<string, unknown> = {}) => {
    const doc = clone(scenario) as ScenarioDocument & { integration: Record<string, unknown> };
    doc.integration = { ...doc.integration, stop_time_s: stop_s, ...extra };
    return ascent.simulate(doc) as SimulationSuccess;
  };
  const say = (run: SimulationSuccess, units: 'si' | 'imperial' = 'si') =>
    describeSummary(run.summary, units, 0.12, run.columns.velocity_mps[run.columns.velocity_mps.length - 1]);
  it('has the stop time and the stop altitude in the form', () => {
    const stop = allFields.find((f) => f.path === 'integration.stop_time_s');
    expect(stop).toMatchObject({ kind: 'number', quantity: 'time', range: [1, 30 * 86400] });
    expect(allFields.find((f) => f.path === 'integration.stop_altitude_m')).toMatchObject({ kind: 'number', quantity: 'altitude', optional: true });
    expect(stopTimeNote(scenario)).toEqual({ text: '= 8 h', warning: false });
    expect(stopTimeNote({ ...scenario, integration: { stop_time_s: 5 * 86400 } } as ScenarioDocument)?.text).toBe('= 120 h (5 days)');
  });
  it('takes the Stop time typed empty as the default, and says so where it refuses text (QA: empty was refused)', () => {
    const stop = allFields.find((f) => f.path === 'integration.stop_time_s') as NumberField;
    expect(stop.optional).toBe(true);
    const allowed = 'enter a number between 1 and 2592000 s, or nothing for the default 3 h';
    expect(numberProblem(readNumber('abc'), stop, 'si')).toBe(`not a number: ${allowed}`);
    expect(numberProblem(readNumber('1e400'), stop, 'si')).toBe(`out of range: beyond the allowed range; ${allowed}`);
  });
  it("says the core's default stop time for a scenario without one (QA: an empty field, the flight cut at 3 h)", () => {
    const doc = structuredClone(scenario);
    delete (doc.integration as Record<string, unknown>).stop_time_s;
    const run = ascent.simulate(doc) as SimulationSuccess;
    expect(run.ok).toBe(true);
    expect(run.summary.termination).toBe('stop_time');
    expect(run.summary.final_time_s).toBeCloseTo(defaultStopTime_s, 6);
    expect(stopTimeNote(doc)).toEqual({ text: 'empty: the default, 10800 s = 3 h', warning: false });
    expect(stopTimeNote({ ...doc, integration: { ...doc.integration, stop_time_s: null } } as ScenarioDocument)?.text).toBe('empty: the default, 10800 s = 3 h');
  });
  it('says how a run ended when it did not land or float to the stop time', () => {
    // The default flight lands before the 8 h stop: as before.
    expect(say(flown(28800))).toMatch(/^float \d+ m after 2\.\d\d h, landed after 6\.\d\d h$/);
    expect(say(flown(3 * 3600))).toMatch(/^float \d+ m after 2\.\d\d h, still at float at 3\.00 h \(the stop time\)$/);
    expect(say(flown(5 * 3600))).toMatch(/^float \d+ m after 2\.\d\d h; stopped at 5\.00 h \(the stop time\) at \d+ m, descending$/);
    expect(say(flown(5 * 3600), 'imperial')).toMatch(/; stopped at 5\.00 h \(the stop time\) at \d+ ft, descending$/);
    expect(say(flown(1800))).toMatch(/^no float, highest \d+ m; stopped at 0\.50 h \(the stop time\) at \d+ m, climbing$/);
    const high = flown(28800, { stop_altitude_m: 20000 });
    expect(high.summary.termination).toBe('stop_altitude');
    expect(say(high)).toMatch(/^stopped at the stop altitude, 20000 m, after 1\.\d\d h$/);
    expect(say(high, 'imperial')).toMatch(/^stopped at the stop altitude, 65617 ft, after/);
  });
  it("draws the comparison's model past the flight's end, and says so", () => {
    // A 5 h record of the flight against a 3 h stop time.
    const whole = flown(5 * 3600);
    const times = Array.from({ length: 61 }, (_, i) => i * 300);
    const measured = { source: 'five.csv', time_s: times, altitude_m: times.map((t) => columnAt(whole.columns.time_s, whole.columns.altitude_m, t) as number) };
    const short = flown(3 * 3600);
    const compared = ascent.compare({ ...scenario, integration: { ...(scenario.integration as object), stop_time_s: 3 * 3600 } } as ScenarioDocument, measured);
    expect(compared.ok).toBe(true);
    if (!compared.ok) return;
    const past = modelPastEnd(short, compared.result)!;
    expect(past.time_s[0]).toBe(3 * 3600);
    expect(past.time_s.at(-1)).toBe(5 * 3600);
    // The comparison flew on: it is the whole flight's altitude there, not the 3 h one's.
    expect(past.altitude_m.at(-1)).toBeCloseTo(measured.altitude_m.at(-1)!, -1);
    const chart = altitudeChart(short, 'si', { comparison: compared.result });
    expect(chart.tables.at(-1)!.series[0]).toMatchObject({ label: 'Model in the comparison (m)', dash: [3, 4] });
    expect(modelEndNote(short, compared.result)).toBe(
      "The model flight stops at 3.00 h (the stop time); the comparison flies it on to the record's end at 5.00 h (dashed), and the residual is against that. Raise the stop time to see the whole flight.",
    );
    // A record that ends within the flight: nothing past it, no note.
    const within = ascent.compare(scenario, { ...measured, time_s: times.slice(0, 30), altitude_m: measured.altitude_m.slice(0, 30) });
    expect(within.ok).toBe(true);
    if (within.ok) {
      expect(modelPastEnd(whole, within.result)).toBeNull();
      expect(modelEndNote(whole, within.result)).toBeNull();
      expect(altitudeChart(whole, 'si', { comparison: within.result }).tables).toHaveLength(2);
    }
  });
});

describe('several fields the core refuses', () => {
  // QA: the page marked one value the core refused at a time, and a new one
  // wiped out the mark of one still refused.
  it('are all returned, the first as error', () => {
    const doc = clone(scenario) as ScenarioDocument & { launch: Record<string, unknown>; balloon: Record<string, unknown>; load: Record<string, unknown> };
    doc.launch.elevation_m = 9000;
    doc.balloon.film_thickness_m = 0.002;
    doc.load.payload_mass_kg = -5;
    const refused = ascent.simulate(doc);
    expect(refused.ok).toBe(false);
    if (refused.ok) return;
    expect(refused.errors?.map((e) => e.where)).toEqual(['load.payload_mass_kg', 'launch.elevation_m', 'balloon.film_thickness_m']);
    expect(refused.errors?.[0]).toEqual(refused.error);
    expect(refused.errors?.[2]).toEqual({ code: 'input', where: 'balloon.film_thickness_m', message: 'balloon.film_thickness_m: must be between 0 m and 0.001 m (got 0.002 m)' });
    // One refused: error alone, as before.
    doc.launch.elevation_m = 1260;
    doc.balloon.film_thickness_m = 2.032e-5;
    const one = ascent.simulate(doc);
    expect(one.ok).toBe(false);
    if (!one.ok) expect(one.errors).toBeUndefined();
  });
});

describe('a flight above its atmosphere', () => {
  // QA: a scenario whose sounding ended at 10.5 km held the air at its top
  // level's temperature up to float, and nothing said so.
  it("says where the flight rose above the sounding's top and what air it flew in there", () => {
    const doc = clone(scenario) as ScenarioDocument & { atmosphere: unknown };
    doc.atmosphere = { kind: 'sounding', levels: [[0, 288.15], [11000, 216.65], [20000, 216.65]], first_level_pressure_Pa: 101325, tropopause: 'wmo' };
    const run = ascent.simulate(doc) as SimulationSuccess;
    expect(run.ok).toBe(true);
    const above = run.summary.above_atmosphere!;
    // 20 km geopotential is 20063 m geometric (r0 = 6356766 m), 65824 ft; 216.65 K is -69.7 °F.
    expect(above.top_m).toBeCloseTo(20063.2, 0);
    expect(above.top_temperature_K).toBe(216.65);
    expect(above.time_s).toBeLessThan(run.summary.time_to_float_s!);
    const said = describeAboveAtmosphere(run.summary, 'si')!;
    expect(said).toMatch(/^The flight rose above its atmosphere's top level, 20063 m, after 1\.\d\d h, and up to 3\d{4} m: the air there is taken at the top level's 216\.7 K \(the seed's VIRON has no rule there: it reads past its table\)\./);
    expect(describeAboveAtmosphere(run.summary, 'imperial')).toMatch(/top level, 65824 ft, .* -69\.\d °F/);
    const standard = ascent.simulate(scenario) as SimulationSuccess;
    expect(standard.summary.above_atmosphere).toBeNull();
    expect(describeAboveAtmosphere(standard.summary, 'si')).toBeNull();
  });
});

describe('a launch-site pressure far from the standard atmosphere at the launch elevation', () => {
  const at = (pressure_Pa: number | undefined, elevation_m = 1260) => {
    const doc = clone(scenario) as ScenarioDocument & { launch: Record<string, unknown> };
    doc.launch = { ...doc.launch, elevation_m, pressure_Pa };
    if (pressure_Pa === undefined) delete doc.launch.pressure_Pa;
    return doc;
  };
  it('the standard pressures', () => {
    expect(usStandard1962Pressure_Pa(0)).toBe(101325);
    expect(usStandard1962Pressure_Pa(11000)).toBeCloseTo(22632, 0);
    expect(usStandard1962Pressure_Pa(20000)).toBeCloseTo(5474.9, 0);
    expect(usStandard1962Pressure_Pa(32000)).toBeCloseTo(868.0, 0);
    expect(usStandard1962Pressure_Pa(geopotentialFromGeometric_m(1260)) / 100).toBeCloseTo(870.8, 1);
  });
  it('warns, naming the rule, and refuses nothing', () => {
    expect(groundPressureNote(at(undefined), 'si')).toBeNull();
    expect(groundPressureNote(at(87000), 'si')).toBeNull();
    // Weather: 5 % off is no warning.
    expect(groundPressureNote(at(87000 * 1.05), 'si')).toBeNull();
    expect(groundPressureNote(at(101325), 'si')).toEqual({
      text: '1013.25 hPa is a sea-level pressure; the 1962 US Standard Atmosphere gives 871 hPa at 1260 m (this is 16 % more, and the page warns beyond 10 %): check that this is the pressure at the launch site, not reduced to sea level (QNH)',
      warning: true,
    });
    expect(groundPressureNote(at(30000), 'si')?.text).toBe(
      'the 1962 US Standard Atmosphere gives 871 hPa at 1260 m; 300 hPa is 66 % less, and the page warns beyond 10 %: check that this is the pressure at the launch site',
    );
    expect(groundPressureNote(at(101325), 'imperial')?.text).toMatch(/^1013\.25 mb is a sea-level pressure; the 1962 US Standard Atmosphere gives 871 mb at 4134 ft \(this is 16 % more/);
    // Just past the threshold: not rounded to it (QA: "10 %" beside "the page warns beyond 10 %").
    const standard = usStandard1962Pressure_Pa(geopotentialFromGeometric_m(1260));
    expect(groundPressureNote(at(standard * 1.104), 'si')?.text).toMatch(/ is 10\.4 % more, and the page warns beyond 10 %/);
    expect(groundPressureNote(at(standard * 0.8996), 'si')?.text).toMatch(/ is 10\.04 % less, and the page warns beyond 10 %/);
    expect(groundPressureNote(at(standard * 1.16), 'si')?.text).toMatch(/ is 16 % more/);
    expect(percentBeyond(10.6, 10)).toBe('11');
    // At sea level, a sea-level pressure is right.
    expect(groundPressureNote(at(101325, 0), 'si')).toBeNull();
    expect(groundPressureNote(at(110000, 0), 'si')).toBeNull();
    // The core takes each of these: the warning blocks nothing.
    for (const p of [30000, 101325, 110000]) expect(ascent.simulate(at(p), { until_s: 60, diagnostics: false }).ok).toBe(true);
  });
});

describe('a link made with a record too large to carry', () => {
  const measured = { source: 'big.csv', time_s: Array.from({ length: 5000 }, (_, i) => i * 10), altitude_m: Array.from({ length: 5000 }, (_, i) => 1260 + i * 5 + Math.sin(i) * 7) };
  const state = { scenario: { title: 'mine' }, measured, units: 'si' as const };
  it('says so in the link, and the page that opens it is told', () => {
    const { hash, measuredIncluded } = encodeShare(state);
    expect(measuredIncluded).toBe(false);
    const decoded = decodeShare(hash);
    expect(decoded).toEqual({ ok: true, state: { scenario: { title: 'mine' }, units: 'si', measured_left_out: { points: 5000, source: 'big.csv' } } });
    // A fresh browser: nothing kept, so the record is said to be left out.
    expect(chooseRestored(hash, null, null).measuredLeftOut).toEqual({ points: 5000, source: 'big.csv' });
    // The sender's own reload brings the record back: nothing to say.
    const kept = { tab: { hash, local: true, measured: { id: 'm1', points: 5000 } }, load: () => measured, idForHash: () => null };
    const mine = chooseRestored(hash, null, null, kept);
    expect(mine.state?.measured).toEqual(measured);
    expect(mine.measuredLeftOut).toBeUndefined();
    // A link that carries its record, or has none, says nothing.
    expect(chooseRestored(encodeShare({ ...state, measured: { time_s: [0, 60], altitude_m: [1260, 1500] } }).hash, null, null).measuredLeftOut).toBeUndefined();
    expect(chooseRestored(encodeShare({ scenario: { title: 'mine' } }).hash, null, null).measuredLeftOut).toBeUndefined();
    // The page's state from the link is the scenario alone; a malformed note in a hand-made link is ignored.
    expect(chooseRestored(hash, null, null).state).toEqual({ scenario: { title: 'mine' }, units: 'si' });
    const odd = `#v1=${LZString.compressToEncodedURIComponent(JSON.stringify({ scenario: { title: 'odd' }, measured_left_out: 'all of it' }))}`;
    expect(decodeShare(odd)).toEqual({ ok: true, state: { scenario: { title: 'odd' } } });
    expect(chooseRestored(odd, null, null).measuredLeftOut).toBeUndefined();
  });
});

describe("a sounding's levels in the scenario", () => {
  const launch = { elevation_m: 1260, latitude_deg: 34.47, longitude_deg: -104.24 };
  const level = (z: number) => ({ geopotential_altitude_m: z, geometric_altitude_m: z, temperature_K: 288.15 - 0.0065 * Math.min(z, 11000) });
  it('says how many it kept, and why, where the log counts them', () => {
    const long: Sounding = { format: 'plain_csv', levels: Array.from({ length: 256 }, (_, i) => level(1000 + i * 100)) };
    const { atmosphere, notes } = soundingForLaunch(long, launch);
    const added = atmosphere.levels.filter(([z]) => z > 1000 + 255 * 100).length;
    expect(notes).toEqual([
      `${atmosphere.levels.length - added} of its 256 levels kept: thinned evenly to fit the 200 levels the page gives the core, the lowest, the top and the coldest always among them; ${added} levels added above its top, blending into the 1962 standard atmosphere within 5 km: ${atmosphere.levels.length} levels in the atmosphere`,
    ]);
    expect(atmosphere.levels.length).toBeLessThanOrEqual(200);
    // A short one is kept whole; what is added above it is said.
    const short = soundingForLaunch({ format: 'plain_csv', levels: Array.from({ length: 5 }, (_, i) => level(1000 + i * 1000)) }, launch);
    expect(short.notes).toEqual([`${short.atmosphere.levels.length - 5} levels added above its top, blending into the 1962 standard atmosphere within 5 km: ${short.atmosphere.levels.length} levels in the atmosphere`]);
    expect(levelsNote(30, 30, 0)).toBeNull();
    expect(levelsNote(30, 30, 1)).toBe('1 level added above its top, blending into the 1962 standard atmosphere within 5 km: 31 levels in the atmosphere');
  });
  const oun = '../shared/data/wyoming-siphon/OUN_72357_2023-05-22_12Z_TEXT-CSV.csv';
  it.skipIf(!existsSync(oun))("QA's Wyoming CSV: 256 levels read, the Atmosphere panel's 199 explained", () => {
    const parsed = parseSounding(readFileSync(oun, 'utf8'), 'OUN.csv');
    expect(parsed.ok).toBe(true);
    if (!parsed.ok) return;
    expect(parsed.sounding.levels).toHaveLength(256);
    const { atmosphere, notes } = soundingForLaunch(parsed.sounding, launch);
    expect(atmosphere.levels).toHaveLength(199);
    expect(notes.at(-1)).toMatch(/^\d+ of its 256 levels kept: thinned evenly .*: 199 levels in the atmosphere$/);
  });
});

describe('the comparison and the inversion in words', () => {
  const example = readFileSync(new URL('../../web/public/examples/measured-flight.csv', import.meta.url), 'utf8');
  const comparison = () => {
    const parsed = ascent.parseMeasured(example, scenario, { file_name: 'measured-flight.csv' });
    if (!parsed.ok) throw new Error(parsed.error.message);
    const compared = ascent.compare(scenario, parsed.result.measured);
    if (!compared.ok) throw new Error(compared.error.message);
    return compared.result;
  };
  it('end each note of the inversion with a full stop', () => {
    expect(sentences(['the model\'s envelope is full at t = 7800 s (float)', null, 'Fit (log_linear, all, 65 points): CD = 0.6, R² = 0.544.'])).toBe(
      "The model's envelope is full at t = 7800 s (float). Fit (log_linear, all, 65 points): CD = 0.6, R² = 0.544.",
    );
    expect(sentences(['Stopped near float (float is near; the drag no longer governs the ascent)', 'Fit (…).'])).toBe(
      'Stopped near float (float is near; the drag no longer governs the ascent). Fit (…).',
    );
    expect(sentences(['Done!', '', undefined, ' spaced '])).toBe('Done! Spaced.');
  });
  it('give the segments and the spans beyond 3× the noise in the units shown', () => {
    const c = comparison();
    expect(c.exceedances.length).toBeGreaterThan(0);
    const si = segmentTable(c, 'si');
    const imperial = segmentTable(c, 'imperial');
    expect(si.head.slice(4)).toEqual(['RMSE (m)', 'Mean error (m)', 'Rate RMSE (m/s)']);
    expect(imperial.head.slice(4)).toEqual(['RMSE (ft)', 'Mean error (ft)', 'Rate RMSE (ft/min)']);
    const s = c.segments[0]!;
    expect(si.rows[0]!.slice(4)).toEqual([s.rmse_altitude_m.toFixed(1), s.mean_altitude_error_m.toFixed(1), s.rmse_ascent_rate_mps.toFixed(3)]);
    expect(imperial.rows[0]!.slice(4)).toEqual([
      (s.rmse_altitude_m / 0.3048).toFixed(0),
      (s.mean_altitude_error_m / 0.3048).toFixed(0),
      ((s.rmse_ascent_rate_mps * 60) / 0.3048).toFixed(1),
    ]);
    const e = c.exceedances[0]!;
    expect(exceedanceText(c, 'si')).toContain(`(max ${e.max_abs_error_m.toFixed(0)} m)`);
    expect(exceedanceText(c, 'imperial')).toContain(`(max ${(e.max_abs_error_m / 0.3048).toFixed(0)} ft)`);
    expect(exceedanceText(c, 'imperial')).not.toMatch(/\d m\)/);
    expect(exceedanceText({ ...c, exceedances: [] }, 'imperial')).toBe('The model stays within 3× the noise everywhere.');
  });
});

describe('controls not carried out, in imperial units', () => {
  it('gives the altitudes in whole feet, as the summary does (QA: "highest 65616.8 ft", "-3.28084 ft")', () => {
    expect(messageInDisplayUnits('the balloon never rose through 40000 m (highest 20000 m)', 'altitude', 'imperial', 0)).toBe('the balloon never rose through 131234 ft (highest 65617 ft)');
    expect(messageInDisplayUnits('below -1 m', 'altitude', 'imperial', 0)).toBe('below -3 ft');
    expect(messageInDisplayUnits('at 0.1 m', 'altitude', 'imperial', 0)).toBe('at 0 ft');
    expect(messageInDisplayUnits('highest 20000 m', 'altitude', 'si', 0)).toBe('highest 20000 m');
    // Without decimals asked for, six digits as before.
    expect(messageInDisplayUnits('highest 20000 m', 'altitude', 'imperial')).toBe('highest 65616.8 ft');
  });
});

// QA: after a large measured upload the status read "ready" (the run
// before's words) between the record's reading and the comparison, and only
// then "running… compare": the engine goes idle between the calls the page
// chains, and each idle put the last outcome back.
describe("the status while an upload's work is under way", () => {
  // The status element and the cancel button, as far as RunStatus uses them.
  function status() {
    const classes = new Set<string>();
    const element = {
      textContent: '',
      dataset: {} as Record<string, string>,
      classList: { toggle: (c: string, on: boolean) => (on ? classes.add(c) : classes.delete(c)), contains: (c: string) => classes.has(c) },
      setAttribute: () => {},
    };
    const cancel = { hidden: true };
    const run = new RunStatus(element as unknown as HTMLElement, cancel as unknown as HTMLButtonElement);
    run.ready('the run before');
    return { run, element, cancel };
  }

  function work() {
    let done!: () => void;
    const promise = new Promise<void>((resolve) => (done = resolve));
    return { promise, done };
  }

  // QA: a diagnosis queued behind another ran under "ready: … — diagnosis:
  // 25 effects ranked", with Cancel beside it.
  it('a side call that ends while another is running keeps "running…" and its note waits', () => {
    const { run, element, cancel } = status();
    run.busy('diagnose');
    run.restore('diagnosis: 25 effects ranked');
    expect(element.textContent).toBe('running… diagnose');
    expect(cancel.hidden).toBe(false);
    run.idle();
    expect(element.textContent).toBe('ready: the run before');
    expect(cancel.hidden).toBe(true);
    run.restore('diagnosis: 25 effects ranked');
    expect(element.textContent).toBe('ready: the run before — diagnosis: 25 effects ranked');
  });

  it('stays "running…" while the engine is idle between the calls, until the run is ready', async () => {
    const { run, element, cancel } = status();
    const upload = work();
    const held = run.during(upload.promise);
    run.busy('parseMeasured');
    run.idle();
    expect(element.textContent).toBe('running… parseMeasured');
    expect(cancel.hidden).toBe(true);
    run.busy('compare');
    run.idle();
    expect(element.textContent).toBe('running… compare');
    run.ready('the new run', { ms: 1 });
    upload.done();
    await held;
    expect(element.textContent).toBe('ready: the new run');
    expect(element.dataset.runCount).toBe('1');
  });

  it('a refused upload, which starts no run, puts the last outcome back when it ends', async () => {
    const { run, element } = status();
    const upload = work();
    const held = run.during(upload.promise);
    run.busy('parseMeasured');
    run.idle();
    expect(element.textContent).toBe('running… parseMeasured');
    upload.done();
    await held;
    expect(element.textContent).toBe('ready: the run before');
  });

  it('an engine call still running when the work ends keeps "running…"', async () => {
    const { run, element } = status();
    const upload = work();
    const held = run.during(upload.promise);
    run.busy('diagnose');
    upload.done();
    await held;
    expect(element.textContent).toBe('running… diagnose');
    run.idle();
    expect(element.textContent).toBe('ready: the run before');
  });
});
