// Soundings: format detection, parsing (one parser per format, in ./sounding/), and the
// scenario "atmosphere" block the C++ core reads.
import {
  US1962_BREAKPOINTS_M, findCsvHeader, splitLines, usStandard1962Temperature_K,
} from './sounding/common';
import { IGRA2_HEADER, parseIgra2Derived, parseIgra2Raw } from './sounding/igra2';
import { looksLikeSeedTable, parsePlainCsv, parseSeedTable, plainCsvColumns } from './sounding/plain';
import { parseRaobCsv, parseSharppy, raobColumns } from './sounding/spc';
import type { Sounding, SoundingFormat, SoundingResult } from './sounding/types';
import { parseWyomingCsv, parseWyomingList, wyomingCsvColumns } from './sounding/wyoming';

export type { LineMessage, Sounding, SoundingFormat, SoundingLevel, SoundingResult } from './sounding/types';
export {
  EARTH_RADIUS_M, geometricFromGeopotential_m, geopotentialFromGeometric_m, usStandard1962Pressure_Pa, usStandard1962Temperature_K,
} from './sounding/common';

/** Human names of the formats, for messages and menus. */
export const SOUNDING_FORMAT_NAMES: Record<SoundingFormat, string> = {
  wyoming_list: 'University of Wyoming TEXT:LIST (HTML page or text)',
  wyoming_csv: 'University of Wyoming CSV',
  igra2_raw: 'IGRA2 sounding data',
  igra2_derived: 'IGRA2 derived parameters',
  raob_csv: 'NOAA RAOB CSV (LINTYP, PRESSURE, HEIGHT, TEMP)',
  sharppy: 'SHARPpy/SPC %RAW%',
  plain_csv: 'CSV with height_m (or altitude_m, geopotential_altitude_m, height_ft) and temperature_K/_C/_F columns',
  seed_table: 'seed 30-level table ("geopotential_km temperature_K" pairs)',
};

const PARSERS: Record<SoundingFormat, (text: string) => SoundingResult> = {
  wyoming_list: parseWyomingList,
  wyoming_csv: parseWyomingCsv,
  igra2_raw: parseIgra2Raw,
  igra2_derived: parseIgra2Derived,
  raob_csv: parseRaobCsv,
  sharppy: parseSharppy,
  plain_csv: parsePlainCsv,
  seed_table: parseSeedTable,
};

/** Recognises a sounding format from the content (the file name is only a tie-breaker for IGRA2). */
export function detectSoundingFormat(text: string, fileName?: string): SoundingFormat | null {
  const lines = splitLines(text);
  if (lines.some((l) => l.trim().toUpperCase() === '%RAW%')) return 'sharppy';
  const first = lines.find((l) => l.trim() !== '');
  if (first !== undefined && IGRA2_HEADER.test(first)) {
    if (/drvd/i.test(fileName ?? '')) return 'igra2_derived';
    return first.trimEnd().length > 100 ? 'igra2_derived' : 'igra2_raw';
  }
  if (lines.some((l) => /^\s*PRES\s+HGHT\s+TEMP\b/.test(l))) return 'wyoming_list';
  if (findCsvHeader(lines, raobColumns)) return 'raob_csv';
  if (findCsvHeader(lines, wyomingCsvColumns)) return 'wyoming_csv';
  if (findCsvHeader(lines, plainCsvColumns)) return 'plain_csv';
  if (looksLikeSeedTable(text)) return 'seed_table';
  return null;
}

/** Parses a sounding in the given (or detected) format; never throws. */
export function parseSounding(text: string, fileName?: string, format?: SoundingFormat): SoundingResult {
  try {
    const chosen = format ?? detectSoundingFormat(text, fileName);
    if (!chosen)
      return {
        ok: false,
        error: { line: 0, message: `${fileName ? `${fileName} is` : 'this is'} not a sounding this page reads; accepted: ${Object.values(SOUNDING_FORMAT_NAMES).join('; ')}` },
      };
    const result = PARSERS[chosen](text);
    if (result.ok && fileName) result.sounding.file_name = fileName;
    return result;
  } catch (e) {
    return { ok: false, error: { line: 0, message: `could not read the sounding: ${e instanceof Error ? e.message : String(e)}` } };
  }
}

