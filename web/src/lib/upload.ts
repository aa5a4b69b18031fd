// Classifies an uploaded file: scenario JSON, a seed deck, a measured flight log, or a sounding.
import { SOUNDING_FORMAT_NAMES, detectSoundingFormat, type SoundingFormat } from './sounding';

export type UploadKind = 'scenario_json' | 'fly' | 'rfv' | 'cmv' | 'gaf' | 'measured_csv' | 'sounding';

/** The columns a measured flight was recognised by (header names as written in the file). */
export interface MeasuredColumns {
  time: string;
  altitude?: string;
  pressure?: string;
}

export type UploadClass =
  | { kind: UploadKind; soundingFormat?: SoundingFormat; measuredColumns?: MeasuredColumns }
  | { kind: null; error: string };

const DECK_EXTENSIONS: Record<string, UploadKind> = { fly: 'fly', rfv: 'rfv', cmv: 'cmv', gaf: 'gaf' };

/** A header cell as a key: BOM and unit brackets removed, lower case, spaces to "_" ("GPS altitude" -> "gps_altitude"). */
function headerKey(cell: string): string {
  return cell.replace(/^\uFEFF/, '').trim().toLowerCase().replace(/[()[\]]/g, ' ').trim().replace(/[\s-]+/g, '_');
}

const TIME_KEYS = /^(time|time_s|t_s|elapsed_s|elapsed|flight_time_s|time_utc|utc|timestamp|datetime|date_time|gps_time|time_min)$/;
/** Altitude columns in order of preference: explicit units, GPS (geometric), plain, then pressure altitude. */
const ALTITUDE_KEYS = [
  /^(altitude|alt|z)_(m|ft|km)$/, /^gps_(altitude|alt)(_m|_ft)?$/, /^(altitude|alt)$/, /^(baro|pressure)_(altitude|alt)(_m|_ft)?$/, /^height_(m|ft)$/,
];
const PRESSURE_KEYS = /^((baro_)?(pressure|press)(_pa|_hpa|_mb|_mbar)?)$/;

/** The first header-like line of a CSV (comma, semicolon or tab separated), as raw cells. */
function csvHeaderCells(text: string): string[] | null {
  const line = text.split(/\r\n|\n|\r/).find((l) => l.trim() !== '' && !l.trim().startsWith('#'));
  if (line === undefined) return null;
  const delimiter = line.includes(',') ? ',' : line.includes(';') ? ';' : line.includes('\t') ? '\t' : null;
  if (!delimiter) return null;
  return line.split(delimiter).map((c) => c.replace(/^\s*"|"\s*$/g, ''));
}

/** The time and altitude (or pressure) columns of a flight-log header, or null when it lacks them. */
export function measuredColumns(text: string): MeasuredColumns | null {
  const cells = csvHeaderCells(text);
  if (!cells) return null;
  const find = (...patterns: RegExp[]) => {
    for (const pattern of patterns) {
      const cell = cells.find((c) => pattern.test(headerKey(c)));
      if (cell !== undefined) return cell.replace(/^\uFEFF/, '').trim();
    }
    return undefined;
  };
  const time = find(TIME_KEYS);
  const altitude = find(...ALTITUDE_KEYS);
  const pressure = find(PRESSURE_KEYS);
  if (time === undefined || (altitude === undefined && pressure === undefined)) return null;
  const out: MeasuredColumns = { time };
  if (altitude !== undefined) out.altitude = altitude;
  if (pressure !== undefined) out.pressure = pressure;
  return out;
}

function extensionOf(fileName: string): string {
  const m = /\.([^./\\]+)$/.exec(fileName.trim());
  return m ? m[1]!.toLowerCase() : '';
}

function scenarioJson(text: string): { ok: true } | { ok: false; error: string } {
  try {
    const x: unknown = JSON.parse(text);
    return typeof x === 'object' && x !== null && !Array.isArray(x) ? { ok: true } : { ok: false, error: 'holds JSON but not an object (a scenario is a JSON object)' };
  } catch (e) {
    return { ok: false, error: `is not valid JSON (${e instanceof Error ? e.message : String(e)})` };
  }
}

export const ACCEPTED_UPLOADS =
  'a scenario (.json); seed decks (.fly, .rfv, .cmv, .gaf); a measured flight CSV with a time column ' +
  '(time_s, time_utc, timestamp, time, ...) and an altitude (altitude_m, altitude_ft, alt, ...) or pressure column; ' +
  `or a sounding: ${Object.values(SOUNDING_FORMAT_NAMES).join('; ')}`;

/** What an uploaded file is: by extension (.fly, .rfv, .cmv, .gaf, .json) first, then by content.
 *  Soundings in a radiosonde format win over flight logs (a Wyoming CSV has time and pressure columns);
 *  a CSV with a time and an altitude or pressure column is a measured flight; plain CSV soundings and
 *  seed tables come last. */
export function classifyUpload(fileName: string, text: string): UploadClass {
  const ext = extensionOf(fileName);
  const deck = DECK_EXTENSIONS[ext];
  if (deck) return { kind: deck };
  if (ext === 'json') {
    const json = scenarioJson(text);
    return json.ok ? { kind: 'scenario_json' } : { kind: null, error: `${fileName} ${json.error}` };
  }
  if (text.trim() === '') return { kind: null, error: `${fileName} is empty` };
  if (text.trim().startsWith('{') && scenarioJson(text).ok) return { kind: 'scenario_json' };
  const format = detectSoundingFormat(text, fileName);
  if (format && format !== 'plain_csv' && format !== 'seed_table') return { kind: 'sounding', soundingFormat: format };
  const measured = measuredColumns(text);
  if (measured) return { kind: 'measured_csv', measuredColumns: measured };
  if (format) return { kind: 'sounding', soundingFormat: format };
  return { kind: null, error: `${fileName || 'the file'} is not a file this page reads. Accepted: ${ACCEPTED_UPLOADS}` };
}

/** The upload that takes every file but a sounding, as its label names it (web/index.html). */
export const MAIN_UPLOAD = '"Measured flight, deck or files"';

/** Why a file given to the sounding slot is another slot's, or empty: "it is
 *  a measured flight (columns time_s, altitude_m), not a sounding: ..." (a measured
 *  CSV, a scenario or a deck there once got the list of sounding formats
 *  alone, and an empty file too). Null for anything else, whose refusal the
 *  sounding reader words itself. The reason does not name the file: the
 *  line it goes in does. */
export function notASoundingReason(fileName: string, text: string): string | null {
  if (text.trim() === '') return fileName ? 'the file is empty' : 'the text pasted is empty';
  const kind = classifyUpload(fileName, text);
  const elsewhere = `not a sounding: the ${MAIN_UPLOAD} upload takes it`;
  switch (kind.kind) {
    case 'measured_csv': {
      const columns = kind.measuredColumns;
      const named = columns ? [columns.time, columns.altitude ?? columns.pressure].filter(Boolean).join(', ') : '';
      return `it is a measured flight${named ? ` (columns ${named})` : ''}, ${elsewhere}`;
    }
    case 'scenario_json':
      return `it is a scenario (JSON), ${elsewhere}`;
    case 'fly':
      return `it is a seed deck (.FLY), ${elsewhere}, with its .RFV, .CMV and .GAF`;
    case 'rfv':
    case 'cmv':
    case 'gaf':
      return `it is a seed file (.${kind.kind.toUpperCase()}), ${elsewhere}, with its .FLY deck or on its own`;
    default:
      return null;
  }
}
