// What each trajectory chart shows, from a simulation, the comparison and
// the unit system (pure, apart from the Chart objects it updates).
import type { Columns, SimulationSuccess } from '../generated/ascent.mjs';
import type { Comparison, MeasuredFlight } from '../engine/types';
import { commandMarks } from './events';
import { usStandard1962Temperature_K } from '../lib/sounding';
import { unit, type Quantity, type UnitSystem } from '../lib/units';
import { flightTime } from './numbers';
import type { ChartSpec, Series, Span, Table } from '../plots';

export interface Overlay {
  // The run before the last applied effect, for the before/after view.
  before?: { time_s: Float64Array; altitude_m: Float64Array } | null;
  comparison?: Comparison | null;
  // The record compared with: its gas and film temperatures, when it has them.
  measured?: MeasuredFlight | null;
}

const palette = ['#1f5fbf', '#c0392b', '#16a085', '#8e44ad', '#d35400', '#2c3e50', '#7f8c8d', '#27ae60', '#b7950b', '#e84393', '#0097a7'];

function convert(values: ArrayLike<number>, q: Quantity, units: UnitSystem): Float64Array {
  const u = unit(q, units);
  return Float64Array.from(values, (v) => u.toDisplay(v));
}

function label(name: string, q: Quantity, units: UnitSystem): string {
  const symbol = unit(q, units).symbol;
  return symbol ? `${name} (${symbol})` : name;
}

const hours = (t: ArrayLike<number>) => Float64Array.from(t, (s) => s / 3600);
const timeLabel = 'Time from release (h)';

function spansOf(comparison: Comparison | null | undefined): Span[] {
  return (comparison?.exceedances ?? []).map((e) => ({ from: e.start_s / 3600, to: e.end_s / 3600 }));
}

// The balloon's nights in flight hours, from its sunsets and sunrises: from
// release when its first crossing is a sunrise (or, with none, the sun is
// down at release), to the next sunrise or the flight's end.
export function nightSpans(run: SimulationSuccess): Span[] {
  const s = run.summary;
  const crossings = s.sunsets_and_sunrises;
  const spans: Span[] = [];
  let from: number | null = (crossings.length ? crossings[0]!.kind === 'sunrise' : s.sun_at_release.elevation_deg < 0) ? 0 : null;
  for (const c of crossings) {
    if (c.kind === 'sunset') from = c.time_s;
    else if (from !== null) {
      spans.push({ from: from / 3600, to: c.time_s / 3600, kind: 'night' });
      from = null;
    }
  }
  if (from !== null && s.final_time_s > from) spans.push({ from: from / 3600, to: s.final_time_s / 3600, kind: 'night' });
  return spans;
}

export function altitudeChart(run: SimulationSuccess, units: UnitSystem, overlay: Overlay): ChartSpec {
  const c = run.columns;
  const tables: Table[] = [
    { x: hours(c.time_s), series: [{ label: label('Model', 'altitude', units), color: palette[0], values: convert(c.altitude_m, 'altitude', units) }] },
  ];
  if (overlay.before)
    tables.push({
      x: hours(overlay.before.time_s),
      series: [{ label: 'Before the effect', color: '#9aa3b5', dash: [6, 4], values: convert(overlay.before.altitude_m, 'altitude', units) }],
    });
  // The record at the compared points; the record as read without a
  // comparison, or with one cut short by a model failure (it holds the
  // points up to the failure only).
  const series = overlay.comparison?.model_failure ? undefined : overlay.comparison?.series;
  const measured = series
    ? { time_s: series.time_s, altitude_m: series.measured_altitude_m }
    : overlay.measured
      ? { time_s: overlay.measured.time_s, altitude_m: overlay.measured.altitude_m }
      : null;
  if (measured)
    tables.push({
      x: hours(measured.time_s),
      series: [{ label: 'Measured', color: 'rgba(17, 17, 17, 0.6)', points: true, values: convert(measured.altitude_m, 'altitude', units) }],
    });
  // Past the flight's end, the model the residual is against (dashed).
  const past = overlay.comparison ? modelPastEnd(run, overlay.comparison) : null;
  if (past)
    tables.push({
      x: hours(past.time_s),
      series: [{ label: label('Model in the comparison', 'altitude', units), color: palette[0], dash: [3, 4], values: convert(past.altitude_m, 'altitude', units) }],
    });
  return {
    xLabel: timeLabel,
    yLabel: label('Altitude', 'altitude', units),
    tables,
    spans: [...nightSpans(run), ...spansOf(overlay.comparison)],
    marks: commandMarks(run.summary, units),
  };
}