export interface ScenarioAtmosphere {
  kind: 'sounding';
  levels: [number, number][];
  first_level_pressure_Pa?: number;
  tropopause: 'wmo';
  source: string;
}

export interface ScenarioLaunchFromSounding {
  elevation_m?: number;
  pressure_Pa?: number;
  latitude_deg?: number;
  longitude_deg?: number;
}

/** Most levels handed to the core. */
export const MAX_SCENARIO_LEVELS = 200;
/** Width of the blend from the sounding's top temperature into the standard atmosphere, m'. */
export const BLEND_DEPTH_M = 5000;

/** Evenly thins [H, T] levels to at most `budget`, keeping the first, the last and the coldest. */
export function thinLevels(levels: readonly [number, number][], budget: number): [number, number][] {
  if (levels.length <= budget) return [...levels];
  let coldest = 0;
  levels.forEach((l, i) => {
    if (l[1] < levels[coldest]![1]) coldest = i;
  });
  const keep = new Set<number>([coldest]);
  const even = Math.max(2, budget - 1);
  for (let k = 0; k < even; k++) keep.add(Math.round((k * (levels.length - 1)) / (even - 1)));
  return [...keep].sort((a, b) => a - b).map((i) => levels[i]!);
}

/** Levels above the sounding's top, up to `top_m`, so the core's atmosphere reaches float altitude.
 *  Choice: temperature = standard(H) + (T_top - standard(H_top)) * w(H), with w falling linearly
 *  from 1 at the top of the sounding to 0 at BLEND_DEPTH_M above it. The profile is continuous at
 *  the top, keeps the observed anomaly near it, and relaxes to the 1962 standard (the best neutral
 *  guess) higher up. Points every 1 km through the blend (the blend is not linear between standard
 *  breakpoints), then at the standard breakpoints, then at `top_m`. */
export function extensionLevels(topH_m: number, topT_K: number, top_m: number): [number, number][] {
  if (!(top_m > topH_m)) return [];
  const anomaly_K = topT_K - usStandard1962Temperature_K(topH_m);
  const at = new Set<number>();
  for (let d = 1000; d <= BLEND_DEPTH_M; d += 1000) at.add(topH_m + d);
  for (const b of US1962_BREAKPOINTS_M) at.add(b);
  at.add(top_m);
  return [...at]
    .filter((h) => h > topH_m && h <= top_m)
    .sort((a, b) => a - b)
    .map((h) => {
      const w = Math.max(0, 1 - (h - topH_m) / BLEND_DEPTH_M);
      return [h, usStandard1962Temperature_K(h) + anomaly_K * w];
    });
}

/** The atmosphere's source, as the Atmosphere panel names it: "72365 ABQ
 *  2012-06-22T12:00:00Z (abq.txt), wyoming_list". The file is in brackets
 *  only after the station and time; a table without them is named by its
 *  file alone (the panel once read "Sounding: (pdas_us1976_table.csv), ..."). */
export function soundingSource(s: Pick<Sounding, 'station' | 'time_utc' | 'file_name' | 'format'>): string {
  const label = [s.station, s.time_utc].filter(Boolean).join(' ');
  const named = label && s.file_name ? `${label} (${s.file_name})` : label || s.file_name || 'sounding';
  return `${named}, ${s.format}`;
}

/** The scenario's atmosphere block and launch fields from a sounding, and
 *  how many of its levels it keeps (`kept`: thinned to fit MAX_SCENARIO_LEVELS
 *  with the `added` levels above its top). */
