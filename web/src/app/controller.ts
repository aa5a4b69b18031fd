// The page's state and what happens on every change: the scenario (SI, the
// document the core reads), the measurement, the unit system and an undo
// stack. A change re-simulates, re-compares and redraws in place; runs are
// sequenced and stale results dropped; the state goes to the URL hash and
// localStorage. Every change of the scenario or the measurement is a new
// revision: a diagnosis or inversion still running is cancelled, and
// results computed for an earlier revision are dropped, never shown or
// applied. While the form holds a value the page refuses (not a number),
// the results are marked stale and the status names the field.
import { CancelledError, EngineClient } from '../engine/client';
import type { CatalogEffect, Comparison, DiagnosedEffect, DiagnosisProgress, MeasuredFlight, ScenarioDocument } from '../engine/types';
import type { SimulationSuccess } from '../generated/ascent.mjs';
import { DEFAULT_MAX_HASH_LENGTH, longestPart } from '../lib/share';
import { describeLaunchChange, hasStationInfo, soundingAgeNote, soundingForLaunch, type Sounding } from '../lib/sounding';
import { messageInDisplayUnits, type UnitSystem } from '../lib/units';
import { AnalysisPanel, type AnalysisButton } from './analysis';
import { button, byTestId, h, message } from './dom';
import { eventRows, whenAndWhere } from './events';
import { ScenarioForm, type DroppedText, type FieldError, type PageError } from './form';
import { clone, describeValue, getPath, setPath } from './paths';
import { PlotsBoard } from './plots-board';
import { Persistence, type PageState } from './persistence';
import { SoundingPanel } from './sounding-panel';
import { describeAboveAtmosphere, describeSummary, describeSun, RunStatus } from './status';
import { applyUploads, releaseDiffers, splitMeasured, unitChosen, type ReadLog } from './uploads';

interface Snapshot {
  scenario: ScenarioDocument;
  measured: MeasuredFlight | null;
  // The text the page refused in the form then, by path (form.typedTexts()):
  // Undo puts it back (a reset or a link over "abc" in Payload once dropped it for good).
  typed: Record<string, string>;
}

const undoDepth = 50;

export class App {
  private scenario!: ScenarioDocument;
  private measured: MeasuredFlight | null = null;
  private units: UnitSystem = 'si';
  private readonly undo: Snapshot[] = [];
  // What the upload log says after an action Undo takes back (the snapshot
  // count just after it), and how the log then reads.
  private onUndo: { depth: number; restore: () => void } | null = null;
  // How many times the log was written, for lines added after an action
  // that may have written it itself (sayAfter).
  private logWrites = 0;
  private run: SimulationSuccess | null = null;
  private comparison: Comparison | null = null;
  // The measurement the comparison is with (its file name is shown with the metrics).
  private compared: MeasuredFlight | null = null;
  // The release time offered for each record uploaded with one, for when Undo brings it back.
  private readonly offers = new WeakMap<MeasuredFlight, { time: string; name: string }>();
  // The core's refusal of the last run, if it refused it.
  private failure: FieldError | null = null;
  // The run drawn is the flight up to the model's failure (this.failure).
  private partialShown = false;
  private before: { time_s: Float64Array; altitude_m: Float64Array; rmse: number | null } | null = null;
  private seq = 0;
  // The scenario and measurement's revision; analyses carry the one they ran for.
  private revision = 0;
  // Diagnoses and inversions in the engine now.
  private analysing = 0;
  private changedAt = performance.now();
  private compute_ms = 0;
  private runFreeLift: number | undefined;
  // Whether the run's sun came from launch.time_utc (not the hour angle).
  private runTimeGiven = false;
  private lossReported = false;
  // The run now under way (an upload waits for it to say whether the core took the scenario).
  private running: Promise<void> = Promise.resolve();
  // The page shows a link opened over other saved work, not yet changed:
  // the hash follows it, the saved work is left alone.
  private viewingLink = false;
  // An effect being applied (applyEffect in the engine).
  private adding = false;
  // The last measured log uploaded (refused or loaded), read again when the
  // altitude unit is chosen; not kept over a reload.
  private lastLog: ReadLog | null = null;

  private readonly status = new RunStatus(byTestId('run-status'), byTestId<HTMLButtonElement>('cancel'));
  private readonly engine = new EngineClient((busy, method) => (busy ? this.status.busy(method ?? '') : this.status.idle()));
  private readonly form: ScenarioForm;
  private readonly plots = new PlotsBoard();
  private readonly analysis: AnalysisPanel;
  private readonly soundingPanel: SoundingPanel;
  private readonly persistence = new Persistence();
  private readonly summary = byTestId('summary');
  private readonly sunNote = byTestId('sun-note');
  private readonly aboveAtmosphere = byTestId('above-atmosphere');
  private readonly notDone = byTestId('controls-not-done');
  private readonly events = byTestId('flight-events');
  private readonly uploadLog = byTestId('upload-log');
  private readonly title = byTestId('scenario-title');

  constructor() {
    this.form = new ScenarioForm(
      byTestId('scenario-form'),
      (path, value) => this.edit(path, value),
      byTestId('error-summary'),
      () => this.validityChanged(),
    );
    this.analysis = new AnalysisPanel({
      diagnose: () => void this.diagnose(),
      invert: () => void this.invert(),
      addEffect: (effect, revision) => void this.addEffect(effect, revision),
      addSunControl: (effect, revision) => this.addSunControl(effect, revision),
    });
    this.soundingPanel = new SoundingPanel({
      useSounding: (s, warnings) => this.useSounding(s, warnings),
      standardAtmosphere: () => this.change((d) => {
        d.atmosphere = { kind: 'us_standard_1962', tropopause: 'wmo' };
      }),
      problem: (text) => this.report([text], true),
    });
    this.form.setCatalogSource((scenario) => this.catalogFor(scenario));
    this.wire();
  }

