// Plain CSV soundings with self-describing headers, and the seed program's 30-level table.
import {
  PA_PER_HPA, RowCollector, ZERO_CELSIUS_K, finishSounding, readCsvTable, readField, splitLines,
} from './common';
import type { SoundingResult } from './types';

const M_PER_FT = 0.3048;

/** Height column names and their scale to metres; "geopotential" in the name means geopotential. */
const HEIGHT_NAMES: Record<string, number> = {
  height_m: 1, altitude_m: 1, alt_m: 1, z_m: 1, geometric_altitude_m: 1, geometric_height_m: 1,
  geopotential_altitude_m: 1, geopotential_height_m: 1, gph_m: 1, h_geopotential_m: 1, z_geometric_m: 1,
  height_km: 1000, altitude_km: 1000, alt_km: 1000, geopotential_altitude_km: 1000, geopotential_height_km: 1000,
  height_ft: M_PER_FT, altitude_ft: M_PER_FT, alt_ft: M_PER_FT, geopotential_altitude_ft: M_PER_FT,
};
const TEMPERATURE_NAMES: Record<string, (v: number) => number> = {
  temperature_k: (v) => v, temp_k: (v) => v, t_k: (v) => v,
  temperature_c: (v) => v + ZERO_CELSIUS_K, temp_c: (v) => v + ZERO_CELSIUS_K, t_c: (v) => v + ZERO_CELSIUS_K,
  temperature_f: (v) => ((v - 32) * 5) / 9 + ZERO_CELSIUS_K, temp_f: (v) => ((v - 32) * 5) / 9 + ZERO_CELSIUS_K,
};
const PRESSURE_NAMES: Record<string, number> = {
  pressure_pa: 1, pressure_hpa: PA_PER_HPA, pressure_mb: PA_PER_HPA, pressure_mbar: PA_PER_HPA, pressure_kpa: 1000,
  p_pa: 1, p_hpa: PA_PER_HPA,
};

/** A header cell as a lookup key: "Height (m)" and "height_m" both become "height_m". */
export function plainHeaderKey(cell: string): string {
  return cell.replace(/^\uFEFF/, '').trim().toLowerCase().replace(/[()[\]]/g, ' ').trim().replace(/[\s-]+/g, '_');
}

export interface PlainCsvColumns {
  height: number;
  height_scale_m: number;
  geopotential: boolean;
  temperature: number;
  temperature_K: (v: number) => number;
  pressure: number;
  pressure_scale_Pa: number;
}

/** Finds the height, temperature and (optional) pressure columns of a plain CSV header. */
export function plainCsvColumns(header: readonly string[]): PlainCsvColumns | null {
  const keys = header.map(plainHeaderKey);
  const height = keys.findIndex((k) => k in HEIGHT_NAMES);
  const temperature = keys.findIndex((k) => k in TEMPERATURE_NAMES);
  if (height < 0 || temperature < 0) return null;
  const pressure = keys.findIndex((k) => k in PRESSURE_NAMES);
  return {
    height,
    height_scale_m: HEIGHT_NAMES[keys[height]!]!,
    geopotential: /geopotential|gph/.test(keys[height]!),
    temperature,
    temperature_K: TEMPERATURE_NAMES[keys[temperature]!]!,
    pressure,
    pressure_scale_Pa: pressure >= 0 ? PRESSURE_NAMES[keys[pressure]!]! : 1,
  };
}

/** Reads a plain CSV: a header naming height (height_m, geopotential_altitude_m, height_ft, ...),
 *  temperature (temperature_K/_C/_F) and optionally pressure (pressure_Pa/_hPa/_mb); '#' lines are comments. */
export function parsePlainCsv(text: string): SoundingResult {
  const table = readCsvTable(text, plainCsvColumns);
  const columns = table.columns;
  if (!columns)
    return { ok: false, error: { line: table.headerLine, message: 'the header must name a height (height_m, altitude_m, geopotential_altitude_m, height_ft, ...) and a temperature (temperature_K, temperature_C, temperature_F)' } };
  const rows = new RowCollector();
  if (table.cut) rows.warn(table.cut.line, table.cut.message);
  for (const { line, cells } of table.rows) {
    rows.add(
      line,
      { height: readField(cells[columns.height]), temperature: readField(cells[columns.temperature]), ...(columns.pressure >= 0 ? { pressure: readField(cells[columns.pressure]) } : {}) },
      { height_m: (v) => v * columns.height_scale_m, geopotential: columns.geopotential, temperature_K: columns.temperature_K, pressure_Pa: (v) => v * columns.pressure_scale_Pa },
    );
  }
  return finishSounding('plain_csv', {}, rows, 'CSV sounding');
}

/** The numbers of a seed table with the line each came from; null when a line holds anything else. */
export function seedTableNumbers(text: string): { value: string; line: number }[] | null {
  const out: { value: string; line: number }[] = [];
  const lines = splitLines(text);
  for (let i = 0; i < lines.length; i++) {
    const t = lines[i]!.trim();
    if (t === '' || t.startsWith('#')) continue;
    const tokens = t.split(/[\s,;]+/);
    if (tokens.length > 2) return null;
    for (const value of tokens) out.push({ value, line: i + 1 });
  }
  return out;
}

/** Whether text looks like a seed table: 4-60 numbers in altitude (0-120 gkm), temperature (100-400 K) pairs. */
export function looksLikeSeedTable(text: string): boolean {
  const numbers = seedTableNumbers(text);
  if (!numbers || numbers.length < 4 || numbers.length % 2 !== 0) return false;
  for (let k = 0; k + 1 < numbers.length; k += 2) {
    const km = Number(numbers[k]!.value);
    const kelvin = Number(numbers[k + 1]!.value);
    if (!(km >= -1 && km <= 120 && kelvin > 100 && kelvin < 400)) return false;
  }
  return true;
}

/** Reads the seed deck's sounding table (Dwyer 1985 DATAFORM .FLY): "geopotential_km temperature_K"
 *  pairs, one pair a line or one value a line; 2-30 levels. */
export function parseSeedTable(text: string): SoundingResult {
  const numbers = seedTableNumbers(text);
  if (!numbers) return { ok: false, error: { line: 0, message: 'a seed table holds only "geopotential_km temperature_K" pairs (one or two numbers a line)' } };
  if (numbers.length % 2 !== 0)
    return { ok: false, error: { line: numbers[numbers.length - 1]!.line, message: `line ${numbers[numbers.length - 1]!.line}: the table holds ${numbers.length} numbers; altitude and temperature must come in pairs` } };
  if (numbers.length > 60)
    return { ok: false, error: { line: 0, message: `the table holds ${numbers.length / 2} levels; the seed's sounding table holds at most 30` } };
  const rows = new RowCollector();
  for (let k = 0; k + 1 < numbers.length; k += 2) {
    const line = numbers[k]!.line;
    rows.add(line, { height: readField(numbers[k]!.value), temperature: readField(numbers[k + 1]!.value) }, {
      height_m: (v) => v * 1000, geopotential: true, temperature_K: (v) => v,
    });
  }
  return finishSounding('seed_table', {}, rows, 'seed sounding table');
}