export function soundingToScenario(
  s: Sounding,
  options?: { extendToGeopotential_m?: number },
): { atmosphere: ScenarioAtmosphere; launch: ScenarioLaunchFromSounding; kept: number; added: number } {
  const observed = s.levels.map((l): [number, number] => [l.geopotential_altitude_m, l.temperature_K]);
  const top = observed[observed.length - 1]!;
  const extension = extensionLevels(top[0], top[1], options?.extendToGeopotential_m ?? 50000).slice(0, MAX_SCENARIO_LEVELS - 2);
  const thinned = thinLevels(observed, MAX_SCENARIO_LEVELS - extension.length);
  const levels = [...thinned, ...extension];
  const atmosphere: ScenarioAtmosphere = { kind: 'sounding', levels, tropopause: 'wmo', source: soundingSource(s) };
  const firstPressure = s.levels[0]?.pressure_Pa;
  if (firstPressure !== undefined) atmosphere.first_level_pressure_Pa = firstPressure;
  const launch: ScenarioLaunchFromSounding = { elevation_m: s.elevation_m ?? s.levels[0]?.geometric_altitude_m };
  if (s.surface_pressure_Pa !== undefined) launch.pressure_Pa = s.surface_pressure_Pa;
  if (s.latitude_deg !== undefined) launch.latitude_deg = s.latitude_deg;
  if (s.longitude_deg !== undefined) launch.longitude_deg = s.longitude_deg;
  return { atmosphere, launch, kept: thinned.length, added: extension.length };
}

/** What became of a sounding's levels in the scenario, for the upload log:
 *  the page thins a long sounding and extends it above its top, and the
 *  Atmosphere panel counts the levels in the scenario (QA: "256 levels" in
 *  the log, "199 levels" in the panel, and not a word why). Null when the
 *  scenario holds the sounding's levels as they are. */
export function levelsNote(read: number, kept: number, added: number): string | null {
  const parts: string[] = [];
  if (kept < read)
    parts.push(`${kept} of its ${read} levels kept: thinned evenly to fit the ${MAX_SCENARIO_LEVELS} levels the page gives the core, the lowest, the top and the coldest always among them`);
  if (added > 0) parts.push(`${added} level${added === 1 ? '' : 's'} added above its top, blending into the 1962 standard atmosphere within ${BLEND_DEPTH_M / 1000} km`);
  if (!parts.length) return null;
  return `${parts.join('; ')}: ${kept + added} levels in the atmosphere`;
}

/** A sounding made more than this long before or after the release (s) is
 *  not the flight's own: the morning's sounding is hours from it. */
export const SOUNDING_AGE_NOTE_S = 2 * 86400;

/** "the sounding was made at 2012-06-22T12:00Z, 5198.4 days before the
 *  release time (…)": an upload log line when the sounding and the release
 *  are days apart (the atmosphere is then another day's), null when they are
 *  not or either time is unknown. */
export function soundingAgeNote(soundingTimeUtc: string | undefined, releaseTimeUtc: unknown): string | null {
  if (soundingTimeUtc === undefined || typeof releaseTimeUtc !== 'string') return null;
  const made = Date.parse(soundingTimeUtc);
  const release = Date.parse(releaseTimeUtc);
  if (!Number.isFinite(made) || !Number.isFinite(release)) return null;
  const apart_s = (release - made) / 1000;
  if (Math.abs(apart_s) <= SOUNDING_AGE_NOTE_S) return null;
  const days = (Math.abs(apart_s) / 86400).toFixed(1);
  return `the sounding was made at ${soundingTimeUtc}, ${days} days ${apart_s > 0 ? 'before' : 'after'} the release time (launch.time_utc ${releaseTimeUtc}): the atmosphere is another day's, and the sun follows the release time`;
}

/** Whether a sounding names its station (a station id, position or elevation);
 *  plain tables and the standard-atmosphere tables do not. */
export function hasStationInfo(s: Sounding): boolean {
  return s.station !== undefined || s.latitude_deg !== undefined || s.longitude_deg !== undefined || s.elevation_m !== undefined;
}

/** One launch field a sounding changed, for the upload log. */
export interface LaunchChange {
  field: string;
  from: unknown;
  to: unknown;
  why: string;
}

function shown(v: unknown, unit: string): string {
  if (v === undefined) return 'unset';
  if (typeof v === 'number') return `${Number(v.toPrecision(8))}${unit ? ` ${unit}` : ''}`;
  return JSON.stringify(v);
}

/** "launch.elevation_m: 1260 m → 180 m (…)" */
export function describeLaunchChange(c: LaunchChange): string {
  const unit = c.field.endsWith('_m') ? 'm' : c.field.endsWith('_deg') ? '°' : c.field.endsWith('_Pa') ? 'Pa' : '';
  return `${c.field}: ${shown(c.from, unit)} → ${shown(c.to, unit)} (${c.why})`;
}

