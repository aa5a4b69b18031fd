// Regressions from QA on the uploads: a measured log too short to compare
// with replaced the loaded record, and so did a scenario's measured block or
// a deck's flight points as short; a .FLY deck without flight points removed
// it without a word; choosing the altitude unit did not read again the log
// refused for it; the sounding's source read "(file.csv)" when the table
// names no station; and the sounding slot called a measured flight, a
// scenario, a deck or an empty file "not a sounding" with the formats alone.
// applyUploads runs against the real module through a stand-in engine.
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { loadAscent } from './load-ascent.js';
import { MIN_COMPARED_POINTS, applyUploads, pointsAfterRelease, tooFewPoints, unitChosen, type ReadLog, type UploadTarget } from '../../web/src/app/uploads';
import { notASoundingReason } from '../../web/src/lib/upload';
import { parseSounding, soundingSource } from '../../web/src/lib/sounding';
import type { EngineClient } from '../../web/src/engine/client';
import type { MeasuredFlight, ScenarioDocument } from '../../web/src/engine/types';
import type { AscentModule } from '../../web/src/generated/ascent.mjs';

let ascent: AscentModule;
let scenario: ScenarioDocument;
const example = readFileSync('web/public/examples/measured-flight.csv', 'utf8');
const firstRows = (n: number) => example.split('\n').slice(0, n + 1).join('\n') + '\n';

beforeAll(async () => {
  ascent = (await loadAscent()) as AscentModule;
  scenario = ascent.defaultScenario();
});

// The engine's calls made on the module itself, as the worker makes them
// (trailing undefined arguments dropped).
function moduleEngine(): EngineClient {
  const call = async (method: string, ...args: unknown[]) => {
    while (args.length && args[args.length - 1] === undefined) args.pop();
    return (ascent as unknown as Record<string, (...a: unknown[]) => unknown>)[method]!(...args);
  };
  return { call } as unknown as EngineClient;
}

// A page with `measured` loaded: what the upload replaced and what it logged.
function page(measured: MeasuredFlight | null) {
  const seen = { measured, replaced: [] as (MeasuredFlight | null | undefined)[], lines: [] as string[], isError: false };
  const target: UploadTarget = {
    scenario: () => scenario,
    replace: (_scenario, next) => {
      seen.replaced.push(next);
      if (next !== undefined) seen.measured = next;
    },
    sounding: () => ({ ok: false, lines: [] }),
    report: (lines, isError) => {
      seen.lines = lines;
      seen.isError = isError;
    },
    measured: () => seen.measured,
  };
  return { seen, target };
}

async function loaded(): Promise<MeasuredFlight> {
  const read = ascent.parseMeasured(example, scenario, { file_name: 'measured-flight.csv' });
  if (!read.ok) throw new Error(read.error.message);
  return read.result.measured;
}

describe('a measured log with too few points after release', () => {
  it('mirrors the core: 4 points are refused by compare, 5 are compared', () => {
    const record = (n: number) => ({ time_s: Array.from({ length: n }, (_, i) => i * 60), altitude_m: Array.from({ length: n }, (_, i) => 1260 + 300 * i) });
    const four = ascent.compare(scenario, record(MIN_COMPARED_POINTS - 1));
    expect(four.ok).toBe(false);
    if (!four.ok) expect(four.error.message).toMatch(new RegExp(`needs at least ${MIN_COMPARED_POINTS} points after release`));
    expect(ascent.compare(scenario, record(MIN_COMPARED_POINTS)).ok).toBe(true);
    expect(tooFewPoints(record(MIN_COMPARED_POINTS))).toBeNull();
  });

  it('counts the points as the core does: from release on, with an altitude', () => {
    const padded = { time_s: [-120, -60, 0, 60, 120], altitude_m: [1260, 1260, 1260, Number.NaN, 1800] };
    expect(pointsAfterRelease(padded)).toBe(2);
    expect(tooFewPoints(padded)).toBe('needs at least 5 points after release to compare (got 2 of its 5)');
  });

  it('is refused by name, and the measurement loaded is kept', async () => {
    const before = await loaded();
    const { seen, target } = page(before);
    const changed = await applyUploads([{ name: 'three.csv', text: firstRows(3) }], moduleEngine(), target);
    expect(changed).toBe(false);
    expect(seen.replaced).toEqual([]);
    expect(seen.measured).toBe(before);
    expect(seen.isError).toBe(true);
    expect(seen.lines).toEqual([
      'three.csv: needs at least 5 points after release to compare (got 3)',
      `three.csv was not loaded: the previous measurement, measured-flight.csv (${before.time_s.length} points), is kept, and the comparison is with it`,
    ]);
  });

  it('with nothing loaded, is refused by name too', async () => {
    const { seen, target } = page(null);
    expect(await applyUploads([{ name: 'three.csv', text: firstRows(3) }], moduleEngine(), target)).toBe(false);
    expect(seen.lines).toEqual(['three.csv: needs at least 5 points after release to compare (got 3)']);
  });

  it('five points are loaded', async () => {
    const { seen, target } = page(await loaded());
    expect(await applyUploads([{ name: 'five.csv', text: firstRows(5) }], moduleEngine(), target)).toBe(true);
    expect(seen.measured?.time_s).toHaveLength(5);
    expect(seen.lines[0]).toBe('five.csv: 5 measured points');
  });
});

