// The inputs form: one labelled input per scalar scenario field (name = the
// field's path, value in display units), the controls table, the drag model
// and the list of applied effects. Edits go out as (path, SI value); the
// value undefined removes an optional field.
import { messageInDisplayUnits, toDisplay, unit, type UnitSystem } from '../lib/units';
import type { CatalogEffect, ScenarioDocument } from '../engine/types';
import { h, uniqueId } from './dom';
import { fieldNotes } from './field-notes';
import { correctionFactorPaths, fieldGroups, type Field, type NumberField } from './fields';
import { formatInput } from './numbers';
import { getPath } from './paths';
import { numberProblem, readInUnits, validityEvent } from './validity';
import { ControlsEditor } from './controls-editor';
import { DragEditor } from './drag-editor';
import { EffectsList } from './effects-list';

export type Edit = (path: string, value: unknown) => void;

export interface FieldError {
  where: string;
  message: string;
}

// A value the page itself refuses (it never reaches the scenario).
export interface PageError {
  path: string;
  label: string;
  message: string;
}

// Text the page refused in a field or table cell (by its path), dropped
// when a new scenario set its field, or put back there by Undo.
export interface DroppedText {
  path: string;
  label: string;
  text: string;
}

export class ScenarioForm {
  private readonly inputs = new Map<string, { field: Field; input: HTMLInputElement | HTMLSelectElement }>();
  private readonly errorSlots = new Map<string, HTMLElement>();
  private readonly unitSlots = new Map<string, HTMLElement>();
  // Notes under fields from the scenario (field-notes.ts): a stop time in hours, an implausible value.
  private readonly noteSlots = new Map<string, HTMLElement>();
  private readonly labels = new Map<string, string>();
  // The fields of table cells (controls, drag terms, effect parameters), for
  // the core's messages about them in the units shown.
  private readonly cellFields = new Map<string, Field>();
  // The cells a slot's message is about (a drag term's exponents), and the inputs marked for the core's messages.
  private readonly marks = new Map<string, string[]>();
  private marked: HTMLElement[] = [];
  private coreLines: { error: FieldError; line: string }[] = [];
  private coreErrors: FieldError[] = [];
  // Fields whose refused text was dropped: the next show() puts the
  // scenario's value in them, focused or not.
  private readonly retaken = new Set<string>();
  // The refused texts the last show() drew no cell for (takeLost).
  private lost: DroppedText[] = [];
  private readonly controls: ControlsEditor;
  private readonly drag: DragEditor;
  private readonly effects: EffectsList;
  private units: UnitSystem = 'si';
  private scenario: ScenarioDocument | null = null;
  private sun: HTMLSelectElement | null = null;
  private lastTime = '2026-09-15T20:40:00Z';
  // The sun's angles at the last run's release time, for the switch to angles.
  private sunAtTime: { time_utc: string; greenwich_hour_angle_deg: number; declination_deg: number } | null = null;

  constructor(
    private readonly root: HTMLElement,
    private readonly edit: Edit,
    private readonly summary: HTMLElement,
    // Called when the page starts or stops refusing a typed value.
    private readonly onValidity: () => void = () => {},
  ) {
    // Tables render their own values: only their error slots are kept here.
    const slots = (entry: { field: Field; error: HTMLElement; marks?: string[] }) => {
      this.errorSlots.set(entry.field.path, entry.error);
      this.labels.set(entry.field.path, entry.field.label);
      this.cellFields.set(entry.field.path, entry.field);
      if (entry.marks) this.marks.set(entry.field.path, entry.marks);
      else this.marks.delete(entry.field.path);
    };
    // A core message about text the page now refuses goes, from under its
    // field and from the summary; it comes back if that text goes.
    root.addEventListener(validityEvent, () => {
      this.showErrors(this.coreErrors);
      this.onValidity();
    });
    this.controls = new ControlsEditor(edit, slots);
    this.drag = new DragEditor(edit, slots);
    this.effects = new EffectsList(edit, slots);
    for (const group of fieldGroups) {
      const fieldset = h('fieldset', { class: `group group-${group.id}` }, h('legend', {}, group.title));
      const grid = h('div', { class: 'fields' });
      const factors = h('div', { class: 'fields' });
      for (const field of group.fields) {
        if (field.path === 'launch.time_utc') grid.append(this.sunElement());
        (correctionFactorPaths.includes(field.path) ? factors : grid).append(this.fieldElement(field));
      }
      fieldset.append(grid);
      if (factors.childElementCount)
        fieldset.append(h('details', { class: 'subgroup' }, h('summary', {}, 'Heat-term correction factors CQ1–CQ11'), factors));
      if (group.id === 'model') fieldset.append(this.drag.element, this.effects.element);
      root.append(fieldset);
      if (group.id === 'launch') root.append(this.controls.element);
    }
  }

