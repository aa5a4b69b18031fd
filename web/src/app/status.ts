// run-status: "ready: …" after a run, "running…" while a call takes longer
// than 200 ms, "error: …" on failure. data-run-count counts finished
// run+redraw cycles; data-run-ms is the time from the parameter change to
// the end of the redraw (the Chromium benchmark reads both).
import type { FlightSummary } from '../generated/ascent.mjs';
import { unit, type UnitSystem } from '../lib/units';
import { flightTime } from './numbers';

// A flight that ends on the ground within this time of release never rose.
const landedAtRelease_s = 1;

// A float within this fraction of the climb below its altitude is still float
// (as the comparison's float: within 2 % of the climb from the top).
const floatBand = 0.02;
// Slower than this (m/s) at the end is neither climbing nor descending.
const levelSpeed_mps = 0.1;

// The summary line; `freeLift` (load.free_lift_fraction) says why a balloon
// that lands at release did not rise, and `finalVelocity_mps` (the last row's
// velocity) whether a run cut at the stop time was climbing or descending.
// A run that ends otherwise than on the ground or still at float says how
// (the stop time was hidden, and flights were cut at 8 h without a word).
export function describeSummary(summary: FlightSummary, units: UnitSystem, freeLift?: number, finalVelocity_mps?: number): string {
  const alt = unit('altitude', units);
  const z = (m: number) => `${alt.toDisplay(m).toFixed(0)} ${alt.symbol}`;
  if (summary.termination === 'landed' && summary.final_time_s <= landedAtRelease_s && summary.float_altitude_m === null) {
    const why =
      freeLift !== undefined && freeLift < 0
        ? `it is too heavy to rise: the free lift is negative (${formatFraction(freeLift)})`
        : freeLift === 0
          ? 'it is too heavy to rise: the free lift is zero'
          : 'it is too heavy to rise (its lift does not exceed its weight)';
    return `landed at release, ${z(summary.final_altitude_m)}: ${why}`;
  }
  const floated = summary.float_altitude_m !== null && summary.time_to_float_s !== null;
  const head = floated ? `float ${z(summary.float_altitude_m as number)} after ${flightTime(summary.time_to_float_s as number)}` : null;
  // A flight that comes down before the stop time says so (a short hop, a valve left open).
  if (summary.termination === 'landed') return `${head ?? `no float, highest ${z(summary.max_altitude_m)}`}, landed after ${flightTime(summary.final_time_s)}`;
  // The valve (or a leak) let out all but 1 % of the gas: the flight ends there, falling.
  if (summary.termination === 'gas_exhausted')
    return `${head ?? `no float, highest ${z(summary.max_altitude_m)}`}; the gas ran out after ${flightTime(summary.final_time_s)}, falling through ${z(summary.final_altitude_m)}`;
  // The flight up to the model's failure, or up to an input error it found
  // (the status says what failed).
  if (summary.termination === 'model_error' || summary.termination === 'input_error')
    return `${head ?? `no float, highest ${z(summary.max_altitude_m)}`}; ${summary.termination === 'model_error' ? 'the model failed' : 'the flight stopped on the input error'} after ${flightTime(summary.final_time_s)}, at ${z(summary.final_altitude_m)}: the flight is drawn up to there`;
  if (summary.termination === 'stop_altitude') {
    const stopped = `stopped at the stop altitude, ${z(summary.final_altitude_m)}, after ${flightTime(summary.final_time_s)}`;
    return head ? `${head}; ${stopped}` : stopped;
  }
  const at = `${flightTime(summary.final_time_s)} (the stop time)`;
  if (head && stillAtFloat(summary)) return `${head}, still at float at ${at}`;
  const moving =
    finalVelocity_mps === undefined || !Number.isFinite(finalVelocity_mps)
      ? ''
      : finalVelocity_mps > levelSpeed_mps
        ? ', climbing'
        : finalVelocity_mps < -levelSpeed_mps
          ? ', descending'
          : ', level';
  return `${head ?? `no float, highest ${z(summary.max_altitude_m)}`}; stopped at ${at} at ${z(summary.final_altitude_m)}${moving}`;
}

// The sun line under the summary: the sun at release (its elevation and the
// local solar time there) and the balloon's sunsets and sunrises, which
// explain a flight that sinks in the evening or stalls at night. A release
// at night also says that the release time is UTC: a local time typed as
// UTC turns an afternoon launch into a night one without another sign.
export function describeSun(summary: FlightSummary, units: UnitSystem, timeGiven: boolean): string {
  const sun = summary.sun_at_release;
  const alt = unit('altitude', units);
  const minutes = Math.round(sun.local_solar_time_h * 60) % 1440;
  const clock = `${String(Math.floor(minutes / 60)).padStart(2, '0')}:${String(minutes % 60).padStart(2, '0')}`;
  const elevation = Math.abs(sun.elevation_deg).toFixed(1);
  const night = sun.elevation_deg < 0;
  const release = night
    ? `Released at night, ${clock} local solar time, the sun ${elevation}° below the horizon${timeGiven ? ' (the release time is UTC)' : ''}`
    : `Released by day, ${clock} local solar time, the sun ${elevation}° up`;
  const crossings = summary.sunsets_and_sunrises.map(
    (c) => `${c.kind} at the balloon after ${flightTime(c.time_s)}, at ${alt.toDisplay(c.altitude_m).toFixed(0)} ${alt.symbol}`,
  );
  const rest = crossings.length
    ? crossings.join('; ')
    : `the sun stays ${night ? 'down' : 'up'} to the flight's end at ${flightTime(summary.final_time_s)}`;
  const shaded = night || summary.sunsets_and_sunrises.some((c) => c.kind === 'sunset') ? " The balloon's night is shaded on the plots against time." : '';
  return `${release}; ${rest}.${shaded}`;
}

