// Shared pieces of the sounding parsers: altitude conversions, the 1962 standard
// atmosphere, number fields, and turning collected rows into a checked Sounding.
import type { LineMessage, Sounding, SoundingFormat, SoundingLevel, SoundingResult } from './types';

/** US Standard Atmosphere 1962 effective Earth radius for geopotential altitude, m. */
export const EARTH_RADIUS_M = 6356766;
export const ZERO_CELSIUS_K = 273.15;
export const PA_PER_HPA = 100;

/** Geopotential altitude H (m') of a geometric altitude z (m): H = R z / (R + z). */
export function geopotentialFromGeometric_m(geometric_m: number): number {
  return (EARTH_RADIUS_M * geometric_m) / (EARTH_RADIUS_M + geometric_m);
}

/** Geometric altitude z (m) of a geopotential altitude H (m'): z = R H / (R - H). */
export function geometricFromGeopotential_m(geopotential_m: number): number {
  return (EARTH_RADIUS_M * geopotential_m) / (EARTH_RADIUS_M - geopotential_m);
}

/** Layer bases of the 1962 US Standard Atmosphere (geopotential m) and their lapse rates (K/m). */
export const US1962_BREAKPOINTS_M = [0, 11000, 20000, 32000, 47000, 51000, 71000, 84852] as const;
const US1962_LAPSE_K_PER_M = [-0.0065, 0, 0.001, 0.0028, 0, -0.0028, -0.002] as const;
const US1962_BASE_TEMPERATURES_K: number[] = (() => {
  const t = [288.15];
  for (let i = 0; i < US1962_LAPSE_K_PER_M.length; i++)
    t.push(t[i]! + US1962_LAPSE_K_PER_M[i]! * (US1962_BREAKPOINTS_M[i + 1]! - US1962_BREAKPOINTS_M[i]!));
  return t;
})();

/** Temperature of the 1962 US Standard Atmosphere at a geopotential altitude (m'); below 0 the
 *  tropospheric lapse rate continues, above 84.852 km the top temperature holds. */
export function usStandard1962Temperature_K(geopotential_m: number): number {
  const top = US1962_BREAKPOINTS_M.length - 1;
  if (geopotential_m >= US1962_BREAKPOINTS_M[top]) return US1962_BASE_TEMPERATURES_K[top]!;
  let i = 0;
  while (i < top - 1 && geopotential_m >= US1962_BREAKPOINTS_M[i + 1]!) i++;
  return US1962_BASE_TEMPERATURES_K[i]! + US1962_LAPSE_K_PER_M[i]! * (geopotential_m - US1962_BREAKPOINTS_M[i]!);
}

/** Sea-level pressure of the 1962 US Standard Atmosphere, Pa. */
export const US1962_SEA_LEVEL_PRESSURE_PA = 101325;
// g0 / R (m/s² over J/(kg K)) of the 1962 standard: 9.80665 / 287.053.
const US1962_G0_OVER_R = 9.80665 / 287.053;

/** Pressure of the 1962 US Standard Atmosphere at a geopotential altitude
 *  (m'), hydrostatic through its layers; below 0 the tropospheric lapse rate
 *  continues, above 84.852 km the top layer goes on isothermal. */
export function usStandard1962Pressure_Pa(geopotential_m: number): number {
  let p = US1962_SEA_LEVEL_PRESSURE_PA;
  const top = US1962_BREAKPOINTS_M.length - 1;
  for (let i = 0; i < top + 1; i++) {
    const base = US1962_BREAKPOINTS_M[i]!;
    const last = i === top || geopotential_m < US1962_BREAKPOINTS_M[i + 1]!;
    const to = last ? geopotential_m : US1962_BREAKPOINTS_M[i + 1]!;
    const lapse = i < top ? US1962_LAPSE_K_PER_M[i]! : 0;
    const t0 = US1962_BASE_TEMPERATURES_K[i]!;
    if (lapse === 0) p *= Math.exp((-US1962_G0_OVER_R * (to - base)) / t0);
    else p *= ((t0 + lapse * (to - base)) / t0) ** (-US1962_G0_OVER_R / lapse);
    if (last) return p;
  }
  return p;
}