  setCatalog(catalog: CatalogEffect[]): void {
    this.effects.setCatalog(catalog);
  }

  // Where Add effect gets the catalog for the scenario shown (its nominal values).
  setCatalogSource(source: (scenario: ScenarioDocument) => Promise<CatalogEffect[] | null>): void {
    this.effects.catalogFor = source;
  }

  show(scenario: ScenarioDocument, units: UnitSystem): void {
    const previous = this.scenario;
    const shownUnits = this.units;
    this.scenario = scenario;
    this.units = units;
    for (const [path, { field, input }] of this.inputs) {
      // A focused input being typed in keeps its text; one that still shows
      // the value it was committed with follows the scenario (an upload, a
      // sounding), and so does one whose refused text was dropped.
      if (document.activeElement === input && !this.retaken.has(path)) {
        if (!previous || !(input instanceof HTMLInputElement) || field.kind === 'flag') continue;
        const units = this.units;
        this.units = shownUnits;
        const committed = input.value === this.display(field, getPath(previous, path));
        this.units = units;
        if (!committed) continue;
      }
      // An input the page refused keeps its text; one the core refused keeps
      // it too, but in new units shows the scenario's value converted (-5 kg
      // once stayed "-5" under "lb", to be read as -5 lb).
      const slot = this.errorSlots.get(path);
      if (slot?.textContent && (slot.dataset.source === 'page' || units === shownUnits)) continue;
      const value = getPath(scenario, path);
      if (field.kind === 'flag' && input instanceof HTMLInputElement) input.checked = value === true;
      else input.value = this.display(field, value);
    }
    this.retaken.clear();
    for (const [path, slot] of this.unitSlots) {
      const field = this.inputs.get(path)?.field;
      if (field?.kind === 'number') slot.textContent = unitLabel(field, units);
    }
    this.showNotes();
    this.showSun(scenario);
    this.lost = [...this.controls.show(scenario, units), ...this.drag.show(scenario), ...this.effects.show(scenario)].map((l) => ({
      path: l.path,
      label: this.labels.get(l.path) ?? l.path,
      text: l.text,
    }));
    // After the tables are drawn again in the new units: a cell's message
    // goes into its new slot (it was once written into the old one, thrown
    // away with the table, and lost).
    if (units !== shownUnits) this.rewordMessages();
  }

  // The sun from the release time, or from the hour angle and declination
  // (the core takes one or the other): a choice that swaps the fields.
  private sunElement(): HTMLElement {
    const id = uniqueId('field');
    const select = h('select', { id, name: 'sun_position' });
    select.append(h('option', { value: 'time' }, 'release time (UTC)'), h('option', { value: 'hour_angle' }, 'hour angle and declination'));
    select.addEventListener('change', () => {
      const launch = { ...((this.scenario?.launch as Record<string, unknown> | undefined) ?? {}) };
      if (select.value === 'time') {
        delete launch.greenwich_hour_angle_deg;
        delete launch.declination_deg;
        launch.time_utc = this.lastTime;
      } else {
        // The angles of the release time just shown, so that the flight stays
        // the same; 0 and 0 only when that time has not been flown.
        const known = this.sunAtTime !== null && this.sunAtTime.time_utc === launch.time_utc ? this.sunAtTime : null;
        if (typeof launch.time_utc === 'string') this.lastTime = launch.time_utc;
        delete launch.time_utc;
        launch.greenwich_hour_angle_deg = known ? roundAngle(known.greenwich_hour_angle_deg) : 0;
        launch.declination_deg = known ? roundAngle(known.declination_deg) : 0;
      }
      this.edit('launch', launch);
    });
    this.sun = select;
    return h('div', { class: 'field field-choice' }, h('label', { for: id }, 'Sun position from'), select);
  }

