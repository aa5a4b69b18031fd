// The comparison panel (metrics, segments, spans where the model fails),
// the drag inversion (interval table, CD against Re, Fr and VB with the
// fitted regression) and the ranked diagnosis with its add-effect buttons.
import type {
  Comparison,
  DiagnosedEffect,
  Diagnosis,
  DiagnosisProgress,
  DragFit,
  DragInversion,
  DragInterval,
  FittedParameter,
} from '../engine/types';
import { formatNumber, type Chart, type ChartSpec } from '../plots';
import { figureChart } from './plots-board';
import { button, byTestId, h } from './dom';
import { fixed, formatWithError } from './numbers';
import { unit, type Quantity, type UnitSystem } from '../lib/units';

// " (1446 ft)" after a metric given in SI, when the page shows imperial units;
// the SI number itself stays (metric-rmse-altitude is metres by contract).
function alsoIn(q: Quantity, si: number | null | undefined, units: UnitSystem, digits: number): string {
  if (units === 'si' || si === null || si === undefined || !Number.isFinite(si)) return '';
  const u = unit(q, units);
  return ` (${u.toDisplay(si).toFixed(digits)} ${u.symbol})`;
}

const analysisButtons = ['diagnose', 'invert-drag'] as const;
export type AnalysisButton = (typeof analysisButtons)[number];

export interface AnalysisActions {
  diagnose(): void;
  invert(): void;
  // revision: the scenario revision the diagnosis was computed for.
  addEffect(effect: DiagnosedEffect, revision: number): void;
  // The effect's drop as a control at the balloon's sunset or sunrise instead (effect.sun_control).
  addSunControl(effect: DiagnosedEffect, revision: number): void;
}

export class AnalysisPanel {
  private readonly metrics = byTestId('metrics');
  private readonly segments = byTestId('segments');
  private readonly effects = byTestId('effect-list');
  private readonly diagnosisWhy = byTestId('diagnosis-why');
  private readonly intervals = byTestId('inversion-table');
  private readonly inversionNote = byTestId('inversion-note');
  private readonly change = byTestId('rmse-change');
  private readonly cdCharts: Chart[];
  private measured = false;
  // The analyses running now: each one's button stays disabled until it ends
  // (QA: a double click on Diagnose queued a second full diagnosis; the first
  // one's end then said "ready: … — diagnosis: 25 effects ranked" and left its
  // Add buttons live under the second one's progress).
  private readonly running = new Set<AnalysisButton>();

  constructor(private readonly actions: AnalysisActions) {
    byTestId<HTMLButtonElement>('diagnose').addEventListener('click', () => actions.diagnose());
    byTestId<HTMLButtonElement>('invert-drag').addEventListener('click', () => actions.invert());
    this.cdCharts = ['cd-re-plot', 'cd-fr-plot', 'cd-vb-plot'].map((id) => figureChart(id));
  }

  enable(measured: boolean): void {
    this.measured = measured;
    this.showButtons();
    byTestId('analysis').classList.toggle('no-measurement', !measured);
  }

  // An analysis starts or ends (done, refused, failed, cancelled or dropped after an edit).
  setRunning(id: AnalysisButton, on: boolean): void {
    if (on) this.running.add(id);
    else this.running.delete(id);
    this.showButtons();
  }

  private showButtons(): void {
    for (const id of analysisButtons) byTestId<HTMLButtonElement>(id).disabled = !this.measured || this.running.has(id);
  }