export function lineMessage(line: number, message: string): LineMessage {
  return { line, message: line > 0 ? `line ${line}: ${message}` : message };
}

/** Splits text into lines (without terminators), dropping a leading byte-order mark. */
export function splitLines(text: string): string[] {
  return text.replace(/^\uFEFF/, '').split(/\r\n|\n|\r/);
}

/** A number field: `missing` when blank or one of the sentinels, `bad` when not a number. */
export type Field = { kind: 'value'; value: number } | { kind: 'missing' } | { kind: 'bad'; text: string };

export function readField(raw: string | undefined, sentinels: readonly number[] = []): Field {
  const text = (raw ?? '').trim();
  if (text === '') return { kind: 'missing' };
  const value = Number(text);
  if (!Number.isFinite(value)) return { kind: 'bad', text };
  if (sentinels.includes(value)) return { kind: 'missing' };
  return { kind: 'value', value };
}

/** One level as a parser read it, before the altitude checks. */
export interface RawLevel {
  line: number;
  height_m: number;
  height_is_geopotential: boolean;
  temperature_K: number;
  pressure_Pa?: number;
}

/** Collects rows, warnings, and the lines skipped for missing data (reported grouped). */
export class RowCollector {
  readonly rows: RawLevel[] = [];
  readonly warnings: LineMessage[] = [];
  private readonly skipped = new Map<string, number[]>();

  warn(line: number, message: string): void {
    this.warnings.push(lineMessage(line, message));
  }

  /** A level left out because a value is missing (such rows are common and reported together). */
  skip(line: number, reason: string): void {
    const lines = this.skipped.get(reason) ?? [];
    lines.push(line);
    this.skipped.set(reason, lines);
  }

  /** Reads the height, temperature and optional pressure fields of a row; records why a row is unusable. */
  add(
    line: number,
    fields: { height: Field; temperature: Field; pressure?: Field },
    convert: { height_m: (v: number) => number; geopotential: boolean; temperature_K: (v: number) => number; pressure_Pa?: (v: number) => number },
  ): void {
    for (const [name, f] of [['height', fields.height], ['temperature', fields.temperature], ['pressure', fields.pressure]] as const) {
      if (f?.kind === 'bad') {
        this.warn(line, `${name} "${f.text}" is not a number; level skipped`);
        return;
      }
    }
    if (fields.temperature.kind !== 'value') return this.skip(line, 'no temperature');
    if (fields.height.kind !== 'value') return this.skip(line, 'no height');
    // Rounded to 1e-9 K and 1e-6 Pa: removes binary noise such as 273.04999999999995 (shorter JSON, same data).
    const temperature_K = round(convert.temperature_K(fields.temperature.value), 9);
    if (!(temperature_K > 100 && temperature_K < 400)) {
      this.warn(line, `temperature ${round(temperature_K, 2)} K is outside 100-400 K; level skipped`);
      return;
    }
    const row: RawLevel = { line, height_m: convert.height_m(fields.height.value), height_is_geopotential: convert.geopotential, temperature_K };
    if (fields.pressure?.kind === 'value' && convert.pressure_Pa) {
      const p = round(convert.pressure_Pa(fields.pressure.value), 6);
      if (p > 0) row.pressure_Pa = p;
      else this.warn(line, `pressure ${fields.pressure.value} is not positive; pressure ignored`);
    }
    this.rows.push(row);
  }

  /** The grouped "skipped for missing data" warnings. */
  skipWarnings(): LineMessage[] {
    const out: LineMessage[] = [];
    for (const [reason, lines] of this.skipped) {
      if (lines.length === 1) out.push(lineMessage(lines[0]!, `${reason}; level skipped`));
      else {
        const shown = lines.slice(0, 8).join(', ') + (lines.length > 8 ? ', ...' : '');
        out.push({ line: lines[0]!, message: `lines ${shown} (${lines.length} levels): ${reason}; skipped` });
      }
    }
    return out;
  }
}

