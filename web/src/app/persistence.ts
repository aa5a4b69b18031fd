// The page state in the URL hash (share.ts's #v1=… link) and in
// localStorage; the link wins over the stored state when both are present.
// A measurement too large for the link is kept apart under its content's id
// (measured-store.ts), and each tab records in sessionStorage (its own, kept
// over a reload) the hash it wrote and the measurement that goes with it:
// a second tab's edits once overwrote the one stored measurement, and the
// first tab's reload lost it without a word. A link opened over different
// work saved in this browser does not overwrite that work until it is
// changed, and the page offers the work back (Undo).
import type { MeasuredFlight, ScenarioDocument } from '../engine/types';
import { evictOldest, idForHash, keepMeasured, loadMeasured, measuredId } from '../lib/measured-store';
import {
  decodeShare,
  encodeShare,
  loadSaved,
  saveState,
  STATE_KEY,
  withoutMeasured,
  type KeyValueStore,
  type LeftOut,
  type MeasuredRef,
  type SharedState,
} from '../lib/share';
import type { UnitSystem } from '../lib/units';

export interface PageState {
  scenario: ScenarioDocument;
  measured?: MeasuredFlight;
  units?: UnitSystem;
}

/** localStorage key of the hash an earlier version of the page last wrote without the measurement (read only). */
export const TRIMMED_HASH_KEY = `${STATE_KEY}.trimmed-hash`;
/** sessionStorage key of what this tab last wrote. */
export const TAB_KEY = `${STATE_KEY}.tab`;

/** What a tab last wrote: its hash, whether that is also the work saved in
 *  this browser (false while it shows a link not yet changed), and its
 *  measurement kept apart, if any. */
export interface TabRecord {
  hash: string;
  local: boolean;
  measured?: MeasuredRef;
  // Text typed in fields that the page cannot read as a value, by field path.
  typed?: Record<string, string>;
}

function storage(kind: 'localStorage' | 'sessionStorage' = 'localStorage'): Storage | null {
  try {
    return window[kind];
  } catch {
    return null;
  }
}

function read(store: KeyValueStore | null, key: string): string | null {
  try {
    return store?.getItem(key) ?? null;
  } catch {
    return null;
  }
}

function readTab(store: KeyValueStore | null): TabRecord | null {
  try {
    const tab = JSON.parse(read(store, TAB_KEY) ?? 'null') as TabRecord | null;
    return tab && typeof tab.hash === 'string' ? tab : null;
  } catch {
    return null;
  }
}

/** Where restore() looks for a measurement the link cannot carry. */
export interface KeptMeasurements {
  // What this tab wrote before the reload (sessionStorage).
  tab: TabRecord | null;
  // The saved state's measurement, kept apart.
  savedRef?: MeasuredRef;
  load(id: string): object | null;
  idForHash(hash: string): string | null;
}

export interface Restored {
  state: SharedState | null;
  error?: string;
  measuredFromStorage?: boolean;
  // A measurement that was kept for this page but is no longer in storage.
  measuredMissing?: MeasuredRef;
  // The link replaced this work saved in the browser (it differs from the link's).
  replacedWork?: SharedState;
  // The link was made with a measurement too large to carry, and none came back from storage.
  measuredLeftOut?: LeftOut;
}

const noneKept: KeptMeasurements = { tab: null, load: () => null, idForHash: () => null };

function sameWork(a: SharedState, b: SharedState): boolean {
  const m = (s: SharedState) => (s.measured === undefined ? '' : measuredId(s.measured));
  return JSON.stringify(a.scenario) === JSON.stringify(b.scenario) && m(a) === m(b);
}

/** What to restore from a location hash and the stored state (pure). A hash
 *  without a measurement gets one back from, in turn: this tab's own record
 *  (the hash it wrote), the kept measurement last saved with this hash, the
 *  saved state's when its scenario is the link's (or `trimmedHash`, an
 *  earlier version's marker, is this hash). */
export function chooseRestored(hash: string, saved: SharedState | null, trimmedHash: string | null, kept: KeptMeasurements = noneKept): Restored {
  let savedMissing: MeasuredRef | undefined;
  if (saved && saved.measured === undefined && kept.savedRef) {
    const measured = kept.load(kept.savedRef.id);
    if (measured) saved = { ...saved, measured };
    else savedMissing = kept.savedRef;
  }
  const decoded = decodeShare(hash);
  if (decoded && decoded.ok) {
    // The link's note on a record it could not carry is no part of the page's state.
    const { measured_left_out: leftOut, ...fromLink } = decoded.state;
    const tab = kept.tab && kept.tab.hash === hash ? kept.tab : null;
    const restored = restoreMeasured(fromLink, hash, saved, trimmedHash, tab, kept);
    // Whoever opens such a link is told (only the sender was), unless storage gave the record back.
    if (leftOut && restored.state.measured === undefined && !restored.measuredMissing) restored.measuredLeftOut = leftOut;
    // A reload of this tab's own saved work is no link opened over it.
    const opened = !(tab && tab.local);
    if (opened && saved && !sameWork(saved, restored.state)) restored.replacedWork = saved;
    return restored;
  }
  const missing = savedMissing ? { measuredMissing: savedMissing } : {};
  const restoredSaved = saved?.measured !== undefined && kept.savedRef ? { measuredFromStorage: true } : {};
  if (decoded && !decoded.ok) return { state: saved, error: String(decoded.error), ...missing, ...restoredSaved };
  return { state: saved, ...missing, ...restoredSaved };
}