// A record that runs on past the model flight's end (a 12 h record, an 8 h
// stop time): the comparison flies the model to the record's last time
// (core/src/compare.cpp), and holds it at its last altitude once it has
// landed or stopped at the stop altitude. Its model altitudes from the
// flight's end on, so that the altitude plot shows what the residual plot
// is against; null when the record ends with the flight.
export function modelPastEnd(run: SimulationSuccess, comparison: Comparison): { time_s: number[]; altitude_m: number[] } | null {
  const s = comparison.series;
  const t = run.columns.time_s;
  const end = t.length ? t[t.length - 1] : 0;
  if (!s || !s.time_s.length || !(s.time_s[s.time_s.length - 1] > end + 1)) return null;
  // From the flight's last row, so that the dashed line joins the model's.
  const out = { time_s: [end], altitude_m: [run.columns.altitude_m[t.length - 1]] };
  s.time_s.forEach((time, i) => {
    if (time > end) {
      out.time_s.push(time);
      out.altitude_m.push(s.model_altitude_m[i]);
    }
  });
  return out;
}

// What the altitude plot says under it when the record runs on past the
// model flight's end: where the flight ends, and what the comparison does
// from there to the record's end.
export function modelEndNote(run: SimulationSuccess, comparison: Comparison | null | undefined): string | null {
  if (!comparison || !modelPastEnd(run, comparison)) return null;
  const end = run.summary.final_time_s;
  const last = comparison.series.time_s[comparison.series.time_s.length - 1];
  // A comparison cut short: the model flown on until it failed, before the record's end.
  const failure = comparison.model_failure;
  const to = failure ? `to its failure at ${flightTime(failure.time_s)}, before the record's end` : `to the record's end at ${flightTime(last)}`;
  if (run.summary.termination === 'stop_time')
    return `The model flight stops at ${flightTime(end)} (the stop time); the comparison flies it on ${to} (dashed), and the residual is against that. Raise the stop time to see the whole flight.`;
  if (run.summary.termination === 'stop_altitude')
    return `The model flight stops at the stop altitude at ${flightTime(end)}; the comparison holds it there ${to} (dashed), and the residual is against that.`;
  if (run.summary.termination === 'gas_exhausted')
    return `The model flight's gas runs out at ${flightTime(end)}, and it falls; the comparison puts it on the ground ${to} (dashed), and the residual is against that.`;
  return `The model flight lands at ${flightTime(end)}; the comparison holds it on the ground ${to} (dashed), and the residual is against that.`;
}

export function residualChart(comparison: Comparison, units: UnitSystem): ChartSpec | null {
  const series = comparison.series;
  if (!series) return null;
  const noise = unit('altitude', units).toDisplay(comparison.noise_m) - unit('altitude', units).toDisplay(0);
  const x = hours(series.time_s);
  return {
    xLabel: timeLabel,
    yLabel: label('Model − measured', 'altitude', units),
    tables: [
      {
        x,
        series: [
          { label: label('Residual', 'altitude', units), color: '#c0392b', values: convertDifference(series.altitude_error_m, units) },
          { label: '+3 noise', color: '#9aa3b5', dash: [4, 4], values: x.map(() => 3 * noise) },
          { label: '−3 noise', color: '#9aa3b5', dash: [4, 4], values: x.map(() => -3 * noise) },
        ],
      },
    ],
    spans: spansOf(comparison),
  };
}

// Altitude differences: the scale of the altitude unit without its offset.
function convertDifference(values: ArrayLike<number>, units: UnitSystem): Float64Array {
  const u = unit('altitude', units);
  const zero = u.toDisplay(0);
  return Float64Array.from(values, (v) => u.toDisplay(v) - zero);
}

