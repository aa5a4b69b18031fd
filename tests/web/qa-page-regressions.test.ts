// Regressions from the page's QA pass (measured temperatures, the stop time
// and altitude, core messages in table cells, the launch pressure, share
// links without their record, the sounding's levels, the inversion's note,
// the segments in imperial units), on the pure parts of the page and
// against the real module.
import { beforeAll, describe, expect, it } from 'vitest';
import { loadAscent } from './load-ascent.js';
import { columnAt, superheatChart, temperatureChart } from '../../web/src/app/charts';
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
  it('are drawn on the temperature plot and, as gas less the model air, on the superheat plot', () => {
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

    const superheat = superheatChart(run, 'si', measured)!;
    expect(superheat.tables).toHaveLength(2);
    const points = superheat.tables[1]!.series[0]!;
    expect(points.label).toBe('Measured gas − model air (K)');
    // The model's own superheat, 2 K up: the record's gas is 2 K warmer.
    const model = columnAt(run.columns.time_s, run.columns.superheat_K as Float64Array, 3600) as number;
    expect(points.values[12]).toBeCloseTo(model + 2, 6);
    expect(superheatChart(run, 'imperial', measured)!.tables[1]!.series[0]!.values[12]).toBeCloseTo((model + 2) * 1.8, 6);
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