function restoreMeasured(
  fromLink: SharedState,
  hash: string,
  saved: SharedState | null,
  trimmedHash: string | null,
  tab: TabRecord | null,
  kept: KeptMeasurements,
): Restored & { state: SharedState } {
  if (fromLink.measured !== undefined) return { state: fromLink };
  const found = (measured: object) => ({ state: { ...fromLink, measured }, measuredFromStorage: true });
  if (tab?.measured) {
    const measured = kept.load(tab.measured.id);
    return measured ? found(measured) : { state: fromLink, measuredMissing: tab.measured };
  }
  if (tab) return { state: fromLink };
  const id = kept.idForHash(hash);
  const byHash = id ? kept.load(id) : null;
  if (byHash) return found(byHash);
  if (saved?.measured !== undefined) {
    const written = trimmedHash !== null && trimmedHash === hash;
    const same = JSON.stringify(saved.scenario) === JSON.stringify(fromLink.scenario);
    if (written || same) return found(saved.measured);
  }
  return { state: fromLink };
}

export interface SaveReport {
  // The measurement is in neither the hash nor the stored state: a reload loses it.
  measuredLost: boolean;
}

export class Persistence {
  restore(): Restored & { state: PageState | null; replacedWork?: PageState } {
    const store = storage();
    const saved = store ? loadSaved(store) : null;
    this.written = window.location.hash;
    const restored = chooseRestored(window.location.hash, saved?.state ?? null, read(store, TRIMMED_HASH_KEY), {
      tab: readTab(storage('sessionStorage')),
      savedRef: saved?.measuredRef,
      load: (id) => (store ? loadMeasured(store, id) : null),
      idForHash: (hash) => (store ? idForHash(store, hash) : null),
    });
    return restored as Restored & { state: PageState | null; replacedWork?: PageState };
  }

  // A link pasted into this tab's address bar while it shows the page (a
  // hashchange the page did not make: it writes its own hash with
  // replaceState, which fires none, and records it): restored as at load,
  // with the work on screen as the work it replaces. Null when the hash is
  // this tab's own or no link at all (QA: a pasted link was ignored).
  openedLink(current: PageState): (Restored & { state: PageState | null; replacedWork?: PageState }) | null {
    const hash = window.location.hash;
    if (hash === this.written || decodeShare(hash) === null) return null;
    const store = storage();
    const restored = chooseRestored(hash, current, null, {
      tab: null,
      load: (id) => (store ? loadMeasured(store, id) : null),
      idForHash: (h) => (store ? idForHash(store, h) : null),
    });
    return restored as Restored & { state: PageState | null; replacedWork?: PageState };
  }

  // The hash this page last wrote.
  private written: string | null = null;

  // Keeps the hash, this tab's record and (when `local`: the state is the
  // user's work, not a link merely looked at) the stored state in step with the page.
  save(state: PageState, local = true): SaveReport {
    const { hash, measuredIncluded } = encodeShare(state);
    this.written = hash;
    if (window.location.hash !== hash) history.replaceState(null, '', hash);
    const store = storage();
    let kept: MeasuredRef | undefined;
    if (store && state.measured !== undefined && !measuredIncluded) {
      const id = keepMeasured(store, state.measured, hash);
      if (id) kept = { id, points: state.measured.time_s?.length ?? 0, ...(state.measured.source ? { source: state.measured.source } : {}) };
    }
    const tab: TabRecord = { hash, local, ...(kept ? { measured: kept } : {}) };
    try {
      storage('sessionStorage')?.setItem(TAB_KEY, JSON.stringify(tab));
    } catch {
      // No record for this tab: a reload finds its measurement by the hash.
    }
    if (store && local) {
      // The measurement in the link goes in the state too; one kept apart by reference.
      const saved = measuredIncluded ? state : withoutMeasured(state);
      while (!saveState(store, saved, kept).ok && evictOldest(store, kept?.id ?? null));
      try {
        store.removeItem(TRIMMED_HASH_KEY);
      } catch {
        // An earlier version's marker, read only when its hash comes back.
      }
    }
    return { measuredLost: state.measured !== undefined && !measuredIncluded && !kept };
  }

  // Text typed in fields that the page cannot read as a value never reaches
  // the scenario, so the hash cannot carry it: this tab's record keeps it
  // with the hash it goes with, for a reload (QA: "abc" typed as the
  // ballast came back as 150 kg without a word).
  keepTyped(texts: Record<string, string>): void {
    const session = storage('sessionStorage');
    const tab = readTab(session);
    if (!tab || tab.hash !== this.written) return;
    const next: TabRecord = { ...tab };
    if (Object.keys(texts).length) next.typed = texts;
    else delete next.typed;
    try {
      session?.setItem(TAB_KEY, JSON.stringify(next));
    } catch {
      // No room: a reload shows the last values read, as before.
    }
  }

  // What this tab had typed and the page could not read, if it goes with the
  // hash shown now (read before the page saves anything); null when none.
  typed(): Record<string, string> | null {
    const tab = readTab(storage('sessionStorage'));
    if (!tab || tab.hash !== window.location.hash || !tab.typed || typeof tab.typed !== 'object') return null;
    const texts = Object.entries(tab.typed).filter((e): e is [string, string] => typeof e[1] === 'string');
    return texts.length ? Object.fromEntries(texts) : null;
  }

  // A page preference kept in this browser only (not in the scenario or the
  // link): the altitude unit for logs that name none.
  preference(name: string): string | null {
    return read(storage(), `${STATE_KEY}.${name}`);
  }

  setPreference(name: string, value: string): void {
    try {
      storage()?.setItem(`${STATE_KEY}.${name}`, value);
    } catch {
      // Storage full or disabled: the choice lasts until the page closes.
    }
  }

  link(state: PageState): { url: string; measuredIncluded: boolean; tooLong: boolean } {
    const { hash, measuredIncluded, tooLong } = encodeShare(state);
    return { url: `${window.location.origin}${window.location.pathname}${hash}`, measuredIncluded, tooLong };
  }
}