export function rateChart(run: SimulationSuccess, units: UnitSystem, comparison: Comparison | null | undefined): ChartSpec {
  const c = run.columns;
  const tables: Table[] = [
    { x: hours(c.time_s), series: [{ label: label('Model', 'ascent_rate', units), color: palette[0], values: convert(c.velocity_mps, 'ascent_rate', units) }] },
  ];
  const s = comparison?.series;
  if (s?.measured_rate_mps)
    tables.push({ x: hours(s.time_s), series: [{ label: 'Measured', color: 'rgba(17, 17, 17, 0.6)', points: true, values: convert(s.measured_rate_mps, 'ascent_rate', units) }] });
  return { xLabel: timeLabel, yLabel: label('Ascent rate', 'ascent_rate', units), tables, spans: nightSpans(run) };
}

// Indices of the climb: each row higher than every one before it (x must rise).
export function climbRows(altitude: ArrayLike<number>): number[] {
  const rows: number[] = [];
  let top = -Infinity;
  for (let i = 0; i < altitude.length; ++i)
    if (altitude[i] > top) {
      top = altitude[i];
      rows.push(i);
    }
  return rows;
}

export function rateVsAltitudeChart(run: SimulationSuccess, units: UnitSystem): ChartSpec {
  const c = run.columns;
  const rows = climbRows(c.altitude_m);
  const pick = (v: Float64Array) => Float64Array.from(rows, (i) => v[i]);
  return {
    xLabel: label('Altitude', 'altitude', units),
    yLabel: label('Ascent rate', 'ascent_rate', units),
    tables: [{ x: convert(pick(c.altitude_m), 'altitude', units), series: [{ label: label('Climb', 'ascent_rate', units), color: palette[0], values: convert(pick(c.velocity_mps), 'ascent_rate', units) }] }],
  };
}

function optional(columns: Columns, id: keyof Columns): Float64Array | null {
  return columns[id] ?? null;
}

function lines(columns: Columns, entries: [keyof Columns, string, Quantity, string?][], units: UnitSystem): Series[] {
  const out: Series[] = [];
  entries.forEach(([id, name, q, scale], i) => {
    const values = optional(columns, id);
    if (values) out.push({ label: label(name, q, units), color: palette[i % palette.length], values: convert(values, q, units), scale: scale === 'y2' ? 'y2' : 'y' });
  });
  return out;
}

const measuredColor = 'rgba(17, 17, 17, 0.6)';

// A record's optional reading after release, as numbers or null where a
// reading is missing (the reader gives null for a blank cell).
function readings(measured: MeasuredFlight | null | undefined, id: 'gas_temperature_K' | 'film_temperature_K'): { time_s: number[]; values: (number | null)[] } | null {
  const values = measured?.[id] as (number | null)[] | undefined;
  if (!measured || !Array.isArray(values) || !values.some((v) => typeof v === 'number' && Number.isFinite(v))) return null;
  const out: { time_s: number[]; values: (number | null)[] } = { time_s: [], values: [] };
  measured.time_s.forEach((t, i) => {
    if (!(t >= 0)) return;
    const v = values[i];
    out.time_s.push(t);
    out.values.push(typeof v === 'number' && Number.isFinite(v) ? v : null);
  });
  return out.time_s.length ? out : null;
}

// The column at time t (s), linear between rows; null outside the flight.
export function columnAt(time_s: ArrayLike<number>, column: ArrayLike<number>, t: number): number | null {
  const n = time_s.length;
  if (n === 0 || !(t >= time_s[0]) || !(t <= time_s[n - 1])) return null;
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (time_s[mid] <= t) lo = mid;
    else hi = mid;
  }
  const span = time_s[hi] - time_s[lo];
  if (!(span > 0)) return column[lo];
  return column[lo] + ((column[hi] - column[lo]) * (t - time_s[lo])) / span;
}

// Model gas, film and air temperatures, with the record's gas and film
// temperatures as points (a measured column was read but never shown).
export function temperatureChart(run: SimulationSuccess, units: UnitSystem, measured?: MeasuredFlight | null): ChartSpec {
  const series = lines(run.columns, [['gas_temperature_K', 'Gas', 'temperature'], ['film_temperature_K', 'Film', 'temperature'], ['air_temperature_K', 'Air', 'temperature']], units);
  const tables: Table[] = [{ x: hours(run.columns.time_s), series }];
  const t = unit('temperature', units);
  for (const [id, name, color] of [['gas_temperature_K', 'Measured gas', measuredColor], ['film_temperature_K', 'Measured film', 'rgba(142, 68, 173, 0.8)']] as const) {
    const read = readings(measured, id);
    if (read)
      tables.push({ x: hours(read.time_s), series: [{ label: label(name, 'temperature', units), color, points: true, values: read.values.map((v) => (v === null ? null : t.toDisplay(v))) }] });
  }
  return { xLabel: timeLabel, yLabel: label('Temperature', 'temperature', units), tables, spans: nightSpans(run) };
}