  // A finished run's sun at release, kept when the scenario gave the time.
  rememberSun(scenario: ScenarioDocument, sun: { greenwich_hour_angle_deg: number; declination_deg: number }): void {
    const time = getPath(scenario, 'launch.time_utc');
    if (typeof time === 'string') this.sunAtTime = { time_utc: time, ...sun };
  }

  private showSun(scenario: ScenarioDocument): void {
    // By the angles once either is given: clearing one of them keeps the pair
    // in view, with the core's message on the missing one.
    const byTime =
      getPath(scenario, 'launch.time_utc') !== undefined ||
      (getPath(scenario, 'launch.greenwich_hour_angle_deg') === undefined && getPath(scenario, 'launch.declination_deg') === undefined);
    if (this.sun) this.sun.value = byTime ? 'time' : 'hour_angle';
    const hide = (path: string, hidden: boolean) => {
      const element = this.inputs.get(path)?.input.closest('.field');
      if (element instanceof HTMLElement) element.hidden = hidden;
    };
    hide('launch.time_utc', !byTime);
    hide('launch.greenwich_hour_angle_deg', byTime);
    hide('launch.declination_deg', byTime);
  }

  // Messages next to the fields they name (or their nearest named parent)
  // and all of them in the summary, but for those about text the page now
  // refuses in their place (superseded).
  showErrors(errors: FieldError[]): void {
    this.clearErrors();
    const lines: { error: FieldError; line: string }[] = [];
    const refused = this.refusedPaths();
    for (const error of errors) {
      const slot = this.slotFor(error.where);
      const text = this.inDisplayUnits(error);
      // A value the page refuses keeps its own message: the core's is about the value before.
      if (slot && slot.dataset.source !== 'page' && !superseded(error, refused)) {
        slot.textContent = text;
        slot.dataset.source = 'core';
        slot.closest('.field')?.classList.add('invalid');
        // A table cell's input is its slot's neighbour (the form keeps only its slot).
        const input = this.inputs.get(slot.dataset.errorFor ?? '')?.input ?? slot.closest('.field')?.querySelector<HTMLElement>('input, select');
        if (input) {
          input.setAttribute('aria-invalid', 'true');
          this.marked.push(input);
        }
        for (const path of this.marks.get(slot.dataset.errorFor ?? '') ?? []) this.mark(path);
      }
      lines.push({ error, line: error.where ? `${error.where}: ${text.replace(`${error.where}: `, '')}` : text });
    }
    this.coreLines = lines;
    this.coreErrors = errors;
    this.renderSummary();
  }

  // The core's messages of the last run still about the text the form
  // shows: one about a field whose text the page now refuses was about the
  // value before (QA: the status quoted "must be between 1 m and 1000 m
  // (got 2000 m)" beside a gore length of "x").
  standingCoreErrors(): FieldError[] {
    const refused = this.refusedPaths();
    return this.coreErrors.filter((error) => !superseded(error, refused));
  }

  private refusedPaths(): string[] {
    return this.pageErrors().map((e) => e.path);
  }

  // After a unit toggle: the page's refusals and the core's messages in the
  // units the fields show now (a range in lb, not the kg it was written in).
  private rewordMessages(): void {
    for (const [path, { field, input }] of this.inputs) {
      const slot = this.errorSlots.get(path);
      if (slot?.dataset.source !== 'page' || !(input instanceof HTMLInputElement)) continue;
      const again = this.parse(field, input.value);
      if (again instanceof Refused) slot.textContent = again.message;
    }
    if (this.coreErrors.length) this.showErrors(this.coreErrors);
    else this.renderSummary();
  }