  // record: the measurement compared with, named above the metrics (after a
  // refused upload the numbers once stood there without saying whose they were).
  showComparison(comparison: Comparison | null, units: UnitSystem = 'si', record: { name: string; points: number } | null = null): void {
    if (!comparison) {
      this.metrics.replaceChildren(h('p', { class: 'hint' }, 'Load a measured flight to compare the model with it.'));
      this.segments.replaceChildren();
      return;
    }
    const m = comparison.metrics;
    const item = (testid: string, name: string, value: string, unitText: string, imperial = '') =>
      h('div', { class: 'metric' }, h('dt', {}, name), h('dd', {}, h('span', { 'data-testid': testid }, value), ` ${unitText}${imperial}`));
    this.metrics.replaceChildren(
      ...(record ? [h('p', { class: 'hint', 'data-testid': 'compared-record' }, `Compared with ${record.name} (${record.points} measured points)`)] : []),
      // What the comparison cannot do with the record (a burst: no float, the fall its own phase).
      ...(comparison.notes ?? []).map((note) => h('p', { class: 'hint', 'data-testid': 'comparison-note' }, `Note: ${note}.`)),
      h(
        'dl',
        { class: 'metrics' },
        item('metric-rmse-altitude', 'Altitude RMSE', fixed(m.rmse_altitude_m, 1), 'm', alsoIn('altitude', m.rmse_altitude_m, units, 0)),
        item('metric-max-error', 'Max altitude error', fixed(m.max_abs_altitude_error_m, 1), 'm', alsoIn('altitude', m.max_abs_altitude_error_m, units, 0)),
        item('metric-rmse-rate', 'Ascent-rate RMSE', fixed(m.rmse_ascent_rate_mps, 3), 'm/s', alsoIn('ascent_rate', m.rmse_ascent_rate_mps, units, 1)),
        item('metric-float-altitude-error', 'Float altitude error', fixed(m.float_altitude_error_m, 1), 'm', alsoIn('altitude', m.float_altitude_error_m, units, 0)),
        item('metric-float-time-error', 'Time-to-float error', fixed(m.time_to_float_error_s, 0), 's'),
        // The record's temperatures, when it has them (read, and once never shown).
        ...(m.rmse_gas_temperature_K !== null && m.rmse_gas_temperature_K !== undefined
          ? [item('metric-rmse-gas-temperature', 'Gas temperature RMSE', fixed(m.rmse_gas_temperature_K, 2), 'K', alsoIn('temperature_difference', m.rmse_gas_temperature_K, units, 2))]
          : []),
        ...(m.rmse_film_temperature_K !== null && m.rmse_film_temperature_K !== undefined
          ? [item('metric-rmse-film-temperature', 'Film temperature RMSE', fixed(m.rmse_film_temperature_K, 2), 'K', alsoIn('temperature_difference', m.rmse_film_temperature_K, units, 2))]
          : []),
        item('metric-noise', 'Noise', fixed(comparison.noise_m, 1), 'm', alsoIn('altitude', comparison.noise_m, units, 0)),
        item('metric-points', 'Points', String(m.points), ''),
      ),
    );
    const table = segmentTable(comparison, units);
    const rows = table.rows.map((cells) => h('tr', {}, ...cells.map((c) => h('td', {}, c))));
    this.segments.replaceChildren(
      h('table', { class: 'data' }, h('caption', {}, 'Where the model fails, by segment'), h('thead', {}, h('tr', {}, ...table.head.map((t) => h('th', { scope: 'col' }, t)))), h('tbody', {}, ...rows)),
      h('p', { class: 'hint' }, exceedanceText(comparison, units)),
    );
  }

  showChange(before: number | null, after: number | null, units: UnitSystem = 'si'): void {
    const ft = units === 'si' || before === null || after === null ? '' : ` (${unit('altitude', units).toDisplay(before).toFixed(0)} → ${unit('altitude', units).toDisplay(after).toFixed(0)} ${unit('altitude', units).symbol})`;
    this.change.textContent = before !== null && after !== null ? `Altitude RMSE ${fixed(before, 1)} m → ${fixed(after, 1)} m${ft}` : '';
  }

  clearDiagnosis(text = ''): void {
    this.effects.replaceChildren();
    this.diagnosisWhy.textContent = text;
    delete this.diagnosisWhy.dataset.discarded;
    delete this.diagnosisWhy.dataset.progress;
  }

  // How far the diagnosis running has come (data-progress: "stage done/total").
  diagnosisProgress(now: DiagnosisProgress): void {
    this.diagnosisWhy.textContent = progressWords(now);
    this.diagnosisWhy.dataset.progress = `${now.stage} ${now.done}/${now.total}`;
  }

  // A diagnosis computed for an earlier scenario: nothing of it is shown.
  discardDiagnosis(text: string): void {
    this.clearDiagnosis(text);
    this.diagnosisWhy.dataset.discarded = 'true';
  }

  showDiagnosis(diagnosis: Diagnosis, revision: number): void {
    this.clearDiagnosis(diagnosis.why ?? '');
    this.effects.dataset.revision = String(revision);
    this.effects.replaceChildren(...diagnosis.effects.map((effect, rank) => this.effectRow(effect, rank + 1, revision)));
  }

