// The flight's events as a timeline under the summary (release, fills,
// commands, the balloon's sunsets and sunrises, the end), and the commands
// as marks on the altitude plot: where a ballast drop or a valve opening
// came, and so where the flight's course turns.
import type { FlightEvent, FlightSummary } from '../generated/ascent.mjs';
import { messageInDisplayUnits, unit, type UnitSystem } from '../lib/units';
import type { Mark } from '../plots';
import { flightTime } from './numbers';

export interface EventRow {
  time_s: number;
  // The last time of a run of float oscillations shown as one row.
  to_time_s?: number;
  altitude_m: number;
  to_altitude_m?: number;
  kind: FlightEvent['kind'] | 'sunset' | 'sunrise' | 'oscillation';
  text: string;
}

const WORDS: Record<FlightEvent['kind'], string> = {
  release: 'Released',
  full: 'Envelope full, venting through the ducts',
  slack: 'Envelope slack',
  ballast_start: 'Ballast drop starts',
  ballast_end: 'Ballast drop ends',
  valve_open: 'Valve opens',
  valve_close: 'Valve closes',
  stop_time: 'Stop time',
  stop_altitude: 'Stop altitude',
  landed: 'Landed',
  gas_exhausted: 'Gas exhausted (1 % left)',
};

// Twice the core's location tolerance of a sunset or sunrise (1 ms).
const crossingTolerance_s = 2e-3;

// The description in the units shown: "drop 60 kg at 0.5 kg/s" as "drop 132.277 lb at 1.10231 lb/s".
function described(e: FlightEvent, units: UnitSystem): string {
  if (!e.description) return WORDS[e.kind];
  let d = messageInDisplayUnits(e.description, 'mass', units);
  d = messageInDisplayUnits(d, 'mass_rate', units);
  return `${WORDS[e.kind]}: ${d}`;
}

export function eventRows(summary: FlightSummary, units: UnitSystem): EventRow[] {
  const events = summary.events;
  const rows: EventRow[] = [];
  // The float's oscillation, as the core finds it, is one row between its first and its last event.
  const runs = new Map(summary.float_oscillations.map((o) => [o.first_event, o]));
  for (let i = 0; i < events.length; ) {
    const o = runs.get(i);
    if (o) {
      rows.push({
        time_s: o.time_s,
        to_time_s: o.to_time_s,
        altitude_m: o.lowest_m,
        to_altitude_m: o.highest_m,
        kind: 'oscillation',
        text: `Envelope slack and full in turn, ${o.count} times (the float's oscillation)`,
      });
      i = o.last_event + 1;
      continue;
    }
    const e = events[i]!;
    rows.push({ time_s: e.time_s, altitude_m: e.altitude_m, kind: e.kind, text: described(e, units) });
    i += 1;
  }
  const crossings = new Set<EventRow>();
  for (const c of summary.sunsets_and_sunrises) {
    const row: EventRow = { time_s: c.time_s, altitude_m: c.altitude_m, kind: c.kind, text: c.kind === 'sunset' ? 'Sunset at the balloon: its direct sunlight ends' : 'Sunrise at the balloon: its direct sunlight returns' };
    crossings.add(row);
    rows.push(row);
  }
  // In time order; at one time, the events as the core gave them. A
  // crossing is located to 1 ms, a command at it to a few ulps at or after
  // the root: within that, the crossing comes first.
  const key = (r: EventRow) => (crossings.has(r) ? r.time_s - crossingTolerance_s : r.time_s);
  return rows.map((r, k) => ({ r, k })).sort((a, b) => key(a.r) - key(b.r) || a.k - b.k).map(({ r }) => r);
}

// The row's time and altitude columns as shown.
export function whenAndWhere(row: EventRow, units: UnitSystem): [string, string] {
  const alt = unit('altitude', units);
  const z = (m: number) => alt.toDisplay(m).toFixed(0);
  const when = row.to_time_s === undefined ? flightTime(row.time_s) : `${flightTime(row.time_s)} to ${flightTime(row.to_time_s)}`;
  const where = row.to_altitude_m === undefined ? `${z(row.altitude_m)} ${alt.symbol}` : `${z(row.altitude_m)} to ${z(row.to_altitude_m)} ${alt.symbol}`;
  return [when, where];
}

// The commands on the altitude plot (flight hours): each drop and valve opening where it starts.
export function commandMarks(summary: FlightSummary, units: UnitSystem): Mark[] {
  const mass = unit('mass', units);
  return summary.events.flatMap((e): Mark[] => {
    if (e.kind === 'ballast_start') {
      const kg = e.drop_kg;
      return [{ at: e.time_s / 3600, label: kg === undefined ? 'ballast' : `ballast ${Number(mass.toDisplay(kg).toPrecision(3))} ${mass.symbol}` }];
    }
    if (e.kind === 'valve_open') return [{ at: e.time_s / 3600, label: 'valve' }];
    return [];
  });
}
