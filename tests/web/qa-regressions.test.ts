// Regressions from the QA pass: axis ranges for flat data (a flight that lands
// at release), the summary of such a flight, the page's own refusals of typed
// values and the ranges they quote (checked against the core), restoring a
// measurement too large for the link, the launch fields a sounding may change,
// and the deck error named by the uploaded file once.
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { loadAscent } from './load-ascent.js';
import { flatRange, isFlatRange, safeRange } from '../../web/src/lib/ranges';
import { describeSummary, describeSun } from '../../web/src/app/status';
import { readNumber } from '../../web/src/app/numbers';
import { numberProblem } from '../../web/src/app/validity';
import { allFields, type NumberField } from '../../web/src/app/fields';
import { chooseRestored } from '../../web/src/app/persistence';
import { encodeShare } from '../../web/src/lib/share';
import { altitudeChart, climbRows, modelEndNote, modelPastEnd, nightSpans, residualChart } from '../../web/src/app/charts';
import { decimalCommaHint, deckErrorLine, fileLine, namedDeck } from '../../web/src/app/uploads';
import { getPath, setPath } from '../../web/src/app/paths';
import { greatCircle_km, launchFromSounding, parseSounding, soundingForLaunch, type Sounding } from '../../web/src/lib/sounding';
import type { Comparison, ScenarioDocument } from '../../web/src/engine/types';
import type { AscentModule, SimulationFailure, SimulationSuccess } from '../../web/src/generated/ascent.mjs';

let ascent: AscentModule;
let scenario: ScenarioDocument;
const clone = <T>(x: T): T => JSON.parse(JSON.stringify(x)) as T;
const SHARED = '../shared/data';

beforeAll(async () => {
  ascent = (await loadAscent()) as AscentModule;
  scenario = ascent.defaultScenario();
});

