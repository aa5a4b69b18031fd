// Measured flights too large for a share link, kept in localStorage under a
// key derived from their content, so that several tabs (or documents) of the
// page each keep their own: one tab's edit once overwrote the single slot,
// and another tab's reload lost its measurement without a word. An index
// lists the entries most recently used first; only the oldest beyond
// MAX_KEPT_MEASURED, or the oldest when storage is full, are dropped. Which
// tabs still refer to an entry cannot be known (a tab may be closed or
// asleep), so nothing else is ever deleted.
import { STATE_KEY, type KeyValueStore } from './share';

/** localStorage key of the index of kept measurements. */
export const MEASURED_INDEX_KEY = `${STATE_KEY}.measured`;
/** How many large measurements are kept at most. */
export const MAX_KEPT_MEASURED = 5;

export interface KeptEntry {
  id: string;
  // The location hash it was last saved with (a copied address finds it again).
  hash: string;
  points: number;
  source?: string;
  // When a page last saved or restored it (ms since 1970).
  used: number;
}

export function measuredKey(id: string): string {
  return `${MEASURED_INDEX_KEY}.${id}`;
}

// cyrb53 (a fast 53-bit string hash): the content's id, by identity once per
// measurement object, as the page saves on every edit.
function cyrb53(text: string): string {
  let h1 = 0xdeadbeef;
  let h2 = 0x41c6ce57;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    h1 = Math.imul(h1 ^ c, 2654435761);
    h2 = Math.imul(h2 ^ c, 1597334677);
  }
  h1 = Math.imul(h1 ^ (h1 >>> 16), 2246822507) ^ Math.imul(h2 ^ (h2 >>> 13), 3266489909);
  h2 = Math.imul(h2 ^ (h2 >>> 16), 2246822507) ^ Math.imul(h1 ^ (h1 >>> 13), 3266489909);
  return (4294967296 * (2097151 & h2) + (h1 >>> 0)).toString(36);
}

const ids = new WeakMap<object, string>();

/** The measurement's content id (the same flight in two tabs has the same id). */
export function measuredId(measured: object): string {
  let id = ids.get(measured);
  if (id === undefined) {
    id = cyrb53(JSON.stringify(measured));
    ids.set(measured, id);
  }
  return id;
}

function isEntry(x: unknown): x is KeptEntry {
  const e = x as KeptEntry;
  return typeof e === 'object' && e !== null && typeof e.id === 'string' && typeof e.hash === 'string' && typeof e.used === 'number';
}

/** The index, most recently used first; [] when absent or unreadable. Never throws. */
export function keptIndex(store: KeyValueStore): KeptEntry[] {
  try {
    const parsed: unknown = JSON.parse(store.getItem(MEASURED_INDEX_KEY) ?? '[]');
    return Array.isArray(parsed) ? parsed.filter(isEntry) : [];
  } catch {
    return [];
  }
}

function writeIndex(store: KeyValueStore, index: KeptEntry[]): void {
  store.setItem(MEASURED_INDEX_KEY, JSON.stringify(index));
}

/** Drops the least recently used entry other than `keep`; false when there is none. */
export function evictOldest(store: KeyValueStore, keep: string | null): boolean {
  const index = keptIndex(store);
  const victim = [...index].reverse().find((e) => e.id !== keep);
  if (!victim) return false;
  try {
    store.removeItem(measuredKey(victim.id));
    writeIndex(store, index.filter((e) => e.id !== victim.id));
  } catch {
    return false;
  }
  return true;
}

// Runs a write, making room by dropping old entries (never `keep`) while storage is full.
export function withRoom(store: KeyValueStore, keep: string | null, write: () => void): boolean {
  for (;;) {
    try {
      write();
      return true;
    } catch {
      if (!evictOldest(store, keep)) return false;
    }
  }
}

/** Keeps the measurement (written once, touched after) and returns its id, or null
 *  when storage cannot hold it even with every other entry dropped. Never throws. */
export function keepMeasured(store: KeyValueStore, measured: { time_s?: unknown; source?: unknown }, hash: string, now = Date.now()): string | null {
  const id = measuredId(measured);
  const index = keptIndex(store);
  const known = index.some((e) => e.id === id);
  if (!known && !withRoom(store, id, () => store.setItem(measuredKey(id), JSON.stringify(measured)))) return null;
  const entry: KeptEntry = {
    id,
    hash,
    points: Array.isArray(measured.time_s) ? measured.time_s.length : 0,
    ...(typeof measured.source === 'string' ? { source: measured.source } : {}),
    used: now,
  };
  // Read again at each try: making room changes it.
  const written = withRoom(store, id, () => {
    const next = [entry, ...keptIndex(store).filter((e) => e.id !== id)];
    writeIndex(store, next.slice(0, MAX_KEPT_MEASURED));
    for (const dropped of next.slice(MAX_KEPT_MEASURED)) {
      try {
        store.removeItem(measuredKey(dropped.id));
      } catch {
        // Left behind; the index no longer lists it.
      }
    }
  });
  if (written || known) return id;
  try {
    store.removeItem(measuredKey(id));
  } catch {
    // Nothing more to do: the index does not list it.
  }
  return null;
}

/** A kept measurement, or null when it is no longer there. Never throws. */
export function loadMeasured(store: KeyValueStore, id: string): object | null {
  try {
    const text = store.getItem(measuredKey(id));
    if (text === null) return null;
    const parsed: unknown = JSON.parse(text);
    return typeof parsed === 'object' && parsed !== null && !Array.isArray(parsed) ? parsed : null;
  } catch {
    return null;
  }
}

/** The id of the entry last saved with this location hash, if any. */
export function idForHash(store: KeyValueStore, hash: string): string | null {
  return keptIndex(store).find((e) => e.hash === hash)?.id ?? null;
}
