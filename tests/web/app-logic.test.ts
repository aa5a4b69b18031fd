// The page's pure logic: field paths, number parsing, the form's field list
// against the core's default scenario, control and drag edits that the core
// accepts, the charts' data and the measured block split off a deck.
import { beforeAll, describe, expect, it } from 'vitest';
import { loadAscent } from './load-ascent.js';
import { getPath, parsePath, setPath } from '../../web/src/app/paths';
import { flightTime, formatInput, formatWithError, parseNumber } from '../../web/src/app/numbers';
import { allFields } from '../../web/src/app/fields';
import { maxEverySunDelay_s, newControl, rekind, retrigger, sunChoiceOf, triggerOf, withSunChoice, type Control } from '../../web/src/app/controls-editor';
import { convertDrag, termsOf, type DragModel } from '../../web/src/app/drag-editor';
import { climbRows, soundingChart, soundingTemperature_K, trajectoryCsv } from '../../web/src/app/charts';
import { splitMeasured } from '../../web/src/app/uploads';
import type { ScenarioDocument } from '../../web/src/engine/types';
import type { AscentModule, SimulationSuccess } from '../../web/src/generated/ascent.mjs';

let ascent: AscentModule;
let scenario: ScenarioDocument;

beforeAll(async () => {
  ascent = (await loadAscent()) as AscentModule;
  scenario = ascent.defaultScenario();
});

describe('field paths', () => {
  it('splits dots and indices', () => {
    expect(parsePath('controls[0].mass_kg')).toEqual(['controls', 0, 'mass_kg']);
    expect(parsePath('model.drag.terms[12].froude_exponent')).toEqual(['model', 'drag', 'terms', 12, 'froude_exponent']);
    expect(() => parsePath('a[b]')).toThrow();
  });
  it('reads, writes and deletes', () => {
    const doc: Record<string, unknown> = { load: { payload_mass_kg: 800 } };
    expect(getPath(doc, 'load.payload_mass_kg')).toBe(800);
    expect(getPath(doc, 'load.nothing.deeper')).toBeUndefined();
    setPath(doc, 'controls[0].mass_kg', 5);
    expect(doc.controls).toEqual([{ mass_kg: 5 }]);
    setPath(doc, 'load.payload_mass_kg', undefined);
    expect(doc.load).toEqual({});
    setPath(doc, 'controls[0]', undefined);
    expect(doc.controls).toEqual([]);
  });
});

describe('numbers', () => {
  it('accepts numbers only', () => {
    expect(parseNumber(' 12.5 ')).toBe(12.5);
    expect(parseNumber('-3e2')).toBe(-300);
    expect(parseNumber('.5')).toBe(0.5);
    for (const bad of ['', 'fast', '1,5', '12abc', 'Infinity', '1e999']) expect(parseNumber(bad)).toBeNull();
  });
  it('formats without float noise', () => {
    expect(formatInput(0.1 + 0.2)).toBe('0.3');
    expect(formatInput(113267.38636800002)).toBe('113267.39');
    expect(formatInput(2.032e-5)).toBe('0.00002032');
    expect(formatInput(1e-9)).toBe('1e-9');
    expect(formatInput(0)).toBe('0');
  });
});

describe('flight times in words', () => {
  it('are in hours to two decimals, or in whole seconds under 0.1 h', () => {
    // A flight cut short 12 s after release once read "after 0.00 h".
    expect(flightTime(12.0046)).toBe('12 s');
    expect(flightTime(359.4)).toBe('359 s');
    expect(flightTime(360)).toBe('0.10 h');
    expect(flightTime(7790)).toBe('2.16 h');
    expect(flightTime(-600)).toBe('-0.17 h');
  });
});

