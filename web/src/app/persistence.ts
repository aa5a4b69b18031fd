// The page state in the URL hash (share.ts's #v1=… link) and in
// localStorage; the link wins over the stored state when both are present,
// except where the hash is one this page wrote without the measurement
// (too long for a link): then the stored state, which holds it, is read.
import type { MeasuredFlight, ScenarioDocument } from '../engine/types';
import { decodeShare, encodeShare, loadState, saveState, STATE_KEY, type KeyValueStore, type SharedState } from '../lib/share';
import type { UnitSystem } from '../lib/units';

export interface PageState {
  scenario: ScenarioDocument;
  measured?: MeasuredFlight;
  units?: UnitSystem;
}

/** localStorage key of the hash this page last wrote without the measurement. */
export const TRIMMED_HASH_KEY = `${STATE_KEY}.trimmed-hash`;

function storage(): Storage | null {
  try {
    return window.localStorage;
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

/** What to restore from a location hash and the stored state (pure). A hash
 *  without a measurement that this page wrote itself, trimmed from the saved
 *  state (`trimmedHash`), or whose scenario is the saved one, gets the saved
 *  measurement back. */
export function chooseRestored(
  hash: string,
  saved: SharedState | null,
  trimmedHash: string | null,
): { state: SharedState | null; error?: string; measuredFromStorage?: boolean } {
  const decoded = decodeShare(hash);
  if (decoded && decoded.ok) {
    const fromLink = decoded.state;
    if (fromLink.measured === undefined && saved?.measured !== undefined) {
      const written = trimmedHash !== null && trimmedHash === hash;
      const same = JSON.stringify(saved.scenario) === JSON.stringify(fromLink.scenario);
      if (written || same) return { state: { ...fromLink, measured: saved.measured }, measuredFromStorage: true };
    }
    return { state: fromLink };
  }
  if (decoded && !decoded.ok) return { state: saved, error: String(decoded.error) };
  return { state: saved };
}

export interface SaveReport {
  // The measurement is in neither the hash nor the stored state: a reload loses it.
  measuredLost: boolean;
}

export class Persistence {
  restore(): { state: PageState | null; error?: string; measuredFromStorage?: boolean } {
    const store = storage();
    const saved = store ? (loadState(store) as PageState | null) : null;
    const chosen = chooseRestored(window.location.hash, saved, read(store, TRIMMED_HASH_KEY));
    return { state: chosen.state as PageState | null, error: chosen.error, measuredFromStorage: chosen.measuredFromStorage };
  }

  // Keeps the hash and the stored state in step with the page.
  save(state: PageState): SaveReport {
    const { hash, measuredIncluded } = encodeShare(state);
    if (window.location.hash !== hash) history.replaceState(null, '', hash);
    const store = storage();
    let stored = false;
    if (store) {
      const result = saveState(store, state);
      stored = result.ok && result.measuredIncluded;
      try {
        if (state.measured !== undefined && !measuredIncluded && stored) store.setItem(TRIMMED_HASH_KEY, hash);
        else store.removeItem(TRIMMED_HASH_KEY);
      } catch {
        // Storage full or disabled: the stored state decides alone.
      }
    }
    return { measuredLost: state.measured !== undefined && !measuredIncluded && !stored };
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

  link(state: PageState): { url: string; measuredIncluded: boolean } {
    const { hash, measuredIncluded } = encodeShare(state);
    return { url: `${window.location.origin}${window.location.pathname}${hash}`, measuredIncluded };
  }
}
