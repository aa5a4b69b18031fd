import LZString from 'lz-string';
import { describe, expect, it, vi } from 'vitest';
import { SHARE_VERSION, STATE_KEY, clearState, decodeShare, encodeShare, loadSaved, longestPart, loadState, saveState, type KeyValueStore, type SharedState } from '../../web/src/lib/share';
import { MAX_KEPT_MEASURED, idForHash, keepMeasured, keptIndex, loadMeasured } from '../../web/src/lib/measured-store';

const scenario = {
  balloon: { volume_m3: 145600.123456789, film_thickness_m: 20.32e-6, gores: 96 },
  launch: { elevation_m: 1249.45, latitude_deg: 32.85, longitude_deg: -106.1, time_utc: '2026-06-21T13:00:00Z' },
  atmosphere: { kind: 'sounding', levels: [[1249.45, 280.0286], [11000, 216.65]], tropopause: 'wmo', source: 'test' },
  note: 'unicode ✓ «» ° µ',
  tiny: 5e-324,
  big: 1.7976931348623157e308,
  third: 1 / 3,
};

/** A pseudo-random measured flight of n points (deterministic). */
function measuredFlight(n: number): { time_s: number[]; altitude_m: number[]; source: string } {
  let seed = 12345;
  const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
  const time_s: number[] = [];
  const altitude_m: number[] = [];
  for (let i = 0; i < n; i++) {
    time_s.push(i * 10 + random());
    altitude_m.push(1249.45 + i * 51.3 + random() * 3.7);
  }
  return { time_s, altitude_m, source: 'synthetic' };
}

class MemoryStore implements KeyValueStore {
  readonly data = new Map<string, string>();
  constructor(private readonly limit = Infinity) {}
  getItem(k: string): string | null {
    return this.data.get(k) ?? null;
  }
  setItem(k: string, v: string): void {
    if (v.length > this.limit) {
      const e = new Error('The quota has been exceeded.');
      e.name = 'QuotaExceededError';
      throw e;
    }
    this.data.set(k, v);
  }
  removeItem(k: string): void {
    this.data.delete(k);
  }
}