  // The values the page refuses now (not a number, out of range), in form order.
  pageErrors(): PageError[] {
    const out: PageError[] = [];
    for (const slot of this.root.querySelectorAll<HTMLElement>('.field-error[data-source="page"]')) {
      const path = slot.dataset.errorFor ?? '';
      if (!slot.isConnected || !slot.textContent) continue;
      out.push({ path, label: this.labels.get(path) ?? this.inputs.get(path)?.field.label ?? path, message: slot.textContent });
    }
    return out;
  }

  // The text of each field or table cell the page refuses now, with its
  // label, in form order.
  refusedTexts(): DroppedText[] {
    return this.pageErrors().flatMap((e) => {
      const input = this.textInput(e.path);
      return input ? [{ path: e.path, label: e.label, text: input.value }] : [];
    });
  }

  // The same by path: what a reload or an Undo puts back.
  typedTexts(): Record<string, string> {
    return Object.fromEntries(this.refusedTexts().map((d) => [d.path, d.text]));
  }

  // Puts text typed before a reload back in its fields and cells, where the
  // page refuses it again as it did; the paths of those it was put in.
  retype(texts: Record<string, string>): string[] {
    const done: string[] = [];
    for (const [path, text] of Object.entries(texts)) {
      const input = this.textInput(path);
      if (!input) continue;
      input.value = text;
      input.dispatchEvent(new Event('change'));
      done.push(path);
    }
    return done;
  }

  // The text input of a field, or of a table cell (the tables render their
  // own inputs, named by their paths; a refused cell's text once came back
  // after a reload as the last value read, where a field's text came back).
  private textInput(path: string): HTMLInputElement | null {
    const input = this.inputs.get(path)?.input ?? this.root.querySelector(`input[name="${CSS.escape(path)}"]`);
    return input instanceof HTMLInputElement && input.type === 'text' ? input : null;
  }

  // The text refused in table cells that the last show() no longer draws,
  // though their rows are there (another drag model, a control's other
  // trigger or action), for the log; once.
  takeLost(): DroppedText[] {
    const lost = this.lost;
    this.lost = [];
    return lost;
  }

  // Forgets the page's refusals (a reset or an undo replaces what was typed;
  // a link, an upload or a release time, what was typed where `which` says it sets a value):
  // the next show() puts the scenario's values in those fields, a focused
  // one too (QA: "abc" stayed in the Payload box, with no message, under a
  // link's 700 kg), and a table cell goes back to the value it was drawn
  // with. The texts dropped, for the log.
  clearRefusals(which: (path: string, cell: boolean) => boolean = () => true): DroppedText[] {
    const dropped: DroppedText[] = [];
    for (const slot of this.root.querySelectorAll<HTMLElement>('.field-error[data-source="page"]')) {
      const path = slot.dataset.errorFor ?? '';
      const field = this.inputs.get(path);
      if (!which(path, field === undefined)) continue;
      const input = this.textInput(path);
      if (input && slot.textContent) dropped.push({ path, label: this.labels.get(path) ?? path, text: input.value });
      slot.textContent = '';
      delete slot.dataset.source;
      slot.closest('.field')?.classList.remove('invalid');
      input?.removeAttribute('aria-invalid');
      if (field) this.retaken.add(path);
      else if (input) input.value = input.defaultValue;
    }
    this.renderSummary();
    return dropped;
  }

  // The notes under fields, from the scenario; none beside a value the page
  // or the core refuses (QA: "= 720 h (30 days)" stayed beside a refusal of
  // 2592001 s, "= 0 h" beside 0, the previous value's hours after "abc").
  private showNotes(): void {
    for (const [path, slot] of this.noteSlots) {
      const refused = Boolean(this.errorSlots.get(path)?.textContent);
      const note = this.scenario && !refused ? (fieldNotes[path]?.(this.scenario, this.units) ?? null) : null;
      slot.textContent = note?.text ?? '';
      slot.classList.toggle('field-warning', note?.warning === true);
      slot.classList.toggle('hint', note !== null && !note.warning);
    }
  }