// QA: a scenario whose measured block is too short to compare with replaced
// the record loaded without a word (a CSV as short is refused by name). The
// scenario is still taken, its balloon and sounding being the user's; its
// block is not, and the log says so, naming the file and the count.
describe("a scenario's measured block with too few points after release", () => {
  const withBlock = (points: number, base: ScenarioDocument = scenario) =>
    JSON.stringify({
      ...base,
      load: { ...(base.load as object), payload_mass_kg: 1234 },
      measured: { time_s: Array.from({ length: points }, (_, i) => i * 60), altitude_m: Array.from({ length: points }, (_, i) => 1260 + 300 * i) },
    });

  it('takes the scenario, keeps the record loaded and says so by name', async () => {
    const before = await loaded();
    const { seen, target } = page(before);
    const taken: ScenarioDocument[] = [];
    const replace = target.replace;
    target.replace = (next, measured) => {
      taken.push(next);
      replace(next, measured);
    };
    expect(await applyUploads([{ name: 'day.json', text: withBlock(3) }], moduleEngine(), target)).toBe(true);
    // undefined: the page keeps the measurement it has.
    expect(seen.replaced).toEqual([undefined]);
    expect(seen.measured).toBe(before);
    expect((taken[0]!.load as { payload_mass_kg: number }).payload_mass_kg).toBe(1234);
    expect('measured' in taken[0]!).toBe(false);
    expect(seen.isError).toBe(true);
    expect(seen.lines).toEqual([
      "day.json: scenario loaded, but not its measured block, which needs at least 5 points after release to compare (got 3)",
      `day.json's measured block was not loaded: the previous measurement, measured-flight.csv (${before.time_s.length} points), is kept, and the comparison is with it`,
    ]);
  });

  it('with nothing loaded, takes the scenario alone and says why', async () => {
    const { seen, target } = page(null);
    expect(await applyUploads([{ name: 'day.json', text: withBlock(4) }], moduleEngine(), target)).toBe(true);
    expect(seen.replaced).toEqual([undefined]);
    expect(seen.measured).toBeNull();
    expect(seen.lines).toEqual(['day.json: scenario loaded, but not its measured block, which needs at least 5 points after release to compare (got 4)']);
  });

  it('with a record uploaded beside it, that record is the measurement', async () => {
    const { seen, target } = page(await loaded());
    await applyUploads([{ name: 'day.json', text: withBlock(3) }, { name: 'five.csv', text: firstRows(5) }], moduleEngine(), target);
    expect(seen.measured?.source).toBe('five.csv');
    expect(seen.lines[0]).toBe('day.json: scenario loaded, but not its measured block, which needs at least 5 points after release to compare (got 3)');
    expect(seen.lines.some((l) => /was not loaded: the previous measurement/.test(l))).toBe(false);
  });

  it('five points are the measurement, as before', async () => {
    const { seen, target } = page(await loaded());
    expect(await applyUploads([{ name: 'day.json', text: withBlock(5) }], moduleEngine(), target)).toBe(true);
    expect(seen.measured?.time_s).toHaveLength(5);
    expect(seen.isError).toBe(false);
    expect(seen.lines).toEqual(['day.json: scenario loaded']);
  });

  it('leaves a block that is no record to the core, which names its field', async () => {
    const { seen, target } = page(null);
    const text = JSON.stringify({ ...scenario, measured: { time_s: 'soon' } });
    expect(await applyUploads([{ name: 'odd.json', text }], moduleEngine(), target)).toBe(true);
    expect(seen.replaced).toEqual([{ time_s: 'soon' }]);
  });
});