describe('share links', () => {
  it('round-trips the state exactly, with a 400-point measured flight', () => {
    const state: SharedState = { scenario, measured: measuredFlight(400), units: 'imperial' };
    const { hash, measuredIncluded, tooLong } = encodeShare(state);
    expect(hash.startsWith(`#v${SHARE_VERSION}=`)).toBe(true);
    expect(hash.length).toBeLessThanOrEqual(16000);
    expect(measuredIncluded).toBe(true);
    expect(tooLong).toBe(false);
    expect(decodeShare(hash)).toEqual({ ok: true, state });
    const decoded = decodeShare(hash);
    if (decoded?.ok) expect((decoded.state.measured as { time_s: number[] }).time_s[399]).toBe(state.measured && (state.measured as { time_s: number[] }).time_s[399]);
  });

  it('uses lz-string compressToEncodedURIComponent of the JSON', () => {
    const state: SharedState = { scenario: { a: 1 } };
    expect(encodeShare(state).hash).toBe(`#v1=${LZString.compressToEncodedURIComponent(JSON.stringify(state))}`);
    expect(encodeShare(state).measuredIncluded).toBe(false);
  });

  it('compresses a measured flight too large for the link once, not at every save', () => {
    // The page saves on every edit and unit toggle; with a 10,000-point log
    // each save once spent 140 ms compressing it again.
    const measured = measuredFlight(5000);
    const spy = vi.spyOn(LZString, 'compressToEncodedURIComponent');
    try {
      const first = encodeShare({ scenario, measured, units: 'si' });
      const calls = spy.mock.calls.length;
      const again = encodeShare({ scenario: { ...scenario, title: 'edited' }, measured, units: 'imperial' });
      expect(first.measuredIncluded).toBe(false);
      expect(again.measuredIncluded).toBe(false);
      // The second save compresses the scenario alone: one short string.
      expect(spy.mock.calls.length - calls).toBe(1);
      expect((spy.mock.calls.at(-1)?.[0] ?? '').length).toBeLessThan(2000);
      expect(decodeShare(again.hash)).toEqual({ ok: true, state: { scenario: { ...scenario, title: 'edited' }, units: 'imperial', measured_left_out: { points: 5000, source: measured.source } } });
    } finally {
      spy.mockRestore();
    }
  });

  it('drops a huge measured flight to keep the link short', () => {
    const state: SharedState = { scenario, measured: measuredFlight(5000), units: 'si' };
    const { hash, measuredIncluded } = encodeShare(state);
    expect(measuredIncluded).toBe(false);
    expect(hash.length).toBeLessThanOrEqual(16000);
    // The link says a record was left out, for whoever opens it.
    expect(decodeShare(hash)).toEqual({ ok: true, state: { scenario, units: 'si', measured_left_out: { points: 5000, source: (state.measured as { source: string }).source } } });
    expect(encodeShare({ scenario, measured: measuredFlight(400) }, { maxLength: 500 }).measuredIncluded).toBe(false);
  });

  it('survives a percent-encoded hash and a leading "#"-less hash', () => {
    const state: SharedState = { scenario };
    const { hash } = encodeShare(state);
    expect(decodeShare(hash.slice(1))).toEqual({ ok: true, state });
    expect(decodeShare(hash.replace(/\$/g, '%24').replace(/\+/g, '%2B'))).toEqual({ ok: true, state });
    expect(decodeShare(`#tab=plots&${hash.slice(1)}`)).toEqual({ ok: true, state });
  });

  it('returns null when the hash holds no shared state', () => {
    for (const h of ['', '#', '#plots', '#tab=2', '#version=1']) expect(decodeShare(h)).toBeNull();
  });

  it('explains a newer or unknown version', () => {
    expect(decodeShare('#v7=abc')).toEqual({ ok: false, error: expect.stringContaining("the link's version v7 is newer than this page understands") });
    expect(decodeShare('#v0=abc')).toEqual({ ok: false, error: expect.stringMatching(/v0 is not one this page understands/) });
  });

  it('reports a damaged link', () => {
    const { hash } = encodeShare({ scenario });
    const cases = ['#v1=', '#v1=garbage!!!', '#v1=%E0%A4%A', `${hash.slice(0, hash.length / 2)}`, `#v1=${LZString.compressToEncodedURIComponent('[1,2]')}`, `#v1=${LZString.compressToEncodedURIComponent('{"scenario":3}')}`, `#v1=${LZString.compressToEncodedURIComponent('{"scenario":{},"units":"metric"}')}`];
    for (const h of cases) {
      const r = decodeShare(h);
      expect(r?.ok, h).toBe(false);
      if (r && !r.ok) expect(r.error).toMatch(/^the link is damaged: /);
    }
    // Text that is no longer JSON is said to be so, not in the parser's words (QA).
    const notJson = decodeShare(`#v1=${LZString.compressToEncodedURIComponent('{"scenario":{"load":1e}}')}`);
    expect(notJson).toEqual({ ok: false, error: 'the link is damaged: its data decompress, but not to a scenario (was a character changed or lost in copying?)' });
  });
});

describe('saved state', () => {
  it('saves and loads under ascent.state.v1', () => {
    const store = new MemoryStore();
    const state: SharedState = { scenario, measured: measuredFlight(50), units: 'si' };
    expect(saveState(store, state)).toEqual({ ok: true, measuredIncluded: true });
    expect([...store.data.keys()]).toEqual([STATE_KEY]);
    expect(loadState(store)).toEqual(state);
    clearState(store);
    expect(loadState(store)).toBeNull();
  });

  it('drops the measured flight when storage is full, and reports a full store', () => {
    const small = new MemoryStore(JSON.stringify({ v: 1, state: { scenario } }).length + 10);
    expect(saveState(small, { scenario, measured: measuredFlight(500) })).toEqual({ ok: true, measuredIncluded: false });
    expect(loadState(small)).toEqual({ scenario });
    const tiny = new MemoryStore(10);
    const r = saveState(tiny, { scenario });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.error).toMatch(/storage for this page is full/);
  });

  it('returns null for nothing, garbage, another version or a throwing store', () => {
    const store = new MemoryStore();
    expect(loadState(store)).toBeNull();
    for (const text of ['not json', '[]', '{"v":2,"state":{"scenario":{}}}', '{"v":1,"state":{"scenario":[]}}', 'null']) {
      store.data.set(STATE_KEY, text);
      expect(loadState(store), text).toBeNull();
    }
    const throwing: KeyValueStore = { getItem: () => { throw new Error('SecurityError'); }, setItem: () => { throw new Error('denied'); }, removeItem: () => { throw new Error('denied'); } };
    expect(loadState(throwing)).toBeNull();
    expect(saveState(throwing, { scenario }).ok).toBe(false);
    expect(() => clearState(throwing)).not.toThrow();
  });
});