  // The summary: the page's own refusals first, then the core's messages.
  private renderSummary(): void {
    this.showNotes();
    const refused = this.pageErrors();
    const page = refused.map((e) => `${e.path}: ${e.message} (${e.label}; the last run used the previous value)`);
    const paths = refused.map((e) => e.path);
    const lines = [...page, ...this.coreLines.filter((c) => !superseded(c.error, paths)).map((c) => c.line)];
    this.summary.textContent = lines.join('\n');
    this.summary.hidden = lines.length === 0;
  }

  // Marks a cell another slot's message is about; one the page refuses is marked already.
  private mark(path: string): void {
    const slot = this.errorSlots.get(path);
    if (!slot?.isConnected || slot.dataset.source === 'page') return;
    const cell = slot.closest<HTMLElement>('.field');
    cell?.classList.add('invalid');
    const input = cell?.querySelector<HTMLElement>('input, select');
    if (input) {
      input.setAttribute('aria-invalid', 'true');
      this.marked.push(input);
    }
  }

  clearErrors(): void {
    for (const [path, slot] of this.errorSlots) {
      if (slot.dataset.source === 'page') continue;
      slot.textContent = '';
      slot.closest('.field')?.classList.remove('invalid');
      this.inputs.get(path)?.input.removeAttribute('aria-invalid');
    }
    // Marked cells the page has since refused keep their own mark.
    for (const input of this.marked)
      if (input.closest('.field')?.querySelector('.field-error[data-source="page"]') === null) input.removeAttribute('aria-invalid');
    this.marked = [];
    this.coreLines = [];
    this.coreErrors = [];
    this.renderSummary();
  }

  // A core message about a number field, in the units the field shows.
  inDisplayUnits(error: FieldError): string {
    const field = this.inputs.get(error.where)?.field ?? this.cellFields.get(error.where);
    return field?.kind === 'number' ? messageInDisplayUnits(error.message, field.quantity, this.units) : error.message;
  }

  private slotFor(where: string): HTMLElement | null {
    let path = where;
    while (path) {
      const slot = this.errorSlots.get(path);
      if (slot?.isConnected) return slot;
      const cut = Math.max(path.lastIndexOf('.'), path.lastIndexOf('['));
      path = cut > 0 ? path.slice(0, cut) : '';
    }
    return null;
  }

  private display(field: Field, value: unknown): string {
    if (field.kind === 'number') return typeof value === 'number' ? formatInput(toDisplay(field.quantity, value, this.units)) : '';
    if (field.kind === 'flag') return '';
    return typeof value === 'string' ? value : '';
  }

  // Registers an input built elsewhere (tables) for values, errors and units.
  private register(entry: { field: Field; input: HTMLInputElement | HTMLSelectElement; error: HTMLElement; unit?: HTMLElement }): void {
    this.inputs.set(entry.field.path, { field: entry.field, input: entry.input });
    this.errorSlots.set(entry.field.path, entry.error);
    this.labels.set(entry.field.path, entry.field.label);
    if (entry.unit) this.unitSlots.set(entry.field.path, entry.unit);
  }

  private fieldElement(field: Field): HTMLElement {
    const id = uniqueId('field');
    const error = h('span', { class: 'field-error', 'data-error-for': field.path, id: `${id}-error`, role: 'alert' });
    const unitSlot = h('span', { class: 'unit' });
    const label = h('label', { for: id }, field.label, ' ', unitSlot);
    let input: HTMLInputElement | HTMLSelectElement;
    if (field.kind === 'choice') {
      input = h('select', { id, name: field.path });
      for (const option of field.options) input.append(h('option', { value: option }, option.replaceAll('_', ' ')));
      input.addEventListener('change', () => this.edit(field.path, input.value));
    } else if (field.kind === 'flag') {
      const box = h('input', { id, name: field.path, type: 'checkbox' });
      box.addEventListener('change', () => this.edit(field.path, box.checked));
      input = box;
    } else {
      const text = h('input', {
        id,
        name: field.path,
        type: 'text',
        inputmode: field.kind === 'number' ? 'decimal' : undefined,
        autocomplete: 'off',
        'aria-describedby': `${id}-error`,
      });
      this.wireText(field, text, error);
      input = text;
    }
    this.register({ field, input, error, unit: unitSlot });
    const children: (Node | string)[] = [label, input];
    if ('hint' in field && field.hint) children.push(h('span', { class: 'hint' }, field.hint));
    if (fieldNotes[field.path]) {
      const note = h('span', { class: 'field-note', 'data-note-for': field.path, 'aria-live': 'polite' });
      this.noteSlots.set(field.path, note);
      children.push(note);
    }
    children.push(error);
    const element = h('div', { class: `field field-${field.kind}`, 'data-field': field.path }, ...children);
    if (field.kind === 'flag') element.classList.add('checkbox');
    return element;
  }