  // The effect catalog for a scenario: venting_energy's and
  // reflected_solar_at_night's nominal values are its model.readings, the
  // albedo's its latitude and the albedo effects in its model (the catalog
  // fetched at load is the default scenario's, and adding one of them at
  // those values once changed a flight read with the seed's readings). A
  // scenario the core refuses still gives the catalog of the default scenario
  // with what of these the core takes: its readings, latitude and effects,
  // then without the effects, then the readings alone; null if even that is
  // refused (or cancelled).
  private async catalogFor(scenario: ScenarioDocument): Promise<CatalogEffect[] | null> {
    try {
      const own = await this.engine.call('effectCatalog', scenario);
      if (own.ok) return own.effects;
      const base = await this.engine.call('defaultScenario');
      for (const paths of [['model.readings', 'launch.latitude_deg', 'model.effects'], ['model.readings', 'launch.latitude_deg'], ['model.readings']]) {
        const trial = clone(base) as Record<string, unknown>;
        const taken = paths.filter((path) => getPath(scenario, path) !== undefined);
        if (taken.length === 0) continue;
        for (const path of taken) setPath(trial, path, clone(getPath(scenario, path)));
        const onDefault = await this.engine.call('effectCatalog', trial as ScenarioDocument);
        if (onDefault.ok) return onDefault.effects;
      }
      return null;
    } catch {
      return null;
    }
  }

  async start(): Promise<void> {
    try {
      const restored = this.persistence.restore();
      const typed = this.persistence.typed();
      const state = restored.state;
      const lines: (string | HTMLElement)[] = [];
      if (restored.error) lines.push(`the shared link was not read: ${restored.error}`);
      if (restored.measuredFromStorage && state?.measured)
        lines.push(`the measurement (${state.measured.time_s.length} points) was restored from this browser's storage: it is too large for the link`);
      if (restored.measuredMissing) lines.push(h('li', { 'data-testid': 'measured-not-restored' }, missingText(restored.measuredMissing)));
      if (restored.measuredLeftOut) lines.push(h('li', { 'data-testid': 'measured-left-out' }, leftOutText(restored.measuredLeftOut)));
      this.scenario = state?.scenario ?? (await this.engine.call('defaultScenario'));
      this.measured = state?.measured ?? null;
      this.units = state?.units ?? 'si';
      if (restored.replacedWork) lines.push(this.offerReplacedWork(restored.replacedWork));
      this.reportItems(lines, Boolean(restored.error || restored.measuredMissing));
      if (restored.replacedWork)
        this.onUndo = { depth: this.undo.length, restore: () => this.report(['undone: your earlier work is back'], false) };
      this.showUnits();
      const retyped = typed ? this.form.retype(typed) : [];
      if (retyped.length) {
        const refused = this.form.pageErrors().filter((e) => retyped.includes(e.path));
        if (refused.length)
          this.uploadLog.append(
            h('li', { 'data-testid': 'typed-restored' },
              `the text typed before the reload is back in its field${refused.length === 1 ? '' : 's'}, which the page cannot read: ${refused.map((e) => `${e.label} ("${typed![e.path]}")`).join(', ')}; the flight uses the last value read`),
          );
      }
      window.addEventListener('hashchange', () => this.openPastedLink());
      const run = this.rerun();
      const catalog = await this.engine.call('effectCatalog');
      if (catalog.ok) this.form.setCatalog(catalog.effects);
      await run;
    } catch (error) {
      this.status.error(message(error));
    }
  }

  private wire(): void {
    byTestId('cancel').addEventListener('click', () => this.engine.cancel());
    byTestId('unit-toggle').addEventListener('click', () => {
      this.units = this.units === 'si' ? 'imperial' : 'si';
      this.viewingLink = false;
      this.showUnits();
      this.redraw();
      // The sounding's chart and warnings follow at once, not at the next run.
      this.soundingPanel.show(this.scenario, this.units);
      this.rewordStatus();
      this.persist();
    });
    byTestId('undo').addEventListener('click', () => this.popUndo());
    byTestId('reset').addEventListener('click', async () => {
      const scenario = await this.engine.call('defaultScenario');
      const typed = this.form.typedTexts();
      const dropped = this.form.clearRefusals();
      const written = this.logWrites;
      this.replace(scenario, null, false, typed);
      if (dropped.length)
        this.sayAfter(written, [h('li', { 'data-testid': 'typed-dropped' }, `Reset to the default scenario replaced ${typedText(dropped)}${undoBrings(dropped)}`)]);
    });
    const upload = byTestId<HTMLInputElement>('measured-upload');
    upload.addEventListener('change', async () => {
      const files = await Promise.all([...(upload.files ?? [])].map(async (f) => ({ name: f.name, text: await f.text() })));
      upload.value = '';
      if (files.length) await this.upload(files);
    });
    byTestId('load-example').addEventListener('click', async () => {
      try {
        const response = await fetch('./examples/measured-flight.csv');
        if (!response.ok) throw new Error(`HTTP ${response.status}`);
        await this.upload([{ name: 'measured-flight.csv', text: await response.text() }]);
      } catch (error) {
        this.report([`the example flight did not load: ${message(error)}`], true);
      }
    });
    byTestId('clear-measured').addEventListener('click', () => this.replace(this.scenario, null));
    const altitudeUnit = byTestId<HTMLSelectElement>('altitude-unit');
    const savedUnit = this.persistence.preference('altitude-unit');
    if (savedUnit === 'm' || savedUnit === 'ft') altitudeUnit.value = savedUnit;
    altitudeUnit.addEventListener('change', () => {
      this.persistence.setPreference('altitude-unit', altitudeUnit.value);
      void this.status.during(this.altitudeUnitChosen());
    });
    byTestId('share-link').addEventListener('click', () => this.share());
  }

  // The status says "running…" from the files' reading to the run they start.
  private upload(files: { name: string; text: string }[]): Promise<void> {
    return this.status.during(this.applyFiles(files));
  }