/** A station within this great-circle distance of the launch (km) is the
 *  launch site's own sounding: the nearest radiosonde station is often 200
 *  to 300 km from a launch site (Fort Sumner's is Albuquerque, 226 km), and
 *  the engineer who loads its sounding flies from the site. A station
 *  farther away sounds somewhere else, and the launch moves to it. */
export const NEARBY_STATION_KM = 500;

/** How far below a nearby station's first level a launch may stay (m): the
 *  core carries the first layer's lapse rate down to 2 km below it; more
 *  than a kilometre of air that the sounding did not see is a mountain
 *  station's, and the launch moves to it. */
export const BELOW_FIRST_LEVEL_M = 1000;

/** The great-circle distance between two positions, km (haversine, on a
 *  sphere of the Earth's mean radius). */
export function greatCircle_km(lat1_deg: number, lon1_deg: number, lat2_deg: number, lon2_deg: number): number {
  const rad = Math.PI / 180;
  const a =
    Math.sin(((lat2_deg - lat1_deg) * rad) / 2) ** 2 +
    Math.cos(lat1_deg * rad) * Math.cos(lat2_deg * rad) * Math.sin(((lon2_deg - lon1_deg) * rad) / 2) ** 2;
  return 2 * 6371.0 * Math.asin(Math.min(1, Math.sqrt(a)));
}

/** The scenario's launch block after a sounding, and what changed in it.
 *  - The elevation the user gave is kept when the sounding reaches down to it
 *    (its lowest level at or below it); otherwise a sounding with station
 *    information moves the launch up to its lowest level (the station),
 *    unless it is the launch site's own (below).
 *  - A table without station information (a plain CSV, a standard-atmosphere
 *    table) never moves the launch.
 *  - A sounding with the station's position moves the latitude and longitude
 *    to it, and names the site after the station.
 *  - Neither moves for the launch site's own sounding: a station within
 *    NEARBY_STATION_KM that starts at most BELOW_FIRST_LEVEL_M above the
 *    launch. The launch then stays, and `notes` says how far the station is.
 *  - A given ground pressure goes when the sounding has pressures: the core
 *    then takes the ground pressure from the sounding. */
export function launchFromSounding(
  s: Sounding,
  current: Readonly<Record<string, unknown>>,
  atmosphere: Pick<ScenarioAtmosphere, 'first_level_pressure_Pa'> = {},
): { launch: Record<string, unknown>; changes: LaunchChange[]; notes: string[] } {
  const launch: Record<string, unknown> = { ...current };
  const changes: LaunchChange[] = [];
  const notes: string[] = [];
  const set = (field: string, to: unknown, why: string) => {
    const from = launch[field];
    if (from === to || (typeof from === 'number' && typeof to === 'number' && Math.abs(from - to) < 1e-9)) return;
    if (to === undefined) delete launch[field];
    else launch[field] = to;
    changes.push({ field: `launch.${field}`, from, to, why });
  };
  const station = hasStationInfo(s);
  const lowest = s.levels[0]?.geometric_altitude_m;
  const elevation = typeof current.elevation_m === 'number' ? current.elevation_m : undefined;
  if (station && lowest !== undefined) {
    const covered = elevation !== undefined && lowest <= elevation + 0.5;
    const lat = current.latitude_deg;
    const lon = current.longitude_deg;
    const distance_km =
      s.latitude_deg !== undefined && s.longitude_deg !== undefined && typeof lat === 'number' && typeof lon === 'number'
        ? greatCircle_km(lat, lon, s.latitude_deg, s.longitude_deg)
        : undefined;
    // The launch site's own sounding: a station nearby that reaches down to
    // the launch, or to within BELOW_FIRST_LEVEL_M of it (Albuquerque's
    // starts at 1619 m, 359 m above Fort Sumner).
    const under_m = elevation !== undefined ? lowest - elevation : Infinity;
    if (distance_km !== undefined && distance_km <= NEARBY_STATION_KM && under_m <= BELOW_FIRST_LEVEL_M) {
      const where = `the sounding's station${s.station ? ` ${s.station}` : ''} is ${distance_km.toFixed(0)} km from the launch site`;
      const under =
        under_m > 0.5
          ? `, ${under_m.toFixed(0)} m below the sounding's first level (its first layer's lapse rate, at most the dry adiabat's, is carried down to it)`
          : '';
      if (distance_km >= 1 || under)
        notes.push(`${where}: the launch stays there${under} (a station more than ${NEARBY_STATION_KM} km away, or starting more than ${BELOW_FIRST_LEVEL_M} m above the launch, moves it)`);
    } else {
      if (!covered) {
        const to = s.elevation_m !== undefined && s.elevation_m >= lowest - 0.5 ? s.elevation_m : lowest;
        set('elevation_m', to, `the sounding starts at ${Number(lowest.toPrecision(6))} m, above the launch elevation: the launch moves to its station`);
      }
      if (s.latitude_deg !== undefined && s.longitude_deg !== undefined) {
        const before = changes.length;
        set('latitude_deg', s.latitude_deg, "the sounding's station");
        set('longitude_deg', s.longitude_deg, "the sounding's station");
        // The old site's name would now be wrong: name the station, or its position.
        const station = s.station ?? `station at ${Number(s.latitude_deg.toFixed(4))}, ${Number(s.longitude_deg.toFixed(4))}`;
        if (changes.length > before) {
          set('site', `${station} (the sounding's station)`, 'the position is now the station\'s');
          // The elevation stays where the sounding reaches down to it, but
          // the launch is now the station's: said, with how far above the
          // station's ground it lies (QA: Camborne's, first level 88 m,
          // kept Fort Sumner's 1260 m without a word).
          if (covered && elevation !== undefined && elevation - lowest > 0.5)
            notes.push(
              `launch.elevation_m kept at ${Number(elevation.toPrecision(8))} m, ${(elevation - lowest).toFixed(0)} m above the sounding's first level (${lowest.toFixed(0)} m): set it to the station's if the balloon is launched there`,
            );
        }
      }
    }
  }
  if ((s.surface_pressure_Pa !== undefined || atmosphere.first_level_pressure_Pa !== undefined) && launch.pressure_Pa !== undefined)
    set('pressure_Pa', undefined, 'the ground pressure now comes from the sounding');
  return { launch, changes, notes };
}

