// SHARPpy/SPC "%RAW%" soundings and NOAA RAOB (LINTYP) CSV exports.
import {
  PA_PER_HPA, RowCollector, ZERO_CELSIUS_K, finishSounding, geometricFromGeopotential_m, isoFromYymmddHhmm,
  readCsvTable, readField, splitLines, validLatLon, type SoundingMeta,
} from './common';
import type { SoundingResult } from './types';

/** Reads a SHARPpy/SPC file: %TITLE% (station, YYMMDD/HHMM, optional lat,lon), then %RAW% rows
 *  "pres (hPa), hght (m, geopotential), temp (C), dwpt, wdir, wspd" up to %END%; -9999 missing. */
export function parseSharppy(text: string): SoundingResult {
  const lines = splitLines(text);
  const start = lines.findIndex((l) => l.trim().toUpperCase() === '%RAW%');
  if (start < 0) return { ok: false, error: { line: 0, message: 'no %RAW% section: not a SHARPpy/SPC sounding' } };
  const meta: SoundingMeta = {};
  const titleAt = lines.findIndex((l) => l.trim().toUpperCase() === '%TITLE%');
  if (titleAt >= 0 && titleAt + 1 < lines.length) {
    const [station, time, position] = lines[titleAt + 1]!.trim().split(/\s+/);
    meta.station = station;
    meta.time_utc = time ? isoFromYymmddHhmm(time) : undefined;
    const [lat, lon] = (position ?? '').split(',').map(Number);
    Object.assign(meta, validLatLon(lat, lon));
  }
  const rows = new RowCollector();
  let i = start + 1;
  for (; i < lines.length; i++) {
    const line = lines[i]!;
    if (line.trim().toUpperCase() === '%END%') break;
    if (line.trim() === '') continue;
    const cells = line.split(',');
    if (cells.length < 3) {
      rows.warn(i + 1, `expected "pres, hght, temp, ..." but found ${cells.length} field${cells.length === 1 ? '' : 's'}; line skipped`);
      continue;
    }
    rows.add(
      i + 1,
      { pressure: readField(cells[0], [-9999]), height: readField(cells[1], [-9999]), temperature: readField(cells[2], [-9999]) },
      { height_m: (v) => v, geopotential: true, temperature_K: (v) => v + ZERO_CELSIUS_K, pressure_Pa: (v) => v * PA_PER_HPA },
    );
  }
  if (i >= lines.length) rows.warn(lines.length, 'no %END% after %RAW%; read to the end of the file');
  return finishSounding('sharppy', meta, rows, 'SHARPpy sounding');
}

/** The RAOB CSV header: LINTYP, PRESSURE, HEIGHT, TEMP columns. */
export function raobColumns(header: readonly string[]): { type: number; pressure: number; height: number; temperature: number } | null {
  const names = header.map((c) => c.replace(/^\uFEFF/, '').trim().toUpperCase());
  const type = names.indexOf('LINTYP');
  const pressure = names.indexOf('PRESSURE');
  const height = names.indexOf('HEIGHT');
  const temperature = names.indexOf('TEMP');
  return type < 0 || pressure < 0 || height < 0 || temperature < 0 ? null : { type, pressure, height, temperature };
}

/** Reads a NOAA RAOB CSV: LINTYP (9 = surface), PRESSURE (tenths of hPa), HEIGHT (geopotential m),
 *  TEMP (tenths of C); 99999 missing. */
export function parseRaobCsv(text: string): SoundingResult {
  const table = readCsvTable(text, raobColumns);
  const columns = table.columns;
  if (!columns) return { ok: false, error: { line: table.headerLine, message: 'the header does not name LINTYP, PRESSURE, HEIGHT and TEMP: not a RAOB CSV' } };
  const rows = new RowCollector();
  if (table.cut) rows.warn(table.cut.line, table.cut.message);
  const meta: SoundingMeta = {};
  for (const { line, cells } of table.rows) {
    const pressure = readField(cells[columns.pressure], [99999]);
    const height = readField(cells[columns.height], [99999]);
    if ((cells[columns.type] ?? '').trim() === '9' && meta.elevation_m === undefined) {
      if (height.kind === 'value') meta.elevation_m = geometricFromGeopotential_m(height.value);
      if (pressure.kind === 'value') meta.surface_pressure_Pa = (pressure.value / 10) * PA_PER_HPA;
    }
    rows.add(line, { pressure, height, temperature: readField(cells[columns.temperature], [99999]) }, {
      height_m: (v) => v, geopotential: true, temperature_K: (v) => v / 10 + ZERO_CELSIUS_K, pressure_Pa: (v) => (v / 10) * PA_PER_HPA,
    });
  }
  return finishSounding('raob_csv', meta, rows, 'RAOB CSV sounding');
}
