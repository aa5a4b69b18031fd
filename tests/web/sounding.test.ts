import { existsSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  detectSoundingFormat, geometricFromGeopotential_m, geopotentialFromGeometric_m, parseSounding, soundingAgeNote, soundingToScenario,
  thinLevels, usStandard1962Temperature_K, type Sounding, type SoundingFormat, type SoundingLevel, type SoundingResult,
} from '../../web/src/lib/sounding';

const FIXTURES = 'tests/fixtures/soundings';
const SHARED = '../shared/data';
const R = 6356766;

function fixture(name: string): string {
  return readFileSync(`${FIXTURES}/${name}`, 'utf8');
}

function ok(r: SoundingResult): { sounding: Sounding; warnings: { line: number; message: string }[] } {
  if (!r.ok) throw new Error(`expected a sounding, got: ${r.error.message}`);
  return r;
}

/** Detects and parses a fixture, expecting the given format. */
function readFixture(name: string, format: SoundingFormat): { r: ReturnType<typeof ok>; s: Sounding } {
  const text = fixture(name);
  expect(detectSoundingFormat(text, name)).toBe(format);
  const r = ok(parseSounding(text, name));
  expect(r.sounding.format).toBe(format);
  return { r, s: r.sounding };
}

/** The level a radiosonde file gives at geopotential height H (m), T (K), p (Pa). */
function level(H: number, T: number, p?: number): SoundingLevel {
  return { geopotential_altitude_m: H, geometric_altitude_m: (R * H) / (R - H), temperature_K: T, ...(p === undefined ? {} : { pressure_Pa: p }) };
}

function warningAt(r: { warnings: { line: number; message: string }[] }, line: number): string {
  const w = r.warnings.find((x) => x.line === line);
  if (!w) throw new Error(`no warning at line ${line}; warnings: ${JSON.stringify(r.warnings)}`);
  return w.message;
}

describe('altitude conversions and the 1962 standard atmosphere', () => {
  it('converts geometric and geopotential altitude with R = 6356766 m', () => {
    expect(geopotentialFromGeometric_m(10000)).toBeCloseTo((R * 10000) / (R + 10000), 9);
    expect(geopotentialFromGeometric_m(10000)).toBeCloseTo(9984.3, 1);
    expect(geometricFromGeopotential_m(geopotentialFromGeometric_m(32000))).toBeCloseTo(32000, 8);
    expect(geometricFromGeopotential_m(0)).toBe(0);
  });

  it('follows the 1962 profile through its breakpoints', () => {
    const T = usStandard1962Temperature_K;
    expect(T(0)).toBeCloseTo(288.15, 10);
    expect(T(5000)).toBeCloseTo(255.65, 10);
    expect(T(11000)).toBeCloseTo(216.65, 10);
    expect(T(15000)).toBeCloseTo(216.65, 10);
    expect(T(20000)).toBeCloseTo(216.65, 10);
    expect(T(32000)).toBeCloseTo(228.65, 10);
    expect(T(47000)).toBeCloseTo(270.65, 10);
    expect(T(51000)).toBeCloseTo(270.65, 10);
    expect(T(71000)).toBeCloseTo(214.65, 10);
    expect(T(84852)).toBeCloseTo(186.946, 10);
    expect(T(90000)).toBeCloseTo(186.946, 10);
    expect(T(-500)).toBeCloseTo(291.4, 10);
  });
});