// Superheat is gas − air (the core's superheat_K). The record's is its gas
// temperature less the air's at its own altitude, in the flight's
// atmosphere (the comparison's measured_superheat_K): the record has no air
// temperature of its own, and the model's air at the same time is the air
// at the model's altitude (QA: +65 K with the record near 1 km and the
// model near 12 km). None past the model flight's end, nor without a
// comparison.
export function superheatChart(run: SimulationSuccess, units: UnitSystem, comparison?: Comparison | null): ChartSpec | null {
  const superheat = run.columns.superheat_K;
  if (!superheat) return null;
  const tables: Table[] = [{ x: hours(run.columns.time_s), series: [{ label: label('Gas − air', 'temperature_difference', units), color: '#c0392b', values: convert(superheat, 'temperature_difference', units) }] }];
  const measured = comparison?.series.measured_superheat_K;
  if (comparison && measured?.some((v) => v !== null)) {
    const d = unit('temperature_difference', units);
    const values = measured.map((v) => (v === null ? null : d.toDisplay(v)));
    tables.push({ x: hours(comparison.series.time_s), series: [{ label: label('Measured gas − air at its altitude', 'temperature_difference', units), color: measuredColor, points: true, values }] });
  }
  return { xLabel: timeLabel, yLabel: label('Superheat', 'temperature_difference', units), tables, spans: nightSpans(run) };
}

export function volumeChart(run: SimulationSuccess, units: UnitSystem): ChartSpec {
  const series = lines(run.columns, [['volume_m3', 'Volume', 'volume'], ['fractional_volume', 'Fractional volume', 'dimensionless', 'y2']], units);
  return { xLabel: timeLabel, yLabel: label('Volume', 'volume', units), y2Label: run.columns.fractional_volume ? 'V / VT' : undefined, tables: [{ x: hours(run.columns.time_s), series }] };
}

export function dragChart(run: SimulationSuccess): ChartSpec | null {
  const c = run.columns;
  if (!c.drag_coefficient) return null;
  return {
    xLabel: timeLabel,
    yLabel: 'CD',
    y2Label: 'Fr',
    tables: [{ x: hours(c.time_s), series: lines(c, [['drag_coefficient', 'CD', 'dimensionless'], ['froude_number', 'Fr', 'dimensionless', 'y2']], 'si') }],
  };
}

export function reynoldsChart(run: SimulationSuccess): ChartSpec | null {
  const c = run.columns;
  if (!c.reynolds_number) return null;
  return { xLabel: timeLabel, yLabel: 'Re', logY: true, tables: [{ x: hours(c.time_s), series: lines(c, [['reynolds_number', 'Re', 'dimensionless']], 'si') }] };
}

export function heatChart(run: SimulationSuccess, units: UnitSystem): ChartSpec | null {
  const c = run.columns;
  const ids = Array.from({ length: 11 }, (_, i) => `q${i + 1}_W` as keyof Columns);
  if (!c[ids[0]]) return null;
  const series = lines(c, ids.map((id, i) => [id, `Q${i + 1}`, 'heat_rate'] as [keyof Columns, string, Quantity]), units);
  return { xLabel: timeLabel, yLabel: label('Heat rate', 'heat_rate', units), tables: [{ x: hours(c.time_s), series }] };
}

// The imperial columns of the trajectory CSV, by the channel's SI unit: the
// quantity the page converts it as and the unit its name ends in, SI and
// imperial ("altitude_m" becomes "altitude_ft"). Channels in other units
// (W, W/m2, N, deg, s, flags, pure numbers) keep their SI names and values.
const imperialColumns: Record<string, { quantity: Quantity; si: string; imperial: string }> = {
  m: { quantity: 'length', si: '_m', imperial: '_ft' },
  'm/s': { quantity: 'ascent_rate', si: '_mps', imperial: '_ftpmin' },
  K: { quantity: 'temperature', si: '_K', imperial: '_F' },
  m2: { quantity: 'area', si: '_m2', imperial: '_ft2' },
  m3: { quantity: 'volume', si: '_m3', imperial: '_ft3' },
  'm3/s': { quantity: 'volume_rate', si: '_m3ps', imperial: '_ft3ps' },
  kg: { quantity: 'mass', si: '_kg', imperial: '_lb' },
  Pa: { quantity: 'pressure', si: '_Pa', imperial: '_mb' },
  'kg/m3': { quantity: 'density', si: '_kgpm3', imperial: '_lbpft3' },
};
// Channels that are a difference of temperatures: °F steps, no 32 °F offset.
const temperatureDifferences = new Set(['superheat_K']);