describe('a .FLY deck and the measurement loaded', () => {
  it('without flight points, keeps the record and says so', async () => {
    const before = await loaded();
    const { seen, target } = page(before);
    const text = readFileSync('tests/fixtures/oracle/night.fly', 'utf8');
    expect(await applyUploads([{ name: 'night.fly', text }], moduleEngine(), target)).toBe(true);
    // undefined: the page keeps the measurement it has.
    expect(seen.replaced).toEqual([undefined]);
    expect(seen.lines).toEqual([
      `night.fly: deck imported; it has no flight points, so the measurement, measured-flight.csv (${before.time_s.length} points), is kept, and the comparison is with it`,
    ]);
  });

  it('with flight points, replaces it with them', async () => {
    const { seen, target } = page(await loaded());
    const text = readFileSync('tests/fixtures/oracle/findcd_c.fly', 'utf8');
    await applyUploads([{ name: 'findcd_c.fly', text }], moduleEngine(), target);
    expect(seen.replaced).toHaveLength(1);
    expect(seen.measured?.source).toBe('findcd_c.fly');
    expect(seen.lines[0]).toMatch(/^findcd_c\.fly: deck imported with \d+ flight points as the measurement$/);
  });

  // FROUDE reads all 30 levels whatever XIN says; the reader's note on it
  // reaches the log, by the file's name.
  it('with XIN below 30 before real levels, logs the reader\'s note', async () => {
    const { seen, target } = page(await loaded());
    const lines = readFileSync('tests/fixtures/oracle/night.fly', 'utf8').split(/\r?\n/);
    lines[27] = '11.   XIN';
    await applyUploads([{ name: 'xin11.fly', text: lines.join('\n') }], moduleEngine(), target);
    expect(seen.lines[1]).toBe(
      'xin11.fly:28 XIN = 11: the flight reads all 30 sounding levels, as FROUDE does, which takes XIN only as the layer its search starts from (levels past XIN that are DATAFORM\'s 0.000 0.000 padding are left out)',
    );
    expect(seen.lines).toHaveLength(2);
  });

  it("with a .GAF whose null values keep FROUDE's DATA values, logs them by the files' names, alone or beside the deck", async () => {
    const gaf = readFileSync('tests/fixtures/oracle/default.gaf', 'utf8').split(/\r?\n/);
    gaf[4] = '/   CV';
    const note = "site.gaf:5: value 4 CV is a null value ('/'): FROUDE keeps its DATA value 586.73";
    let { seen, target } = page(await loaded());
    await applyUploads([{ name: 'site.gaf', text: gaf.join('\n') }], moduleEngine(), target);
    expect(seen.lines).toEqual(['site.gaf: GAF applied', note]);
    ({ seen, target } = page(await loaded()));
    const deck = readFileSync('tests/fixtures/oracle/night.fly', 'utf8');
    await applyUploads([{ name: 'night.fly', text: deck }, { name: 'site.gaf', text: gaf.join('\n') }], moduleEngine(), target);
    expect(seen.lines.at(-1)).toBe(note);
  });

  it('with fewer than 5 flight points, keeps the record and says so', async () => {
    const before = await loaded();
    const { seen, target } = page(before);
    // findcd_c.fly cut to its first 3 flight points (XINN, line 29, says 3).
    const lines = readFileSync('tests/fixtures/oracle/findcd_c.fly', 'utf8').split(/\r?\n/).slice(0, 62);
    lines[28] = lines[28]!.replace('7.3000000000E+01', '3.0000000000E+00');
    expect(await applyUploads([{ name: 'short.fly', text: `${lines.join('\n')}\n` }], moduleEngine(), target)).toBe(true);
    expect(seen.replaced).toEqual([undefined]);
    expect(seen.measured).toBe(before);
    expect(seen.isError).toBe(true);
    expect(seen.lines).toEqual([
      'short.fly: deck imported, but not its flight points as the measurement: the record needs at least 5 points after release to compare (got 3)',
      `short.fly's flight record was not loaded: the previous measurement, measured-flight.csv (${before.time_s.length} points), is kept, and the comparison is with it`,
    ]);
  });

  it('with a record uploaded beside it, leaves the word to the record', async () => {
    const { seen, target } = page(await loaded());
    const text = readFileSync('tests/fixtures/oracle/night.fly', 'utf8');
    await applyUploads([{ name: 'night.fly', text }, { name: 'five.csv', text: firstRows(5) }], moduleEngine(), target);
    expect(seen.lines[0]).toBe('night.fly: deck imported');
    expect(seen.measured?.source).toBe('five.csv');
  });
});