describe('fitted values with their errors', () => {
  // The cases of tests/core/error_test.cpp: the page writes them as the core does.
  const shown = (value: number, sigma: number) => {
    const s = formatWithError(value, sigma);
    return `${s.value} ± ${s.error}`;
  };
  it('give the error two significant digits and the value its decimal place', () => {
    expect(shown(1.96447, 0.0192661)).toBe('1.964 ± 0.019');
    expect(shown(-1975.3, 20.7669)).toBe('-1975 ± 21');
    expect(shown(7.02757, 0.235863)).toBe('7.03 ± 0.24');
    expect(shown(0.300579, 0.000196982)).toBe('0.30058 ± 0.00020');
    expect(shown(4.990325061972199, 0.00041628704563077763)).toBe('4.99033 ± 0.00042');
    expect(shown(6024.52, 130.4)).toBe('6020 ± 130');
    expect(shown(-31987, 1540)).toBe('-32000 ± 1500');
  });
  it('keep two digits when the rounding carries, and no sign on a zero', () => {
    expect(shown(1.23456, 0.0996)).toBe('1.23 ± 0.10');
    expect(shown(512, 99.7)).toBe('510 ± 100');
    expect(shown(3, 0.995)).toBe('3.0 ± 1.0');
    expect(shown(-0.0004, 0.021)).toBe('0.000 ± 0.021');
    expect(shown(-3, 150)).toBe('0 ± 150');
  });
  it('leave values alone whose errors are outside 1e-9 to 1e6', () => {
    expect(shown(0.002, 5e8)).toBe('0.002 ± 5.0e+8');
    expect(shown(0.5, 0)).toBe('0.5 ± 0');
    expect(shown(2.5, 1e-12)).toBe('2.5 ± 1.0e-12');
    expect(shown(1, Number.NaN)).toBe('1 ± NaN');
  });
});

describe('the form fields', () => {
  it('name fields of the default scenario', () => {
    const missing = allFields.filter((f) => !(f.kind === 'number' && f.optional) && getPath(scenario, f.path) === undefined);
    expect(missing.map((f) => f.path)).toEqual([]);
  });
  it('use each path once', () => {
    const paths = allFields.map((f) => f.path);
    expect(new Set(paths).size).toBe(paths.length);
  });
  it('choose values the core accepts', () => {
    for (const field of allFields) {
      if (field.kind !== 'choice') continue;
      for (const option of field.options) {
        const doc = structuredClone(scenario) as Record<string, unknown>;
        setPath(doc, field.path, option);
        const result = ascent.simulate(doc as ScenarioDocument, { until_s: 60, diagnostics: false });
        expect(result.ok, `${field.path} = ${option}: ${result.ok ? '' : result.error.message}`).toBe(true);
      }
    }
  });
});