describe('fixtures: one per format, exact values', () => {
  it('Wyoming TEXT:LIST (HTML)', () => {
    const { r, s } = readFixture('wyoming_list.html', 'wyoming_list');
    expect(s.format).toBe('wyoming_list');
    expect(s.levels).toHaveLength(15);
    expect(s.station).toBe('99999 TST Testville');
    expect(s.time_utc).toBe('2021-06-15T12:00:00Z');
    expect(s.latitude_deg).toBe(40.5);
    expect(s.longitude_deg).toBe(-105.25);
    expect(s.elevation_m).toBe(180);
    expect(s.surface_pressure_Pa).toBe(98500);
    expect(s.levels[0]).toEqual(level(180, 288.55, 98500));
    expect(s.levels[14]).toEqual(level(31100, 230.45, 1000));
    expect(warningAt(r, 10)).toMatch(/^line 10: no temperature/);
    expect(warningAt(r, 16)).toBe('line 16: temperature "abc" is not a number; level skipped');
  });

  it('Wyoming TEXT:CSV', () => {
    const { r, s } = readFixture('wyoming.csv', 'wyoming_csv');
    expect(s.levels).toHaveLength(9);
    expect(s.time_utc).toBe('2021-06-15T11:05:00Z');
    expect(s.latitude_deg).toBe(40.5);
    expect(s.longitude_deg).toBe(-105.25);
    expect(s.levels[0]).toEqual(level(180, 288.55, 98500));
    expect(s.surface_pressure_Pa).toBe(98500);
    expect(warningAt(r, 2)).toMatch(/^line 2: no height/);
    expect(warningAt(r, 6)).toMatch(/^line 6: height 1450 m is not above the previous level \(1450 m\); level dropped/);
  });

  it('IGRA2 sounding data: the first sounding only', () => {
    const { r, s } = readFixture('igra2-data.txt', 'igra2_raw');
    expect(s.levels).toHaveLength(7);
    expect(s.station).toBe('USM00099999');
    expect(s.time_utc).toBe('2021-06-15T12:00:00Z');
    expect(s.latitude_deg).toBe(40.5);
    expect(s.longitude_deg).toBe(-105.25);
    expect(s.elevation_m).toBeCloseTo((R * 180) / (R - 180), 9);
    expect(s.surface_pressure_Pa).toBe(98500);
    expect(s.levels[0]).toEqual(level(180, 288.55, 98500));
    expect(s.levels[6]).toEqual(level(16370, 212.85, 10000));
    expect(warningAt(r, 4)).toMatch(/^line 4: no temperature/);
    expect(warningAt(r, 6)).toBe('line 6: temperature "x35" is not a number; level skipped');
    expect(warningAt(r, 11)).toMatch(/1 more sounding in the file ignored/);
  });

  it('IGRA2 derived: reported height, else the calculated one; TEMP in tenths of K', () => {
    const { s } = readFixture('igra2-drvd.txt', 'igra2_derived');
    expect(s.levels).toHaveLength(7);
    expect(s.time_utc).toBe('2021-06-15T12:00:00Z');
    expect(s.levels[0]).toEqual(level(180, 288.5, 98500));
    expect(s.levels[2]).toEqual(level(1452, 279.3, 85000));
  });

  it('NOAA RAOB CSV: tenths of hPa and of C, LINTYP 9 = surface', () => {
    const { r, s } = readFixture('raob.csv', 'raob_csv');
    expect(s.levels).toHaveLength(9);
    expect(s.surface_pressure_Pa).toBe(98500);
    expect(s.elevation_m).toBe((R * 180) / (R - 180));
    expect(s.levels[0]).toEqual(level(180, 288.55, 98500));
    expect(warningAt(r, 5)).toMatch(/^line 5: no temperature/);
    expect(warningAt(r, 8)).toBe('line 8: temperature "-1x5" is not a number; level skipped');
  });

  it('SHARPpy %RAW%', () => {
    const { r, s } = readFixture('sounding.spc', 'sharppy');
    expect(s.levels).toHaveLength(8);
    expect(s.station).toBe('TST');
    expect(s.time_utc).toBe('2021-06-15T12:00:00Z');
    expect(s.latitude_deg).toBe(40.5);
    expect(s.longitude_deg).toBe(-105.25);
    expect(s.levels[0]).toEqual(level(180, 288.55, 98500));
    expect(warningAt(r, 7)).toMatch(/^line 7: no temperature/);
    expect(warningAt(r, 11)).toBe('line 11: temperature "one" is not a number; level skipped');
  });

  it('plain CSV in feet, mb and °F (geometric heights)', () => {
    const { r, s } = readFixture('plain.csv', 'plain_csv');
    expect(s.levels).toHaveLength(9);
    expect(s.levels[0]).toMatchObject({ geopotential_altitude_m: 0, geometric_altitude_m: 0, pressure_Pa: 101325 });
    expect(s.levels[0]!.temperature_K).toBeCloseTo(288.15, 10);
    expect(s.levels[1]!.geometric_altitude_m).toBeCloseTo(1524, 9);
    expect(s.levels[1]!.geopotential_altitude_m).toBeCloseTo((R * 1524) / (R + 1524), 9);
    expect(s.levels[1]!.pressure_Pa).toBeCloseTo(84310, 6);
    expect(s.levels[1]!.temperature_K).toBeCloseTo(((41.2 - 32) * 5) / 9 + 273.15, 8);
    expect(warningAt(r, 11)).toMatch(/^line 11: height 12192 m is not above the previous level \(15240 m\)/);
  });

  it('plain CSV headers choose the altitude kind and units', () => {
    const geopotential = ok(parseSounding('geopotential_altitude_m,temperature_C\n100,15\n2000,3\n')).sounding;
    expect(geopotential.levels[1]!.geopotential_altitude_m).toBe(2000);
    expect(geopotential.levels[1]!.geometric_altitude_m).toBeCloseTo((R * 2000) / (R - 2000), 9);
    const km = ok(parseSounding('Height (km);Temperature (K);Pressure (hPa)\n0;288;1013\n1;281.5;899\n')).sounding;
    expect(km.levels[1]).toMatchObject({ geometric_altitude_m: 1000, temperature_K: 281.5, pressure_Pa: 89900 });
  });

  it('plain CSV after title lines', () => {
    const text = 'Holloman AFB site sounding\nmade by hand\n\naltitude_m,temperature_C\n1249,8.5\n3000,-3.2\n';
    expect(detectSoundingFormat(text)).toBe('plain_csv');
    const r = ok(parseSounding(text));
    expect(r.sounding.levels.map((l) => l.geometric_altitude_m)).toEqual([1249, 3000]);
    expect(r.warnings).toEqual([]);
  });

  it('the seed 30-level table: pairs, padding dropped', () => {
    const { r, s } = readFixture('seed.txt', 'seed_table');
    expect(s.levels).toHaveLength(12);
    expect(s.levels[0]!.geopotential_altitude_m).toBeCloseTo(1249.45, 9);
    expect(s.levels[0]!.temperature_K).toBe(280.0286);
    expect(s.levels[11]!.geopotential_altitude_m).toBe(38000);
    expect(r.warnings.map((w) => w.line)).toEqual([13, 14, 15]);
  });

  it('the seed table as 60 values one per line', () => {
    const values = ['1.0', '280.0', '11.0', '216.65', '20.0', '216.65'].join('\n');
    const s = ok(parseSounding(values, 'seed.txt', 'seed_table')).sounding;
    expect(s.levels.map((l) => [l.geopotential_altitude_m, l.temperature_K])).toEqual([[1000, 280], [11000, 216.65], [20000, 216.65]]);
    const odd = parseSounding('1.0\n280\n2.0\n', undefined, 'seed_table');
    expect(odd.ok).toBe(false);
    const tooMany = parseSounding(Array.from({ length: 31 }, (_, i) => `${i + 1} 250`).join('\n'), undefined, 'seed_table');
    expect(tooMany.ok).toBe(false);
    if (!tooMany.ok) expect(tooMany.error.message).toMatch(/31 levels.*at most 30/);
  });
});