export function round(x: number, decimals: number): number {
  const f = 10 ** decimals;
  return Math.round(x * f) / f;
}

/** Metadata a parser found besides the levels. */
export type SoundingMeta = Omit<Sounding, 'format' | 'levels'>;

/** Turns collected rows into a Sounding: drops non-increasing heights (with a warning) and
 *  requires at least two usable levels. */
export function finishSounding(format: SoundingFormat, meta: SoundingMeta, rows: RowCollector, what: string): SoundingResult {
  const levels: SoundingLevel[] = [];
  const warnings = [...rows.warnings];
  const ordered = topDown(rows.rows) ? [...rows.rows].reverse() : rows.rows;
  if (ordered !== rows.rows) warnings.push(lineMessage(0, 'the levels are listed from the top down; read in reverse'));
  for (const r of ordered) {
    const geopotential_altitude_m = r.height_is_geopotential ? r.height_m : geopotentialFromGeometric_m(r.height_m);
    const geometric_altitude_m = r.height_is_geopotential ? geometricFromGeopotential_m(r.height_m) : r.height_m;
    const previous = levels[levels.length - 1];
    if (previous && !(geopotential_altitude_m > previous.geopotential_altitude_m)) {
      warnings.push(lineMessage(r.line, `height ${round(r.height_m, 2)} m is not above the previous level (${round(r.height_is_geopotential ? previous.geopotential_altitude_m : previous.geometric_altitude_m, 2)} m); level dropped`));
      continue;
    }
    const level: SoundingLevel = { geopotential_altitude_m, geometric_altitude_m, temperature_K: r.temperature_K };
    if (r.pressure_Pa !== undefined) level.pressure_Pa = r.pressure_Pa;
    levels.push(level);
  }
  warnings.push(...rows.skipWarnings());
  warnings.sort((a, b) => a.line - b.line);
  if (levels.length < 2) {
    const why = rows.rows.length === 0 ? 'no level has both a height and a temperature' : `only ${levels.length} level has an increasing height and a temperature`;
    const detail = warnings.length ? ` (${warnings[0]!.message}${warnings.length > 1 ? `; ${warnings.length - 1} more problems` : ''})` : '';
    return { ok: false, error: lineMessage(0, `${what}: ${why}; a sounding needs at least 2 levels${detail}`) };
  }
  const sounding: Sounding = { format, ...dropUndefined(meta), levels };
  if (sounding.surface_pressure_Pa === undefined && levels[0]!.pressure_Pa !== undefined) sounding.surface_pressure_Pa = levels[0]!.pressure_Pa;
  return { ok: true, sounding, warnings };
}

/** Whether a table lists its levels from the top down (the last height below the first, and most steps down). */
function topDown(rows: readonly RawLevel[]): boolean {
  if (rows.length < 2 || !(rows[rows.length - 1]!.height_m < rows[0]!.height_m)) return false;
  let down = 0;
  for (let i = 1; i < rows.length; i++) if (rows[i]!.height_m < rows[i - 1]!.height_m) down++;
  return down > (rows.length - 1) / 2;
}

function dropUndefined<T extends object>(o: T): T {
  return Object.fromEntries(Object.entries(o).filter(([, v]) => v !== undefined)) as T;
}

/** A latitude/longitude pair, or nothing when either is out of range (e.g. the -99.99 sentinel). */
export function validLatLon(lat: number | undefined, lon: number | undefined): { latitude_deg?: number; longitude_deg?: number } {
  if (lat === undefined || lon === undefined || !Number.isFinite(lat) || !Number.isFinite(lon)) return {};
  if (Math.abs(lat) > 90 || Math.abs(lon) > 180 || (lat === -99.99 && lon === -99.99)) return {};
  return { latitude_deg: lat, longitude_deg: lon };
}