describe('controls and drag edits', () => {
  const runs = (doc: ScenarioDocument) => {
    const result = ascent.simulate(doc, { until_s: 600, diagnostics: false });
    return result.ok ? 'ok' : result.error.message;
  };
  it('build controls the core reads', () => {
    const ballast = newControl('ballast');
    const valve = rekind(ballast, 'valve');
    const byAltitude = retrigger(valve, 'altitude');
    expect(valve).toEqual({ kind: 'valve', at_time_s: 3600, duration_s: 300 });
    expect(byAltitude).toEqual({ kind: 'valve', at_altitude_m: 20000, when: 'ascending', duration_s: 300 });
    expect(retrigger(byAltitude, 'time')).toEqual({ kind: 'valve', at_time_s: 3600, duration_s: 300 });
    const atSunset = retrigger(byAltitude, 'sun');
    expect(atSunset).toEqual({ kind: 'valve', at_sun: 'sunset', delay_s: 0, duration_s: 300 });
    expect(triggerOf(atSunset)).toBe('sun');
    expect(rekind({ ...atSunset, delay_s: 900 }, 'ballast')).toEqual({ kind: 'ballast', at_sun: 'sunset', delay_s: 900, mass_kg: 20, rate_kgps: 0.5 });
    expect(retrigger(atSunset, 'altitude')).toEqual({ kind: 'valve', at_altitude_m: 20000, when: 'ascending', duration_s: 300 });
    for (const control of [ballast, valve, byAltitude, rekind(byAltitude, 'ballast'), atSunset, rekind(atSunset, 'ballast')])
      expect(runs({ ...scenario, controls: [control] })).toBe('ok');
  });
  it('drops ballast at the balloon\'s sunset, or a delay after it, through the WASM core', () => {
    const drop = (delay_s: number) => ({ kind: 'ballast' as const, at_sun: 'sunset' as const, delay_s, mass_kg: 60, rate_kgps: 0.5 });
    const fly = (controls: Control[]) => {
      const result = ascent.simulate({ ...scenario, controls, integration: { ...(scenario.integration as object), stop_time_s: 28800 } }, { diagnostics: false });
      if (!result.ok) throw new Error(result.error.message);
      return result;
    };
    const plain = fly([]);
    const sunset = plain.summary.sunsets_and_sunrises[0];
    expect(sunset.kind).toBe('sunset');
    for (const delay_s of [0, 1800]) {
      const r = fly([drop(delay_s)]);
      const start = r.summary.events.find((e) => e.kind === 'ballast_start');
      expect(start?.time_s).toBeCloseTo(sunset.time_s + delay_s, 2);
      expect(start?.description).toContain(delay_s ? "1800 s after the balloon's sunset" : "at the balloon's sunset");
      expect(r.summary.ballast_used_kg).toBeCloseTo(60, 6);
    }
    const refused = ascent.simulate({ ...scenario, controls: [{ ...drop(0), delay_s: 90000 }] }, { until_s: 60 });
    expect(refused.ok).toBe(false);
    if (!refused.ok) expect(refused.error.where).toBe('controls[0].delay_s');
  });
  it('drops ballast at each of the balloon\'s sunsets of a two-day flight', () => {
    const once: Control = { kind: 'ballast', at_sun: 'sunset', delay_s: 0, mass_kg: 75, rate_kgps: 0.5 };
    const each = withSunChoice(once, 'every sunset');
    expect(each).toEqual({ ...once, every: true });
    expect(sunChoiceOf(each)).toBe('every sunset');
    expect(withSunChoice(each, 'sunrise')).toEqual({ ...once, at_sun: 'sunrise' });
    expect(sunChoiceOf(withSunChoice(each, 'every sunrise'))).toBe('every sunrise');
    // Leaving the sun drops "every"; a new kind keeps it.
    expect(retrigger(each, 'time')).toEqual({ kind: 'ballast', at_time_s: 3600, mass_kg: 75, rate_kgps: 0.5 });
    expect(rekind(each, 'valve')).toEqual({ kind: 'valve', at_sun: 'sunset', every: true, delay_s: 0, duration_s: 300 });
    const result = ascent.simulate({ ...scenario, controls: [each], integration: { ...(scenario.integration as object), stop_time_s: 34 * 3600 } }, { diagnostics: false });
    if (!result.ok) throw new Error(result.error.message);
    const sunsets = result.summary.sunsets_and_sunrises.filter((c) => c.kind === 'sunset');
    const starts = result.summary.events.filter((e) => e.kind === 'ballast_start');
    expect(sunsets.length).toBe(2);
    expect(starts.map((e) => e.description)).toEqual(["drop 75 kg at 0.5 kg/s (at the balloon's 1st sunset)", "drop 75 kg at 0.5 kg/s (at the balloon's 2nd sunset)"]);
    starts.forEach((e, k) => expect(e.time_s).toBeCloseTo(sunsets[k]!.time_s, 2));
    // Half a day after each at most, as the cell's range says.
    const late = ascent.simulate({ ...scenario, controls: [{ ...each, delay_s: maxEverySunDelay_s + 1 }] }, { until_s: 60 });
    expect(late.ok).toBe(false);
    if (!late.ok) {
      expect(late.error.where).toBe('controls[0].delay_s');
      expect(late.error.message).toContain(String(maxEverySunDelay_s));
    }
  });
  it('converts drag models', () => {
    const constant: DragModel = { kind: 'constant', drag_coefficient: 0.6 };
    const sum = convertDrag(constant, 'power_sum');
    expect(sum).toEqual({ kind: 'power_sum', terms: [{ coefficient: 0.6 }] });
    expect(convertDrag(sum, 'constant')).toEqual(constant);
    for (const drag of [constant, sum, convertDrag(sum, 'sphere')]) {
      const doc = structuredClone(scenario) as Record<string, unknown>;
      setPath(doc, 'model.drag', drag);
      expect(runs(doc as ScenarioDocument)).toBe('ok');
    }
  });
  it('converts a malformed power sum (terms not a list, a null term) without throwing', () => {
    const notList = { kind: 'power_sum', terms: 5 } as unknown as DragModel;
    expect(convertDrag(notList, 'constant')).toEqual({ kind: 'constant', drag_coefficient: 0.6 });
    expect(convertDrag(notList, 'power_sum')).toEqual({ kind: 'power_sum', terms: [{ coefficient: 0.6 }] });
    expect(convertDrag({ kind: 'power_sum', terms: [null] } as unknown as DragModel, 'constant')).toEqual({ kind: 'constant', drag_coefficient: 0.6 });
    expect(termsOf(notList)).toEqual([]);
  });
});