// QA: a log refused for its altitude's unit was not read again when the unit
// was then chosen; it had to be uploaded again.
describe('choosing the altitude unit for logs without one', () => {
  // Climbs 5 m/s from 4134 ft (the default's 1260 m), its altitude unnamed.
  const unitless = `time_s,altitude\n${Array.from({ length: 31 }, (_, i) => `${i * 30},${4134 + 492 * i}`).join('\n')}\n`;

  it('a log refused for its unit is remembered, and its refusal says the page reads it again', async () => {
    const { seen, target } = page(null);
    const logs: ReadLog[] = [];
    target.logRead = (log) => logs.push(log);
    await applyUploads([{ name: 'aprs.csv', text: unitless }], moduleEngine(), target);
    expect(logs).toEqual([{ name: 'aprs.csv', text: unitless, record: null }]);
    expect(seen.lines[0]).toMatch(/gives altitudes without a unit: .*m or ft: choose the unit under "Altitude of logs without a unit", and the page reads it again$/);
    // Read in feet, the same log is loaded, and remembered with its record.
    target.altitudeUnit = () => 'ft';
    await applyUploads([{ name: 'aprs.csv', text: unitless }], moduleEngine(), target);
    expect(logs[1]!.record).toBe(seen.measured);
    expect(seen.measured?.altitude_m[0]).toBeCloseTo(1260.0, 1);
  });

  it('reads the refused log again in the unit chosen', async () => {
    const last = { name: 'aprs.csv', text: unitless, record: null };
    expect(await unitChosen('ft', last, await loaded(), moduleEngine(), scenario)).toEqual({ reread: last, line: 'aprs.csv: read again, its altitudes in feet (the unit chosen)' });
    expect(await unitChosen('m', last, null, moduleEngine(), scenario)).toEqual({ reread: last, line: 'aprs.csv: read again, its altitudes in metres (the unit chosen)' });
  });

  it('reads the loaded log again while it is the measurement, and not once it is gone', async () => {
    const record = (await loaded()) as MeasuredFlight;
    const last = { name: 'aprs.csv', text: unitless, record };
    expect(await unitChosen('m', last, record, moduleEngine(), scenario)).toMatchObject({ reread: last });
    expect(await unitChosen('m', last, null, moduleEngine(), scenario)).toEqual({
      line: 'aprs.csv is not read again in metres: it is no longer the measurement loaded; logs whose altitude names no unit are read in metres from the next upload on.',
    });
  });

  it('says why a log is not read again: its unit named, another refusal, its text gone', async () => {
    const record = await loaded();
    expect(await unitChosen('ft', { name: 'measured-flight.csv', text: example, record }, record, moduleEngine(), scenario)).toEqual({
      line: 'measured-flight.csv is not read again: its altitude column names its unit, and the unit chosen is for logs whose altitude names none.',
    });
    // Refused for its length, not its unit.
    expect(await unitChosen('ft', { name: 'three.csv', text: firstRows(3), record: null }, record, moduleEngine(), scenario)).toEqual({
      line: 'three.csv is not read again: its altitude column names its unit, and the unit chosen is for logs whose altitude names none.',
    });
    const noTime = unitless.replace('time_s,', 'elapsed,');
    expect((await unitChosen('ft', { name: 'elapsed.csv', text: noTime, record: null }, record, moduleEngine(), scenario))?.line).toMatch(
      /^elapsed\.csv is not read again: the unit chosen does not change its refusal \(elapsed\.csv: needs a time column: .*\)\.$/,
    );
    // After a reload the page holds the record, not its text.
    expect(await unitChosen('ft', null, record, moduleEngine(), scenario)).toEqual({
      line: 'measured-flight.csv is not read again in feet: the page does not hold its text (it was read before the page was reloaded, or came with a scenario or a deck); upload it again to read it so, as logs whose altitude names no unit are read in feet from the next upload on.',
    });
    expect(await unitChosen('m', null, null, moduleEngine(), scenario)).toEqual({
      line: 'No log to read again in metres: none was uploaded since the page was opened; logs whose altitude names no unit are read in metres from the next upload on.',
    });
  });

  it('reads nothing again when logs without a unit are to be refused', async () => {
    expect(await unitChosen(undefined, { name: 'aprs.csv', text: unitless, record: null }, null, moduleEngine(), scenario)).toBeNull();
  });
});