  private effectRow(effect: DiagnosedEffect, rank: number, revision: number): HTMLElement {
    const params = Object.entries(effect.params).map(([name, p]) =>
      h(
        'li',
        { 'data-at-bound': p.at_bound ?? undefined, 'data-bound-stops-fit': p.at_bound ? String(p.bound_stops_fit) : undefined },
        `${name} = ${shownWithError(p.value, p.sigma)}${p.unit ? ` ${p.unit}` : ''}${boundWords(p)}`,
      ),
    );
    const add = button('Add to the model', () => this.actions.addEffect(effect, revision), { 'data-testid': 'add-effect', 'aria-label': `Add ${effect.title} to the model` });
    // A fit that does not improve on the model is reported at its nominal
    // values: adding it would change nothing.
    if (!(effect.reduction > 0)) {
      add.disabled = true;
      add.title = 'This fit does not improve on the model: there is nothing to add';
    }
    const sun = effect.sun_control;
    const asControl = sun
      ? [button(`Add as a control at the ${sun.at_sun}`, () => this.actions.addSunControl(effect, revision), {
          'data-testid': 'add-sun-control',
          title: `The same drop as a command in the controls, ${sun.delay_s} s after the balloon's ${sun.at_sun}, instead of the effect: it moves with the ${sun.at_sun} when the launch does`,
        })]
      : [];
    return h(
      'li',
      { class: `effect-row${effect.significant ? ' significant' : ''}`, 'data-testid': 'effect-row', 'data-effect-id': effect.id },
      h('div', { class: 'effect-head' }, h('strong', {}, `${rank}. ${effect.title}`), h('code', {}, effect.id), add, ...asControl),
      h(
        'div',
        { class: 'effect-numbers' },
        h('span', {}, `reduction ${(effect.reduction * 100).toFixed(1)} %`),
        h('span', {}, `RMSE ${fixed(effect.rmse_before_m, 1)} → ${fixed(effect.rmse_after_m, 1)} m`),
        h('span', {}, effect.significant ? (effect.explains_residual ? 'significant, explains the residual' : 'significant') : 'not significant'),
        h('span', {}, `ΔBIC ${fixed(effect.bic_delta, 1)}`),
      ),
      h('ul', { class: 'effect-params' }, ...params),
      h('p', { class: 'effect-why' }, effect.reason),
    );
  }

  clearInversion(text = ''): void {
    this.intervals.replaceChildren();
    this.inversionNote.textContent = text;
    delete this.inversionNote.dataset.discarded;
    for (const chart of this.cdCharts) chart.clear();
  }

  // An inversion computed for an earlier scenario: nothing of it is shown.
  discardInversion(text: string): void {
    this.clearInversion(text);
    this.inversionNote.dataset.discarded = 'true';
  }

  showInversion(inversion: DragInversion, revision: number): void {
    this.clearInversion();
    this.intervals.dataset.revision = String(revision);
    const rows = inversion.intervals.map((i) =>
      h('tr', { class: i.converged ? '' : 'unconverged' }, ...[i.t0_s, i.t1_s].map((t) => h('td', {}, fixed(t, 0))), h('td', {}, formatNumber(i.reynolds_number)), h('td', {}, formatNumber(i.froude_number)), h('td', {}, formatNumber(i.fractional_volume)), h('td', {}, formatNumber(i.drag_coefficient)), h('td', {}, formatNumber(i.closure_error_m)), h('td', {}, i.converged ? 'yes' : 'no')),
    );
    this.intervals.replaceChildren(
      h('table', { class: 'data' }, h('caption', {}, `Drag inversion: ${inversion.intervals.length} intervals`), h('thead', {}, h('tr', {}, ...['t0 (s)', 't1 (s)', 'Re', 'Fr', 'VB', 'CD', 'Closure (m)', 'Converged'].map((t) => h('th', { scope: 'col' }, t)))), h('tbody', {}, ...rows)),
    );
    const fit = inversion.fits[0] ?? null;
    this.inversionNote.textContent = sentences([inversion.stopped, inversion.fit_note, fit ? describeFit(fit) : null]);
    const usable = inversion.intervals.filter((i) => i.converged && Number.isFinite(i.drag_coefficient));
    const axes: [keyof DragInterval, string][] = [['reynolds_number', 'Re'], ['froude_number', 'Fr'], ['fractional_volume', 'VB']];
    axes.forEach(([key, name], k) => this.cdCharts[k].update(scatter(usable, key, name, fit)));
  }
}

// Notes as sentences, each from a capital to a full stop: the core's start
// in lower case and end without one ("…(float is near; the drag no longer
// governs the ascent) Fit (…" ran two together).
export function sentences(parts: (string | null | undefined)[]): string {
  return parts
    .map((t) => (t ?? '').trim())
    .filter((t) => t !== '')
    .map((t) => t.charAt(0).toUpperCase() + t.slice(1))
    .map((t) => (/[.!?]$/.test(t) ? t : `${t}.`))
    .join(' ');
}

