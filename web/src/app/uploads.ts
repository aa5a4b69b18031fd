// The one upload for everything: measured flights (CSV), .FLY decks with
// their .RFV/.CMV/.GAF companions, seed files on their own, scenario JSON
// and soundings. Files are classified by upload.ts and applied in a fixed
// order (scenario, deck, seed files, sounding, measurement).
import type { EngineClient } from '../engine/client';
import type { MeasuredFlight, ModelFileKind, ScenarioDocument } from '../engine/types';
import { classifyUpload } from '../lib/upload';

export interface UploadTarget {
  scenario(): ScenarioDocument;
  // Replaces the scenario (and, when given, the measurement); `whole`: with
  // a scenario file's or a deck's, which replaces the work. A line for the
  // upload log when it dropped text the page had refused in a field it sets.
  replace(scenario: ScenarioDocument, measured?: MeasuredFlight | null, whole?: boolean): string | null;
  // Reads a sounding into the scenario; the lines for the upload log (what it changed), or an error.
  sounding(text: string, fileName: string): { ok: boolean; lines: string[] };
  report(lines: string[], isError: boolean): void;
  // The measurement the model is compared with now (kept when an upload's is refused).
  measured?(): MeasuredFlight | null;
  // The unit to read a log's altitude column in when its header names none
  // ("altitude", "GPS altitude"); undefined: such a log is refused with a message.
  altitudeUnit?(): 'm' | 'ft' | undefined;
  // A record with UTC timestamps released at another time than the
  // scenario's: offer to fly at its release time (under its sun).
  offerReleaseTime?(releaseUtc: string, fileName: string): void;
  // A measured log was read: its text, and the record it gave (null: refused).
  logRead?(log: ReadLog): void;
}

// A measured log as uploaded, kept so that choosing the altitude unit can read it again.
export interface ReadLog {
  name: string;
  text: string;
  // The record it gave, or null when it was refused.
  record: MeasuredFlight | null;
}

// The reader's refusal of a log whose altitude column names no unit.
const unitless = /without a unit/;

// Whether a record's release differs from the scenario's release time by
// more than a minute (or the scenario gives the sun by its angles).
export function releaseDiffers(scenario: ScenarioDocument, releaseUtc: string): boolean {
  const launch = scenario.launch as { time_utc?: unknown } | undefined;
  if (typeof launch?.time_utc !== 'string') return true;
  const difference_ms = Math.abs(Date.parse(releaseUtc) - Date.parse(launch.time_utc));
  return !(difference_ms <= 60000);
}

// ", 475 rows skipped, 2 merged": every row left out or averaged, counted
// (the warnings list only the first 50; the count once stopped there too).
export function rowsLeftOut(skipped: number, merged: number): string {
  const parts = [
    ...(skipped ? [`${skipped} row${skipped === 1 ? '' : 's'} skipped`] : []),
    ...(merged ? [`${merged} merged (a repeated time)`] : []),
  ];
  return parts.length ? `, ${parts.join(', ')}` : '';
}

interface Classified {
  name: string;
  text: string;
  kind: 'scenario_json' | 'fly' | 'rfv' | 'cmv' | 'gaf' | 'measured_csv' | 'sounding';
}

const order: Classified['kind'][] = ['scenario_json', 'fly', 'rfv', 'cmv', 'gaf', 'sounding', 'measured_csv'];

// An error from importDeck, named by the uploaded file once: the core calls
// the deck "deck.fly" and puts its place both in `where` and at the front of
// the message ("deck.fly:20: deck.fly:20: file ends …" before).
export function deckErrorLine(fileName: string, error: { where?: string; message: string }): string {
  const where = error.where ?? '';
  let text = error.message;
  if (where && text.startsWith(`${where}: `)) text = text.slice(where.length + 2);
  const rename = (t: string) => t.replaceAll('deck.fly', fileName);
  const place = rename(where);
  if (place.startsWith(fileName)) return `${place}: ${rename(text)}`;
  return `${fileName}: ${place ? `${place}: ` : ''}${rename(text)}`;
}

// A deck's scenario with the uploaded file's name where the core wrote its
// own "deck.fly": the atmosphere line once read "Sounding: deck.fly
// (30-level sounding)" whatever the file was called.
export function namedDeck(scenario: ScenarioDocument, fileName: string): ScenarioDocument {
  const out = structuredClone(scenario) as ScenarioDocument & { atmosphere?: { source?: unknown }; measured?: { source?: unknown } };
  const rename = (text: unknown) => (typeof text === 'string' ? text.replaceAll('deck.fly', fileName) : text);
  if (out.atmosphere && typeof out.atmosphere === 'object' && 'source' in out.atmosphere) out.atmosphere.source = rename(out.atmosphere.source);
  if (out.measured && typeof out.measured === 'object' && 'source' in out.measured) out.measured.source = rename(out.measured.source);
  return out;
}

