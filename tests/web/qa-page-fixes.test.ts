// Regressions from the page's QA pass on typed values and the status: a
// number whose conversion to SI overflows (1e308 hPa), the allowed values
// the page states for fields without one fixed range (checked against the
// core), and the status while a call is still queued after a diagnosis.
import { beforeAll, describe, expect, it } from 'vitest';
import { loadAscent } from './load-ascent.js';
import { controlAltitudeRange_m } from '../../web/src/app/controls-editor';
import { allFields, type AllowedWords, type NumberField } from '../../web/src/app/fields';
import { getPath, setPath } from '../../web/src/app/paths';
import { numberProblem, readInUnits } from '../../web/src/app/validity';
import { QUANTITIES, unit } from '../../web/src/lib/units';
import type { ScenarioDocument } from '../../web/src/engine/types';
import type { AscentModule } from '../../web/src/generated/ascent.mjs';

let ascent: AscentModule;
let scenario: ScenarioDocument;
const clone = <T>(x: T): T => JSON.parse(JSON.stringify(x)) as T;
const field = (path: string) => allFields.find((f) => f.path === path) as NumberField;

beforeAll(async () => {
  ascent = (await loadAscent()) as AscentModule;
  scenario = ascent.defaultScenario();
});

describe('a typed number whose conversion to SI overflows', () => {
  const pressure = field('launch.pressure_Pa');
  it('is out of range, as 1e400 is (QA: 1e308 hPa ran as an empty ground pressure)', () => {
    for (const units of ['si', 'imperial'] as const) {
      for (const text of ['1e308', '5e306', '1e309']) {
        const read = readInUnits(text, 'pressure', units);
        expect(read, `${text} ${unit('pressure', units).symbol}`).toEqual({ kind: 'out_of_range', negative: false });
      }
      expect(readInUnits('-5e306', 'pressure', units)).toEqual({ kind: 'out_of_range', negative: true });
      expect(readInUnits('1013.25', 'pressure', units)).toEqual({ kind: 'number', value: 101325 });
    }
    expect(numberProblem(readInUnits('1e308', 'pressure', 'si'), pressure, 'si')).toBe('out of range: beyond the allowed range; enter a number between 300 and 1100 hPa, or nothing for the atmosphere\'s pressure at the launch');
    expect(numberProblem(readInUnits('1e308', 'pressure', 'imperial'), pressure, 'imperial')).toBe('out of range: beyond the allowed range; enter a number between 300 and 1100 mb, or nothing for the atmosphere\'s pressure at the launch');
    expect(numberProblem(readInUnits('-5e306', 'pressure', 'si'), pressure, 'si')).toMatch(/^out of range: below the allowed range/);
  });
  it('never reaches the scenario as a value that is not finite, in any quantity or units', () => {
    for (const quantity of QUANTITIES)
      for (const units of ['si', 'imperial'] as const)
        for (const text of ['1.7e308', '-1.7e308', '1e-320']) {
          const read = readInUnits(text, quantity, units);
          if (read.kind === 'number') expect(Number.isFinite(read.value), `${text} ${quantity} ${units}`).toBe(true);
          else expect(read.kind, `${text} ${quantity} ${units}`).toBe('out_of_range');
        }
  });
});