  // `first`: a line the log starts with (why the files are read).
  private async applyFiles(files: { name: string; text: string }[], first?: string): Promise<void> {
    try {
      const changed = await applyUploads(files, this.engine, {
        scenario: () => this.scenario,
        replace: (scenario, measured, whole) => {
          const typed = this.form.typedTexts();
          const dropped = this.dropTyped(scenario, whole === true);
          this.replace(scenario, measured === undefined ? this.measured : measured, false, typed);
          return dropped.length ? `the upload replaced ${typedText(dropped)}: ${dropped.length === 1 ? 'its field shows' : 'their fields show'} the value uploaded${undoBrings(dropped)}` : null;
        },
        sounding: (text, name) => this.soundingPanel.read(text, name),
        report: (lines, isError) => this.report(first ? [first, ...lines] : lines, isError),
        measured: () => this.measured,
        offerReleaseTime: (time, name) => {
          if (!this.measured) return;
          this.offers.set(this.measured, { time, name });
          this.offerReleaseTime(this.measured, time, name);
        },
        altitudeUnit: () => this.altitudeUnit(),
        logRead: (log) => {
          this.lastLog = log;
        },
      });
      if (changed) await this.sayIfRefused();
      // The log was written anew; a record still loaded keeps its offer (a
      // refused upload once took it away while the record stayed compared with).
      const offer = this.measured ? this.offers.get(this.measured) : undefined;
      if (this.measured && offer && releaseDiffers(this.scenario, offer.time) && !this.uploadLog.querySelector('[data-testid="use-record-time"]'))
        this.offerReleaseTime(this.measured, offer.time, offer.name);
    } catch (error) {
      this.report([error instanceof CancelledError ? 'the upload was cancelled before it was read; upload the files again' : message(error)], true);
    }
  }

  private altitudeUnit(): 'm' | 'ft' | undefined {
    const chosen = byTestId<HTMLSelectElement>('altitude-unit').value;
    return chosen === 'm' || chosen === 'ft' ? chosen : undefined;
  }

  // The altitude unit chosen: the last log read in it again (QA: a log
  // refused for its unit had to be uploaded again), or a line in the log
  // that says why it is not (unitChosen).
  private async altitudeUnitChosen(): Promise<void> {
    try {
      const choice = await unitChosen(this.altitudeUnit(), this.lastLog, this.measured, this.engine, this.scenario);
      if (!choice) return;
      if ('reread' in choice) await this.applyFiles([{ name: choice.reread.name, text: choice.reread.text }], choice.line);
      // Added under what the log says (the refusal it answers stays).
      else this.uploadLog.append(h('li', { 'data-testid': 'unit-not-reread' }, choice.line));
    } catch (error) {
      this.report([error instanceof CancelledError ? 'reading the log again was cancelled; choose the unit again, or upload it' : message(error)], true);
    }
  }

  // "Fly at its release time" in the upload log, for the record it came from
  // while that record is the one loaded (a removed record's offer once stayed,
  // and set the launch time from a record no longer there).
  private offerReleaseTime(record: MeasuredFlight, time: string, name: string): void {
    const use = button(`Fly at its release time, ${time}`, () => {
      if (this.measured !== record) {
        this.report([`${name} is no longer loaded: its release time, ${time}, was not used`], true);
        return;
      }
      const before = launchTimeText(this.scenario.launch as Record<string, unknown> | undefined);
      const launch = { ...((this.scenario.launch as Record<string, unknown> | undefined) ?? {}) };
      delete launch.greenwich_hour_angle_deg;
      delete launch.declination_deg;
      launch.time_utc = time;
      // Text refused in the hour angle or the declination goes with them
      // (it once stayed, refused, in fields the release time hides).
      const typed = this.form.typedTexts();
      const dropped = this.dropTyped({ ...this.scenario, launch: launch as ScenarioDocument['launch'] }, false);
      this.change((d) => {
        d.launch = clone(launch) as ScenarioDocument['launch'];
      }, false, typed);
      this.report([
        `launch.time_utc set to ${time}, ${name}'s release`,
        ...(dropped.length ? [`the release time replaced ${typedText(dropped)}${undoBrings(dropped)}`] : []),
      ], false);
      // Undo puts the time back, and the log and the offer with it.
      this.onUndo = {
        depth: this.undo.length,
        restore: () => {
          this.report([`undone: the launch is back at ${before}`], false);
          this.offerReleaseTime(record, time, name);
        },
      };
    }, { 'data-testid': 'use-record-time' });
    this.uploadLog.append(h('li', {}, `${name} was released at ${time}, another time than the scenario's release: `, use));
  }

  // The upload log when the measurement goes (Remove, Reset, Undo) or an
  // Undo brings one back: it once went on listing a removed record's points
  // and offering its release time. An upload that loads another says so itself.
  private measurementChanged(previous: MeasuredFlight | null, undone: boolean): void {
    const current = this.measured;
    if (current === previous) return;
    const named = (m: MeasuredFlight) => `${recordName(m)} (${m.time_s.length} measured points)`;
    if (!current) {
      if (!previous) return;
      const offered = this.offers.has(previous) ? ', and its release time is no longer offered' : '';
      this.report([undone
        ? `undone: ${named(previous)} is no longer loaded: the model is compared with no measurement${offered}`
        : `${named(previous)} was removed: the model is compared with no measurement${offered}; Undo brings it back`], false);
    } else if (undone) {
      this.report([`undone: the measurement is ${named(current)} again`], false);
      const offer = this.offers.get(current);
      if (offer && releaseDiffers(this.scenario, offer.time)) this.offerReleaseTime(current, offer.time, offer.name);
    }
  }

  // After an upload: the log says "scenario loaded", and when the core
  // refuses what was loaded, it says so too, naming the field.
  private async sayIfRefused(): Promise<void> {
    await this.running;
    if (!this.failure) return;
    const shown = this.partialShown ? 'The flight is drawn up to the failure' : 'The results shown (faded) are for the one before';
    this.uploadLog.append(h('li', { 'data-testid': 'upload-refused' }, `The core refuses the scenario now: ${this.form.inDisplayUnits(this.failure)}. ${shown}; fix the field or Undo.`));
    this.uploadLog.classList.add('error');
  }

  private report(lines: string[], isError: boolean): void {
    this.reportItems(lines, isError);
  }

  // The log's lines; an element is a list item of its own (with its test id).
  private reportItems(lines: (string | HTMLElement)[], isError: boolean): void {
    this.onUndo = null;
    this.logWrites += 1;
    this.uploadLog.replaceChildren(...lines.map((line) => (typeof line === 'string' ? h('li', {}, line) : line)));
    this.uploadLog.classList.toggle('error', isError);
  }