describe('chart data', () => {
  it('keeps the climb rising', () => {
    expect(climbRows([1, 3, 2, 3, 5, 4])).toEqual([0, 1, 4]);
  });
  it('writes the trajectory with a header', () => {
    const run = ascent.simulate(scenario, { until_s: 120 }) as SimulationSuccess;
    const lines = trajectoryCsv(run).trim().split('\n');
    expect(lines[0].split(',')[0]).toBe('time_s');
    expect(lines.length).toBe(run.columns.time_s.length + 1);
    expect(lines[1].split(',').length).toBe(lines[0].split(',').length);
  });
  it('names the SI trajectory columns as the CLI does, and the imperial ones by their units', () => {
    const run = ascent.simulate(scenario, { until_s: 120 }) as SimulationSuccess;
    // The CLI's columns are the core's channel ids (tests/web/wasm.test.js checks them against the binary):
    // "velocity_mps (m/s)" and six more once carried their unit twice.
    const si = trajectoryCsv(run).trim().split('\n');
    expect(si[0]).toBe(run.channels.map((c) => c.id).join(','));
    for (const name of ['velocity_mps', 'air_density_kgpm3', 'gas_density_kgpm3', 'direct_solar_Wpm2', 'duct_flow_m3ps', 'valve_flow_m3ps', 'vertical_air_velocity_mps'])
      expect(si[0].split(',')).toContain(name);
    const imperial = trajectoryCsv(run, 'imperial').trim().split('\n');
    const names = imperial[0].split(',');
    expect(names.slice(0, 8)).toEqual(['time_s', 'phase', 'altitude_ft', 'velocity_ftpmin', 'gas_temperature_F', 'film_temperature_F', 'air_temperature_F', 'superheat_F']);
    for (const name of ['volume_ft3', 'gas_mass_lb', 'air_pressure_mb', 'air_density_lbpft3', 'cross_section_ft2', 'duct_flow_ft3ps', 'q1_W', 'direct_solar_Wpm2', 'drag_N', 'solar_elevation_deg'])
      expect(names).toContain(name);
    // Every name says its unit: none is left with an SI suffix, none is repeated.
    expect(names.filter((n) => /_(m|mps|K|m2|m3|m3ps|kg|Pa|kgpm3)$/.test(n))).toEqual([]);
    expect(new Set(names).size).toBe(names.length);
    const row = (lines: string[], name: string, i: number) => Number(lines[i].split(',')[lines[0].split(',').indexOf(name)]);
    const last = imperial.length - 1;
    expect(row(imperial, 'altitude_ft', last)).toBeCloseTo(row(si, 'altitude_m', last) / 0.3048, 6);
    expect(row(imperial, 'velocity_ftpmin', last)).toBeCloseTo((row(si, 'velocity_mps', last) / 0.3048) * 60, 6);
    expect(row(imperial, 'air_temperature_F', last)).toBeCloseTo((row(si, 'air_temperature_K', last) - 273.15) * 1.8 + 32, 6);
    expect(row(imperial, 'superheat_F', last)).toBeCloseTo(row(si, 'superheat_K', last) * 1.8, 6);
    expect(row(imperial, 'gas_mass_lb', last)).toBeCloseTo(row(si, 'gas_mass_kg', last) / 0.45359237, 6);
    expect(row(imperial, 'air_pressure_mb', last)).toBeCloseTo(row(si, 'air_pressure_Pa', last) / 100, 6);
  });
  it('gives the sounding chart a rising x axis', () => {
    const spec = soundingChart([[1000, 290], [5000, 260], [20000, 216.65]], 'imperial');
    const x = Array.from(spec.tables[0].x);
    expect(x.every((v, i) => i === 0 || v > x[i - 1])).toBe(true);
    expect(spec.tables[0].series.map((s) => s.label)).toEqual(['Standard 1962', 'Sounding']);
    expect(spec.xLabel).toMatch(/ft/);
  });
  it('gives the sounding a value at every grid height it spans, linear between its levels (QA: its hover read "–" between them)', () => {
    const levels: [number, number][] = [[5000, 260], [1000, 290], [20000, 216.65]];
    const spec = soundingChart(levels, 'si');
    const x = Array.from(spec.tables[0].x);
    const sounding = spec.tables[0].series[1].values;
    x.forEach((z, i) => expect(sounding[i] === null, String(z)).toBe(z < 1000 || z > 20000));
    expect(soundingTemperature_K([[1000, 290], [5000, 260]], 3000)).toBeCloseTo(275, 12);
    expect(soundingTemperature_K([[1000, 290], [5000, 260]], 5000)).toBe(260);
    expect(soundingTemperature_K([[1000, 290], [5000, 260]], 999)).toBeNull();
    expect(soundingTemperature_K([[1000, 290]], 1000)).toBe(290);
  });
});

describe('uploads', () => {
  it('split the measured block off a scenario', () => {
    const measured = { time_s: [0, 60], altitude_m: [1000, 1200] };
    const { scenario: rest, measured: split } = splitMeasured({ ...scenario, measured } as ScenarioDocument);
    expect(split).toEqual(measured);
    expect('measured' in rest).toBe(false);
  });
});
