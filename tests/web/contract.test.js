// wasm/ascent.d.ts against the real module: every declared function exists,
// and the results carry exactly the fields the declarations promise.
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { loadAscent } from './load-ascent.js';

const declarations = readFileSync(new URL('../../wasm/ascent.d.ts', import.meta.url), 'utf8');

// The members of `export interface name { ... }`: the required and optional
// names, and whether an index signature admits others. The d.ts keeps one
// member per line, which is all this reader needs.
function members(name) {
  const body = declarations.match(new RegExp(`export interface ${name} \\{\\n([\\s\\S]*?)\\n\\}`))?.[1];
  if (!body) throw new Error(`ascent.d.ts declares no interface ${name}`);
  const required = [];
  const optional = [];
  for (const [, member, question] of body.matchAll(/^ {2}(\w+)(\?)?[:(]/gm)) (question ? optional : required).push(member);
  return { required, optional, open: /^ {2}\[\w+: string\]:/m.test(body) };
}

// The string literals of `export type name = 'a' | 'b' ...;`.
function literals(name) {
  const body = declarations.match(new RegExp(`export type ${name} =([\\s\\S]*?);`))?.[1];
  if (!body) throw new Error(`ascent.d.ts declares no type ${name}`);
  return [...body.matchAll(/'(\w+)'/g)].map((m) => m[1]);
}

function expectShape(value, name) {
  const { required, optional, open } = members(name);
  for (const key of required) expect(value, `${name}.${key}`).toHaveProperty(key);
  if (open) return;
  for (const key of Object.keys(value)) expect([...required, ...optional], `${name} has no member ${key}`).toContain(key);
}

let ascent;
let run;
beforeAll(async () => {
  ascent = await loadAscent();
  run = ascent.simulate(ascent.defaultScenario(), { until_s: 10800 });
});

describe('ascent.d.ts', () => {
  it('declares functions the module has', () => {
    const { required } = members('AscentModule');
    expect(required).toEqual([
      'simulate',
      'defaultScenario',
      'importDeck',
      'applyModelFile',
      'parseMeasured',
      'compare',
      'invertDrag',
      'diagnose',
      'applyEffect',
      'effectCatalog',
      'version',
    ]);
    for (const name of required) expect(typeof ascent[name], name).toBe('function');
    expect(ascent.version()).toMatch(/^\d+\.\d+\.\d+$/);
  });

  it('describes a successful run', () => {
    expectShape(run, 'SimulationSuccess');
    expectShape(run.summary, 'FlightSummary');
    expectShape(run.summary.integration, 'IntegrationStats');
    const kinds = literals('EventKind');
    for (const event of run.summary.events) {
      expectShape(event, 'FlightEvent');
      expect(kinds).toContain(event.kind);
    }
    expect(kinds).toContain(run.summary.termination);
    for (const channel of run.channels) expectShape(channel, 'ChannelInfo');
  });

  it('lists the channels a run returns, with and without diagnostics', () => {
    const state = literals('StateChannelId');
    const all = [...state, ...literals('DiagnosticChannelId')];
    expect(run.channels.map((c) => c.id).sort()).toEqual([...all].sort());
    const lean = ascent.simulate(ascent.defaultScenario(), { until_s: 600, diagnostics: false });
    expect(lean.channels.map((c) => c.id).sort()).toEqual([...state].sort());
    for (const id of all) {
      expect(run.columns[id], id).toBeInstanceOf(Float64Array);
      expect(run.columns[id].length).toBe(run.columns.time_s.length);
    }
  });

  it('describes failures and imports', () => {
    const failure = ascent.simulate('not json');
    expectShape(failure, 'Failure');
    expectShape(failure.error, 'AscentError');
    expect(literals('ErrorCode')).toContain(failure.error.code);
    const scenario = ascent.defaultScenario();
    expectShape(scenario, 'ScenarioDocument');
    expect(scenario.format).toBe('ascent-scenario');
    const imported = ascent.importDeck(readFileSync(new URL('../fixtures/oracle/day.fly', import.meta.url), 'utf8'));
    expectShape(imported, 'ImportSuccess');
  });
});

describe('ascent.d.ts: model against measurement', () => {
  // The example flight of the page, cut to its first three hours.
  let scenario;
  let measured;
  beforeAll(() => {
    scenario = ascent.defaultScenario();
    const csv = readFileSync(new URL('../../web/public/examples/measured-flight.csv', import.meta.url), 'utf8');
    const parsed = ascent.parseMeasured(csv, scenario);
    expect(parsed.ok).toBe(true);
    expectShape(parsed.result, 'MeasuredParse');
    const keep = parsed.result.measured.time_s.filter((t) => t <= 10800).length;
    measured = Object.fromEntries(
      Object.entries(parsed.result.measured).map(([k, v]) => [k, Array.isArray(v) ? v.slice(0, keep) : v]),
    );
    expectShape(measured, 'MeasuredFlight');
  });

  it('describes a comparison', () => {
    const compared = ascent.compare(scenario, measured);
    expect(compared.ok).toBe(true);
    const c = compared.result;
    expectShape(c, 'Comparison');
    expectShape(c.metrics, 'ComparisonMetrics');
    const kinds = members('Segment');
    expect(kinds.required).toContain('kind');
    for (const segment of c.segments) expectShape(segment, 'Segment');
    for (const span of c.exceedances) expectShape(span, 'Exceedance');
    expect(c.series.time_s.length).toBe(measured.time_s.length);
    expect(c.model_failure).toBe(null);
    // A model that fails before the record's end: the comparison up to there.
    const steep = structuredClone(scenario);
    steep.model.drag = { kind: 'power_sum', terms: [{ coefficient: 1, reynolds_exponent: 2.5, froude_exponent: -1, fractional_volume_exponent: 0.05 }] };
    const time_s = Array.from({ length: 60 }, (_, i) => 10 * i);
    const failed = ascent.compare(steep, { time_s, altitude_m: time_s.map((t) => 1260 + 5 * t) });
    expect(failed.ok).toBe(false);
    expectShape(failed.error, 'AscentError');
    expectShape(failed.partial, 'Comparison');
    expect(Object.keys(failed.partial.model_failure)).toEqual(['code', 'message', 'time_s', 'altitude_m', 'points_after']);
  });

  it('places the release of a record found on the pad', () => {
    // The default at 62 % free lift, on 30 s rows from 600 s on the pad,
    // released at 613 s (between rows): the reader finds the release a few
    // seconds off, and the comparison places it where the model's climb meets
    // the record's, within the range the reader gives.
    const fast = structuredClone(scenario);
    fast.load.free_lift_fraction = 0.62;
    fast.integration = { ...fast.integration, stop_time_s: 5400 };
    const flight = ascent.simulate(fast, { until_s: 5400 });
    expect(flight.ok).toBe(true);
    const t = flight.columns.time_s;
    const z = flight.columns.altitude_m;
    const at = (s) => {
      let k = 1;
      while (k < t.length - 1 && t[k] < s) k++;
      return z[k - 1] + ((z[k] - z[k - 1]) * (s - t[k - 1])) / (t[k] - t[k - 1]);
    };
    // 10 m of noise, Box-Muller on a fixed linear congruential sequence.
    let state = 7;
    const uniform = () => ((state = (Math.imul(state, 1103515245) + 12345) >>> 0) + 1) / 4294967297;
    const noise = () => 10 * Math.sqrt(-2 * Math.log(uniform())) * Math.cos(2 * Math.PI * uniform());
    const release = 613;
    let csv = 'time_s,altitude_m\n';
    for (let s = 0; s <= release + 5400; s += 30)
      csv += `${s},${((s < release ? 1260 : at(s - release)) + noise()).toFixed(2)}\n`;
    const parsed = ascent.parseMeasured(csv, fast, { file_name: 'pad.csv' });
    expect(parsed.ok).toBe(true);
    const record = parsed.result.measured;
    expectShape(record, 'MeasuredFlight');
    expect(Object.keys(record.release_range)).toEqual(['earliest_s', 'latest_s']);
    expect(record.release_range.earliest_s).toBeLessThanOrEqual(-5);
    expect(record.release_range.latest_s).toBeGreaterThanOrEqual(5);
    const compared = ascent.compare(fast, record);
    expect(compared.ok).toBe(true);
    const placed = compared.result.release;
    expect(Object.keys(placed)).toEqual(['time_s', 'standard_error_s', 'earliest_s', 'latest_s', 'at_bound']);
    expect(placed.at_bound).toBe(false);
    expect(placed.earliest_s).toBe(record.release_range.earliest_s);
    // The truth, in the record's times from the release found.
    const truth = release - parsed.result.launch_offset_s;
    expect(Math.abs(truth)).toBeGreaterThan(1.5);
    expect(Math.abs(placed.time_s - truth)).toBeLessThan(0.5);
    expect(compared.result.series.time_s[0]).toBeCloseTo(record.time_s[0] - placed.time_s, 9);
    expect(compared.result.metrics.rmse_altitude_m).toBeLessThan(11);
    // Without its range the record is compared as found, and the seconds off are metres.
    const { release_range: _range, ...asFound } = record;
    const unplaced = ascent.compare(fast, asFound);
    expect(unplaced.result.release).toBe(null);
    expect(unplaced.result.metrics.rmse_altitude_m).toBeGreaterThan(compared.result.metrics.rmse_altitude_m + 5);
    // The range travels in the scenario document's measured block.
    const withRecord = ascent.compare({ ...fast, measured: record }, null);
    expect(withRecord.result.release.time_s).toBeCloseTo(placed.time_s, 12);
  });

  it('describes a drag inversion', () => {
    const inverted = ascent.invertDrag(scenario, measured);
    expect(inverted.ok).toBe(true);
    expectShape(inverted.result, 'DragInversion');
    expect(inverted.result.intervals.length).toBeGreaterThan(10);
    for (const interval of inverted.result.intervals) expectShape(interval, 'DragInterval');
    for (const fit of inverted.result.fits) {
      expectShape(fit, 'DragFit');
      expectShape(fit.coefficient, 'Estimate');
    }
  });

  it('describes a diagnosis, an applied effect and the catalog', () => {
    const diagnosed = ascent.diagnose(scenario, measured, { effects: ['drag.froude', 'free_lift'], try_pairs: false });
    expect(diagnosed.ok).toBe(true);
    const d = diagnosed.result;
    expectShape(d, 'Diagnosis');
    for (const effect of d.effects) {
      expectShape(effect, 'DiagnosedEffect');
      for (const p of Object.values(effect.params)) expectShape(p, 'FittedParameter');
    }
    for (const c of d.correlations) expectShape(c, 'ResidualCorrelation');
    expect(d.effects[0].id).toBe('drag.froude');
    // By default 2 m per hour of the record (3 h here), 5 m at least; or as given.
    const times = measured.time_s.filter((t) => t >= 0);
    const hours = (times.at(-1) - times[0]) / 3600;
    expect(d.model_accuracy_m).toBeCloseTo(Math.max(5, 2 * hours), 9);
    expect(d.tolerance_m).toBeCloseTo(Math.hypot(d.noise_m, d.model_accuracy_m), 9);
    // Progress after each fit, as the page's worker posts it: the singles, then the pairs.
    const told = [];
    const withProgress = ascent.diagnose(scenario, measured, { effects: ['drag.froude', 'free_lift', 'gas_leak'] }, (now) => told.push(now));
    expect(withProgress.ok).toBe(true);
    for (const now of told) expectShape(now, 'DiagnosisProgress');
    expect(told.slice(0, 3)).toEqual([1, 2, 3].map((done) => ({ stage: 'single effects', done, total: 3 })));
    expect(told.at(-1).done).toBe(told.at(-1).total);
    expect(ascent.diagnose(scenario, measured, {}, 'not a function')).toMatchObject({ ok: false, error: { where: 'progress' } });
    const given = ascent.diagnose(scenario, measured, { effects: ['free_lift'], try_pairs: false, model_accuracy_m: 5 });
    expect(given.result.model_accuracy_m).toBe(5);
    // An empty or unknown list of effects is refused, not read as the whole catalog.
    for (const effects of [[], ['no.such']])
      expect(ascent.diagnose(scenario, measured, { effects })).toMatchObject({ ok: false, error: { where: 'options.effects' } });
    expect(ascent.diagnose(scenario, measured, { effects: ['free_lift'], model_accuracy_m: -1 })).toMatchObject({
      ok: false,
      error: { where: 'options.model_accuracy_m' },
    });
    const applied = ascent.applyEffect(scenario, d.effects[0]);
    expect(applied.ok).toBe(true);
    expect(applied.scenario.model.effects.map((e) => e.id)).toEqual(['drag.froude']);
    const catalog = ascent.effectCatalog();
    expect(catalog.ok).toBe(true);
    for (const effect of catalog.effects) {
      expectShape(effect, 'CatalogEffect');
      for (const p of effect.params) expectShape(p, 'CatalogParameter');
    }
    // One more effect's nominal is read with the model's own effects applied:
    // with an albedo of 0.3 in the model, adding another at its nominal changes nothing.
    const withAlbedo = structuredClone(scenario);
    withAlbedo.model = { ...withAlbedo.model, effects: [{ id: 'albedo', params: { albedo: 0.3 } }] };
    const nominalOf = (c) => c.effects.find((e) => e.id === 'albedo').params[0].nominal;
    expect(nominalOf(ascent.effectCatalog(withAlbedo))).toBeCloseTo(0.3, 12);
    expect(nominalOf(ascent.effectCatalog(scenario))).toBeLessThan(0.2);
  });

  it('applies seed files and names their faults', () => {
    const rfv = 'TWO TERMS\n2\n0.5\n0\n0\n0\n0.1\n0\n0.3\n0\n';
    const applied = ascent.applyModelFile(scenario, 'rfv', rfv, 'drag.rfv');
    expect(applied.ok).toBe(true);
    expect(applied.scenario.model.drag.kind).toBe('power_sum');
    expect(applied.scenario.model.drag.terms).toHaveLength(2);
    const truncated = ascent.applyModelFile(scenario, 'rfv', 'ONE TERM\n1\n0.5\n', 'drag.rfv');
    expect(truncated.ok).toBe(false);
    expect(truncated.error.where).toMatch(/^drag\.rfv:\d+$/);
    const wrongKind = ascent.applyModelFile(scenario, 'xyz', '');
    expect(wrongKind.ok).toBe(false);
    expect(wrongKind.error.where).toBe('kind');
  });

  it('reads a log with a unit-less altitude only in the unit given', () => {
    const log = 'time,altitude\n2026-09-15 20:40:00,1260\n2026-09-15 20:41:00,1560\n2026-09-15 20:42:00,1860\n';
    const refused = ascent.parseMeasured(log, null, { file_name: 'aprs.csv' });
    expect(refused.ok).toBe(false);
    expect(refused.error.where).toBe('aprs.csv');
    expect(refused.error.message).toMatch(/altitude_m or altitude_ft/);
    const read = ascent.parseMeasured(log, null, { file_name: 'aprs.csv', altitude_unit: 'm' });
    expect(read.ok).toBe(true);
    expect(read.result.measured.time_s).toEqual([0, 60, 120]);
    expect(read.result.measured.altitude_m).toEqual([1260, 1560, 1860]);
    const wrong = ascent.parseMeasured(log, null, { altitude_unit: 'furlong' });
    expect(wrong.ok).toBe(false);
    expect(wrong.error.where).toBe('options.altitude_unit');
  });
});