  // Lines said after an action that may have written the log itself since
  // `written` (a measurement removed or back, an undone offer or link): added
  // under what it wrote, else they are the log (not under an earlier action's lines).
  private sayAfter(written: number, lines: (string | HTMLElement)[]): void {
    if (!lines.length) return;
    if (this.logWrites === written) this.reportItems(lines, false);
    else this.uploadLog.append(...lines.map((line) => (typeof line === 'string' ? h('li', {}, line) : line)));
  }

  // A link pasted into this tab while it shows the page: opened as at load,
  // over the work on screen (the link's scenario shown, the log says it
  // replaced the earlier work, Undo brings that back). A link that cannot be
  // read leaves the work as it was, and the address shows that work again.
  private openPastedLink(): void {
    const current: PageState = { scenario: this.scenario, units: this.units };
    if (this.measured) current.measured = this.measured;
    const restored = this.persistence.openedLink(current);
    if (!restored) return;
    const state = restored.state;
    if (restored.error || !state) {
      this.report([`the shared link was not read: ${restored.error ?? 'it holds no scenario'}; the work shown is kept`], true);
      this.persist();
      return;
    }
    const lines: (string | HTMLElement)[] = [];
    if (restored.measuredFromStorage && state.measured)
      lines.push(`the measurement (${state.measured.time_s.length} points) was restored from this browser's storage: it is too large for the link`);
    if (restored.measuredMissing) lines.push(h('li', { 'data-testid': 'measured-not-restored' }, missingText(restored.measuredMissing)));
    if (restored.measuredLeftOut) lines.push(h('li', { 'data-testid': 'measured-left-out' }, leftOutText(restored.measuredLeftOut)));
    const split = splitMeasured(state.scenario);
    const typed = this.form.typedTexts();
    const dropped = this.dropTyped(split.scenario, true);
    this.newRevision();
    const previous = this.measured;
    if (restored.replacedWork) lines.push(this.offerReplacedWork(restored.replacedWork, dropped, typed));
    else {
      this.viewingLink = true;
      // A link that changes nothing else still takes the text: the step
      // before it holds that text, for Undo (it once had none, the text gone).
      if (dropped.length) {
        this.pushUndo({ scenario: this.scenario, measured: this.measured, typed });
        lines.push(h('li', { 'data-testid': 'typed-dropped' }, `The link replaced ${typedText(dropped)} with its value${dropped.length === 1 ? '' : 's'}${undoBrings(dropped)}.`));
      }
    }
    this.scenario = split.scenario;
    this.measured = state.measured ?? split.measured ?? null;
    this.units = state.units ?? this.units;
    this.before = null;
    this.reportItems(lines, Boolean(restored.measuredMissing));
    if (restored.replacedWork)
      this.onUndo = { depth: this.undo.length, restore: () => this.report(['undone: your earlier work is back'], false) };
    else if (this.measured === null) this.measurementChanged(previous, false);
    this.showUnits();
    void this.rerun();
  }

  // A link opened over other work saved in this browser: that work becomes
  // the Undo step, and stays the saved work until the link's scenario is
  // changed (a link merely looked at once replaced it, with no way back).
  // The text the page had refused in the fields the link sets is named
  // (`dropped`): it goes, and Undo brings it back with the work (`typed`,
  // all the text refused in the form of that work; none for work saved in
  // this browser and opened over at load).
  private offerReplacedWork(work: PageState, dropped: DroppedText[] = [], typed: Record<string, string> = {}): HTMLElement {
    this.pushUndo({ scenario: splitMeasured(work.scenario).scenario, measured: work.measured ?? null, typed });
    this.viewingLink = true;
    const title = typeof work.scenario.title === 'string' && work.scenario.title ? ` ("${work.scenario.title}")` : '';
    const what = dropped.length ? `your earlier work${title} and ${typedText(dropped)}; Undo brings them back` : `your earlier work${title}; Undo brings it back`;
    return h('li', { 'data-testid': 'link-replaced-work' }, `The link replaced ${what}. It stays saved in this browser until you change the link's scenario.`);
  }

  // Drops the text the page refused in the fields a new scenario sets, so
  // that they show its values (QA: "abc" stayed in Payload under a link's
  // 700 kg, and Share then shared a payload the form did not show). A
  // `whole` scenario (a link, a scenario file, a deck) sets every field it
  // holds a value for, and its tables; another change (a sounding, a model
  // file), the fields whose value it changes. The texts dropped, for the log.
  private dropTyped(next: ScenarioDocument, whole: boolean): DroppedText[] {
    const before = this.scenario;
    return this.form.clearRefusals((path, cell) =>
      whole ? cell || getPath(next, path) !== undefined : JSON.stringify(getPath(next, path)) !== JSON.stringify(getPath(before, path)),
    );
  }

  // The sounding becomes the atmosphere; the launch moves only as
  // soundingForLaunch says, and every launch field it changes is logged.
  private useSounding(sounding: Sounding, warnings: string[]): string[] {
    const current = (this.scenario.launch ?? {}) as Record<string, unknown>;
    const { atmosphere, launch, changes, notes } = soundingForLaunch(sounding, current);
    const typed = this.form.typedTexts();
    const dropped = this.dropTyped({ ...this.scenario, atmosphere, launch: launch as ScenarioDocument['launch'] }, false);
    this.change((d) => {
      d.atmosphere = atmosphere;
      d.launch = launch as ScenarioDocument['launch'];
    }, false, typed);
    const name = sounding.file_name ? `${sounding.file_name}: ` : '';
    const age = soundingAgeNote(sounding.time_utc, launch.time_utc);
    const lines = [
      `${name}sounding: ${sounding.levels.length} levels (${sounding.format})${warnings.length ? `, ${warnings.length} warning${warnings.length === 1 ? '' : 's'}` : ''}`,
      ...notes,
      ...(age ? [age] : []),
      ...(changes.length
        ? changes.map((c) => `the sounding changed ${describeLaunchChange(c)}`)
        : [
            hasStationInfo(sounding)
              ? `the launch is unchanged: the sounding reaches down to its elevation${typeof current.elevation_m === 'number' ? ` (${current.elevation_m} m)` : ''}${sounding.latitude_deg === undefined || sounding.longitude_deg === undefined ? ', and it gives no station position to move the launch to' : ''}`
              : 'the launch is unchanged: a table without station information never moves it',
          ]),
      ...(dropped.length ? [`the sounding replaced ${typedText(dropped)}: ${dropped.length === 1 ? 'its field shows' : 'their fields show'} the launch's new value${dropped.length === 1 ? '' : 's'}${undoBrings(dropped)}`] : []),
    ];
    this.report(lines, false);
    return lines;
  }