describe('errors and robustness', () => {
  it('names why a file has fewer than 2 usable levels', () => {
    const r = parseSounding('height_m,temperature_K\n100,abc\n200,250\n');
    expect(r.ok).toBe(false);
    if (!r.ok) {
      expect(r.error.line).toBe(0);
      expect(r.error.message).toMatch(/only 1 level/);
      expect(r.error.message).toMatch(/line 2: temperature "abc" is not a number/);
    }
  });

  it('rejects unrecognised text without throwing', () => {
    for (const text of ['', 'hello world', '{"scenario": 1}', 'a,b,c\n1,2,3\n', '\u0000\u0001']) {
      const r = parseSounding(text, 'x.txt');
      expect(r.ok).toBe(false);
      if (!r.ok) expect(r.error.message).toMatch(/not a sounding/);
    }
  });

  it('never throws on damaged input in any format', () => {
    const formats: SoundingFormat[] = ['wyoming_list', 'wyoming_csv', 'igra2_raw', 'igra2_derived', 'raob_csv', 'sharppy', 'plain_csv', 'seed_table'];
    const damaged = ['', '%RAW%\n', '#USM00099999 2021', '   PRES   HGHT   TEMP\n', 'LINTYP,PRESSURE,HEIGHT,TEMP\n9,x', '1 2 3 4'];
    for (const f of formats) for (const t of damaged) expect(() => parseSounding(t, undefined, f)).not.toThrow();
  });

  it('reads a table listed from the top down in reverse', () => {
    const r = ok(parseSounding('height_m,temperature_C,pressure_hPa\n3000,-4.5,701.1\n1000,8.5,898.7\n0,15,1013.25\n'));
    expect(r.sounding.levels.map((l) => l.geometric_altitude_m)).toEqual([0, 1000, 3000]);
    expect(r.sounding.levels[1]!.temperature_K).toBe(281.65);
    expect(r.sounding.levels[1]!.pressure_Pa).toBe(89870);
    expect(r.warnings).toEqual([{ line: 0, message: 'the levels are listed from the top down; read in reverse' }]);
  });

  it('warns about a Wyoming TEXT:LIST file that ends inside its table and skips its possibly cut last row', () => {
    const text = fixture('wyoming_list.html');
    const rows = text.split('\n');
    const at = rows.findIndex((l) => l.startsWith('</PRE>'));
    // Cut in the middle of the last level's temperature (-42.7 °C read as -4 °C before), as a download broken off.
    expect(rows[at - 1]).toMatch(/^ {3}10\.0 {2}31100 {2}-42\.7/);
    const cutRow = '   10.0  31100  -4';
    const cut = ok(parseSounding([...rows.slice(0, at - 1), cutRow].join('\n'), 'cut.html'));
    const whole = ok(parseSounding(text, 'whole.html'));
    expect(whole.warnings.some((w) => /ends inside the table/.test(w.message))).toBe(false);
    expect(warningAt(cut, at)).toBe(
      `line ${at}: the file ends inside the table (no </PRE> or station information after it), so it may be cut short; this last row ("${cutRow.trim()}") may be cut and is skipped`,
    );
    expect(cut.sounding.levels).toEqual(whole.sounding.levels.slice(0, -1));
    // Cut at a line break: the last row is whole and kept, and the warning still says the file may be cut short.
    const atBreak = ok(parseSounding(`${rows.slice(0, at).join('\n')}\n`, 'cut.html'));
    expect(warningAt(atBreak, at)).toMatch(/ends inside the table .*levels above it may be missing$/);
    expect(atBreak.sounding.levels).toEqual(whole.sounding.levels);
  });

  it('skips the last row of a CSV sounding that the file was cut short in (QA: "-17.9" cut to "-1" read 17 K too warm)', () => {
    const text = fixture('wyoming.csv').trimEnd();
    const whole = ok(parseSounding(`${text}\n`, 'whole.csv'));
    const rows = text.split('\n');
    const lastRow = rows[rows.length - 1]!;
    const cutRow = lastRow.slice(0, lastRow.indexOf('-58.9') + 2); // "..., 50.0,20700,-5"
    const cut = ok(parseSounding([...rows.slice(0, -1), cutRow].join('\n'), 'cut.csv'));
    expect(cut.sounding.levels).toEqual(whole.sounding.levels.slice(0, -1));
    expect(warningAt(cut, rows.length)).toBe(
      `line ${rows.length}: the file ends inside this row ("${cutRow.trim().slice(0, 60)}", 6 of the header's 13 fields, no line break after it): it was cut short there; row skipped`,
    );
    // All its fields, or a line break after it: the row is read.
    expect(ok(parseSounding(text, 'unterminated.csv')).sounding.levels).toEqual(whole.sounding.levels);
    expect(ok(parseSounding('height_m,pressure_hPa,temperature_C\n0,1013.25,15\n1000,898.7,8.5\n3000,701.1,-4.5', 'plain.csv')).sounding.levels).toHaveLength(3);
    const plainCut = ok(parseSounding('height_m,pressure_hPa,temperature_C\n0,1013.25,15\n1000,898.7,8.5\n3000,701.1,-4.5\n5000,540', 'plain.csv'));
    expect(plainCut.sounding.levels).toHaveLength(3);
    expect(plainCut.warnings.some((w) => /the file ends inside this row \("5000,540", 2 of the header's 3 fields/.test(w.message))).toBe(true);
  });

  it('never throws on truncated or shuffled fixtures', () => {
    let seed = 7;
    const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
    for (const name of ['wyoming_list.html', 'wyoming.csv', 'igra2-data.txt', 'igra2-drvd.txt', 'raob.csv', 'sounding.spc', 'plain.csv', 'seed.txt']) {
      const text = fixture(name);
      for (let k = 0; k < 40; k++) {
        const cut = text.slice(0, Math.floor(random() * text.length));
        const lines = text.split('\n').sort(() => random() - 0.5).join('\n');
        for (const t of [cut, lines]) {
          const r = parseSounding(t, name);
          if (r.ok) for (let i = 1; i < r.sounding.levels.length; i++) expect(r.sounding.levels[i]!.geopotential_altitude_m).toBeGreaterThan(r.sounding.levels[i - 1]!.geopotential_altitude_m);
          else expect(r.error.message.length).toBeGreaterThan(0);
        }
      }
    }
  });

  it('skips temperatures outside 100-400 K', () => {
    const r = ok(parseSounding('height_m,temperature_K\n0,288\n100,-999\n200,287\n'));
    expect(r.sounding.levels).toHaveLength(2);
    expect(warningAt(r, 3)).toMatch(/outside 100-400 K/);
  });
});

describe('soundingToScenario', () => {
  const base = ok(parseSounding(fixture('wyoming_list.html'))).sounding;

  it('gives [geopotential m, K] levels, the first pressure and the launch fields', () => {
    const { atmosphere, launch } = soundingToScenario(base);
    expect(atmosphere.kind).toBe('sounding');
    expect(atmosphere.tropopause).toBe('wmo');
    expect(atmosphere.levels[0]![0]).toBe(180);
    expect(atmosphere.levels[0]![1]).toBeCloseTo(288.55, 10);
    expect(atmosphere.first_level_pressure_Pa).toBe(98500);
    expect(atmosphere.source).toMatch(/99999 TST Testville/);
    expect(launch).toEqual({ elevation_m: 180, pressure_Pa: 98500, latitude_deg: 40.5, longitude_deg: -105.25 });
  });

  it('extends above the top with a 5 km blend into the standard atmosphere', () => {
    const { atmosphere } = soundingToScenario(base);
    const levels = atmosphere.levels;
    const topH = 31100;
    const topT = base.levels[base.levels.length - 1]!.temperature_K;
    const anomaly = topT - usStandard1962Temperature_K(topH);
    const above = levels.filter(([h]) => h > topH);
    expect(above.map(([h]) => h)).toEqual([32000, 32100, 33100, 34100, 35100, 36100, 47000, 50000]);
    expect(above[0]![1]).toBeCloseTo(usStandard1962Temperature_K(32000) + anomaly * (1 - 900 / 5000), 10);
    expect(above[1]![1]).toBeCloseTo(usStandard1962Temperature_K(32100) + anomaly * 0.8, 10);
    expect(above[5]![1]).toBeCloseTo(usStandard1962Temperature_K(36100), 10);
    expect(above[6]).toEqual([47000, 270.65]);
    expect(levels[levels.length - 1]).toEqual([50000, usStandard1962Temperature_K(50000)]);
    for (let i = 1; i < levels.length; i++) expect(levels[i]![0]).toBeGreaterThan(levels[i - 1]![0]);
  });

  it('honours extendToGeopotential_m and adds nothing when the sounding is higher', () => {
    expect(soundingToScenario(base, { extendToGeopotential_m: 33000 }).atmosphere.levels.at(-1)![0]).toBe(33000);
    expect(soundingToScenario(base, { extendToGeopotential_m: 20000 }).atmosphere.levels).toHaveLength(15);
  });

  it('falls back to the first level for the launch elevation', () => {
    const s = ok(parseSounding(fixture('seed.txt'))).sounding;
    const { atmosphere, launch } = soundingToScenario(s);
    expect(launch.elevation_m).toBeCloseTo((R * 1249.45) / (R - 1249.45), 9);
    expect(launch.pressure_Pa).toBeUndefined();
    expect(atmosphere.first_level_pressure_Pa).toBeUndefined();
  });

  it('thins to 200 levels keeping the first, the last and the coldest', () => {
    const levels: [number, number][] = Array.from({ length: 1000 }, (_, i) => [i * 30, 250 + Math.cos(i) * 10]);
    levels[457] = [457 * 30, 150];
    const thinned = thinLevels(levels, 200);
    expect(thinned.length).toBeLessThanOrEqual(200);
    expect(thinned[0]).toEqual(levels[0]);
    expect(thinned.at(-1)).toEqual(levels[999]);
    expect(thinned).toContainEqual([457 * 30, 150]);
    const s: Sounding = { format: 'plain_csv', levels: levels.map(([h, t]) => ({ geopotential_altitude_m: h, geometric_altitude_m: geometricFromGeopotential_m(h), temperature_K: t })) };
    const scenario = soundingToScenario(s).atmosphere.levels;
    expect(scenario.length).toBeLessThanOrEqual(200);
    expect(scenario).toContainEqual([457 * 30, 150]);
    expect(scenario.at(-1)![0]).toBe(50000);
  });
});

/** Real soundings (../shared/data), checked for plausibility; skipped when the data are absent. */
const REAL: { path: string; format: SoundingFormat }[] = [
  { path: 'wyoming-siphon/BOI_72681_2010-12-09_12Z_TEXT-LIST.html', format: 'wyoming_list' },
  { path: 'wyoming-siphon/OUN_72357_1999-05-04_00Z_TEXT-LIST.html', format: 'wyoming_list' },
  { path: 'wyoming-siphon/BOI_72681_2010-12-09_12Z_TEXT-CSV.csv', format: 'wyoming_csv' },
  { path: 'wyoming-siphon/OUN_72357_1999-05-04_00Z_TEXT-CSV.csv', format: 'wyoming_csv' },
  { path: 'wyoming-siphon/OUN_72357_2023-05-22_12Z_TEXT-CSV.csv', format: 'wyoming_csv' },
  { path: 'wyoming-siphon/82244_2012-01-01_00Z_TEXT-CSV.csv', format: 'wyoming_csv' },
  { path: 'astra-wyoming-camborne/Camborne_03808_2012-06-22_12Z_TEXT-LIST.txt', format: 'wyoming_list' },
  { path: 'sharppy-spc-uwyo/oun_uwyo.html', format: 'wyoming_list' },
  { path: 'sharppy-spc-uwyo/14061619.OAX', format: 'sharppy' },
  { path: 'sharppy-spc-uwyo/14072800.BNA', format: 'sharppy' },
  { path: 'igra2-siphon/USM00070026-data-excerpt.txt', format: 'igra2_raw' },
  { path: 'igra2-siphon/USM00070026-drvd-excerpt.txt', format: 'igra2_derived' },
  { path: 'noaa-raob-and-wyoming-hilo/HILO-Nov-1-2023-00z-RAOBS.csv', format: 'raob_csv' },
  { path: 'noaa-raob-and-wyoming-hilo/HILO-Nov-1-2023-00z-WYOMING.csv', format: 'wyoming_csv' },
];

function readShared(path: string): string {
  return readFileSync(`${SHARED}/${path}`, 'utf8');
}

describe.skipIf(!existsSync(SHARED))('real soundings from ../shared/data', () => {
  for (const { path, format } of REAL) {
    it.skipIf(!existsSync(`${SHARED}/${path}`))(`${path} (${format})`, () => {
      const text = readShared(path);
      const name = path.split('/').pop()!;
      expect(detectSoundingFormat(text, name)).toBe(format);
      const s = ok(parseSounding(text, name)).sounding;
      expect(s.format).toBe(format);
      expect(s.levels.length).toBeGreaterThanOrEqual(20);
      if (s.elevation_m !== undefined) expect(Math.abs(s.levels[0]!.geometric_altitude_m - s.elevation_m)).toBeLessThan(2000);
      let coldest = s.levels[0]!;
      for (let i = 0; i < s.levels.length; i++) {
        const l = s.levels[i]!;
        expect(l.temperature_K).toBeGreaterThan(180);
        expect(l.temperature_K).toBeLessThan(320);
        if (l.temperature_K < coldest.temperature_K) coldest = l;
        if (i > 0) {
          expect(l.geopotential_altitude_m).toBeGreaterThan(s.levels[i - 1]!.geopotential_altitude_m);
          expect(l.pressure_Pa!).toBeLessThanOrEqual(s.levels[i - 1]!.pressure_Pa!);
        }
      }
      expect(coldest.geopotential_altitude_m).toBeGreaterThan(8000);
      expect(coldest.geopotential_altitude_m).toBeLessThan(20000);
      const scenario = soundingToScenario(s);
      expect(scenario.atmosphere.levels.length).toBeLessThanOrEqual(200);
      expect(scenario.atmosphere.levels.at(-1)![0]).toBeGreaterThanOrEqual(50000);
    });
  }

  /** T and p of `b` linearly interpolated (p in log) at geopotential altitude H. */
  function at(b: Sounding, H: number): { T: number; p: number } {
    const k = b.levels.findIndex((l) => l.geopotential_altitude_m >= H);
    const hi = b.levels[Math.max(k, 1)]!;
    const lo = b.levels[Math.max(k, 1) - 1]!;
    const f = (H - lo.geopotential_altitude_m) / (hi.geopotential_altitude_m - lo.geopotential_altitude_m);
    return { T: lo.temperature_K + f * (hi.temperature_K - lo.temperature_K), p: Math.exp(Math.log(lo.pressure_Pa!) + f * Math.log(hi.pressure_Pa! / lo.pressure_Pa!)) };
  }

  for (const stem of ['OUN_72357_1999-05-04_00Z', 'BOI_72681_2010-12-09_12Z']) {
    const list = `wyoming-siphon/${stem}_TEXT-LIST.html`;
    const csv = `wyoming-siphon/${stem}_TEXT-CSV.csv`;
    it.skipIf(!existsSync(`${SHARED}/${list}`) || !existsSync(`${SHARED}/${csv}`))(`${stem}: TEXT:LIST and TEXT:CSV give the same levels`, () => {
      const a = ok(parseSounding(readShared(list))).sounding;
      const b = ok(parseSounding(readShared(csv))).sounding;
      // The TEXT:LIST of BOI lists two pairs of levels out of height order (dropped), the CSV re-sorted them.
      expect(Math.abs(a.levels.length - b.levels.length)).toBeLessThanOrEqual(2);
      expect(a.levels[0]).toEqual(b.levels[0]);
      expect(a.levels.at(-1)).toEqual(b.levels.at(-1));
      for (const l of a.levels) {
        const m = at(b, l.geopotential_altitude_m);
        expect(Math.abs(m.T - l.temperature_K), `T at ${l.geopotential_altitude_m} m`).toBeLessThan(0.11);
        // Pressures are printed to 0.1 hPa: allow that rounding on top of 0.2 %.
        expect(Math.abs(m.p - l.pressure_Pa!), `p at ${l.geopotential_altitude_m} m`).toBeLessThan(Math.max(0.002 * l.pressure_Pa!, 12));
      }
    });
  }

  it.skipIf(!existsSync(`${SHARED}/noaa-raob-and-wyoming-hilo`))('Hilo: the RAOB CSV and the Wyoming CSV agree at the mandatory levels', () => {
    const raob = ok(parseSounding(readShared('noaa-raob-and-wyoming-hilo/HILO-Nov-1-2023-00z-RAOBS.csv'))).sounding;
    const wy = ok(parseSounding(readShared('noaa-raob-and-wyoming-hilo/HILO-Nov-1-2023-00z-WYOMING.csv'))).sounding;
    for (const hPa of [850, 700, 500, 300, 200, 100, 50]) {
      const r = raob.levels.find((l) => Math.abs(l.pressure_Pa! - hPa * 100) < 1e-6)!;
      const w = wy.levels.find((l) => Math.abs(l.pressure_Pa! - hPa * 100) < 1e-6)!;
      expect(Math.abs(r.geopotential_altitude_m - w.geopotential_altitude_m), `${hPa} hPa height`).toBeLessThan(30);
      expect(Math.abs(r.temperature_K - w.temperature_K), `${hPa} hPa temperature`).toBeLessThan(1.0);
    }
  });
});

describe('a sounding days from the release', () => {
  it('is named in the upload log with how far apart they are; the morning\'s sounding is not', () => {
    expect(soundingAgeNote('2012-06-22T12:00:00Z', '2026-09-15T20:40:00Z')).toBe(
      "the sounding was made at 2012-06-22T12:00:00Z, 5198.4 days before the release time (launch.time_utc 2026-09-15T20:40:00Z): the atmosphere is another day's, and the sun follows the release time",
    );
    expect(soundingAgeNote('2026-09-18T00:00:00Z', '2026-09-15T20:40:00Z')).toMatch(/, 2\.1 days after the release time/);
    // The morning's 12Z sounding, and the evening's before a night launch.
    expect(soundingAgeNote('2026-09-15T12:00:00Z', '2026-09-15T20:40:00Z')).toBeNull();
    expect(soundingAgeNote('2026-09-14T00:00:00Z', '2026-09-15T20:40:00Z')).toBeNull();
    // An IGRA2 sounding whose hour is missing gives its date alone.
    expect(soundingAgeNote('2023-11-01', '2026-09-15T20:40:00Z')).toMatch(/^the sounding was made at 2023-11-01, 1049\.9 days before/);
    // Without both times (the hour angle given, a table without a time) nothing is said.
    expect(soundingAgeNote(undefined, '2026-09-15T20:40:00Z')).toBeNull();
    expect(soundingAgeNote('2012-06-22T12:00:00Z', undefined)).toBeNull();
    expect(soundingAgeNote('not a time', '2026-09-15T20:40:00Z')).toBeNull();
  });
});
