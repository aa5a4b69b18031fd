// Notes the form shows under a field, from the scenario (pure): what a stop
// time is in hours, and a warning, which blocks nothing, where a value is
// accepted but implausible.
import type { ScenarioDocument } from '../engine/types';
import type { UnitSystem } from '../lib/units';
import { getPath } from './paths';

export interface FieldNote {
  text: string;
  // A warning (drawn as one), not merely a hint.
  warning: boolean;
}

export type NoteRule = (scenario: ScenarioDocument, units: UnitSystem) => FieldNote | null;

// "= 8 h", "= 120 h (5 days)": the stop time in the hours the summary speaks in.
export function stopTimeNote(scenario: ScenarioDocument): FieldNote | null {
  const s = getPath(scenario, 'integration.stop_time_s');
  if (typeof s !== 'number' || !Number.isFinite(s)) return null;
  const hours = Number((s / 3600).toPrecision(4));
  const days = s >= 2 * 86400 ? ` (${Number((s / 86400).toPrecision(4))} days)` : '';
  return { text: `= ${hours} h${days}`, warning: false };
}

export const fieldNotes: Record<string, NoteRule> = {
  'integration.stop_time_s': stopTimeNote,
};