  // One form edit: path = SI value (undefined removes the field). Text
  // refused in a table cell the edit takes away (another drag model, a
  // control's other trigger or action) is named; Undo brings it back.
  private edit(path: string, value: unknown): void {
    const written = this.logWrites;
    const typed = this.form.typedTexts();
    // The whole launch is set only by "Sun position from", which swaps the
    // release time for the angles: text refused in the fields it hides
    // goes, named (it once stayed refused there, hidden, named by the
    // status and the link), and Undo brings it back.
    let swapped: DroppedText[] = [];
    if (path === 'launch') {
      const next = clone(this.scenario);
      setPath(next as Record<string, unknown>, path, value);
      swapped = this.dropTyped(next, false);
    }
    this.change((d) => setPath(d as Record<string, unknown>, path, value), false, typed);
    const lost = [...swapped, ...this.form.takeLost()];
    const what = path === 'launch' ? 'The choice of "Sun position from"' : `The change to ${path}`;
    if (lost.length) this.sayAfter(written, [h('li', { 'data-testid': 'typed-dropped' }, `${what} replaced ${typedText(lost)}${undoBrings(lost)}`)]);
  }

  // `typed`: the text the form refused before the change dropped some (see replace).
  private change(mutate: (draft: ScenarioDocument) => void, keepBefore = false, typed?: Record<string, string>): void {
    const draft = clone(this.scenario);
    mutate(draft);
    this.replace(draft, this.measured, keepBefore, typed);
  }

  // A new revision: analyses of the last one are cancelled (the engine runs
  // one call at a time, and the new run would wait for them) and dropped.
  private newRevision(): void {
    this.revision += 1;
    if (this.analysing > 0) this.engine.cancel();
    this.analysis.clearDiagnosis();
    this.analysis.clearInversion();
  }

  // A step for Undo, the oldest dropped past undoDepth.
  private pushUndo(snapshot: Snapshot): void {
    this.undo.push(snapshot);
    if (this.undo.length > undoDepth) {
      this.undo.shift();
      if (this.onUndo) this.onUndo.depth -= 1;
    }
  }

  // `typed`: the text the form refused before this change, for Undo; taken
  // by whoever drops some of it first (a reset, a link, an upload, a
  // sounding, a release time), else the text the form refuses now.
  private replace(scenario: ScenarioDocument, measured: MeasuredFlight | null, keepBefore = false, typed = this.form.typedTexts()): void {
    this.newRevision();
    this.viewingLink = false;
    this.pushUndo({ scenario: this.scenario, measured: this.measured, typed });
    const split = splitMeasured(scenario);
    const previous = this.measured;
    this.scenario = split.scenario;
    this.measured = split.measured ?? measured;
    if (!keepBefore) this.before = null;
    if (this.measured === null) this.measurementChanged(previous, false);
    void this.rerun();
  }

  // The scenario, the measurement and the text refused in the form before
  // the last change. Text refused now that the step does not hold goes, and
  // the log names it (there is no Redo to bring it back); the step's own
  // comes back in its fields, refused again, and the log says so. The same
  // text in the same field stays, unnamed.
  private popUndo(): void {
    const last = this.undo.pop();
    if (!last) return;
    const now = this.form.typedTexts();
    const replaced = this.form.clearRefusals().filter((d) => last.typed[d.path] !== d.text);
    this.newRevision();
    this.viewingLink = false;
    const previous = this.measured;
    this.scenario = last.scenario;
    this.measured = last.measured;
    this.before = null;
    const written = this.logWrites;
    // What the action taken back said it would restore, else what became of the measurement.
    if (this.onUndo && this.undo.length < this.onUndo.depth) this.onUndo.restore();
    else this.measurementChanged(previous, true);
    // The run draws the step's form at once (before its first await): the text goes back into it.
    void this.rerun();
    const retyped = this.form.retype(last.typed);
    const back = this.form.refusedTexts().filter((d) => retyped.includes(d.path) && now[d.path] !== d.text);
    this.sayAfter(written, [
      ...(replaced.length ? [h('li', { 'data-testid': 'typed-dropped' }, `Undo replaced ${typedText(replaced)}`)] : []),
      ...(back.length ? [h('li', { 'data-testid': 'typed-back' }, `undone: ${typedText(back)} ${back.length === 1 ? 'is back in its field' : 'are back in their fields'}`)] : []),
    ]);
  }

  // The form, the sounding and the title for the scenario; what went wrong
  // if a part could not be drawn. The run goes ahead either way, so that the
  // core's own message about a malformed scenario shows (a renderer that
  // threw once left the last run on screen looking current).
  private showScenario(scenario: ScenarioDocument, formOnly = false): string | null {
    try {
      this.form.show(scenario, this.units);
      if (formOnly) return null;
      this.soundingPanel.show(scenario, this.units);
      this.title.textContent = typeof scenario.title === 'string' && scenario.title ? scenario.title : 'Untitled scenario';
      return null;
    } catch (error) {
      return message(error);
    }
  }

  // The status stays "running…" until the flight and its comparison are both done.
  private rerun(): Promise<void> {
    this.running = this.status.during(this.runScenario());
    return this.running;
  }