// A message about a file, naming it once: the reader and the core often
// name it already ("empty.csv: empty.csv is empty" before). Where a number
// with a decimal comma is what was refused, says that decimals take a point.
export function fileLine(fileName: string, text: string): string {
  const named = fileName && (text.startsWith(`${fileName}:`) || text.startsWith(`${fileName} `)) ? text : `${fileName}: ${text}`;
  return `${named}${decimalCommaHint(text)}`;
}

// "; decimals take a point (1254.5), not a comma" when a refused value reads
// "1254,5"; three digits after the comma may be a thousands separator instead.
export function decimalCommaHint(text: string): string {
  const comma = /"\s*([-+]?\d+),(\d+)\s*"/.exec(text);
  if (!comma) return '';
  const [, whole, rest] = comma;
  if (rest.length === 3) return `; decimals take a point (${whole}.${rest}), not a comma, and thousands no separator (${whole}${rest})`;
  return `; decimals take a point (${whole}.${rest}), not a comma`;
}

// After a refused measured upload: the measurement the comparison is still with.
export function keptMeasurementLine(fileNames: string[], kept: MeasuredFlight): string {
  const name = typeof kept.source === 'string' && kept.source ? kept.source : 'the measurement loaded before';
  return `${fileNames.join(', ')} ${fileNames.length > 1 ? 'were' : 'was'} not loaded: the previous measurement, ${name} (${kept.time_s.length} points), is kept, and the comparison is with it`;
}

// The fewest points after release (time 0 on, with an altitude) that a
// comparison takes. This mirrors the core's rule (min_compared_points in
// core/include/ascent/compare.hpp, "needs at least 5 points after release to
// compare"): a record the reader takes but the comparison would refuse is
// refused at its upload, so that it never replaces the measurement loaded.
export const MIN_COMPARED_POINTS = 5;

// The record's points a comparison uses, counted as the core counts them.
export function pointsAfterRelease(measured: MeasuredFlight): number {
  return measured.time_s.filter((t, i) => t >= 0 && Number.isFinite(measured.altitude_m[i])).length;
}

// Why a record read from a file cannot be compared with, or null when it can.
export function tooFewPoints(measured: MeasuredFlight): string | null {
  const points = pointsAfterRelease(measured);
  if (points >= MIN_COMPARED_POINTS) return null;
  return `needs at least ${MIN_COMPARED_POINTS} points after release to compare (got ${points}${points === measured.time_s.length ? '' : ` of its ${measured.time_s.length}`})`;
}

// Why a scenario's measured block is too short to compare with, or null.
// A block that is no record (its times or altitudes not lists) is left to
// the core, whose refusal names the field (measured.time_s).
export function blockTooShort(measured: MeasuredFlight): string | null {
  if (!Array.isArray(measured.time_s) || !Array.isArray(measured.altitude_m)) return null;
  return tooFewPoints(measured);
}

// A deck without flight points leaves the measurement loaded: said, by name,
// as a refused record's is (the log once said "deck imported" alone).
export function deckKeepsMeasurementLine(kept: MeasuredFlight): string {
  const name = typeof kept.source === 'string' && kept.source ? kept.source : 'the measurement loaded before';
  return `it has no flight points, so the measurement, ${name} (${kept.time_s.length} points), is kept, and the comparison is with it`;
}

// The scenario with its measured block taken out (the page keeps the measurement apart).
export function splitMeasured(scenario: ScenarioDocument): { scenario: ScenarioDocument; measured: MeasuredFlight | null } {
  const { measured, ...rest } = scenario as ScenarioDocument & { measured?: MeasuredFlight };
  return { scenario: rest as ScenarioDocument, measured: measured ?? null };
}

