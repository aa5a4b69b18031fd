// The flight's timeline under the summary and the commands marked on the
// altitude plot (web/src/app/events.ts), from flights of the WASM core.
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { loadAscent } from './load-ascent.js';
import { commandMarks, eventRows, whenAndWhere } from '../../web/src/app/events';
import { boundWords, progressWords } from '../../web/src/app/analysis';
import { altitudeChart } from '../../web/src/app/charts';
import type { ScenarioDocument } from '../../web/src/engine/types';
import type { AscentModule, FlightSummary, SimulationSuccess } from '../../web/src/generated/ascent.mjs';

let ascent: AscentModule;
let scenario: ScenarioDocument;

beforeAll(async () => {
  ascent = (await loadAscent()) as AscentModule;
  scenario = ascent.defaultScenario();
});

function fly(controls: unknown[], stop_time_s = 28800): SimulationSuccess {
  const doc = { ...scenario, controls, integration: { ...(scenario.integration as object), stop_time_s } };
  const result = ascent.simulate(doc, { diagnostics: false });
  if (!result.ok) throw new Error(result.error.message);
  return result;
}

describe('the flight events', () => {
  it('list release, fill, the float in one row, the sunset, the drop and the end, in time order', () => {
    const run = fly([{ kind: 'ballast', at_sun: 'sunset', delay_s: 1800, mass_kg: 60, rate_kgps: 0.5 }]);
    const rows = eventRows(run.summary, 'si');
    expect(rows.map((r) => r.kind)).toEqual(['release', 'full', 'oscillation', 'slack', 'sunset', 'ballast_start', 'ballast_end', 'stop_time']);
    for (let k = 1; k < rows.length; ++k) expect(rows[k]!.time_s).toBeGreaterThanOrEqual(rows[k - 1]!.time_s);
    // Every fill and slack of the float is in the three rows: the first, the run, the last.
    const toggles = run.summary.events.filter((e) => e.kind === 'full' || e.kind === 'slack');
    const run_ = rows[2]!;
    expect(run_.text).toBe(`Envelope slack and full in turn, ${toggles.length - 2} times (the float's oscillation)`);
    expect(run_.time_s).toBe(toggles[1]!.time_s);
    expect(run_.to_time_s).toBe(toggles[toggles.length - 2]!.time_s);
    const [when, where] = whenAndWhere(run_, 'si');
    expect(when).toMatch(/^2\.\d\d h to 2\.\d\d h$/);
    expect(where).toMatch(/^32\d{3} to 32\d{3} m$/);
    const sunset = run.summary.sunsets_and_sunrises[0]!;
    expect(rows[4]).toMatchObject({ time_s: sunset.time_s, altitude_m: sunset.altitude_m, text: 'Sunset at the balloon: its direct sunlight ends' });
    expect(rows[5]!.text).toBe("Ballast drop starts: drop 60 kg at 0.5 kg/s (1800 s after the balloon's sunset)");
    expect(whenAndWhere(rows[5]!, 'si')[0]).toBe('5.22 h');
    // In imperial units, the drop's amounts and the altitudes.
    const imperial = eventRows(run.summary, 'imperial');
    expect(imperial[5]!.text).toBe("Ballast drop starts: drop 132.277 lb at 1.10231 lb/s (1800 s after the balloon's sunset)");
    expect(whenAndWhere(imperial[4]!, 'imperial')[1]).toBe(`${(sunset.altitude_m / 0.3048).toFixed(0)} ft`);
    expect(whenAndWhere(rows[0]!, 'si')).toEqual(['0 s', '1260 m']);
  });

  it('keep a short run of fills and slacks row by row', () => {
    const summary = {
      events: [
        { kind: 'release', time_s: 0, altitude_m: 1260 },
        { kind: 'full', time_s: 7790, altitude_m: 32113 },
        { kind: 'slack', time_s: 9136, altitude_m: 32399 },
        { kind: 'full', time_s: 9185, altitude_m: 32390 },
        { kind: 'slack', time_s: 9329, altitude_m: 32404 },
        { kind: 'stop_time', time_s: 10800, altitude_m: 32380 },
      ],
      float_oscillations: [],
      sunsets_and_sunrises: [],
    } as unknown as FlightSummary;
    expect(eventRows(summary, 'si').map((r) => r.kind)).toEqual(['release', 'full', 'slack', 'full', 'slack', 'stop_time']);
  });

  it('mark each drop and valve opening on the altitude plot, in the units shown', () => {
    const run = fly([
      { kind: 'ballast', at_time_s: 3600, mass_kg: 20, rate_kgps: 0.5 },
      { kind: 'valve', at_sun: 'sunset', duration_s: 60 },
    ]);
    const sunset = run.summary.sunsets_and_sunrises[0]!;
    expect(commandMarks(run.summary, 'si')).toEqual([
      { at: 1, label: 'ballast 20 kg' },
      { at: sunset.time_s / 3600, label: 'valve' },
    ]);
    expect(commandMarks(run.summary, 'imperial')[0]!.label).toBe('ballast 44.1 lb');
    expect(altitudeChart(run, 'si', {}).marks).toEqual(commandMarks(run.summary, 'si'));
    expect(commandMarks(fly([], 10800).summary, 'si')).toEqual([]);
  });

  it('mark a drop with what it lets go when less is left than it asks', () => {
    const ballast = (scenario.load as { ballast_mass_kg: number }).ballast_mass_kg;
    const run = fly([
      { kind: 'ballast', at_time_s: 3600, mass_kg: ballast - 10, rate_kgps: 0.5 },
      { kind: 'ballast', at_time_s: 7200, mass_kg: 30, rate_kgps: 0.5 },
    ], 10800);
    const starts = run.summary.events.filter((e) => e.kind === 'ballast_start');
    expect(starts[1]!.description).toContain('(only 10 kg left: all of it)');
    expect(starts[1]!.drop_kg).toBeCloseTo(10, 6);
    expect(commandMarks(run.summary, 'si').map((m) => m.label)).toEqual([`ballast ${Number((ballast - 10).toPrecision(3))} kg`, 'ballast 10 kg']);
  });

  it('show the core\'s oscillation runs, and the events between them row by row', () => {
    const run = fly([{ kind: 'valve', at_time_s: 9600, duration_s: 30 }], 14400);
    const runs = run.summary.float_oscillations;
    const rows = eventRows(run.summary, 'si');
    const shown = rows.filter((r) => r.kind === 'oscillation');
    expect(shown.map((r) => [r.time_s, r.to_time_s, r.altitude_m, r.to_altitude_m])).toEqual(runs.map((o) => [o.time_s, o.to_time_s, o.lowest_m, o.highest_m]));
    // Every event is in the rows but the runs' own, and nothing twice.
    const inRuns = runs.reduce((n, o) => n + o.count, 0);
    const crossings = run.summary.sunsets_and_sunrises.length;
    expect(rows.length).toBe(run.summary.events.length - inRuns + runs.length + crossings);
  });

  it('put the balloon\'s sunrise before the drop made at it', () => {
    const night = { ...scenario, launch: { ...(scenario.launch as object), time_utc: '2026-09-15T09:50:00Z' } };
    const doc = { ...night, controls: [{ kind: 'ballast', at_sun: 'sunrise', mass_kg: 20 }], integration: { ...(scenario.integration as object), stop_time_s: 14400 } };
    const result = ascent.simulate(doc, { diagnostics: false });
    if (!result.ok) throw new Error(result.error.message);
    const kinds = eventRows(result.summary, 'si').map((r) => r.kind);
    expect(kinds.slice(0, 4)).toEqual(['release', 'sunrise', 'ballast_start', 'ballast_end']);
    expect(eventRows(result.summary, 'si')[2]!.text).toBe("Ballast drop starts: drop 20 kg at 0.5 kg/s (at the balloon's sunrise)");
  });
});