  private async runScenario(): Promise<void> {
    const seq = ++this.seq;
    this.changedAt = performance.now();
    const scenario = this.scenario;
    const measured = this.measured;
    // The flight is asked for first: the worker runs it while the form is drawn.
    const started = performance.now();
    const simulated = this.engine.call('simulate', scenario);
    const drawn = this.showScenario(scenario);
    byTestId<HTMLButtonElement>('undo').disabled = this.undo.length === 0;
    try {
      const result = await simulated;
      if (seq !== this.seq) return;
      if (!result.ok) {
        this.form.showErrors(result.errors ?? [result.error]);
        // Listed under the reader's warnings; a refusal of another field leaves the last word on the atmosphere.
        if (result.error.where.startsWith('atmosphere')) this.soundingPanel.coreError(result.error.message);
        this.failure = result.error;
        // A flight the model failed on partway is drawn up to the failure,
        // with the whole record beside it and compared with it up to there,
        // so that the user sees where it failed; any other refusal fades the
        // last run.
        this.partialShown = result.partial !== undefined && drawn === null;
        if (result.partial && drawn === null) {
          this.run = result.partial;
          this.runFreeLift = freeLiftOf(scenario);
          this.runTimeGiven = timeGiven(scenario);
          this.comparison = null;
          this.compared = measured;
          if (measured) {
            const compared = await this.engine.call('compare', scenario, measured);
            if (seq !== this.seq) return;
            if (!compared.ok && compared.partial) this.comparison = compared.partial;
          }
          // The diagnosis says why it cannot fit the record (the flight is cut short), rather than being greyed out.
          this.analysis.enable(measured !== null);
          this.redraw();
        }
        document.body.classList.toggle('stale', !this.partialShown || this.form.pageErrors().length > 0);
        this.status.error(this.failureText(result.error));
        // Saved as entered, error and all: a reload must not drop a
        // measurement uploaded meanwhile, nor revert the user's values.
        this.persist();
        return;
      }
      this.soundingPanel.coreError(null);
      let comparison: Comparison | null = null;
      if (measured) {
        const compared = await this.engine.call('compare', scenario, measured);
        if (seq !== this.seq) return;
        if (compared.ok) comparison = compared.result;
        else {
          // The model failed past the flight's stop time, before the record's end: compared up to there.
          comparison = compared.partial ?? null;
          this.report([`comparison: ${compared.error.message}${comparison ? '; compared up to the failure' : ''}`], true);
        }
      }
      const compute_ms = performance.now() - started;
      this.compute_ms = compute_ms;
      this.form.clearErrors();
      // Inputs left alone while they showed the core's message take the scenario's values again.
      const redrawn = drawn ?? this.showScenario(scenario, true);
      if (redrawn !== null) {
        document.body.classList.add('stale');
        this.status.error(`the page could not show this scenario's inputs (${redrawn}); the results shown are for the one before`);
        this.persist();
        return;
      }
      this.run = result;
      this.failure = null;
      this.partialShown = false;
      this.runFreeLift = freeLiftOf(scenario);
      this.runTimeGiven = timeGiven(scenario);
      this.form.rememberSun(scenario, result.summary.sun_at_release);
      this.comparison = comparison;
      this.compared = comparison ? measured : null;
      this.analysis.enable(measured !== null);
      this.redraw();
      const text = this.describe(result);
      const refused = this.form.pageErrors();
      document.body.classList.toggle('stale', refused.length > 0);
      if (refused.length) this.status.invalid(refusedText(refused), { ms: performance.now() - this.changedAt });
      else this.status.ready(`${text} (${compute_ms.toFixed(0)} ms)`, { ms: performance.now() - this.changedAt });
      this.persist();
    } catch (error) {
      if (seq !== this.seq) return;
      this.failure = null;
      this.partialShown = false;
      if (error instanceof CancelledError) this.status.error('cancelled; change a value to run again');
      else this.status.error(message(error));
    }
  }