export async function applyUploads(files: { name: string; text: string }[], engine: EngineClient, target: UploadTarget): Promise<boolean> {
  const lines: string[] = [];
  let failed = false;
  let offer: { time: string; name: string } | null = null;
  // Files refused that may have been meant as the measurement (a measured CSV, or one not recognised).
  const refusedRecords: string[] = [];
  const items: Classified[] = [];
  for (const file of files) {
    const kind = classifyUpload(file.name, file.text);
    if (kind.kind === null) {
      lines.push(fileLine(file.name, kind.error));
      refusedRecords.push(file.name);
      failed = true;
    } else items.push({ ...file, kind: kind.kind });
  }
  items.sort((a, b) => order.indexOf(a.kind) - order.indexOf(b.kind));
  const deck = items.find((i) => i.kind === 'fly');
  const companion = (kind: ModelFileKind) => (deck ? items.find((i) => i.kind === kind)?.text : undefined);
  let scenario = target.scenario();
  let measured: MeasuredFlight | null | undefined;
  let changed = false;
  // A scenario file or a deck was taken: the scenario replaces the work.
  let whole = false;
  const replace = () => {
    const dropped = target.replace(scenario, measured, whole);
    if (dropped) lines.push(dropped);
  };
  for (const item of items) {
    if (deck && item !== deck && (item.kind === 'rfv' || item.kind === 'cmv' || item.kind === 'gaf')) continue;
    if (item.kind === 'scenario_json') {
      try {
        const parsed = splitMeasured(JSON.parse(item.text) as ScenarioDocument);
        scenario = parsed.scenario;
        changed = true;
        whole = true;
        // The scenario is taken (its balloon, load and sounding are the
        // user's), but a measured block the comparison would refuse is
        // refused as a CSV as short is: it once replaced the record loaded
        // without a word.
        const few = parsed.measured ? blockTooShort(parsed.measured) : null;
        if (few) {
          lines.push(`${item.name}: scenario loaded, but not its measured block, which ${few}`);
          refusedRecords.push(`${item.name}'s measured block`);
          failed = true;
          continue;
        }
        if (parsed.measured) measured = parsed.measured;
        lines.push(`${item.name}: scenario loaded`);
      } catch (error) {
        lines.push(fileLine(item.name, `not JSON: ${error instanceof Error ? error.message : String(error)}`));
        failed = true;
      }
    } else if (item.kind === 'fly') {
      const result = await engine.call('importDeck', item.text, { rfv: companion('rfv'), cmv: companion('cmv'), gaf: companion('gaf') });
      if (!result.ok) {
        lines.push(deckErrorLine(item.name, result.error));
        failed = true;
        continue;
      }
      const parsed = splitMeasured(namedDeck(result.scenario, item.name));
      scenario = parsed.scenario;
      whole = true;
      // A deck's flight points are its measurement, as a scenario's measured
      // block is: they replace the one loaded. A deck without them (a
      // prediction deck, written before the flight) carries none, as a
      // scenario without the block does, and the record loaded stays: it is
      // most often the flight the deck describes, and removing it once lost
      // the measurement without a word.
      // Flight points too few to compare with are refused as a scenario's
      // short measured block is, and the record loaded stays.
      const few = parsed.measured ? blockTooShort(parsed.measured) : null;
      if (few) {
        refusedRecords.push(`${item.name}'s flight record`);
        failed = true;
      } else if (parsed.measured) measured = parsed.measured;
      // Said here unless a record uploaded with it follows (it replaces the
      // one loaded, or its refusal says which one is kept).
      const recordFollows = items.some((i) => i.kind === 'measured_csv');
      const keeps = parsed.measured || recordFollows || measured !== undefined ? null : target.measured?.();
      changed = true;
      // The companions applied with it, by name (the log once named the deck alone).
      const applied = (['rfv', 'cmv', 'gaf'] as const).flatMap((k) => {
        const file = items.find((i) => i.kind === k);
        return file ? [`${file.name} (${k.toUpperCase()})`] : [];
      });
      lines.push(
        `${item.name}: deck imported${few ? `, but not its flight points as the measurement: the record ${few}` : parsed.measured ? ` with ${parsed.measured.time_s.length} flight points as the measurement` : ''}${applied.length ? `, with ${applied.join(', ')} applied` : ''}${keeps ? `; ${deckKeepsMeasurementLine(keeps)}` : ''}`,
      );
      // What the reader said of it (its XIN below 30 before real levels), by
      // the uploaded file's name: the CLI printed it, the page once did not.
      // So are its companions' (a .GAF's null values, kept at FROUDE's DATA values).
      const named = (note: string) =>
        (['rfv', 'cmv', 'gaf'] as const).reduce((t, k) => {
          const file = items.find((i) => i.kind === k);
          return file ? t.replaceAll(`deck.${k}`, file.name) : t;
        }, note.replaceAll('deck.fly', item.name));
      for (const note of result.notes) lines.push(named(note));
    } else if (item.kind === 'rfv' || item.kind === 'cmv' || item.kind === 'gaf') {
      const result = await engine.call('applyModelFile', scenario, item.kind, item.text, item.name);
      if (!result.ok) {
        lines.push(fileLine(item.name, result.error.message));
        failed = true;
        continue;
      }
      scenario = result.scenario;
      changed = true;
      lines.push(`${item.name}: ${item.kind.toUpperCase()} applied`, ...result.notes);
    } else if (item.kind === 'sounding') {
      if (changed) replace();
      changed = false;
      whole = false;
      const read = target.sounding(item.text, item.name);
      scenario = target.scenario();
      if (!read.ok) failed = true;
      lines.push(...(read.lines.length ? read.lines : [`${item.name}: sounding`]));
    } else {
      const unit = target.altitudeUnit?.();
      const result = await engine.call('parseMeasured', item.text, scenario, {
        file_name: item.name,
        ...(unit ? { altitude_unit: unit } : {}),
      });
      if (!result.ok) {
        lines.push(
          unitless.test(result.error.message)
            ? `${result.error.message.replace(/\s*\(CLI: [^)]*\)/, '')}: choose the unit under "Altitude of logs without a unit", and the page reads it again`
            : fileLine(item.name, result.error.message),
        );
        refusedRecords.push(item.name);
        target.logRead?.({ name: item.name, text: item.text, record: null });
        failed = true;
        continue;
      }
      // A record the comparison would refuse is refused here, as one the
      // reader refuses is: it once replaced the measurement loaded, and the
      // comparison then failed naming no file.
      const few = tooFewPoints(result.result.measured);
      if (few) {
        lines.push(fileLine(item.name, few));
        refusedRecords.push(item.name);
        target.logRead?.({ name: item.name, text: item.text, record: null });
        failed = true;
        continue;
      }
      measured = result.result.measured;
      target.logRead?.({ name: item.name, text: item.text, record: measured });
      changed = true;
      const { warnings, notes, release_utc, skipped_rows, merged_rows } = result.result;
      const commaRow = warnings.find((w) => decimalCommaHint(w) !== '');
      offer = release_utc !== null && releaseDiffers(scenario, release_utc) ? { time: release_utc, name: item.name } : null;
      lines.push(
        `${item.name}: ${measured.time_s.length} measured points${rowsLeftOut(skipped_rows, merged_rows)}`,
        ...notes.map((note) => `${item.name}: ${note}`),
        ...warnings.slice(0, 20),
        // Rows refused for a decimal comma: said once, after the list.
        ...(commaRow ? [`${item.name}: rows were refused for a decimal comma${decimalCommaHint(commaRow)}`] : []),
      );
    }
  }
  if (changed) replace();
  // The comparison on screen is still the previous record's: said, by name.
  const kept = refusedRecords.length && measured === undefined ? target.measured?.() : null;
  if (kept) lines.push(keptMeasurementLine(refusedRecords, kept));
  target.report(lines, failed);
  if (offer) target.offerReleaseTime?.(offer.time, offer.name);
  return changed;
}

