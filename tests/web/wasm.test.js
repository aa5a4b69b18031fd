// The WebAssembly core against the native one, and its error results.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { loadAscent } from './load-ascent.js';
import { trajectoryCsv } from '../../web/src/app/charts';

const repository = fileURLToPath(new URL('../../', import.meta.url));
const nativeCli = join(repository, 'build/native/core/ascent');
const oracle = (name) => readFileSync(join(repository, 'tests/fixtures/oracle', name), 'utf8');

// Both builds run the same C++ on IEEE doubles, but with different C
// libraries (glibc natively, musl in wasm) whose exp/pow/sin differ in the
// last bit now and then. Each value must satisfy
//   |a - b| <= 1e-9 * max(|a|, |b|, S)
// over the whole 3 hours, where the floor S is the largest magnitude of the
// column in the native run, so that values passing through zero (ascent rate
// at float, heat flows, drag) are held to a fraction of their column's scale
// rather than of themselves. Two columns take another column's scale:
// superheat (gas less air temperature) the gas temperature's, and the
// overpressure the gas pressure's: the ducts' flow balance settles at a few
// hundredths of a pascal, and a last-bit difference in the heat terms moves
// it by about 1e-9 of its own range (measured 1.3e-9).
// The last bits cannot change a step: the step sizes are rounded to 32 values
// per octave and the Jacobian is formed with differences of 3e-6 of each
// component, so that its rounding noise (a few 1e-11 relative) stays far
// below the integrator's decisions; Rodas4's 100 s ascent steps carry it as
// h^2*dJ*f (with 1e-6 the Froude number drifted by 1.2e-9). Measured worst,
// over float and the full/slack cycles: 3.0e-10 (the velocity as the
// balloon reaches float, 7860 s).
const tolerance = 1e-9;
const scaleColumn = { overpressure_Pa: 'gas_pressure_Pa', superheat_K: 'gas_temperature_K' };

function parseCsv(text) {
  const [header, ...rows] = text.trim().split('\n');
  const ids = header.split(',');
  const columns = Object.fromEntries(ids.map((id) => [id, []]));
  for (const row of rows) row.split(',').forEach((cell, i) => columns[ids[i]].push(Number(cell)));
  return columns;
}

const largestMagnitude = (values) => values.reduce((m, v) => Math.max(m, Math.abs(v)), 0);

// The row where a column departs most from the native one, as a multiple of the tolerance.
function worstMismatch(id, native, wasm) {
  const floor = largestMagnitude(native[scaleColumn[id] ?? id]);
  let worst = { id, row: -1, ratio: 0 };
  native[id].forEach((a, row) => {
    const b = wasm[id][row];
    const scale = Math.max(Math.abs(a), Math.abs(b), floor);
    const ratio = scale === 0 ? 0 : Math.abs(a - b) / scale / tolerance;
    if (!(ratio <= worst.ratio)) worst = { id, row, time_s: native.time_s[row], native: a, wasm: b, ratio };
  });
  return worst;
}

function runNative(args) {
  if (!existsSync(nativeCli))
    throw new Error(`the native CLI ${nativeCli} is missing: build it first (make native, or cmake --preset native && cmake --build --preset native)`);
  return execFileSync(nativeCli, args, { encoding: 'utf8' });
}

let ascent;
beforeAll(async () => {
  ascent = await loadAscent();
});