// A store whose quota counts every value together, as a browser's does.
class QuotaStore extends MemoryStore {
  constructor(private readonly quota: number) {
    super();
  }
  override setItem(k: string, v: string): void {
    const used = [...this.data].reduce((n, [key, value]) => n + (key === k ? 0 : value.length), 0);
    if (used + v.length > this.quota) {
      const e = new Error('The quota has been exceeded.');
      e.name = 'QuotaExceededError';
      throw e;
    }
    this.data.set(k, v);
  }
}

describe('measurements kept apart (too large for the link)', () => {
  it('keeps one entry per measurement, so that two tabs do not overwrite each other', () => {
    const store = new MemoryStore();
    const a = measuredFlight(3000);
    const b = measuredFlight(10);
    const idA = keepMeasured(store, a, '#v1=a', 1);
    const idB = keepMeasured(store, b, '#v1=b', 2);
    expect(idA).not.toBeNull();
    expect(idB).not.toBe(idA);
    // Tab B saving its own state leaves tab A's measurement alone.
    saveState(store, { scenario: { b: 1 } });
    expect(loadMeasured(store, idA!)).toEqual(a);
    expect(idForHash(store, '#v1=a')).toBe(idA);
    expect(keptIndex(store).map((e) => e.id)).toEqual([idB, idA]);
    // The same content has the same id, and saving it again only touches it.
    expect(keepMeasured(store, structuredClone(a), '#v1=a2', 3)).toBe(idA);
    expect(keptIndex(store)[0]).toMatchObject({ id: idA, hash: '#v1=a2', points: 3000, source: 'synthetic', used: 3 });
  });

  it(`keeps at most ${MAX_KEPT_MEASURED}, dropping the least recently used, and makes room when storage is full`, () => {
    const store = new MemoryStore();
    const ids = Array.from({ length: MAX_KEPT_MEASURED + 1 }, (_, i) => keepMeasured(store, { ...measuredFlight(5), source: `f${i}` }, `#v1=${i}`, i)!);
    expect(loadMeasured(store, ids[0])).toBeNull();
    expect(loadMeasured(store, ids[1])).not.toBeNull();
    expect(keptIndex(store)).toHaveLength(MAX_KEPT_MEASURED);
    // A store that holds one large entry at a time: the older goes, the newer stays.
    const small = new QuotaStore(60000);
    const first = keepMeasured(small, measuredFlight(1500), '#v1=x', 1);
    const second = keepMeasured(small, { ...measuredFlight(1500), source: 'other' }, '#v1=y', 2);
    expect(first).not.toBeNull();
    expect(second).not.toBeNull();
    expect(loadMeasured(small, first!)).toBeNull();
    expect(loadMeasured(small, second!)).not.toBeNull();
    // One it cannot hold at all: null, and nothing of it left behind.
    const tiny = new QuotaStore(100);
    expect(keepMeasured(tiny, measuredFlight(1500), '#v1=z')).toBeNull();
    expect([...tiny.data.keys()]).toEqual([]);
  });

  it('saves the state with a reference to a kept measurement', () => {
    const store = new MemoryStore();
    expect(saveState(store, { scenario }, { id: 'abc', points: 7000, source: 'f.csv' }).ok).toBe(true);
    expect(loadSaved(store)).toEqual({ state: { scenario }, measuredRef: { id: 'abc', points: 7000, source: 'f.csv' } });
    expect(loadState(store)).toEqual({ scenario });
  });
});

describe('what makes a link long', () => {
  it('names the largest section, a sounding by its levels', () => {
    const levels = Array.from({ length: 5000 }, (_, i) => [i * 6, 288 - i * 0.01]);
    expect(longestPart({ title: 't', atmosphere: { kind: 'sounding', levels } })).toMatch(/^the sounding \(atmosphere\.levels, 5,000 levels\): (99|100) % of the scenario$/);
    const controls = Array.from({ length: 400 }, (_, i) => ({ kind: 'ballast', at_time_s: i, mass_kg: 1 }));
    expect(longestPart({ title: 't', controls })).toMatch(/^the controls, 400 commands: \d+ % of the scenario$/);
    expect(longestPart({ title: 'x'.repeat(1000), load: {} })).toMatch(/^title: \d+ % of the scenario$/);
  });
});
