// Notes the form shows under a field, from the scenario (pure): what a stop
// time is in hours, and a warning, which blocks nothing, where a value is
// accepted but implausible.
import type { ScenarioDocument } from '../engine/types';
import { geopotentialFromGeometric_m, usStandard1962Pressure_Pa } from '../lib/sounding';
import { unit, type UnitSystem } from '../lib/units';
import { formatInput } from './numbers';
import { getPath } from './paths';

export interface FieldNote {
  text: string;
  // A warning (drawn as one), not merely a hint.
  warning: boolean;
}

export type NoteRule = (scenario: ScenarioDocument, units: UnitSystem) => FieldNote | null;

// The core's stop time when the scenario gives none (IntegrationSpec in
// core/include/ascent/scenario.hpp): 3 h.
export const defaultStopTime_s = 10800;

// "= 8 h", "= 120 h (5 days)": the stop time in the hours the summary speaks
// in; for none (a file or a link without it) the core's default, which the
// run uses (QA: an empty field with no word while the flight stopped at 3 h).
// The form shows none of it beside a value refused (form.ts).
export function stopTimeNote(scenario: ScenarioDocument): FieldNote | null {
  const s = getPath(scenario, 'integration.stop_time_s');
  if (s === undefined || s === null)
    return { text: `empty: the default, ${defaultStopTime_s} s = ${defaultStopTime_s / 3600} h`, warning: false };
  if (typeof s !== 'number' || !Number.isFinite(s)) return null;
  const hours = Number((s / 3600).toPrecision(4));
  const days = s >= 2 * 86400 ? ` (${Number((s / 86400).toPrecision(4))} days)` : '';
  return { text: `= ${hours} h${days}`, warning: false };
}

// How far (a fraction) a launch-site pressure may lie from the standard
// atmosphere's at the launch elevation before the page warns: weather moves
// it by a few per cent; a sea-level pressure (QNH) typed at a high site, or a
// pressure aloft, by more.
export const groundPressureTolerance = 0.1;

// A percentage past a threshold, whole unless rounding would make it the
// threshold itself (QA: "10 %" beside "the page warns beyond 10 %" for
// 10.4 %): then with the decimals that tell it from it.
export function percentBeyond(percent: number, threshold: number): string {
  for (let decimals = 0; decimals < 4; decimals += 1) {
    const text = percent.toFixed(decimals);
    if (Number(text) !== threshold) return text;
  }
  return percent.toFixed(4);
}

// A ground pressure the core takes but that cannot be the launch site's
// (QA: 1013.25 hPa at a 1260 m site, or 300 hPa, passed without a word):
// a warning naming the rule; nothing is refused.
export function groundPressureNote(scenario: ScenarioDocument, units: UnitSystem): FieldNote | null {
  const p = getPath(scenario, 'launch.pressure_Pa');
  const z = getPath(scenario, 'launch.elevation_m');
  if (typeof p !== 'number' || typeof z !== 'number' || !Number.isFinite(p) || !Number.isFinite(z) || p <= 0) return null;
  const standard = usStandard1962Pressure_Pa(geopotentialFromGeometric_m(z));
  const off = p / standard - 1;
  if (!(Math.abs(off) > groundPressureTolerance)) return null;
  const hPa = unit('pressure', units);
  const alt = unit('altitude', units);
  const given = `${formatInput(hPa.toDisplay(p))} ${hPa.symbol}`;
  const there = `${hPa.toDisplay(standard).toFixed(0)} ${hPa.symbol} at ${alt.toDisplay(z).toFixed(0)} ${alt.symbol}`;
  const percent = `${percentBeyond(Math.abs(off) * 100, groundPressureTolerance * 100)} % ${off > 0 ? 'more' : 'less'}, and the page warns beyond ${groundPressureTolerance * 100} %`;
  const seaLevel = Math.abs(p / usStandard1962Pressure_Pa(0) - 1) <= 0.05;
  const text = seaLevel
    ? `${given} is a sea-level pressure; the 1962 US Standard Atmosphere gives ${there} (this is ${percent}): check that this is the pressure at the launch site, not reduced to sea level (QNH)`
    : `the 1962 US Standard Atmosphere gives ${there}; ${given} is ${percent}: check that this is the pressure at the launch site`;
  return { text, warning: true };
}

export const fieldNotes: Record<string, NoteRule> = {
  'integration.stop_time_s': stopTimeNote,
  'launch.pressure_Pa': groundPressureNote,
};