  private wireText(field: Field, input: HTMLInputElement, error: HTMLElement): void {
    let timer: ReturnType<typeof setTimeout> | null = null;
    const commit = () => {
      if (timer) clearTimeout(timer);
      timer = null;
      // Text that reads as the scenario's value does (a unit conversion
      // rounded for display, typed again or merely committed) keeps that
      // value: 800 kg shown as 1763.6981 lb would come back as 800.0000011.
      const held = this.scenario ? getPath(this.scenario, field.path) : undefined;
      const value =
        field.kind === 'number' && typeof held === 'number' && input.value.trim() === this.display(field, held)
          ? held
          : this.parse(field, input.value);
      if (value instanceof Refused) {
        const changed = error.dataset.source !== 'page' || error.textContent !== value.message;
        error.textContent = value.message;
        error.dataset.source = 'page';
        error.closest('.field')?.classList.add('invalid');
        input.setAttribute('aria-invalid', 'true');
        if (changed) input.dispatchEvent(new CustomEvent(validityEvent, { bubbles: true }));
        return;
      }
      // The page's own message goes; the core's stays until the next run.
      const wasRefused = error.dataset.source === 'page';
      if (wasRefused) {
        error.textContent = '';
        delete error.dataset.source;
        error.closest('.field')?.classList.remove('invalid');
        input.removeAttribute('aria-invalid');
      }
      if (this.scenario && sameValue(getPath(this.scenario, field.path), value)) {
        // Back to the value the scenario holds: nothing to run, but the page is valid again.
        if (wasRefused) input.dispatchEvent(new CustomEvent(validityEvent, { bubbles: true }));
        return;
      }
      if (wasRefused) this.renderSummary();
      this.edit(field.path, value);
    };
    input.addEventListener('change', commit);
    input.addEventListener('input', () => {
      if (timer) clearTimeout(timer);
      timer = setTimeout(commit, 400);
    });
    input.addEventListener('keydown', (event) => {
      if (event.key === 'Enter') commit();
    });
  }

  private parse(field: Field, text: string): unknown {
    if (field.kind !== 'number') {
      if (text.trim() === '' && field.path !== 'launch.site') return undefined;
      return text.trim();
    }
    const read = readInUnits(text, field.quantity, this.units);
    if (read.kind === 'empty' && field.optional) return undefined;
    if (read.kind !== 'number') return new Refused(numberProblem(read, field, this.units) ?? 'not a number');
    return read.value;
  }
}

class Refused {
  constructor(readonly message: string) {}
}

// Whether a core message is about a field whose text the page now refuses,
// or about a whole (a drag term, a control) one of whose cells it refuses.
function superseded(error: FieldError, refused: string[]): boolean {
  const where = error.where;
  return where !== '' && refused.some((path) => path === where || path.startsWith(`${where}.`) || path.startsWith(`${where}[`));
}

function sameValue(current: unknown, next: unknown): boolean {
  if (typeof current === 'number' && typeof next === 'number')
    return Math.abs(current - next) <= 1e-12 * Math.max(1, Math.abs(current));
  return current === next;
}

export function unitLabel(field: NumberField, units: UnitSystem): string {
  const symbol = unit(field.quantity, units).symbol;
  return symbol ? `(${symbol})` : '';
}

// Angles to 0.0001° (the sun's hour angle moves that far in 0.024 s), so the
// fields show a short number and the flight stays the one just shown.
function roundAngle(deg: number): number {
  return Math.round(deg * 1e4) / 1e4;
}