  private redraw(): void {
    if (!this.run) return;
    this.plots.draw(this.run, this.units, { before: this.before, comparison: this.comparison, measured: this.compared });
    this.summary.textContent = this.describe(this.run);
    this.sunNote.textContent = describeSun(this.run.summary, this.units, this.runTimeGiven);
    this.sunNote.hidden = false;
    const above = describeAboveAtmosphere(this.run.summary, this.units);
    this.aboveAtmosphere.textContent = above ?? '';
    this.aboveAtmosphere.hidden = above === null;
    // Controls the flight never reached (QA: a drop at 40 km on a balloon
    // that floats at 32 km, or after the landing, ran without a word).
    const notDone = this.run.summary.controls_not_done ?? [];
    this.notDone.replaceChildren(
      ...notDone.map((c) =>
        h('li', { 'data-control-index': String(c.index) },
          `${c.effect ? `The ${c.effect} effect's drop` : `Control ${c.index + 1} (controls[${c.index}])`} was not carried out: ${messageInDisplayUnits(c.reason, 'altitude', this.units, 0)}`),
      ),
    );
    this.notDone.hidden = notDone.length === 0;
    const rows = eventRows(this.run.summary, this.units);
    this.events.querySelector('tbody')?.replaceChildren(
      ...rows.map((row) => h('tr', { 'data-kind': row.kind }, ...whenAndWhere(row, this.units).map((text) => h('td', {}, text)), h('td', {}, row.text))),
    );
    const summaryLine = this.events.querySelector('summary');
    if (summaryLine) summaryLine.textContent = `Flight events (${rows.length})`;
    this.events.hidden = rows.length === 0;
    this.analysis.showComparison(this.comparison, this.units, this.compared ? { name: recordName(this.compared), points: this.compared.time_s.length } : null);
    // No change over a comparison cut short by a model failure: its points are not the ones before.
    const after = this.comparison && !this.comparison.model_failure ? this.comparison.metrics.rmse_altitude_m : null;
    this.analysis.showChange(this.before?.rmse ?? null, this.before ? after : null, this.units);
  }

  private showUnits(): void {
    const toggle = byTestId('unit-toggle');
    toggle.textContent = this.units === 'si' ? 'Units: SI' : 'Units: imperial';
    toggle.setAttribute('aria-pressed', String(this.units === 'imperial'));
    this.form.show(this.scenario, this.units);
  }

  // The core's refusal of the last run, with the page's own refusals first.
  // A message about text the page refuses now is left out: the core read
  // the value before (QA: "gore_length_m: … (got 2000 m)" beside "x"); with
  // none left, the core stopped at values no longer shown, and the other
  // fields are checked once the refused text is fixed (the engine has no
  // call that checks a scenario without flying it).
  private failureText(error: FieldError): string {
    const refused = this.form.pageErrors();
    const standing = this.form.standingCoreErrors();
    if (refused.length && !standing.length)
      return `${refusedText(refused)}; the other fields are checked once ${refused.length === 1 ? 'that text is' : 'those texts are'} fixed`;
    const said = this.form.inDisplayUnits(standing[0] ?? error) + (this.partialShown && this.run ? `; ${this.describe(this.run)}` : '');
    return refused.length ? `${refusedText(refused)}; ${said}` : said;
  }

  // The last outcome in the units now shown: a flight, the core's refusal,
  // or the page's; a cancel or a crash keeps its words.
  private rewordStatus(): void {
    const refused = this.form.pageErrors();
    if (this.failure) this.status.reword(this.failureText(this.failure), 'error');
    else if (refused.length) this.status.reword(refusedText(refused), 'error');
    else if (this.run) this.status.reword(`${this.describe(this.run)} (${this.compute_ms.toFixed(0)} ms)`);
  }

  private describe(run: SimulationSuccess): string {
    const v = run.columns.velocity_mps;
    return describeSummary(run.summary, this.units, this.runFreeLift, v.length ? v[v.length - 1] : undefined);
  }

  // The page started or stopped refusing a typed value.
  private validityChanged(): void {
    this.persistence.keepTyped(this.form.typedTexts());
    const refused = this.form.pageErrors();
    if (refused.length) {
      document.body.classList.add('stale');
      // The status names the refusal, then the core's messages still about
      // the text shown (failureText), and so does its rewording.
      this.partialShown = false;
      this.status.invalid(this.failure ? this.failureText(this.failure) : refusedText(refused));
    } else void this.rerun();
  }

  // Runs an analysis (a diagnosis, a drag inversion) for the current
  // revision and shows its outcome in its panel. One that ends after an edit
  // (cancelled, or finished for the scenario before) is dropped, and the
  // panel says so. Its button (which) is disabled while it runs. The result
  // when it was shown, else null.
  private async analyse<R>(
    what: string,
    which: AnalysisButton,
    call: () => Promise<{ ok: true; result: R } | { ok: false; error: { message: string } }>,
    panel: { clear(text: string): void; discard(text: string): void; show(result: R, revision: number): void },
  ): Promise<R | null> {
    const revision = this.revision;
    this.analysing += 1;
    this.analysis.setRunning(which, true);
    let outcome: { ok: true; result: R } | { ok: false; error: { message: string } } | { thrown: unknown };
    try {
      outcome = await call();
    } catch (error) {
      outcome = { thrown: error };
    } finally {
      this.analysing -= 1;
      this.analysis.setRunning(which, false);
    }
    if (revision !== this.revision) {
      panel.discard(discarded(what));
      return null;
    }
    if ('thrown' in outcome) {
      panel.clear(outcome.thrown instanceof CancelledError ? 'cancelled' : `error: ${message(outcome.thrown)}`);
      return null;
    }
    if (!outcome.ok) {
      panel.clear(`error: ${outcome.error.message}`);
      return null;
    }
    panel.show(outcome.result, revision);
    return outcome.result;
  }

  private async diagnose(): Promise<void> {
    const measured = this.measured;
    if (!measured) return;
    const scenario = this.scenario;
    this.analysis.clearDiagnosis('Fitting every catalog effect to the measurement…');
    const revision = this.revision;
    // Its progress while this scenario is the one shown (an edit cancels it).
    const progress = (now: DiagnosisProgress) => {
      if (revision === this.revision) this.analysis.diagnosisProgress(now);
    };
    const shown = await this.analyse('diagnosis', 'diagnose', () => this.engine.callWithProgress('diagnose', progress, scenario, measured), {
      clear: (text) => this.analysis.clearDiagnosis(text),
      discard: (text) => this.analysis.discardDiagnosis(text),
      show: (result, revision) => this.analysis.showDiagnosis(result, revision),
    });
    if (shown) this.status.restore(`diagnosis: ${shown.effects.length} effects ranked`);
  }

  private async invert(): Promise<void> {
    const measured = this.measured;
    if (!measured) return;
    const scenario = this.scenario;
    this.analysis.clearInversion('Inverting the drag coefficient interval by interval…');
    await this.analyse('drag inversion', 'invert-drag', () => this.engine.call('invertDrag', scenario, measured), {
      clear: (text) => this.analysis.clearInversion(text),
      discard: (text) => this.analysis.discardInversion(text),
      show: (result, revision) => this.analysis.showInversion(result, revision),
    });
  }

  // Adds a diagnosed effect to the scenario it was fitted for, and only to that one.
  private async addEffect(effect: DiagnosedEffect, revision: number): Promise<void> {
    // A second click while the first is applied (a double click, or another
    // row) adds nothing: the first one's result is the new scenario.
    if (this.adding) return;
    if (revision !== this.revision) {
      this.analysis.discardDiagnosis(discarded('diagnosis'));
      return;
    }
    this.adding = true;
    try {
      const result = await this.engine.call('applyEffect', this.scenario, effect);
      if (revision !== this.revision) {
        this.report([`${effect.id} was not added: the scenario changed meanwhile; diagnose again`], true);
        return;
      }
      if (!result.ok) {
        this.report([`${effect.id}: ${result.error.message}`], true);
        return;
      }
      this.adoptFitted(result.scenario);
    } catch (error) {
      if (revision === this.revision) this.report([message(error)], true);
    } finally {
      this.adding = false;
    }
  }

  // A diagnosed ballast drop at the balloon's sunset or sunrise, added as the
  // control at the sun that describes it instead of as the effect.
  private addSunControl(effect: DiagnosedEffect, revision: number): void {
    if (this.adding || !effect.sun_control) return;
    if (revision !== this.revision) {
      this.analysis.discardDiagnosis(discarded('diagnosis'));
      return;
    }
    const controls = Array.isArray(this.scenario.controls) ? this.scenario.controls : [];
    this.adoptFitted({ ...this.scenario, controls: [...controls, effect.sun_control] });
  }

  // The scenario a diagnosis's Add makes: the run before it stays drawn, for
  // the change in RMSE.
  private adoptFitted(scenario: ScenarioDocument): void {
    const run = this.run;
    this.before = run
      ? { time_s: run.columns.time_s.slice(), altitude_m: run.columns.altitude_m.slice(), rmse: this.comparison?.metrics.rmse_altitude_m ?? null }
      : null;
    // The list the Add button was in goes with the scenario it was for:
    // the keyboard's focus goes to Undo, the next thing to try.
    const testid = document.activeElement instanceof HTMLElement ? document.activeElement.dataset.testid : undefined;
    this.replace(scenario, this.measured, true);
    if (testid === 'add-effect' || testid === 'add-sun-control') byTestId<HTMLButtonElement>('undo').focus();
  }

  private persist(): void {
    const state: PageState = { scenario: this.scenario, units: this.units };
    if (this.measured) state.measured = this.measured;
    const saved = this.persistence.save(state, !this.viewingLink);
    this.persistence.keepTyped(this.form.typedTexts());
    if (saved.measuredLost && !this.lossReported) {
      this.lossReported = true;
      const log = this.uploadLog;
      log.append(h('li', { 'data-testid': 'measured-not-kept' }, 'The measurement is too large for the link and for this browser\'s storage: a reload will lose it (keep the file to upload it again).'));
    }
    if (!saved.measuredLost) this.lossReported = false;
  }

  private share(): void {
    const refused = this.form.pageErrors();
    if (refused.length) {
      // The form shows a value the scenario does not hold: no link to a scenario other than the one shown.
      byTestId<HTMLInputElement>('share-url').hidden = true;
      byTestId('share-note').textContent = `Not shared: ${refusedText(refused)}. Fix the field first.`;
      return;
    }
    const state: PageState = { scenario: this.scenario, units: this.units };
    if (this.measured) state.measured = this.measured;
    const { url, measuredIncluded, tooLong } = this.persistence.link(state);
    const field = byTestId<HTMLInputElement>('share-url');
    field.value = url;
    field.hidden = false;
    field.select();
    // What the link leaves out or cannot do stays said whatever the clipboard
    // does: a refusal once replaced the note on the measurement.
    const notes: string[] = [];
    if (this.measured && !measuredIncluded) notes.push('The measurement is too large for a link; the link carries the scenario only.');
    if (tooLong)
      notes.push(
        `The link is ${url.length.toLocaleString('en-US')} characters long, over the ${DEFAULT_MAX_HASH_LENGTH.toLocaleString('en-US')} that mail and chat tools keep reliably, so it may arrive cut short; ${longestPart(this.scenario)}.`,
      );
    const note = byTestId('share-note');
    note.textContent = notes.length ? notes.join(' ') : 'Link copied.';
    navigator.clipboard?.writeText(url).catch(() => {
      note.textContent = [...notes, 'Copy the link from the field.'].join(' ');
    });
  }
}


// A measurement this page kept in the browser's storage (too large for the
// link) that is gone: said in the log, never dropped silently.
function missingText(ref: { points: number; source?: string }): string {
  const what = ref.source ? `${ref.source}, ${ref.points} points` : `${ref.points} points`;
  return `The measurement this page held (${what}) could not be restored: it is too large for the link, and this browser's storage no longer holds it (other tabs' measurements took its place, or the storage was cleared). Upload the file again.`;
}

// A link made with a measurement too large to carry: said to whoever opens
// it (the sender was told; the receiver once saw a scenario alone, no word).
function leftOutText(ref: { points: number; source?: string }): string {
  const what = ref.source ? `${ref.source}, ${ref.points.toLocaleString('en-US')} points` : `${ref.points.toLocaleString('en-US')} points`;
  return `The link was made with a measured flight (${what}) too large for a link: it carries the scenario only. Upload the record to compare with it.`;
}

// A measurement as the page names it: its file.
function recordName(measured: MeasuredFlight): string {
  return typeof measured.source === 'string' && measured.source ? measured.source : 'the measurement';
}

// The launch's time as the log names it: its UTC time, or its sun's angles.
function launchTimeText(launch: Record<string, unknown> | undefined): string {
  if (typeof launch?.time_utc === 'string') return `launch.time_utc ${launch.time_utc}`;
  const gha = launch?.greenwich_hour_angle_deg;
  const dec = launch?.declination_deg;
  if (typeof gha === 'number' && typeof dec === 'number') return `hour angle ${gha}° and declination ${dec}°`;
  return 'its earlier time';
}

function freeLiftOf(scenario: ScenarioDocument): number | undefined {
  const value = (scenario.load as Record<string, unknown> | undefined)?.free_lift_fraction;
  return typeof value === 'number' ? value : undefined;
}

function timeGiven(scenario: ScenarioDocument): boolean {
  return typeof (scenario.launch as Record<string, unknown> | undefined)?.time_utc === 'string';
}

// 'the unreadable text typed in Payload ("abc")', for the log line that says what replaced it.
function typedText(dropped: DroppedText[]): string {
  return `the unreadable text${dropped.length === 1 ? '' : 's'} typed in ${dropped.map((d) => `${d.label} (${describeValue(d.text)})`).join(', ')}`;
}

// '; Undo brings it back', after typedText, for a change Undo takes back with that text.
function undoBrings(dropped: DroppedText[]): string {
  return `; Undo brings ${dropped.length === 1 ? 'it' : 'them'} back`;
}

// "load.payload_mass_kg (Payload): not a number: …; the results are for the last valid values"
export function refusedText(refused: PageError[]): string {
  return `${refused.map((e) => `${e.path} (${e.label}): ${e.message}`).join('; ')} — the results shown are for the previous value${refused.length > 1 ? 's' : ''}`;
}

function discarded(what: string): string {
  return `The ${what} was discarded: the scenario changed while it ran (it was for the scenario before the change). Run it again.`;
}