// A trajectory column as the CSV writes it: its name and its values' conversion from SI.
export function csvColumn(channel: { id: string; unit: string }, units: UnitSystem): { name: string; toDisplay: (si: number) => number } {
  const same = { name: channel.id, toDisplay: (si: number) => si };
  const imperial = units === 'imperial' ? imperialColumns[channel.unit] : undefined;
  if (!imperial || !channel.id.endsWith(imperial.si)) return same;
  const quantity = imperial.quantity === 'temperature' && temperatureDifferences.has(channel.id) ? 'temperature_difference' : imperial.quantity;
  return { name: channel.id.slice(0, -imperial.si.length) + imperial.imperial, toDisplay: unit(quantity, units).toDisplay };
}

// The trajectory as CSV: every channel. In SI the header is the CLI's
// (`ascent simulate --out`), its column names a contract that carries their
// units ("velocity_mps (m/s)" once doubled them); in imperial units the
// converted columns are named by their unit ("altitude_ft", "velocity_ftpmin").
export function trajectoryCsv(run: SimulationSuccess, units: UnitSystem = 'si'): string {
  const channels = run.channels.filter((ch) => run.columns[ch.id]);
  const columns = channels.map((ch) => ({ ...csvColumn(ch, units), values: run.columns[ch.id] as Float64Array }));
  const n = run.columns.time_s.length;
  const rows = [columns.map((c) => c.name).join(',')];
  for (let i = 0; i < n; ++i) rows.push(columns.map((c) => String(c.toDisplay(c.values[i] ?? NaN))).join(','));
  return rows.join('\n') + '\n';
}

// The sounding's temperature at geopotential height z, linear between its
// levels as VIRON takes it, or null outside them (levels sorted by height).
export function soundingTemperature_K(levels: readonly [number, number][], z: number): number | null {
  if (!levels.length || z < levels[0][0] || z > levels[levels.length - 1][0]) return null;
  let i = 1;
  while (i < levels.length - 1 && levels[i][0] < z) ++i;
  const [z0, t0] = levels[Math.max(0, i - 1)];
  const [z1, t1] = levels[i] ?? levels[0];
  return z1 > z0 ? t0 + ((t1 - t0) * (z - z0)) / (z1 - z0) : t0;
}

// Temperature against geopotential height: the sounding (when there is one)
// over the 1962 standard atmosphere. The sounding has a value at every
// height of the shared grid it spans (QA: its hover read "–" between its
// levels, at 25 km of a sounding up to 30 km).
export function soundingChart(levels: [number, number][], units: UnitSystem): ChartSpec {
  const top = Math.max(50000, ...levels.map((l) => l[0]));
  const grid = Array.from({ length: 101 }, (_, i) => (top * i) / 100);
  const H = [...new Set([...grid, ...levels.map((l) => l[0])])].sort((a, b) => a - b);
  const sorted = [...levels].sort((a, b) => a[0] - b[0]);
  const alt = unit('altitude', units);
  const temp = unit('temperature', units);
  return {
    xLabel: `Geopotential height (${alt.symbol})`,
    yLabel: `Temperature (${temp.symbol})`,
    tables: [
      {
        x: H.map((z) => alt.toDisplay(z)),
        series: [
          { label: 'Standard 1962', color: '#9aa3b5', dash: [6, 4], values: H.map((z) => temp.toDisplay(usStandard1962Temperature_K(z))) },
          ...(levels.length ? [{ label: 'Sounding', color: '#c0392b', values: H.map((z) => {
            const t = soundingTemperature_K(sorted, z);
            return t === null ? null : temp.toDisplay(t);
          }) }] : []),
        ],
      },
    ],
  };
}