describe('axis ranges for flat data', () => {
  it('widens a zero-width range and one narrower than a float step can split', () => {
    expect(isFlatRange(0, 0)).toBe(true);
    expect(isFlatRange(1260, 1260.0000000000002)).toBe(true);
    expect(isFlatRange(null, null)).toBe(true);
    expect(isFlatRange(0, 1e-3)).toBe(false);
    expect(isFlatRange(1260, 1261)).toBe(false);
    expect(safeRange(1260, 1260.0000000000002)).toEqual([1134, 1386]);
    expect(safeRange(0, 0)).toEqual([-1, 1]);
    expect(safeRange(0, 2.17)).toBe('default');
    expect(safeRange(null, null)).toBeNull();
    expect(flatRange(-3, -3)).toEqual([-3.3, -2.7]);
  });
  it('widens a log range that rounds to one decade', () => {
    expect(safeRange(1e5, 1e5, true)).toEqual([1e4, 1e6]);
    expect(safeRange(2e5, 2e5, true)).toEqual([2e4, 2e6]);
    expect(safeRange(2e5, 3e5, true)).toBe('default');
    expect(safeRange(1e3, 1e7, true)).toBe('default');
    expect(safeRange(null, null, true)).toBeNull();
  });
  it('the flight that lands at release gives flat series', () => {
    const heavy = clone(scenario);
    setPath(heavy as Record<string, unknown>, 'load.free_lift_fraction', -0.2);
    const run = ascent.simulate(heavy) as SimulationSuccess;
    expect(run.ok).toBe(true);
    const climb = climbRows(run.columns.altitude_m);
    const x = climb.map((i) => run.columns.altitude_m[i]!);
    expect(safeRange(Math.min(...x), Math.max(...x))).not.toBe('default');
    expect(describeSummary(run.summary, 'si', -0.2)).toMatch(/^landed at release, 1260 m: it is too heavy to rise: the free lift is negative \(-20 %\)/);
    expect(describeSummary(run.summary, 'si')).toMatch(/landed at release.*too heavy to rise/);
  });
  it('a flight that floats is described as before', () => {
    const run = ascent.simulate(scenario) as SimulationSuccess;
    // It floats, and comes down in the night before the 8 h stop.
    expect(describeSummary(run.summary, 'si', 0.12)).toMatch(/^float \d+ m after \d\.\d\d h, landed after \d\.\d\d h$/);
  });
  it('says when the sun sets or rises at the balloon, and that a night release time is UTC', () => {
    // The afternoon default: released at 13:48 local solar time, the sun
    // setting for the balloon on its way down, 4.72 h after release.
    const day = ascent.simulate(scenario) as SimulationSuccess;
    expect(describeSun(day.summary, 'si', true)).toMatch(
      /^Released by day, 13:48 local solar time, the sun 49\.6° up; sunset at the balloon after 4\.7\d h, at 2\d{4} m\. The balloon's night is shaded on the plots against time\.$/,
    );
    expect(describeSun(day.summary, 'imperial', true)).toMatch(/sunset at the balloon after 4\.7\d h, at 7\d{4} ft\. /);
    // Its night, from the balloon's sunset to the flight's end, on the plots against time.
    expect(nightSpans(day)).toEqual([{ from: day.summary.sunsets_and_sunrises[0]!.time_s / 3600, to: day.summary.final_time_s / 3600, kind: 'night' }]);
    expect(altitudeChart(day, 'si', {}).spans).toEqual(nightSpans(day));
    // 09:50 UTC typed for a morning launch at 09:50 local: 02:58 local solar time.
    const typedLocal = clone(scenario);
    setPath(typedLocal as Record<string, unknown>, 'launch.time_utc', '2026-09-15T09:50:00Z');
    setPath(typedLocal as Record<string, unknown>, 'integration.stop_time_s', 7200);
    const night = ascent.simulate(typedLocal) as SimulationSuccess;
    expect(describeSun(night.summary, 'si', true)).toBe(
      "Released at night, 02:58 local solar time, the sun 34.0° below the horizon (the release time is UTC); the sun stays down to the flight's end at 2.00 h. The balloon's night is shaded on the plots against time.",
    );
    expect(nightSpans(night)).toEqual([{ from: 0, to: 2, kind: 'night' }]);
    const hour = clone(scenario);
    setPath(hour as Record<string, unknown>, 'integration.stop_time_s', 3600);
    const short = ascent.simulate(hour) as SimulationSuccess;
    expect(nightSpans(short)).toEqual([]);
    expect(describeSun(short.summary, 'si', true)).toBe(
      "Released by day, 13:48 local solar time, the sun 49.6° up; the sun stays up to the flight's end at 1.00 h.",
    );
    expect(describeSun(night.summary, 'si', false)).not.toMatch(/UTC/);
    setPath(typedLocal as Record<string, unknown>, 'integration.stop_time_s', 21600);
    const dawn = ascent.simulate(typedLocal) as SimulationSuccess;
    expect(dawn.summary.sunsets_and_sunrises.map((c) => c.kind)).toEqual(['sunrise']);
    expect(describeSun(dawn.summary, 'si', true)).toMatch(/; sunrise at the balloon after 2\.58 h, at 15\d{3} m\. /);
    const sunrise_h = dawn.summary.sunsets_and_sunrises[0]!.time_s / 3600;
    expect(nightSpans(dawn)).toEqual([{ from: 0, to: sunrise_h, kind: 'night' }]);
  });
  it('a flight that lands before the stop time says when', () => {
    // Found by QA: a short hop (free lift 0) read "no float by 4.42 h", and a
    // valve left open after float read as floating on.
    const hop = clone(scenario);
    setPath(hop as Record<string, unknown>, 'load.free_lift_fraction', 0);
    const run = ascent.simulate(hop) as SimulationSuccess;
    expect(run.summary.termination).toBe('landed');
    expect(describeSummary(run.summary, 'si', 0)).toMatch(/^no float, highest \d+ m, landed after \d+\.\d\d h$/);
    const valve = clone(scenario) as Record<string, unknown>;
    valve.controls = [{ kind: 'valve', at_time_s: 30, duration_s: 86400 }];
    const vented = ascent.simulate(valve) as SimulationSuccess;
    expect(vented.summary.termination).toBe('landed');
    expect(describeSummary(vented.summary, 'si', 0.12)).toMatch(/, landed after \d+\.\d\d h$/);
  });
  it('a flight whose valve lets out its gas says that the gas ran out', () => {
    // QA (random controls): a 4,800 m3 balloon whose valve opens at 6 km for
    // 41 min failed with "the flight state became unphysical" as it fell.
    const small = clone(scenario) as Record<string, unknown>;
    for (const [path, value] of [
      ['balloon.max_volume_m3', 4831], ['balloon.film_thickness_m', 9.08e-6], ['balloon.cap_thickness_m', 9.08e-6],
      ['balloon.duct_area_m2', 3.9], ['load.payload_mass_kg', 32.65], ['load.ballast_mass_kg', 2.51],
      ['load.free_lift_fraction', 0.0342], ['launch.latitude_deg', -10.6], ['launch.longitude_deg', 65.2],
    ] as const)
      setPath(small, path, value);
    small.controls = [{ kind: 'valve', at_altitude_m: 6055, when: 'ascending', duration_s: 2458 }];
    const run = ascent.simulate(small);
    expect(run.ok).toBe(true);
    const flown = run as SimulationSuccess;
    expect(flown.summary.termination).toBe('gas_exhausted');
    expect(flown.summary.events[flown.summary.events.length - 1].kind).toBe('gas_exhausted');
    expect(describeSummary(flown.summary, 'si', 0.0342)).toMatch(/^float 6\d\d\d m after \d\.\d\d h; the gas ran out after \d\.\d\d h, falling through \d+ m$/);
  });
  it('a flight the model fails on says where, for the flight drawn up to there', () => {
    // The page once showed the last good run, faded, and lost the failed
    // flight: now it draws the flight up to the model's failure.
    const steep = clone(scenario) as Record<string, unknown>;
    setPath(steep, 'model.drag', { kind: 'power_sum', terms: [{ coefficient: 1, reynolds_exponent: 2.5, froude_exponent: -1, fractional_volume_exponent: 0.05 }] });
    const run = ascent.simulate(steep);
    expect(run.ok).toBe(false);
    const partial = (run as SimulationFailure).partial as SimulationSuccess;
    expect(partial.summary.termination).toBe('model_error');
    expect(describeSummary(partial.summary, 'si', 0.12)).toMatch(/^no float, highest 1\d\d\d m; the model failed after 7\d s, at 1\d\d\d m: the flight is drawn up to there$/);
    // An input error found partway: the same, in its own words.
    const negative = clone(scenario) as Record<string, unknown>;
    setPath(negative, 'model.drag', { kind: 'power_sum', terms: [{ coefficient: 0.5 }, { coefficient: -1, froude_exponent: 0.5 }] });
    const refused = ascent.simulate(negative) as SimulationFailure;
    expect(refused.error.code).toBe('input');
    expect(describeSummary((refused.partial as SimulationSuccess).summary, 'si', 0.12)).toMatch(
      /^no float, highest 1\d\d\d m; the flight stopped on the input error after 1\d s, at 1\d\d\d m: the flight is drawn up to there$/,
    );
    // With a record: compared up to the failure, and the whole record drawn
    // beside the flight (the comparison holds its first 8 points only).
    const time_s = Array.from({ length: 180 }, (_, i) => 10 * i);
    const measured = { source: 'steep.csv', time_s, altitude_m: time_s.map((t) => 1260 + 5 * t) };
    const compared = ascent.compare(steep as ScenarioDocument, measured);
    expect(compared.ok).toBe(false);
    const comparison = (compared as { partial?: Comparison }).partial as Comparison;
    expect(comparison.metrics.points).toBe(8);
    const chart = altitudeChart(partial, 'si', { comparison, measured });
    expect(chart.tables).toHaveLength(2);
    expect(chart.tables[1]!.series[0]!.label).toBe('Measured');
    expect(chart.tables[1]!.x).toHaveLength(180);
    expect(modelPastEnd(partial, comparison)).toBeNull();
    expect(residualChart(comparison, 'si')!.tables[0]!.x).toHaveLength(8);
    // A flight stopped at 60 s flies, and its comparison flies on to the failure.
    const stopped = clone(steep) as Record<string, unknown>;
    setPath(stopped, 'integration.stop_time_s', 60);
    const short = ascent.simulate(stopped) as SimulationSuccess;
    expect(short.ok).toBe(true);
    expect(modelPastEnd(short, comparison)!.time_s).toEqual([60, 70]);
    expect(modelEndNote(short, comparison)).toMatch(/^The model flight stops at 60 s \(the stop time\); the comparison flies it on to its failure at 7\d s, before the record's end \(dashed\)/);
  });
});

describe("the page's refusals of typed values", () => {
  const payload = allFields.find((f) => f.path === 'load.payload_mass_kg') as NumberField;
  it('tells a number too large from one that is not a number', () => {
    expect(readNumber('1e400')).toEqual({ kind: 'out_of_range', negative: false });
    expect(readNumber('-Infinity')).toEqual({ kind: 'out_of_range', negative: true });
    expect(readNumber('abc')).toEqual({ kind: 'not_a_number' });
    expect(readNumber('  ')).toEqual({ kind: 'empty' });
    expect(readNumber('800')).toEqual({ kind: 'number', value: 800 });
  });
  it('says what the field takes, in the units shown', () => {
    expect(numberProblem(readNumber('1e400'), payload, 'si')).toBe('out of range: beyond the allowed range; enter a number between 0.01 and 50000 kg');
    expect(numberProblem(readNumber('abc'), payload, 'si')).toMatch(/^not a number: enter a number between 0\.01 and 50000 kg$/);
    expect(numberProblem(readNumber(''), payload, 'imperial')).toMatch(/^empty: enter a number between 0\.022\d* and 110231\.\d+ lb$/);
    expect(numberProblem(readNumber('abc'), { quantity: 'mass' }, 'si')).toBe('not a number: enter a finite number');
    // A field without a fixed range says in words what it takes (QA: "enter a finite number" for an empty gore length).
    const gore = allFields.find((f) => f.path === 'balloon.gore_length_m') as NumberField;
    expect(numberProblem(readNumber(''), gore, 'si')).toBe('empty: enter a number: 0 (derived from the other balloon values), or 1 to 1000 m');
    for (const path of ['balloon.design_sigma', 'balloon.cap_length_m', 'balloon.balloon_mass_kg', 'integration.stop_altitude_m'])
      expect((allFields.find((f) => f.path === path) as NumberField).allowed, path).toBeTruthy();
    expect(numberProblem(readNumber('5'), payload, 'si')).toBeNull();
  });
  it("quotes the core's own ranges", () => {
    const ranged = allFields.filter((f): f is NumberField & { range: readonly [number, number] } => f.kind === 'number' && f.range !== undefined);
    expect(ranged.length).toBeGreaterThan(20);
    for (const field of ranged) {
      const [lo, hi] = field.range;
      for (const [value, accepted] of [[lo, true], [hi, true], [lo - Math.max(1e-6, Math.abs(lo) * 0.01), false], [hi + Math.max(1e-6, Math.abs(hi) * 0.01), false]] as const) {
        const doc = clone(scenario);
        setPath(doc as Record<string, unknown>, field.path, value);
        if (field.path.startsWith('launch.greenwich') || field.path.startsWith('launch.declination')) {
          setPath(doc as Record<string, unknown>, 'launch.time_utc', undefined);
          if (getPath(doc, 'launch.greenwich_hour_angle_deg') === undefined) setPath(doc as Record<string, unknown>, 'launch.greenwich_hour_angle_deg', 0);
          if (getPath(doc, 'launch.declination_deg') === undefined) setPath(doc as Record<string, unknown>, 'launch.declination_deg', 0);
        }
        if (field.path !== 'integration.stop_time_s') setPath(doc as Record<string, unknown>, 'integration.stop_time_s', 60);
        const result = ascent.simulate(doc);
        const named = !result.ok && result.error.where === field.path && /between/.test(result.error.message);
        expect(named, `${field.path} = ${value}: ${result.ok ? 'ok' : result.error.message}`).toBe(!accepted);
      }
    }
  });
});

describe('a measurement too large for the link', () => {
  const measured = { time_s: Array.from({ length: 5000 }, (_, i) => i), altitude_m: Array.from({ length: 5000 }, (_, i) => 1260 + i * 5 + Math.sin(i) * 7) };
  it('comes back from the stored state when the hash was written without it', () => {
    const state = { scenario: { title: 'x', load: { payload_mass_kg: 800 } }, measured, units: 'si' as const };
    const { hash, measuredIncluded } = encodeShare(state);
    expect(measuredIncluded).toBe(false);
    const restored = chooseRestored(hash, state, hash);
    expect(restored.measuredFromStorage).toBe(true);
    expect(restored.state?.measured).toEqual(measured);
    // Also when the marker is missing but the scenario is the stored one.
    expect(chooseRestored(hash, state, null).state?.measured).toEqual(measured);
  });
  it("leaves another scenario's link alone", () => {
    const saved = { scenario: { title: 'x' }, measured };
    const other = encodeShare({ scenario: { title: 'y' } }).hash;
    const restored = chooseRestored(other, saved, null);
    expect(restored.state?.measured).toBeUndefined();
    expect(restored.state?.scenario).toEqual({ title: 'y' });
    expect(chooseRestored('', saved, null).state).toEqual(saved);
  });
});

describe('restoring with several tabs and links', () => {
  const measured = { time_s: Array.from({ length: 5000 }, (_, i) => i), altitude_m: Array.from({ length: 5000 }, (_, i) => 1260 + i * 5), source: 'big.csv' };
  const mine = { scenario: { title: 'mine' }, units: 'si' as const };
  const hash = encodeShare({ ...mine, measured }).hash;
  const kept = (ids: Record<string, object>, tab: { hash: string; local: boolean; measured?: { id: string; points: number; source?: string } } | null) => ({
    tab,
    load: (id: string) => ids[id] ?? null,
    idForHash: () => null,
  });
  it("brings this tab's measurement back after another tab saved its own state", () => {
    const otherTab = { scenario: { title: 'other' }, units: 'si' as const };
    const restored = chooseRestored(hash, otherTab, null, kept({ m1: measured }, { hash, local: true, measured: { id: 'm1', points: 5000 } }));
    expect(restored.state).toEqual({ ...mine, measured });
    expect(restored.measuredFromStorage).toBe(true);
    // This tab's own reload is no link opened over the other tab's work.
    expect(restored.replacedWork).toBeUndefined();
  });
  it('says so when the measurement is gone', () => {
    const restored = chooseRestored(hash, null, null, kept({}, { hash, local: true, measured: { id: 'm1', points: 5000, source: 'big.csv' } }));
    expect(restored.state).toEqual(mine);
    expect(restored.measuredMissing).toEqual({ id: 'm1', points: 5000, source: 'big.csv' });
  });
  it('a link opened over other saved work gives that work back, and a link of the same work does not', () => {
    const link = encodeShare({ scenario: { title: 'colleague' } }).hash;
    expect(chooseRestored(link, mine, null).replacedWork).toEqual(mine);
    expect(chooseRestored(encodeShare(mine).hash, mine, null).replacedWork).toBeUndefined();
    // Reloading a tab that shows a link not yet changed offers the work again.
    expect(chooseRestored(link, mine, null, kept({}, { hash: link, local: false })).replacedWork).toEqual(mine);
  });
});

describe('the launch and a sounding', () => {
  const launch = { site: 'Fort Sumner, NM (CSBF)', elevation_m: 1260, latitude_deg: 34.47, longitude_deg: -104.24 };
  const level = (z: number, T: number, p?: number) => ({ geopotential_altitude_m: z, geometric_altitude_m: z, temperature_K: T, ...(p ? { pressure_Pa: p } : {}) });
  const table: Sounding = { format: 'plain_csv', levels: [level(-5000, 320.7, 177762), level(0, 288.15, 101325), level(11000, 216.65, 22632), level(20000, 216.65, 5475)] };
  it('a table without a station never moves the launch, and drops levels below any launch', () => {
    const { launch: l, changes, atmosphere, notes } = soundingForLaunch(table, launch);
    expect(l).toEqual(launch);
    expect(changes).toEqual([]);
    expect(atmosphere.levels[0]).toEqual([0, 288.15]);
    expect(atmosphere.first_level_pressure_Pa).toBe(101325);
    expect(notes[0]).toMatch(/1 level below -500 m/);
    const high = soundingForLaunch({ ...table, levels: table.levels.slice(2) }, launch);
    expect(high.launch.elevation_m).toBe(1260);
  });
  it('keeps the elevation a station sounding covers, moves it when it does not, and names each change', () => {
    // A station 670 km away (Testville, 40.5 N) starting above the launch: the launch moves to it.
    const station: Sounding = { ...table, format: 'wyoming_list', station: '99999 TST', latitude_deg: 40.5, longitude_deg: -105.25, elevation_m: 1619, levels: [level(1619, 295), level(5000, 270), level(20000, 216)] };
    const above = launchFromSounding(station, launch);
    expect(above.launch.elevation_m).toBe(1619);
    expect(above.changes.map((c) => [c.field, c.from, c.to])).toEqual([
      ['launch.elevation_m', 1260, 1619],
      ['launch.latitude_deg', 34.47, 40.5],
      ['launch.longitude_deg', -104.24, -105.25],
      ['launch.site', 'Fort Sumner, NM (CSBF)', "99999 TST (the sounding's station)"],
    ]);
    expect(above.notes).toEqual([]);
    // A station without a name (a Wyoming CSV) is named by its position: the old site's name would be wrong.
    const { station: _name, ...unnamed } = station;
    const moved = launchFromSounding(unnamed, launch);
    expect(moved.launch.site).toBe("station at 40.5, -105.25 (the sounding's station)");
    // Albuquerque, 226 km away, is the launch site's own sounding: the launch
    // stays (it once moved to ABQ), whether the sounding reaches down to it or
    // starts 359 m above it, as ABQ's does.
    const abq = { ...station, station: '72365 ABQ', latitude_deg: 35.04, longitude_deg: -106.62 };
    const covered = launchFromSounding({ ...abq, elevation_m: 1000, levels: [level(1000, 295), level(5000, 270)] }, launch);
    expect(covered.launch).toEqual(launch);
    expect(covered.changes).toEqual([]);
    expect(covered.notes).toEqual([
      "the sounding's station 72365 ABQ is 226 km from the launch site: the launch stays there (a station more than 500 km away, or starting more than 1000 m above the launch, moves it)",
    ]);
    const own = launchFromSounding(abq, launch);
    expect(own.launch).toEqual(launch);
    expect(own.notes[0]).toMatch(/^the sounding's station 72365 ABQ is 226 km from the launch site: the launch stays there, 359 m below the sounding's first level \(its first layer's lapse rate/);
    // A mountain station nearby, more than 1000 m above the launch, moves it.
    const mountain = launchFromSounding({ ...abq, elevation_m: 2400, levels: [level(2400, 290), level(5000, 270)] }, launch);
    expect(mountain.changes.map((c) => c.field)).toEqual(['launch.elevation_m', 'launch.latitude_deg', 'launch.longitude_deg', 'launch.site']);
    // One farther away sounds somewhere else: the launch moves to it, its elevation kept where covered.
    const far = launchFromSounding({ ...station, station: '03808 Camborne', latitude_deg: 50.22, longitude_deg: -5.32, elevation_m: 88, levels: [level(88, 288), level(5000, 260)] }, launch);
    expect(far.changes.map((c) => [c.field, c.to])).toEqual([
      ['launch.latitude_deg', 50.22],
      ['launch.longitude_deg', -5.32],
      ['launch.site', "03808 Camborne (the sounding's station)"],
    ]);
    // The elevation kept is said, with how far above the station's ground it
    // lies (QA: Camborne's moved the launch and kept 1260 m without a word).
    expect(far.notes).toEqual([
      "launch.elevation_m kept at 1260 m, 1172 m above the sounding's first level (88 m): set it to the station's if the balloon is launched there",
    ]);
    expect(greatCircle_km(34.47, -104.24, 35.04, -106.62)).toBeCloseTo(226, 0);
    const pressure = launchFromSounding({ ...table }, { ...launch, pressure_Pa: 87000 }, { first_level_pressure_Pa: 101325 });
    expect(pressure.changes.map((c) => [c.field, c.from, c.to])).toEqual([['launch.pressure_Pa', 87000, undefined]]);
  });
  it.skipIf(!existsSync(`${SHARED}/standard-atmosphere-tables`))('the standard-atmosphere tables keep the 1260 m launch and run', () => {
    for (const f of ['icao1993_doc7488_table_points.csv', 'pdas_us1976_table_-2to86km_2km_SI.csv', 'ussa1976_table1_points_quoted.csv']) {
      const parsed = parseSounding(readFileSync(`${SHARED}/standard-atmosphere-tables/${f}`, 'utf8'), f);
      expect(parsed.ok, f).toBe(true);
      if (!parsed.ok) continue;
      const { atmosphere, launch: l, changes } = soundingForLaunch(parsed.sounding, launch);
      expect(changes, f).toEqual([]);
      const doc = clone(scenario) as Record<string, unknown>;
      doc.atmosphere = atmosphere;
      doc.launch = { ...(doc.launch as object), ...l };
      const result = ascent.simulate(doc as ScenarioDocument, { until_s: 600 });
      expect(result.ok ? 'ok' : result.error.message, f).toBe('ok');
    }
  });
});

// Every sounding under ../shared/data, put in as the page does (soundingForLaunch:
// the launch moves to a station whose sounding does not reach down to it),
// flies the default balloon for 8 hours, through float and, for most, sunset:
// a noisy first layer once ended a flight at sunset (the air under the
// launch, where the sunset ray's air mass is found, colder than 0 K).
const SOUNDING_FOLDERS = ['wyoming-siphon', 'astra-wyoming-camborne', 'sharppy-spc-uwyo', 'igra2-siphon', 'noaa-raob-and-wyoming-hilo'];
describe.skipIf(!existsSync(SHARED))('real soundings fly', () => {
  const files = SOUNDING_FOLDERS.filter((d) => existsSync(`${SHARED}/${d}`)).flatMap((d) =>
    readdirSync(`${SHARED}/${d}`).filter((f) => f !== 'SOURCE.md').map((f) => `${d}/${f}`),
  );
  it.each(files)('%s', (file) => {
    const name = file.split('/').pop()!;
    const parsed = parseSounding(readFileSync(`${SHARED}/${file}`, 'utf8'), name);
    expect(parsed.ok ? 'ok' : parsed.error, file).toBe('ok');
    if (!parsed.ok) return;
    const doc = clone(scenario) as Record<string, unknown>;
    const { atmosphere, launch } = soundingForLaunch(parsed.sounding, doc.launch as Record<string, unknown>);
    doc.atmosphere = atmosphere;
    doc.launch = launch;
    const result = ascent.simulate(doc as ScenarioDocument, { until_s: 28800 });
    expect(result.ok ? 'ok' : result.error.message, file).toBe('ok');
    if (!result.ok) return;
    const { summary, columns } = result as SimulationSuccess;
    expect(summary.reached_float, file).toBe(true);
    const release = Array.from(columns.time_s).findIndex((t) => t >= 0);
    if (columns.solar_elevation_deg[release]! > 0) {
      // By day the envelope fills near 32 km (31.8 to 32.5 km) and the flight lands after sunset.
      expect(summary.envelope_full, file).toBe(true);
      expect(summary.float_altitude_m!, file).toBeGreaterThan(31000);
    } else {
      // At night the gas runs 20 K colder than the air and the 12 % free lift
      // is not enough: the Camborne sounding (the launch moved to 50.2 N,
      // the sun 20 degrees below the horizon) stalls at 17.0 km, above its tropopause.
      expect(summary.max_altitude_m, file).toBeGreaterThan(15000);
    }
  });
});

describe('upload messages', () => {
  it('name the file once', () => {
    expect(fileLine('empty.csv', 'empty.csv is empty')).toBe('empty.csv is empty');
    expect(fileLine('m.csv', 'm.csv: has no usable rows')).toBe('m.csv: has no usable rows');
    expect(fileLine('m.csv', 'not JSON: x')).toBe('m.csv: not JSON: x');
    // Another file's name at the front is not this one's.
    expect(fileLine('m.csv', 'm.csv.bak: x')).toBe('m.csv: m.csv.bak: x');
  });
  it('say that decimals take a point where a decimal comma was refused', () => {
    expect(fileLine('c.csv', 'c.csv: has no usable rows (line 2: no usable altitude ("1254,5"))')).toBe(
      'c.csv: has no usable rows (line 2: no usable altitude ("1254,5")); decimals take a point (1254.5), not a comma',
    );
    expect(decimalCommaHint('line 3: no usable altitude ("1,254")')).toMatch(/decimals take a point \(1\.254\), not a comma, and thousands no separator \(1254\)/);
    expect(decimalCommaHint('line 3: no usable altitude ("abc")')).toBe('');
  });
  it('from the core, for a log with decimal commas', () => {
    const csv = `time_s;altitude_m\n${Array.from({ length: 10 }, (_, i) => `${i * 60};${1254 + i * 300},5`).join('\n')}\n`;
    const parsed = ascent.parseMeasured(csv, ascent.defaultScenario(), { file_name: 'c.csv' });
    expect(parsed.ok).toBe(false);
    if (!parsed.ok) expect(fileLine('c.csv', parsed.error.message)).toMatch(/^c\.csv: has no usable rows .*; decimals take a point \(1254\.5\), not a comma$/);
  });
});

describe('deck errors', () => {
  it('name the uploaded file once', () => {
    expect(deckErrorLine('trunc.fly', { where: 'deck.fly:20', message: 'deck.fly:20: file ends before value 20 AGAS (gas absorption 0/1)' })).toBe(
      'trunc.fly:20: file ends before value 20 AGAS (gas absorption 0/1)',
    );
    expect(deckErrorLine('neg.fly', { where: 'deck.fly:3 GL', message: 'deck.fly:3 GL: gore length, ft must be between 3 and 3000 (got -99999)' })).toBe(
      'neg.fly:3 GL: gore length, ft must be between 3 and 3000 (got -99999)',
    );
    expect(deckErrorLine('a.fly', { where: '', message: 'empty' })).toBe('a.fly: empty');
    expect(deckErrorLine('a.fly', { where: 'companion.rfv:2', message: 'bad' })).toBe('a.fly: companion.rfv:2: bad');
  });
  it('from the core, for a truncated deck', () => {
    const deck = ascent.importDeck('TITLE\n1\n2\n');
    expect(deck.ok).toBe(false);
    if (!deck.ok) expect(deckErrorLine('trunc.fly', deck.error)).toMatch(/^trunc\.fly:\d+: (?!deck\.fly)/);
  });
  it("give the deck's sounding and flight points the uploaded file's name", () => {
    const fly = readFileSync(new URL('../fixtures/oracle/findcd_c.fly', import.meta.url), 'utf8');
    const deck = ascent.importDeck(fly);
    expect(deck.ok).toBe(true);
    if (!deck.ok) return;
    const named = namedDeck(deck.scenario, 'findcd_c.fly') as { atmosphere: { source: string }; measured?: { source: string } };
    expect(named.atmosphere.source).toBe('findcd_c.fly (30-level sounding)');
    if (named.measured) expect(named.measured.source).toBe('findcd_c.fly');
  });
});