describe('the default flight', () => {
  it('matches the native CLI in every common column and in the summary', () => {
    const dir = mkdtempSync(join(tmpdir(), 'ascent-wasm-test-'));
    try {
      const scenarioPath = join(dir, 'default.json');
      const csvPath = join(dir, 'default.csv');
      runNative(['example', 'default', '--to', scenarioPath]);
      const nativeSummary = JSON.parse(runNative(['simulate', scenarioPath, '--until', '10800', '--out', csvPath, '--json']));
      const native = parseCsv(readFileSync(csvPath, 'utf8'));
      const scenarioText = readFileSync(scenarioPath, 'utf8');

      expect(ascent.defaultScenario()).toEqual(JSON.parse(scenarioText));
      const result = ascent.simulate(scenarioText, { until_s: 10800 });
      expect(result.ok, JSON.stringify(result.error)).toBe(true);

      // The page's trajectory download in SI has the CLI's header, name for name.
      expect(trajectoryCsv(result).split('\n')[0]).toBe(readFileSync(csvPath, 'utf8').split('\n')[0].trim());
      const common = result.channels.map((c) => c.id).filter((id) => id in native);
      expect(common.length).toBe(Object.keys(native).length);
      expect(result.columns.time_s.length).toBe(native.time_s.length);
      const mismatches = common
        .map((id) => worstMismatch(id, native, result.columns))
        .filter((m) => m.ratio > 1);
      expect(mismatches).toEqual([]);

      expect(result.summary.termination).toBe(nativeSummary.termination);
      expect(result.summary.events.map((e) => e.kind)).toEqual(nativeSummary.events.map((e) => e.kind));
      for (const key of ['time_to_float_s', 'float_altitude_m', 'max_altitude_m', 'final_altitude_m', 'gas_vented_kg'])
        expect(Math.abs(result.summary[key] - nativeSummary[key]), key).toBeLessThanOrEqual(
          tolerance * Math.abs(nativeSummary[key]),
        );
      // The events happen at the same times.
      result.summary.events.forEach((e, i) =>
        expect(Math.abs(e.time_s - nativeSummary.events[i].time_s), e.kind).toBeLessThanOrEqual(
          tolerance * Math.max(1, Math.abs(nativeSummary.events[i].time_s)),
        ),
      );
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });

  it('samples at the given times and leaves out diagnostics when asked', () => {
    const result = ascent.simulate(ascent.defaultScenario(), {
      sample_times_s: [0, 1800, 3600],
      diagnostics: false,
      until_s: 3600,
    });
    expect(result.ok).toBe(true);
    expect(Array.from(result.columns.time_s)).toEqual([0, 1800, 3600]);
    expect(result.columns.air_temperature_K).toBeUndefined();
    expect(result.columns.altitude_m[2]).toBeGreaterThan(result.columns.altitude_m[1]);
  });
});

describe('bad input comes back as a failure result, never as an exception', () => {
  const simulateSafely = (...args) => {
    let result;
    expect(() => {
      result = ascent.simulate(...args);
    }).not.toThrow();
    return result;
  };

  it('names the field of an invalid scenario', () => {
    const scenario = ascent.defaultScenario();
    scenario.balloon.max_volume_m3 = -1;
    const result = simulateSafely(scenario);
    expect(result.ok).toBe(false);
    expect(result.error.code).toBe('input');
    expect(result.error.where).toBe('balloon.max_volume_m3');
    expect(result.error.message).toMatch(/balloon\.max_volume_m3/);
  });

  it('returns the flight up to a model failure with the failure', () => {
    // A drag that pins the balloon at VL: the event storm 75 s after release
    // (flight_test's AFlightTheModelFailsOnKeepsItsRowsUpToTheFailure).
    const scenario = ascent.defaultScenario();
    scenario.model.drag = { kind: 'power_sum', terms: [{ coefficient: 1, reynolds_exponent: 2.5, froude_exponent: -1, fractional_volume_exponent: 0.05 }] };
    scenario.integration.stop_time_s = 900;
    const result = simulateSafely(scenario);
    expect(result.ok).toBe(false);
    expect(result.error.code).toBe('model');
    expect(result.error.message).toMatch(/model\.drag/);
    const partial = result.partial;
    expect(partial.ok).toBe(true);
    expect(partial.summary.termination).toBe('model_error');
    const t = partial.columns.time_s;
    expect(t[0]).toBe(-scenario.launch.stabilization_s);
    expect(t[t.length - 1]).toBe(partial.summary.final_time_s);
    expect(partial.summary.final_time_s).toBeGreaterThan(60);
    expect(partial.summary.final_time_s).toBeLessThan(80);
    expect(partial.columns.altitude_m[t.length - 1]).toBe(partial.summary.final_altitude_m);
    for (const channel of partial.channels) expect(partial.columns[channel.id].length).toBe(t.length);
    // The rows up to 60 s are the flight's: those of the same flight stopped there.
    scenario.integration.stop_time_s = 60;
    const upto = simulateSafely(scenario);
    expect(upto.ok).toBe(true);
    upto.columns.time_s.forEach((time, i) => {
      expect(t[i]).toBe(time);
      expect(Math.abs(partial.columns.altitude_m[i] - upto.columns.altitude_m[i])).toBeLessThan(1e-3);
    });
  });

  it('returns the flight up to an input error it finds partway', () => {
    // 0.5 - Fr^0.5 goes below zero 12 s after release (flight_test's
    // DragTermsThatFallBelowZeroPartwayKeepTheFlightUpToThere).
    const scenario = ascent.defaultScenario();
    scenario.model.drag = { kind: 'power_sum', terms: [{ coefficient: 0.5 }, { coefficient: -1, froude_exponent: 0.5 }] };
    scenario.integration.stop_time_s = 900;
    const result = simulateSafely(scenario);
    expect(result.ok).toBe(false);
    expect(result.error).toMatchObject({ code: 'input', where: 'model.drag.terms' });
    expect(result.error.message).toMatch(/sum to a negative drag coefficient/);
    const partial = result.partial;
    expect(partial.summary.termination).toBe('input_error');
    const t = partial.columns.time_s;
    expect(t[t.length - 1]).toBe(partial.summary.final_time_s);
    expect(partial.summary.final_time_s).toBeGreaterThan(5);
    expect(partial.summary.final_time_s).toBeLessThan(20);
    // Against a record every 2 s: compared up to there.
    const time_s = Array.from({ length: 300 }, (_, i) => 2 * i);
    const compared = ascent.compare(scenario, { time_s, altitude_m: time_s.map((t) => 1260 + 5 * t) });
    expect(compared.ok).toBe(false);
    expect(compared.error).toMatchObject({ code: 'input', where: 'model.drag.terms' });
    expect(compared.partial.model_failure.code).toBe('input');
    expect(compared.partial.metrics.points + compared.partial.model_failure.points_after).toBe(300);
    expect(compared.partial.notes.at(-1)).toMatch(/^the flight stopped on the input error after 1\d s/);
    // The diagnosis says why it cannot fit the whole record, and names the field.
    const diagnosed = ascent.diagnose(scenario, { time_s, altitude_m: time_s.map((t) => 1260 + 5 * t) });
    expect(diagnosed.error).toMatchObject({ code: 'input', where: 'model.drag.terms' });
    expect(diagnosed.error.message).toMatch(/^model\.drag\.terms: the nominal flight stops on this input error 1\d s after release, before the record's end/);
    // Below zero from the start: no flight to carry.
    scenario.model.drag.terms = [{ coefficient: 0.6 }, { coefficient: -0.7 }];
    const start = simulateSafely(scenario);
    expect(start.error.where).toBe('model.drag.terms');
    expect(start.partial).toBeUndefined();
  });

  it('compares a record with the flight up to a model failure', () => {
    // The same steep drag against a 30-minute record every 10 s: the
    // comparison over the 8 points up to the failure, beside the error.
    const scenario = ascent.defaultScenario();
    scenario.model.drag = { kind: 'power_sum', terms: [{ coefficient: 1, reynolds_exponent: 2.5, froude_exponent: -1, fractional_volume_exponent: 0.05 }] };
    const time_s = Array.from({ length: 180 }, (_, i) => 10 * i);
    const measured = { time_s, altitude_m: time_s.map((t) => 1260 + 5 * t) };
    const compared = ascent.compare(scenario, measured);
    expect(compared.ok).toBe(false);
    expect(compared.error.code).toBe('model');
    expect(compared.error.message).toMatch(/model\.drag/);
    const c = compared.partial;
    expect(c.metrics.points).toBe(8);
    expect(c.series.time_s).toEqual(time_s.slice(0, 8));
    expect(c.model_failure.code).toBe('model');
    expect(c.model_failure.message).toBe(compared.error.message);
    expect(c.model_failure.points_after).toBe(172);
    expect(c.model_failure.time_s).toBeGreaterThan(70);
    expect(c.model_failure.time_s).toBeLessThan(80);
    expect(c.notes.at(-1)).toMatch(/^the model failed after 7\d s, at 1260 m: compared over the 8 points up to there; the record's 172 points after it are not$/);
    // The same record cut at 70 s: flown whole, the same residuals.
    const cut = ascent.compare(scenario, { time_s: time_s.slice(0, 8), altitude_m: measured.altitude_m.slice(0, 8) });
    expect(cut.ok).toBe(true);
    expect(cut.result.model_failure).toBe(null);
    cut.result.series.altitude_error_m.forEach((e, i) => expect(Math.abs(c.series.altitude_error_m[i] - e)).toBeLessThan(0.05));
    // The diagnosis fits the whole record, and says why it cannot.
    const diagnosed = ascent.diagnose(scenario, measured);
    expect(diagnosed.ok).toBe(false);
    expect(diagnosed.error.message).toMatch(/^the nominal model fails 7\d s after release, before the record's end, so no effect can be fitted/);
  });

  it('rejects text that is not JSON', () => {
    const result = simulateSafely('{"format": "ascent-scenario", "balloon": ');
    expect(result).toMatchObject({ ok: false, error: { code: 'input', where: 'document' } });
  });

  it('rejects a scenario that is neither text nor an object', () => {
    expect(simulateSafely(42)).toMatchObject({ ok: false, error: { code: 'input' } });
  });

  it('answers 1,000 randomly mutated scenarios with a result or a named error', () => {
    // A seeded walk over the default scenario: fields deleted, set to values
    // of the wrong type or out of any range, or scaled by 0, -1, 10, 1000...
    // It once found a negative Nusselt factor and a viscosity exponent of 6.8
    // accepted, and ending in "the integrator's step fell below 1e-07 s"
    // before release. Every answer must now be a flight, an input error that
    // names a field, or a model error; never an exception or an internal error.
    let seed = 1985;
    const random = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
    const pick = (values) => values[Math.floor(random() * values.length)];
    const odd = [0, -1, 1e308, -1e308, 1e-308, NaN, Infinity, null, '', 'x', [], {}, true, 3.5, 1e6, -1e6];
    const mutate = (node) => {
      for (const key of Object.keys(node)) {
        const r = random();
        if (r < 0.005) delete node[key];
        else if (r < 0.012) node[key] = pick(odd);
        else if (typeof node[key] === 'number' && r < 0.05) node[key] *= pick([0, -1, 10, 0.1, 1e3, 1e-3]);
        else if (node[key] && typeof node[key] === 'object') mutate(node[key]);
      }
      return node;
    };
    const base = ascent.defaultScenario();
    const answers = { flight: 0, input: 0, model: 0 };
    for (let i = 0; i < 1000; ++i) {
      const result = simulateSafely(mutate(structuredClone(base)), { until_s: 600, diagnostics: false });
      if (result.ok) {
        answers.flight++;
        continue;
      }
      expect(['input', 'model']).toContain(result.error.code);
      if (result.error.code === 'input') expect(result.error.where).not.toBe('');
      else expect(result.error.message).not.toMatch(/step fell below/);
      answers[result.error.code]++;
    }
    // Measured with this seed: 239 flights, 761 input errors, no model error
    // (258 and 742 before the checks added on 2026-12-12: the launch position
    // required, film optics, control altitudes and durations).
    // The bounds only make sure the walk exercises both outcomes.
    expect(answers.flight).toBeGreaterThan(100);
    expect(answers.input).toBeGreaterThan(100);
  });

  it('names an unknown or mistyped option', () => {
    const scenario = ascent.defaultScenario();
    expect(simulateSafely(scenario, { until: 100 })).toMatchObject({ ok: false, error: { where: 'options.until' } });
    expect(simulateSafely(scenario, { until_s: '100' })).toMatchObject({ ok: false, error: { where: 'options.until_s' } });
    expect(simulateSafely(scenario, { sample_interval_s: -5 })).toMatchObject({
      ok: false,
      error: { code: 'input', where: 'options.sample_interval_s' },
    });
  });
});

describe('values no JSON document holds, and options past the limits (QA: a long session under Node)', () => {
  const call = (name, ...args) => {
    let result;
    expect(() => {
      result = ascent[name](...args);
    }).not.toThrow();
    return result;
  };
  const scenario = () => ascent.defaultScenario();

  it('refuses NaN and Infinity at their field (JSON.stringify had made them "not given")', () => {
    const s = scenario();
    s.load.payload_mass_kg = NaN;
    expect(call('simulate', s)).toMatchObject({ ok: false, error: { code: 'input', where: 'load.payload_mass_kg', message: expect.stringMatching(/finite number \(got NaN\)/) } });
    const t = scenario();
    t.integration.stop_time_s = -Infinity;
    expect(call('simulate', t)).toMatchObject({ ok: false, error: { where: 'integration.stop_time_s' } });
    const c = scenario();
    c.controls = [{ kind: 'ballast', at_time_s: 100, mass_kg: 10, rate_kgps: NaN }];
    expect(call('simulate', c)).toMatchObject({ ok: false, error: { where: 'controls[0].rate_kgps' } });
    expect(call('simulate', scenario(), { until_s: NaN })).toMatchObject({ ok: false, error: { where: 'options.until_s' } });
    expect(call('compare', scenario(), { time_s: [0, 60, 120, 180, 240, 300], altitude_m: [1260, 1500, 1750, 2000, Infinity, 2500] }))
      .toMatchObject({ ok: false, error: { where: 'measured.altitude_m[4]' } });
  });

  it('refuses a cycle, a BigInt, a getter that throws and a nesting too deep, instead of throwing', () => {
    const cyclic = scenario();
    cyclic.balloon.self = cyclic;
    expect(call('simulate', cyclic)).toMatchObject({ ok: false, error: { where: 'document', message: expect.stringMatching(/cycle/) } });
    const big = scenario();
    big.load.payload_mass_kg = 700n;
    expect(call('simulate', big)).toMatchObject({ ok: false, error: { where: 'load.payload_mass_kg', message: expect.stringMatching(/BigInt/) } });
    const surrogate = scenario();
    surrogate.launch.site = 'Fort \uD800Sumner';
    expect(call('simulate', surrogate)).toMatchObject({ ok: false, error: { where: 'launch.site', message: expect.stringMatching(/surrogate pair at character 6/) } });
    const pair = scenario();
    pair.title = 'Balloon \uD83C\uDF88';
    expect(call('simulate', pair, { diagnostics: false }).ok).toBe(true);
    const getter = scenario();
    Object.defineProperty(getter.launch, 'site', { enumerable: true, get() { throw new Error('no site'); } });
    expect(call('simulate', getter)).toMatchObject({ ok: false, error: { where: 'document', message: expect.stringMatching(/no site/) } });
    let deep = {};
    const root = deep;
    for (let i = 0; i < 100000; ++i) deep = deep.x = {};
    expect(call('simulate', scenario(), root)).toMatchObject({ ok: false, error: { where: 'options' } });
    // The module is as it was.
    const again = call('simulate', scenario(), { diagnostics: false });
    expect(again.ok).toBe(true);
    expect(again.summary.float_altitude_m).toBe(ascent.simulate(scenario(), { diagnostics: false }).summary.float_altitude_m);
  });

  it('turns a progress function that throws into a failure result', () => {
    const m = { time_s: [0, 60, 120, 180, 240, 300, 360], altitude_m: [1260, 1560, 1860, 2160, 2460, 2760, 3060] };
    const d = call('diagnose', scenario(), m, { effects: ['drag.scale'], try_pairs: false }, () => {
      throw new Error('stop');
    });
    expect(d).toMatchObject({ ok: false, error: { where: 'progress', message: expect.stringMatching(/threw: stop/) } });
  });

  it('names the option at fault, and holds sample times to the row limit', () => {
    expect(call('simulate', scenario(), { until_s: 1e308 })).toMatchObject({ ok: false, error: { where: 'options.until_s' } });
    expect(call('simulate', scenario(), { until_s: 2e6, sample_interval_s: 0.001 })).toMatchObject({ ok: false, error: { where: 'options.sample_interval_s' } });
    const times = Array.from({ length: 500001 }, (_, i) => i * 0.01);
    expect(call('simulate', scenario(), { sample_times_s: times, diagnostics: false })).toMatchObject({
      ok: false,
      error: { where: 'options.sample_times_s', message: expect.stringMatching(/at most 500000/) },
    });
    const record = { time_s: times, altitude_m: times.map((t) => 1260 + 5 * t) };
    expect(call('compare', scenario(), record)).toMatchObject({ ok: false, error: { where: 'measured', message: expect.stringMatching(/at most 500000 are compared: thin the record/) } });
  });
});

describe('deck import', () => {
  it('reads the night oracle deck into a scenario that runs', () => {
    const imported = ascent.importDeck(oracle('night.fly'));
    expect(imported.ok, JSON.stringify(imported.error)).toBe(true);
    expect(imported.scenario.format).toBe('ascent-scenario');
    const run = ascent.simulate(imported.scenario, { until_s: 600, diagnostics: false });
    expect(run.ok, JSON.stringify(run.error)).toBe(true);
  });

  it('applies the companion files', () => {
    const files = { rfv: oracle('cd_const.rfv'), cmv: oracle('carlson.cmv'), gaf: oracle('default.gaf'), agas: 1 };
    const imported = ascent.importDeck(oracle('night.fly'), files);
    expect(imported.ok, JSON.stringify(imported.error)).toBe(true);
    expect(imported.scenario).not.toEqual(ascent.importDeck(oracle('night.fly')).scenario);
  });

  it('names the file and line of a broken deck', () => {
    const result = ascent.importDeck('A TITLE\n1.0\n');
    expect(result).toMatchObject({ ok: false, error: { code: 'input' } });
    expect(result.error.where).toMatch(/^deck\.fly:\d+/);
    expect(ascent.importDeck(oracle('night.fly'), { rfv: 'x' })).toMatchObject({ ok: false, error: { code: 'input' } });
    expect(ascent.importDeck(oracle('night.fly'), { fly: 'x' })).toMatchObject({ ok: false, error: { where: 'files.fly' } });
  });
});