/** "YYMMDD/HHMM" (Wyoming, SPC) as ISO 8601 UTC; two-digit years 50-99 are 19xx. */
export function isoFromYymmddHhmm(text: string): string | undefined {
  const m = /^(\d{2})(\d{2})(\d{2})\/(\d{2})(\d{2})$/.exec(text.trim());
  if (!m) return undefined;
  const year = Number(m[1]) >= 50 ? `19${m[1]}` : `20${m[1]}`;
  return `${year}-${m[2]}-${m[3]}T${m[4]}:${m[5]}:00Z`;
}

/** Splits one CSV line on a delimiter, honouring double quotes. */
export function splitCsvLine(line: string, delimiter: string): string[] {
  const out: string[] = [];
  let cell = '';
  let quoted = false;
  for (let i = 0; i < line.length; i++) {
    const c = line[i]!;
    if (quoted) {
      if (c === '"' && line[i + 1] === '"') {
        cell += '"';
        i++;
      } else if (c === '"') quoted = false;
      else cell += c;
    } else if (c === '"') quoted = true;
    else if (c === delimiter) {
      out.push(cell);
      cell = '';
    } else cell += c;
  }
  out.push(cell);
  return out;
}

/** The delimiter of a CSV header line: comma, else semicolon, else tab. */
export function csvDelimiter(header: string): string {
  if (header.includes(',')) return ',';
  if (header.includes(';')) return ';';
  return '\t';
}

/** The index of the first non-blank line not starting with '#', or -1. */
export function firstContentLine(lines: readonly string[]): number {
  return lines.findIndex((l) => l.trim() !== '' && !l.trim().startsWith('#'));
}

/** How many leading lines may precede a CSV header (titles, notes). */
export const CSV_HEADER_SEARCH_LINES = 20;

/** The first of the leading non-blank lines whose cells `findColumns` accepts as a header. */
export function findCsvHeader<C>(lines: readonly string[], findColumns: (header: string[]) => C | null): { index: number; delimiter: string; columns: C } | null {
  let seen = 0;
  for (let i = 0; i < lines.length && seen < CSV_HEADER_SEARCH_LINES; i++) {
    const t = lines[i]!.trim();
    if (t === '' || t.startsWith('#')) continue;
    seen++;
    const delimiter = csvDelimiter(lines[i]!);
    const columns = findColumns(splitCsvLine(lines[i]!, delimiter));
    if (columns) return { index: i, delimiter, columns };
  }
  return null;
}

/** A CSV table: the header's columns as `findColumns` reads them (the header may follow a few title
 *  lines), and the data rows after it (blank and '#' lines skipped); `columns` is null when no header fits. */
export function readCsvTable<C>(
  text: string,
  findColumns: (header: string[]) => C | null,
): { headerLine: number; columns: C | null; rows: { line: number; cells: string[] }[]; cut: { line: number; message: string } | null } {
  const lines = splitLines(text);
  const header = findCsvHeader(lines, findColumns);
  if (!header) return { headerLine: firstContentLine(lines) + 1, columns: null, rows: [], cut: null };
  const rows: { line: number; cells: string[] }[] = [];
  for (let i = header.index + 1; i < lines.length; i++) {
    const t = lines[i]!.trim();
    if (t !== '' && !t.startsWith('#')) rows.push({ line: i + 1, cells: splitCsvLine(lines[i]!, header.delimiter) });
  }
  // The file ends inside its last row, short of the header's fields: it was
  // cut there, and the row's last number may be cut too (QA: a Wyoming CSV
  // cut in "-17.9" read the level as -1 °C, 17 K too warm, without a word).
  // The row is left out; a line break after it, or all its fields, keep it.
  const fields = splitCsvLine(lines[header.index]!, header.delimiter).length;
  const last = rows[rows.length - 1];
  let cut: { line: number; message: string } | null = null;
  if (last && last.line === lines.length && last.cells.length < fields) {
    rows.pop();
    cut = { line: last.line, message: `the file ends inside this row ("${lines[last.line - 1]!.trim().slice(0, 60)}", ${last.cells.length} of the header's ${fields} fields, no line break after it): it was cut short there; row skipped` };
  }
  return { headerLine: header.index + 1, columns: header.columns, rows, cut };
}