const unitWords = { m: 'metres', ft: 'feet' } as const;

// What choosing the unit for logs without one does to the last log read
// (QA: a log refused for its unit had to be uploaded again): it is read
// again in that unit if the page holds its text, its altitude names no unit
// (the reader, asked without one, refuses it so) and it was refused or is
// still the measurement loaded (a record removed or replaced since is not
// brought back). Otherwise a line for the log says why it is not.
// "Refuse the log" (no unit) reads nothing again.
export async function unitChosen(
  unit: 'm' | 'ft' | undefined,
  last: ReadLog | null,
  loaded: MeasuredFlight | null,
  engine: EngineClient,
  scenario: ScenarioDocument,
): Promise<{ reread: ReadLog; line: string } | { line: string } | null> {
  if (!unit) return null;
  const from = `logs whose altitude names no unit are read in ${unitWords[unit]} from the next upload on`;
  if (!last) {
    if (!loaded) return { line: `No log to read again in ${unitWords[unit]}: none was uploaded since the page was opened; ${from}.` };
    const name = typeof loaded.source === 'string' && loaded.source ? loaded.source : 'the measurement loaded';
    return {
      line: `${name} is not read again in ${unitWords[unit]}: the page does not hold its text (it was read before the page was reloaded, or came with a scenario or a deck); upload it again to read it so, as ${from}.`,
    };
  }
  if (last.record && last.record !== loaded) return { line: `${last.name} is not read again in ${unitWords[unit]}: it is no longer the measurement loaded; ${from}.` };
  const probe = await engine.call('parseMeasured', last.text, scenario, { file_name: last.name });
  if (probe.ok) return { line: `${last.name} is not read again: its altitude column names its unit, and the unit chosen is for logs whose altitude names none.` };
  if (!unitless.test(probe.error.message))
    return { line: `${last.name} is not read again: the unit chosen does not change its refusal (${fileLine(last.name, probe.error.message)}).` };
  return { reread: last, line: `${last.name}: read again, its altitudes in ${unitWords[unit]} (the unit chosen)` };
}