describe('the allowed values of a field without one fixed range', () => {
  it('are stated once, as the core checks them, in the units shown (QA: "0 … or more" for a gore length of which 0.5 m was refused)', () => {
    const said = (path: string, units: 'si' | 'imperial' = 'si') => numberProblem({ kind: 'not_a_number' }, field(path), units);
    expect(said('balloon.gore_length_m')).toBe('not a number: enter a number: 0 (derived from the other balloon values), or 1 to 1000 m');
    expect(said('balloon.gore_length_m', 'imperial')).toBe('not a number: enter a number: 0 (derived from the other balloon values), or 3.2808399 to 3280.8399 ft');
    expect(said('balloon.design_sigma')).toBe('not a number: enter a number: 0 (the natural shape) to 1.25');
    expect(said('balloon.cap_length_m')).toBe('not a number: enter a number: 0 or more, up to 0.7 of the gore length');
    expect(said('balloon.balloon_mass_kg')).toBe('not a number: enter a number: 0 (derived from the other balloon values), or 0.01 to 20000 kg');
    expect(said('integration.stop_altitude_m')).toBe('not a number: enter a number: an altitude above the launch elevation, up to 100000 m, or nothing for none');
    expect(said('integration.stop_altitude_m', 'imperial')).toBe('not a number: enter a number: an altitude above the launch elevation, up to 328083.99 ft, or nothing for none');
  });
  it('are said by a table cell from what it knows when the value is refused, or as any finite number when it knows nothing', () => {
    let ballast = 150;
    const mass = { quantity: 'mass' as const, allowed: (w: AllowedWords) => `above ${w.amount(0)} and at most the ballast on board, ${w.amount(ballast)}` };
    expect(numberProblem({ kind: 'not_a_number' }, mass, 'si')).toBe('not a number: enter a number: above 0 kg and at most the ballast on board, 150 kg');
    ballast = 120;
    expect(numberProblem({ kind: 'empty' }, mass, 'si')).toBe('empty: enter a number: above 0 kg and at most the ballast on board, 120 kg');
    expect(numberProblem({ kind: 'not_a_number' }, { quantity: 'dimensionless', allowed: () => undefined }, 'si')).toBe('not a number: enter a finite number');
  });
  it('are the values the core takes and refuses', () => {
    // A value inside is not refused on its field (another one may be: a 1 m
    // gore cannot hold the default volume); one outside is, by its range.
    const refusal = (values: Record<string, number>, path: string) => {
      const doc = clone(scenario) as Record<string, unknown>;
      for (const [p, v] of Object.entries(values)) setPath(doc, p, v);
      setPath(doc, 'integration.stop_time_s', 60);
      const result = ascent.simulate(doc as ScenarioDocument, { diagnostics: false });
      return result.ok ? null : [...(result.errors ?? []), result.error].find((e) => e.where === path)?.message ?? null;
    };
    const cases: [string, number[], number[], Record<string, number>?][] = [
      ['balloon.gore_length_m', [0, 1, 1000], [0.99, 1001]],
      ['balloon.design_sigma', [0, 1.25], [1.26]],
      ['balloon.cap_length_m', [0, 70], [70.1], { 'balloon.gore_length_m': 100 }],
      ['balloon.balloon_mass_kg', [0, 0.01, 20000], [0.009, 20001]],
      ['integration.stop_altitude_m', [1261, 100000], [100001, 1260]],
    ];
    expect(getPath(scenario, 'launch.elevation_m')).toBe(1260);
    for (const [path, inside, outside, extra = {}] of cases) {
      for (const v of inside) expect(refusal({ ...extra, [path]: v }, path), `${path} = ${v}`).toBeNull();
      for (const v of outside) expect(refusal({ ...extra, [path]: v }, path), `${path} = ${v}`).toMatch(/between|above|at most/);
    }
  });
});

describe("a control's altitude cell", () => {
  it("states the core's range (it said only \"enter a finite number\")", () => {
    const at = (at_altitude_m: number) => {
      const result = ascent.simulate({ ...scenario, controls: [{ kind: 'valve', at_altitude_m, duration_s: 60 }], integration: { stop_time_s: 60 } } as ScenarioDocument, { diagnostics: false });
      return result.ok ? null : result.error.where;
    };
    const [lo, hi] = controlAltitudeRange_m;
    for (const v of [lo, hi]) expect(at(v), String(v)).toBeNull();
    for (const v of [lo - 1, hi + 1]) expect(at(v), String(v)).toBe('controls[0].at_altitude_m');
    expect(numberProblem({ kind: 'not_a_number' }, { quantity: 'altitude', range: controlAltitudeRange_m }, 'imperial')).toBe('not a number: enter a number between -3280.8399 and 328083.99 ft');
  });
});