/** The lowest launch elevation the core takes, m. */
export const LOWEST_LAUNCH_M = -500;

/** A sounding put into a scenario for its launch: the atmosphere block, the
 *  launch block (launchFromSounding) and lines for the upload log. Levels
 *  deeper below ground than any launch can be (below -500 m) are left out
 *  when the sounding still reaches down to the launch without them: a
 *  standard-atmosphere table that starts 5 km below sea level would
 *  otherwise give a first-level pressure (178 kPa) beyond what the core takes. */
export function soundingForLaunch(
  s: Sounding,
  current: Readonly<Record<string, unknown>>,
  options?: { extendToGeopotential_m?: number },
): { atmosphere: ScenarioAtmosphere; launch: Record<string, unknown>; changes: LaunchChange[]; notes: string[] } {
  const first = launchFromSounding(s, current, { first_level_pressure_Pa: s.levels[0]?.pressure_Pa });
  const elevation = typeof first.launch.elevation_m === 'number' ? first.launch.elevation_m : undefined;
  let levels = s.levels;
  const notes: string[] = [];
  if (elevation !== undefined) {
    const z = (i: number) => levels[i]!.geometric_altitude_m;
    let below = -1;
    for (let i = 0; i < levels.length; i++) if (z(i) <= elevation + 0.5) below = i;
    let base = -1;
    for (let i = 0; i <= below; i++)
      if (z(i) >= LOWEST_LAUNCH_M) {
        base = i;
        break;
      }
    if (base < 0) base = below;
    if (base > 0 && levels.length - base >= 2) {
      notes.push(`${base} level${base === 1 ? '' : 's'} below ${LOWEST_LAUNCH_M} m (under any launch) left out: the sounding starts at ${Number(z(base).toPrecision(6))} m`);
      levels = levels.slice(base);
    }
  }
  const trimmed: Sounding = { ...s, levels };
  const { atmosphere, kept, added } = soundingToScenario(trimmed, options);
  const counted = levelsNote(levels.length, kept, added);
  if (counted) notes.push(counted);
  return { atmosphere, launch: first.launch, changes: first.changes, notes: [...first.notes, ...notes] };
}
