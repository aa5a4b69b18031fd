// Share links (the page state compressed into the URL hash) and the state saved in localStorage.
import LZString from 'lz-string';

export const SHARE_VERSION = 1;
/** The localStorage key of the saved state. */
export const STATE_KEY = 'ascent.state.v1';
/** Default longest hash, in characters: long URLs are cut by some mail clients and chat tools. */
export const DEFAULT_MAX_HASH_LENGTH = 16000;

export interface SharedState {
  scenario: object;
  measured?: object; // {time_s: number[], altitude_m: number[], ...}
  units?: 'si' | 'imperial';
  // The measurement the link was made with but could not carry (too large),
  // so that whoever opens it is told a record was left out.
  measured_left_out?: LeftOut;
}

/** A measurement left out of a link: its points and its file's name. */
export interface LeftOut {
  points: number;
  source?: string;
}

/** A measurement kept apart from the saved state (measured-store.ts): its id, and what the page says of it when it is gone. */
export interface MeasuredRef {
  id: string;
  points: number;
  source?: string;
}

export interface KeyValueStore {
  getItem(k: string): string | null;
  setItem(k: string, v: string): void;
  removeItem(k: string): void;
}

function hashOf(state: SharedState): string {
  return `#v${SHARE_VERSION}=${LZString.compressToEncodedURIComponent(JSON.stringify(state))}`;
}

/** The state without its measured flight. */
export function withoutMeasured(state: SharedState): SharedState {
  const { measured: _measured, measured_left_out: _left, ...rest } = state;
  return rest;
}

// The compressed length of each measured flight seen, by identity: the page
// saves its state on every edit and unit toggle, and compressing a 10,000-point
// log once more each time held the page for 140 ms.
const measuredLength = new WeakMap<object, number>();

function compressedLength(measured: object): number {
  let length = measuredLength.get(measured);
  if (length === undefined) {
    length = LZString.compressToEncodedURIComponent(JSON.stringify(measured)).length;
    measuredLength.set(measured, length);
  }
  return length;
}

/** The state without its measured flight, which the link names instead
 *  (measured_left_out: its points and file). */
function leavingOut(state: SharedState): SharedState {
  const measured = state.measured as { time_s?: unknown; source?: unknown } | undefined;
  if (measured === undefined) return withoutMeasured(state);
  const left: LeftOut = { points: Array.isArray(measured.time_s) ? measured.time_s.length : 0 };
  if (typeof measured.source === 'string' && measured.source) left.source = measured.source;
  return { ...withoutMeasured(state), measured_left_out: left };
}

/** Encodes the state as "#v1=<lz-string>". The measured flight is dropped (measuredIncluded false)
 *  when the hash would be longer than maxLength, and the link says so (measured_left_out);
 *  measuredIncluded is also false when there is none.
 *  `length` is the hash length and `tooLong` says the hash exceeds maxLength even without it. */
export function encodeShare(
  state: SharedState,
  options?: { maxLength?: number },
): { hash: string; measuredIncluded: boolean; length: number; tooLong: boolean } {
  const maxLength = options?.maxLength ?? DEFAULT_MAX_HASH_LENGTH;
  let measuredIncluded = state.measured !== undefined;
  // A measurement that alone compresses past the limit cannot be in the link.
  if (state.measured !== undefined && compressedLength(state.measured) > maxLength) {
    const hash = hashOf(leavingOut(state));
    return { hash, measuredIncluded: false, length: hash.length, tooLong: hash.length > maxLength };
  }
  let hash = hashOf(state);
  if (hash.length > maxLength && measuredIncluded) {
    hash = hashOf(leavingOut(state));
    measuredIncluded = false;
  }
  return { hash, measuredIncluded, length: hash.length, tooLong: hash.length > maxLength };
}

/** What makes a scenario's link long: its largest section, with its share of
 *  the scenario's JSON, e.g. "the sounding (atmosphere.levels, 50,000 levels):
 *  99 % of the scenario". */
export function longestPart(scenario: object): string {
  const total = JSON.stringify(scenario).length;
  let name = '';
  let size = -1;
  for (const [key, value] of Object.entries(scenario)) {
    const length = JSON.stringify(value ?? null).length;
    if (length > size) [name, size] = [key, length];
  }
  const value = (scenario as Record<string, unknown>)[name];
  const count = (list: unknown, what: string) => (Array.isArray(list) ? `, ${list.length.toLocaleString('en-US')} ${what}` : '');
  const described =
    name === 'atmosphere' && isPlainObject(value) && Array.isArray(value.levels)
      ? `the sounding (atmosphere.levels${count(value.levels, 'levels')})`
      : name === 'controls'
        ? `the controls${count(value, 'commands')}`
        : `${name}`;
  return `${described}: ${Math.round((100 * size) / Math.max(total, 1))} % of the scenario`;
}

function isPlainObject(x: unknown): x is Record<string, unknown> {
  return typeof x === 'object' && x !== null && !Array.isArray(x);
}

