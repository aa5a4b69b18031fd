// University of Wyoming soundings: the TEXT:LIST page (HTML or saved text) and TEXT:CSV.
import {
  PA_PER_HPA, RowCollector, ZERO_CELSIUS_K, finishSounding, isoFromYymmddHhmm, readCsvTable, readField, splitLines,
  validLatLon, type SoundingMeta,
} from './common';
import type { SoundingResult } from './types';

const LIST_HEADER = /^\s*PRES\s+HGHT\s+TEMP\b/;

/** Column spans [start, end) of a right-aligned fixed-width header such as "   PRES   HGHT   TEMP". */
function columnSpans(header: string): Map<string, [number, number]> {
  const spans = new Map<string, [number, number]>();
  let previousEnd = 0;
  for (const m of header.matchAll(/\S+/g)) {
    const end = m.index + m[0].length;
    spans.set(m[0], [previousEnd, end]);
    previousEnd = end;
  }
  return spans;
}

/** Reads the TEXT:LIST "key: value" station block (Station identifier, Observation time, ...). */
function readStationBlock(lines: readonly string[], from: number): Map<string, string> {
  const info = new Map<string, string>();
  for (let i = from; i < lines.length; i++) {
    const text = lines[i]!.replace(/<[^>]*>/g, '');
    if (LIST_HEADER.test(text)) break; // a second sounding on the same page
    const m = /^\s*([A-Za-z][^:]*):\s*(\S.*?)\s*$/.exec(text);
    if (m) info.set(m[1]!.trim().toLowerCase(), m[2]!);
  }
  return info;
}

/** Reads the first sounding of a Wyoming TEXT:LIST page: fixed 7-character columns PRES(hPa) HGHT(m,
 *  geopotential) TEMP(C), blank = missing, then the station information block. */
export function parseWyomingList(text: string): SoundingResult {
  const lines = splitLines(text);
  const headerIndex = lines.findIndex((l) => LIST_HEADER.test(l));
  if (headerIndex < 0) return { ok: false, error: { line: 0, message: 'no "PRES HGHT TEMP" column header: not a Wyoming TEXT:LIST sounding' } };
  const spans = columnSpans(lines[headerIndex]!);
  const field = (line: string, name: string) => {
    const span = spans.get(name);
    return span ? line.slice(span[0], span[1]) : undefined;
  };
  const rows = new RowCollector();
  let first = headerIndex + 1;
  while (first < lines.length && (lines[first]!.trim() === '' || /^\s*hPa\b/.test(lines[first]!) || /^-+\s*$/.test(lines[first]!.trim()))) first++;
  let i = first;
  while (i < lines.length && lines[i]!.trim() !== '' && !lines[i]!.trimStart().startsWith('<') && /^\s*[-\d.]/.test(lines[i]!)) i++;
  // A page ends its table with </PRE> and the station information; a file
  // with nothing after the table was cut short, maybe inside its last row
  // ("597.5 4267 -1" once read as -1 °C): that row is left out, unless a
  // line break shows it whole.
  let end = i;
  if (i > first && lines.slice(i).every((l) => l.trim() === '')) {
    const last = i - 1;
    const whole = i < lines.length;
    if (!whole) end = last;
    rows.warn(
      last + 1,
      `the file ends inside the table (no </PRE> or station information after it), so it may be cut short; ${whole ? 'levels above it may be missing' : `this last row ("${lines[last]!.trim()}") may be cut and is skipped`}`,
    );
  }
  for (let k = first; k < end; k++) {
    const line = lines[k]!;
    rows.add(
      k + 1,
      { pressure: readField(field(line, 'PRES')), height: readField(field(line, 'HGHT')), temperature: readField(field(line, 'TEMP')) },
      { height_m: (v) => v, geopotential: true, temperature_K: (v) => v + ZERO_CELSIUS_K, pressure_Pa: (v) => v * PA_PER_HPA },
    );
  }
  const info = readStationBlock(lines, i);
  const later = lines.findIndex((l, k) => k > i && LIST_HEADER.test(l));
  if (later >= 0) rows.warn(later + 1, 'the page holds more soundings; only the first is read');
  const title = lines.slice(0, headerIndex).map((l) => /<H2>\s*(.*?)\s+Observations at\b/i.exec(l)?.[1]).find((t) => t);
  const number = (key: string) => {
    const v = info.get(key);
    return v === undefined || !Number.isFinite(Number(v)) ? undefined : Number(v);
  };
  const meta: SoundingMeta = {
    station: title ?? info.get('station identifier') ?? info.get('station number'),
    time_utc: isoFromYymmddHhmm(info.get('observation time') ?? ''),
    ...validLatLon(number('station latitude'), number('station longitude')),
    elevation_m: number('station elevation'),
  };
  return finishSounding('wyoming_list', meta, rows, 'Wyoming TEXT:LIST sounding');
}

/** A normalised CSV header name: lower case, trimmed, BOM removed. */
function headerName(cell: string): string {
  return cell.replace(/^\uFEFF/, '').trim().toLowerCase();
}

/** Column indices and units of a Wyoming CSV header (TEXT:CSV, or the TEXT:LIST columns saved as CSV). */
export function wyomingCsvColumns(header: readonly string[]): { pressure: number; pressureScale_Pa: number; height: number; temperature: number; time: number; latitude: number; longitude: number } | null {
  const names = header.map(headerName);
  const find = (...candidates: string[]) => names.findIndex((n) => candidates.includes(n));
  const height = find('geopotential height_m', 'hght');
  const temperature = find('temperature_c', 'temp');
  const pressure = find('pressure_hpa', 'pres', 'pressure_pa');
  if (height < 0 || temperature < 0 || pressure < 0) return null;
  return {
    pressure,
    pressureScale_Pa: names[pressure] === 'pressure_pa' ? 1 : PA_PER_HPA,
    height,
    temperature,
    time: find('time'),
    latitude: find('latitude'),
    longitude: find('longitude'),
  };
}

/** Reads a Wyoming CSV: header row naming pressure (hPa), geopotential height (m) and temperature (C). */
export function parseWyomingCsv(text: string): SoundingResult {
  const table = readCsvTable(text, wyomingCsvColumns);
  const columns = table.columns;
  if (!columns) return { ok: false, error: { line: table.headerLine, message: 'the header does not name pressure_hPa, geopotential height_m and temperature_C (or PRES, HGHT, TEMP): not a Wyoming CSV' } };
  const rows = new RowCollector();
  if (table.cut) rows.warn(table.cut.line, table.cut.message);
  const meta: SoundingMeta = {};
  for (const { line, cells } of table.rows) {
    if (meta.time_utc === undefined && columns.time >= 0) {
      const t = /^(\d{4}-\d\d-\d\d)[ T](\d\d:\d\d(:\d\d)?)/.exec((cells[columns.time] ?? '').trim());
      if (t) meta.time_utc = `${t[1]}T${t[3] ? t[2] : `${t[2]}:00`}Z`;
    }
    if (meta.latitude_deg === undefined && columns.latitude >= 0 && columns.longitude >= 0)
      Object.assign(meta, validLatLon(Number(cells[columns.latitude]), Number(cells[columns.longitude])));
    rows.add(
      line,
      { pressure: readField(cells[columns.pressure]), height: readField(cells[columns.height]), temperature: readField(cells[columns.temperature]) },
      { height_m: (v) => v, geopotential: true, temperature_K: (v) => v + ZERO_CELSIUS_K, pressure_Pa: (v) => v * columns.pressureScale_Pa },
    );
  }
  return finishSounding('wyoming_csv', meta, rows, 'Wyoming CSV sounding');
}