// The note under the summary for a flight that rose above its atmosphere's
// top level, where the core holds the air at that level's temperature, for
// which VIRON has no rule (a scenario whose sounding ends below float; the page extends a
// sounding it reads into the standard atmosphere). Null for one that did not.
export function describeAboveAtmosphere(summary: FlightSummary, units: UnitSystem): string | null {
  const above = summary.above_atmosphere;
  if (!above) return null;
  const alt = unit('altitude', units);
  const temp = unit('temperature', units);
  const z = (m: number) => `${alt.toDisplay(m).toFixed(0)} ${alt.symbol}`;
  return (
    `The flight rose above its atmosphere's top level, ${z(above.top_m)}, after ${flightTime(above.time_s)}, and up to ${z(summary.max_altitude_m)}: ` +
    `the air there is taken at the top level's ${temp.toDisplay(above.top_temperature_K).toFixed(1)} ${temp.symbol} (the seed's VIRON has no rule there: it reads past its table). ` +
    'Give the sounding levels up to the flight\'s top, or load the sounding from its file, which the page extends into the standard atmosphere.'
  );
}

// Whether the run ends within the float band: below the float altitude by at
// most 2 % of the climb to it from release.
function stillAtFloat(summary: FlightSummary): boolean {
  const top = summary.float_altitude_m;
  if (top === null) return false;
  const release = summary.events.find((e) => e.kind === 'release')?.altitude_m ?? 0;
  return summary.final_altitude_m >= top - floatBand * Math.max(0, top - release);
}

function formatFraction(f: number): string {
  return `${Number((f * 100).toPrecision(4))} %`;
}

export class RunStatus {
  private count = 0;
  // What the status says once no call is running: the last run's outcome.
  private settled: { text: string; state: 'ready' | 'error' } | null = null;
  // A call is running in the engine (busy until idle).
  private engineBusy = false;
  // The page's own work under way (an upload, a run and its comparison).
  private work = 0;

  constructor(
    private readonly element: HTMLElement,
    private readonly cancel: HTMLButtonElement,
  ) {}

  ready(text: string, run?: { ms: number }): void {
    this.settled = { text: `ready: ${text}`, state: 'ready' };
    this.set(this.settled.text, 'ready');
    if (run) this.counted(run);
  }

  // The last run's outcome in new words (the units changed), if it was of
  // this state: shown now, unless a call is running, which shows it when it ends.
  reword(text: string, state: 'ready' | 'error' = 'ready'): void {
    if (this.settled?.state !== state) return;
    this.settled = { text: `${state}: ${text}`, state };
    if (!this.element.classList.contains('busy')) this.set(this.settled.text, state);
  }

  // The form holds a value the page refuses: an error that names the field,
  // after a run (counted) or at once.
  invalid(text: string, run?: { ms: number }): void {
    this.settled = { text: `error: ${text}`, state: 'error' };
    this.set(this.settled.text, 'error');
    if (run) this.counted(run);
  }

  private counted(run: { ms: number }): void {
    this.count += 1;
    this.element.dataset.runCount = String(this.count);
    this.element.dataset.runMs = run.ms.toFixed(1);
  }

  // Back to the last outcome after a side call (diagnose, inversion); the note
  // only on a ready one. Not while another call or the page's work is under
  // way: the status stays "running…" until it ends (QA: a diagnosis queued
  // behind another ran under "ready: … — diagnosis: 25 effects ranked", with
  // Cancel beside it).
  restore(note = ''): void {
    if (!this.settled || this.engineBusy || this.work > 0) return;
    if (this.settled.state === 'ready') this.set(note ? `${this.settled.text} — ${note}` : this.settled.text, 'ready');
    else this.set(this.settled.text, 'error');
  }

  busy(what: string): void {
    this.engineBusy = true;
    this.set(`running… ${what}`, 'busy');
    this.cancel.hidden = false;
  }

  // The engine has no call now; the last outcome comes back only if the page
  // has no work under way either.
  idle(): void {
    this.engineBusy = false;
    this.cancel.hidden = true;
    this.settleIfDone();
  }

  // Holds the status at "running…" while `work` runs: the engine goes idle
  // between the calls the page chains (a record's reading, the flight, its
  // comparison), and each idle once put the run before's "ready" back for a
  // moment, while the comparison was still to come. The work ends with
  // ready() or error(), or, if it ran nothing more (a refused upload), with
  // the last outcome back.
  async during<T>(work: Promise<T>): Promise<T> {
    this.work += 1;
    try {
      return await work;
    } finally {
      this.work -= 1;
      this.settleIfDone();
    }
  }

  private settleIfDone(): void {
    if (this.work === 0 && !this.engineBusy && this.element.classList.contains('busy')) this.restore();
  }

  error(text: string): void {
    this.settled = { text: `error: ${text}`, state: 'error' };
    this.set(this.settled.text, 'error');
  }

  private set(text: string, state: 'ready' | 'busy' | 'error'): void {
    this.element.textContent = text;
    this.element.classList.toggle('busy', state === 'busy');
    this.element.classList.toggle('error', state === 'error');
    this.element.setAttribute('aria-busy', String(state === 'busy'));
  }
}