describe("the sounding's source", () => {
  it('names a table without a station by its file, with no empty brackets', () => {
    const table = 'alt_km,T_K,p_Pa\n-0.5,291.4,107477\n0.0,288.1,101325\n0.5,284.9,95461\n1.0,281.7,89876\n';
    const read = parseSounding(table, 'pdas_us1976_table.csv');
    expect(read.ok).toBe(true);
    if (read.ok) expect(soundingSource(read.sounding)).toBe('pdas_us1976_table.csv, plain_csv');
  });

  it('puts the file in brackets after the station and time', () => {
    expect(soundingSource({ station: '72365 ABQ', time_utc: '2012-06-22T12:00:00Z', file_name: 'abq.txt', format: 'wyoming_list' })).toBe(
      '72365 ABQ 2012-06-22T12:00:00Z (abq.txt), wyoming_list',
    );
    expect(soundingSource({ station: '72365 ABQ', format: 'wyoming_list' })).toBe('72365 ABQ, wyoming_list');
    expect(soundingSource({ format: 'seed_table' })).toBe('sounding, seed_table');
  });
});

describe('the sounding slot', () => {
  it('says which slot takes a measured flight, a scenario or a deck, and calls an empty file empty', () => {
    expect(notASoundingReason('solar.csv', 'time_s,altitude_m,gas_temperature_K\n0,1260,281\n30,1350,280\n')).toBe(
      'it is a measured flight (columns time_s, altitude_m), not a sounding: the "Measured flight, deck or files" upload takes it',
    );
    expect(notASoundingReason('def.json', JSON.stringify(scenario))).toMatch(/^it is a scenario \(JSON\), not a sounding: the "Measured flight, deck or files" upload takes it$/);
    expect(notASoundingReason('night.fly', readFileSync('tests/fixtures/oracle/night.fly', 'utf8'))).toMatch(/^it is a seed deck \(\.FLY\), not a sounding: the "Measured flight, deck or files" upload takes it/);
    expect(notASoundingReason('cd.rfv', '1\n')).toMatch(/^it is a seed file \(\.RFV\)/);
    expect(notASoundingReason('empty.csv', '')).toBe('the file is empty');
    expect(notASoundingReason('', ' \n')).toBe('the text pasted is empty');
    // Anything else is the sounding reader's to word.
    expect(notASoundingReason('notes.txt', 'hello')).toBeNull();
    expect(notASoundingReason('s.csv', 'height_m,temperature_K\n0,288\n')).toBeNull();
  });

  it('is asked only of what the sounding reader refuses', () => {
    for (const [name, text] of [['solar.csv', 'time_s,altitude_m,gas_temperature_K\n0,1260,281\n'], ['def.json', JSON.stringify(scenario)], ['empty.csv', '']]) {
      expect(parseSounding(text!, name).ok, name).toBe(false);
    }
  });
});