describe('a drop at the balloon\'s sunset, found by the diagnosis', () => {
  it('comes with the control at the sun that describes it, which flies the same drop', () => {
    // tests/fixtures/e2e/sunset-drop.csv: 60 kg dropped 120 s after the default's sunset (its making in 43-sunset-drop-control.mjs).
    const csv = readFileSync(new URL('../fixtures/e2e/sunset-drop.csv', import.meta.url), 'utf8');
    const parsed = ascent.parseMeasured(csv, scenario, { file_name: 'sunset-drop.csv' });
    if (!parsed.ok) throw new Error(parsed.error.message);
    const diagnosed = ascent.diagnose(scenario, parsed.result.measured, { effects: ['ballast_drop', 'drag.scale'], try_pairs: false });
    if (!diagnosed.ok) throw new Error(diagnosed.error.message);
    const drop = diagnosed.result.effects.find((e) => e.id === 'ballast_drop')!;
    const drag = diagnosed.result.effects.find((e) => e.id === 'drag.scale')!;
    expect(drag.sun_control).toBeNull();
    const control = drop.sun_control!;
    expect(control).toMatchObject({ kind: 'ballast', at_sun: 'sunset' });
    expect(control.delay_s).toBeGreaterThan(60);
    expect(control.delay_s).toBeLessThan(180);
    expect(control.mass_kg).toBeCloseTo(60, 0);
    const quoted = /which a control at the sun describes: (\{[^}]*\})\.$/.exec(drop.reason);
    expect(quoted, drop.reason).not.toBeNull();
    expect(JSON.parse(quoted![1]!)).toEqual(control);
    // In the controls, the drop starts where the fit put it.
    const flown = fly([control], 21600);
    const start = flown.summary.events.find((e) => e.kind === 'ballast_start')!;
    expect(Math.abs(start.time_s - drop.params.drop_time_s!.value)).toBeLessThan(1);
  });

  it('of all the ballast is fitted whole, and a free lift just beyond its range is held back by little', () => {
    // 10 m of noise (a fixed pseudo-random sequence, uniform) on a flight of the truth, from its release.
    const noisy = (truth: ScenarioDocument, stop_time_s: number, interval_s: number, name: string) => {
      const real = ascent.simulate({ ...truth, integration: { ...(scenario.integration as object), stop_time_s } }, { diagnostics: false, sample_interval_s: interval_s });
      if (!real.ok) throw new Error(real.error.message);
      let seed = 7;
      const noise = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648 - 0.5) * 2 * Math.sqrt(3) * 10;
      const t = real.columns.time_s!, z = real.columns.altitude_m!;
      // From release on: the rows before it, on the pad, would leave the reader to find the release.
      const rows = Array.from(t, (ts, i) => [ts, z[i]!] as const).filter(([ts]) => ts >= 0);
      const csv = ['time_s,altitude_m', ...rows.map(([ts, zs]) => `${ts},${(zs + noise()).toFixed(2)}`)].join('\n');
      const parsed = ascent.parseMeasured(csv, scenario, { file_name: name });
      if (!parsed.ok) throw new Error(parsed.error.message);
      const nominal = { ...scenario, integration: { ...(scenario.integration as object), stop_time_s } };
      return { nominal, measured: parsed.result.measured };
    };
    // 12 h, all 150 kg dropped 120 s after the sunset: the nominal flight lands, the record floats on.
    const dropped = { ...scenario, model: { ...(scenario.model as object), effects: [{ id: 'ballast_drop', params: { drop_mass_kg: 150, drop_time_s: 17137 } }] } };
    expect(fly([], 43200).summary.termination).toBe('landed');
    const all = noisy(dropped, 43200, 60, 'all-ballast.csv');
    const diagnosed = ascent.diagnose(all.nominal, all.measured, { effects: ['ballast_drop'], try_pairs: false });
    if (!diagnosed.ok) throw new Error(diagnosed.error.message);
    const drop = diagnosed.result.effects[0]!;
    expect(drop.explains_residual).toBe(true);
    expect(drop.params.drop_mass_kg!.value).toBeCloseTo(150, 1);
    expect(drop.params.drop_mass_kg!.bound_stops_fit).not.toBe(true);
    expect(drop.params.drop_time_s!.bound_stops_fit).toBeNull();
    expect(drop.reason).not.toContain('may not be the cause');
    // 90 min, a free lift 0.0001 beyond the free-lift change's range (0.5).
    const lifted = { ...scenario, load: { ...(scenario.load as object), free_lift_fraction: 0.12 + 0.5001 } };
    const lift = noisy(lifted, 5400, 36, 'lifted.csv');
    const fitted = ascent.diagnose(lift.nominal, lift.measured, { effects: ['free_lift'], try_pairs: false });
    if (!fitted.ok) throw new Error(fitted.error.message);
    const effect = fitted.result.effects[0]!;
    const change = effect.params.free_lift_change!;
    expect(change).toMatchObject({ value: 0.5, at_bound: 'upper', bound_stops_fit: false, sigma: null });
    expect(effect.reason).toContain('free_lift_change = 0.5 (at the upper bound of its range; beyond it the rmse would fall by less than 5 %)');
    expect(effect.reason).not.toContain('may not be the cause');
    expect(boundWords(change)).toBe(' (at the upper bound of its range, which holds the fit back by little)');
    expect(boundWords({ at_bound: 'lower', bound_stops_fit: true })).toBe(' (at the lower bound of its range)');
    expect(boundWords(drop.params.drop_time_s!)).toBe('');
  });

  it('says how far a diagnosis has come', () => {
    expect(progressWords({ stage: 'single effects', done: 12, total: 31 })).toBe(
      'Fitting every catalog effect to the measurement: 12 of 31 single effects fitted…',
    );
    expect(progressWords({ stage: 'pairs', done: 3, total: 16 })).toBe(
      'Fitting every catalog effect to the measurement: the single effects fitted; pairs of effects, 3 of 16 tried so far…',
    );
  });
});