// The segments table in the units shown: altitude errors in m or ft, rate
// errors in m/s or ft/min (in imperial units they once stayed in m and m/s).
export function segmentTable(comparison: Comparison, units: UnitSystem): { head: string[]; rows: string[][] } {
  const alt = unit('altitude', units);
  const rate = unit('ascent_rate', units);
  const altDigits = units === 'si' ? 1 : 0;
  const rateDigits = units === 'si' ? 3 : 1;
  return {
    head: ['Kind', 'Segment', 'Points', 'Time (h)', `RMSE (${alt.symbol})`, `Mean error (${alt.symbol})`, `Rate RMSE (${rate.symbol})`],
    rows: comparison.segments.map((s) => [
      s.kind,
      s.name,
      String(s.points),
      `${fixed(s.first_time_s / 3600, 2)}–${fixed(s.last_time_s / 3600, 2)}`,
      fixed(alt.toDisplay(s.rmse_altitude_m), altDigits),
      fixed(alt.toDisplay(s.mean_altitude_error_m), altDigits),
      fixed(rate.toDisplay(s.rmse_ascent_rate_mps), rateDigits),
    ]),
  };
}

// The spans beyond 3× the noise, their largest error in the units shown.
export function exceedanceText(comparison: Comparison, units: UnitSystem): string {
  const alt = unit('altitude', units);
  const spans = comparison.exceedances.map((e) => `${fixed(e.start_s / 3600, 2)}–${fixed(e.end_s / 3600, 2)} h (max ${fixed(alt.toDisplay(e.max_abs_error_m), 0)} ${alt.symbol})`);
  return spans.length ? `Beyond 3× the noise (shaded on the plots): ${spans.join('; ')}.` : 'The model stays within 3× the noise everywhere.';
}

export function fitted(fit: DragFit, i: DragInterval): number {
  return fit.offset.value + fit.coefficient.value * i.reynolds_number ** fit.reynolds_exponent.value * i.froude_number ** fit.froude_exponent.value * i.fractional_volume ** fit.fractional_volume_exponent.value;
}

function describeFit(fit: DragFit): string {
  const e = (x: { value: number }) => formatNumber(x.value);
  const text = `Fit (${fit.method}, ${fit.segment}, ${fit.points} points): CD = ${e(fit.offset)} + ${e(fit.coefficient)} · Re^${e(fit.reynolds_exponent)} · Fr^${e(fit.froude_exponent)} · VB^${e(fit.fractional_volume_exponent)}, R² = ${fixed(fit.r_squared, 3)}.`;
  // The core's reasons why it is no drag law to use, however high its R².
  return fit.warnings.length ? `${text} Not a drag law to use: ${fit.warnings.join('; ')}.` : text;
}

function scatter(intervals: DragInterval[], key: keyof DragInterval, name: string, fit: DragFit | null): ChartSpec {
  const sorted = [...intervals].sort((a, b) => Number(a[key]) - Number(b[key]));
  const x = Float64Array.from(sorted, (i) => Number(i[key]));
  const series = [{ label: 'CD (inverted)', color: '#1f5fbf', points: true, values: Float64Array.from(sorted, (i) => i.drag_coefficient) }];
  if (fit) series.push({ label: 'CD (regression)', color: '#c0392b', points: true, values: Float64Array.from(sorted, (i) => fitted(fit, i)) });
  return { xLabel: name, yLabel: 'CD', compactX: key === 'reynolds_number', tables: [{ x, series }] };
}

// Where the fit left a value at a bound of the effect's range: stopped there,
// or held back by little (the core's bound_stops_fit, its reason says which).
export function boundWords(p: Pick<FittedParameter, 'at_bound' | 'bound_stops_fit'>): string {
  if (!p.at_bound) return '';
  return ` (at the ${p.at_bound} bound of its range${p.bound_stops_fit === false ? ', which holds the fit back by little' : ''})`;
}

// What the panel says while a diagnosis runs: the single effects fitted so
// far, then the pairs tried of those queued (the pairs come in rounds, each
// queued after the last one's results, so their total grows).
export function progressWords(now: DiagnosisProgress): string {
  const head = 'Fitting every catalog effect to the measurement';
  if (now.stage === 'single effects') return `${head}: ${now.done} of ${now.total} single effects fitted…`;
  return `${head}: the single effects fitted; pairs of effects, ${now.done} of ${now.total} tried so far…`;
}

// "1.964 ± 0.019", or the value alone when its error is undetermined.
function shownWithError(value: number, sigma: number | null | undefined): string {
  if (sigma === null || sigma === undefined) return formatNumber(value);
  const shown = formatWithError(value, sigma);
  return `${shown.value} ± ${shown.error}`;
}