/** Checks a parsed value is a SharedState; returns what is wrong otherwise. */
export function validateSharedState(x: unknown): { ok: true; state: SharedState } | { ok: false; error: string } {
  if (!isPlainObject(x)) return { ok: false, error: 'it does not hold an object' };
  if (!isPlainObject(x.scenario)) return { ok: false, error: 'it holds no scenario' };
  if (x.measured !== undefined && !isPlainObject(x.measured)) return { ok: false, error: 'its measured flight is not an object' };
  if (x.units !== undefined && x.units !== 'si' && x.units !== 'imperial') return { ok: false, error: `its units "${String(x.units)}" are neither "si" nor "imperial"` };
  const state: SharedState = { scenario: x.scenario };
  if (x.measured !== undefined) state.measured = x.measured;
  if (x.units !== undefined) state.units = x.units;
  // A note about the link, not its content: one that is not what the page writes is ignored.
  const left = x.measured_left_out;
  if (x.measured === undefined && isPlainObject(left) && typeof left.points === 'number' && Number.isFinite(left.points))
    state.measured_left_out = { points: left.points, ...(typeof left.source === 'string' && left.source ? { source: left.source } : {}) };
  return { ok: true, state };
}

/** Decodes a location hash; null when it holds no shared state (no "v<N>=" part). */
export function decodeShare(hash: string): { ok: true; state: SharedState } | { ok: false; error: string } | null {
  const parts = hash.replace(/^#/, '').split('&');
  const part = parts.find((p) => /^v\d+=/.test(p));
  if (part === undefined) return null;
  const eq = part.indexOf('=');
  const version = Number(part.slice(1, eq));
  if (version > SHARE_VERSION) return { ok: false, error: `the link's version v${version} is newer than this page understands (v${SHARE_VERSION}); reload the page or use a newer one` };
  if (version !== SHARE_VERSION) return { ok: false, error: `the link's version v${version} is not one this page understands (v${SHARE_VERSION})` };
  let payload = part.slice(eq + 1);
  if (payload === '') return { ok: false, error: 'the link is damaged: it holds no data after "v1="' };
  try {
    if (payload.includes('%')) payload = decodeURIComponent(payload);
    const json = LZString.decompressFromEncodedURIComponent(payload);
    if (!json) return { ok: false, error: 'the link is damaged: its data do not decompress (was it cut short?)' };
    let parsed: unknown;
    try {
      parsed = JSON.parse(json);
    } catch {
      // A character changed in the link decompresses to text that is no
      // longer JSON (QA: the parser's own "Exponent part is missing a number
      // in JSON at position 13481" was shown).
      return { ok: false, error: 'the link is damaged: its data decompress, but not to a scenario (was a character changed or lost in copying?)' };
    }
    const checked = validateSharedState(parsed);
    return checked.ok ? checked : { ok: false, error: `the link is damaged: ${checked.error}` };
  } catch (e) {
    return { ok: false, error: `the link is damaged: ${e instanceof Error ? e.message : String(e)}` };
  }
}

function describeStorageError(e: unknown): string {
  const name = e instanceof Error ? e.name : '';
  if (/quota/i.test(name) || /quota/i.test(String(e))) return "the browser's storage for this page is full";
  return `the browser would not store the state (${e instanceof Error ? e.message : String(e)})`;
}

/** Saves the state under 'ascent.state.v1'; when storage is full, retries without the measured
 *  flight (measuredIncluded false). `measuredRef` names a measurement kept apart
 *  (measured-store.ts) instead of one in the state. Never throws. */
export function saveState(
  store: KeyValueStore,
  state: SharedState,
  measuredRef?: MeasuredRef,
): { ok: true; measuredIncluded: boolean } | { ok: false; error: string } {
  const write = (s: SharedState) => store.setItem(STATE_KEY, JSON.stringify({ v: SHARE_VERSION, state: s, ...(measuredRef ? { measured_ref: measuredRef } : {}) }));
  try {
    write(state);
    return { ok: true, measuredIncluded: state.measured !== undefined };
  } catch (first) {
    if (state.measured !== undefined) {
      try {
        write(withoutMeasured(state));
        return { ok: true, measuredIncluded: false };
      } catch {
        // fall through to the first error
      }
    }
    return { ok: false, error: describeStorageError(first) };
  }
}

/** The saved state, or null when there is none or it cannot be read. Never throws. */
export function loadState(store: KeyValueStore): SharedState | null {
  return loadSaved(store)?.state ?? null;
}

/** The saved state and the id of the measurement kept apart for it, if any. Never throws. */
export function loadSaved(store: KeyValueStore): { state: SharedState; measuredRef?: MeasuredRef } | null {
  try {
    const text = store.getItem(STATE_KEY);
    if (text === null) return null;
    const saved: unknown = JSON.parse(text);
    if (!isPlainObject(saved) || saved.v !== SHARE_VERSION) return null;
    const checked = validateSharedState(saved.state);
    if (!checked.ok) return null;
    const ref = saved.measured_ref as Partial<MeasuredRef> | undefined;
    if (isPlainObject(ref) && typeof ref.id === 'string' && typeof ref.points === 'number')
      return { state: checked.state, measuredRef: { id: ref.id, points: ref.points, ...(typeof ref.source === 'string' ? { source: ref.source } : {}) } };
    return { state: checked.state };
  } catch {
    return null;
  }
}

/** Forgets the saved state. Never throws. */
export function clearState(store: KeyValueStore): void {
  try {
    store.removeItem(STATE_KEY);
  } catch {
    // nothing to do
  }
}
