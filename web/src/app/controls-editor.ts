// The controls table: ballast drops and valve openings, each at a time, at
// an altitude (ascending or descending), or at the balloon's sunset or
// sunrise (with a delay after it). Every edit sends the whole list.
import { unit, type Quantity, type UnitSystem } from '../lib/units';
import type { ScenarioDocument } from '../engine/types';
import { button, h } from './dom';
import { afterRemoval, choiceCell, headerRow, keepFocus, malformedCell, numberCell, type LostText, type Register } from './cells';
import type { Edit } from './form';
import { maxStopTime_s } from './fields';
import { isRecord } from './paths';

export interface Control {
  kind: 'ballast' | 'valve';
  at_time_s?: number;
  at_altitude_m?: number;
  when?: 'ascending' | 'descending';
  at_sun?: 'sunset' | 'sunrise';
  // At every such sunset or sunrise, not the first alone.
  every?: boolean;
  delay_s?: number;
  mass_kg?: number;
  rate_kgps?: number;
  duration_s?: number;
}

export function controlsOf(scenario: ScenarioDocument): Control[] {
  return Array.isArray(scenario.controls) ? (structuredClone(scenario.controls) as Control[]) : [];
}

export function newControl(kind: Control['kind']): Control {
  return kind === 'ballast' ? { kind, at_time_s: 3600, mass_kg: 20, rate_kgps: 0.5 } : { kind, at_time_s: 10800, duration_s: 300 };
}

export type Trigger = 'time' | 'altitude' | 'sun';

// The core's longest delay after the balloon's sunset or sunrise
// (max_sun_delay_s), and after every one (max_every_sun_delay_s).
export const maxSunDelay_s = 86400;
export const maxEverySunDelay_s = 43200;
// The core's range of a control's altitude (simulation.cpp): the cell once
// said only "enter a finite number".
export const controlAltitudeRange_m = [-1000, 100000] as const;

// The sun cell's choice: the first sunset or sunrise after release, or every one.
export type SunChoice = 'sunset' | 'sunrise' | 'every sunset' | 'every sunrise';

export function sunChoiceOf(control: Control): SunChoice {
  const sun = control.at_sun ?? 'sunset';
  return control.every ? `every ${sun}` : sun;
}

export function withSunChoice(control: Control, choice: SunChoice): Control {
  const next: Control = { ...control, at_sun: choice.endsWith('sunrise') ? 'sunrise' : 'sunset' };
  if (choice.startsWith('every ')) next.every = true;
  else delete next.every;
  return next;
}

export function triggerOf(control: Control): Trigger {
  return control.at_altitude_m !== undefined ? 'altitude' : control.at_sun !== undefined ? 'sun' : 'time';
}

// The control with another trigger (time, altitude or the sun) or kind, keeping what still applies.
export function retrigger(control: Control, trigger: Trigger): Control {
  const next: Control = { ...control };
  delete next.at_time_s;
  delete next.at_altitude_m;
  delete next.when;
  delete next.at_sun;
  delete next.every;
  delete next.delay_s;
  if (trigger === 'time') next.at_time_s = control.at_time_s ?? 3600;
  else if (trigger === 'altitude') {
    next.at_altitude_m = control.at_altitude_m ?? 20000;
    next.when = control.when ?? 'ascending';
  } else {
    next.at_sun = control.at_sun ?? 'sunset';
    if (control.every) next.every = true;
    next.delay_s = control.delay_s ?? 0;
  }
  return next;
}

export function rekind(control: Control, kind: Control['kind']): Control {
  const fresh = newControl(kind);
  const next: Control = {
    ...fresh,
    at_time_s: control.at_time_s,
    at_altitude_m: control.at_altitude_m,
    when: control.when,
    at_sun: control.at_sun,
    every: control.every,
    delay_s: control.delay_s,
  };
  for (const key of Object.keys(next) as (keyof Control)[]) if (next[key] === undefined) delete next[key];
  return next;
}

export class ControlsEditor {
  readonly element: HTMLElement;
  private readonly body: HTMLTableSectionElement;
  private readonly head = h('thead');
  private rendered = '';

  constructor(
    private readonly edit: Edit,
    private readonly register: Register,
  ) {
    this.body = h('tbody');
    const table = h('table', { class: 'rows', 'data-testid': 'controls-table' }, this.head, this.body);
    this.element = h(
      'fieldset',
      { class: 'group group-controls' },
      h('legend', {}, 'Controls'),
      h('div', { class: 'scroll-x' }, table),
      h(
        'div',
        { class: 'row-buttons' },
        button('Add ballast drop', () => this.add('ballast')),
        button('Add valve opening', () => this.add('valve')),
      ),
    );
  }

  private list: Control[] = [];
  private units: UnitSystem = 'si';
  // The load's ballast, for the mass cells' message (read when one is refused).
  private ballast_kg = 0;
  // The row a Remove button took out, until the table is drawn without it.
  private removed: number | null = null;

  // The refused texts whose cells it no longer draws (keepFocus).
  show(scenario: ScenarioDocument, units: UnitSystem): LostText[] {
    const list = controlsOf(scenario);
    const load = scenario.load as { ballast_mass_kg?: unknown } | undefined;
    this.ballast_kg = typeof load?.ballast_mass_kg === 'number' ? load.ballast_mass_kg : 0;
    const key = JSON.stringify([list, units]);
    this.list = list;
    if (key === this.rendered) return [];
    this.rendered = key;
    this.units = units;
    const u = (q: Quantity) => unit(q, units).symbol;
    this.head.replaceChildren(headerRow('Action', 'Trigger', `At (${u('time')} | ${u('altitude')} | sun)`, `When | delay (${u('time')})`, `Mass (${u('mass')}) | time (${u('time')})`, `Rate (${u('mass_rate')})`, ''));
    const removed = this.removed;
    this.removed = null;
    return keepFocus(this.body, () => {
      this.body.replaceChildren(...list.map((control, i) => this.row(control, i)));
      if (!list.length)
        this.body.append(h('tr', {}, h('td', { colspan: 7, class: 'empty' }, 'No controls: the flight runs on its free lift alone.')));
    }, removed === null ? undefined : afterRemoval('controls', removed));
  }

  private commit(list: Control[]): void {
    this.edit('controls', list);
  }

  private add(kind: Control['kind']): void {
    this.commit([...this.list, newControl(kind)]);
  }

  private change(i: number, next: Control): void {
    const list = [...this.list];
    list[i] = next;
    this.commit(list);
  }

  private removeButton(i: number): HTMLElement {
    return h('td', {}, button('Remove', () => {
      this.removed = i;
      this.commit(this.list.filter((_, j) => j !== i));
    }, { 'aria-label': `Remove control ${i + 1}` }));
  }

  private row(control: Control, i: number): HTMLTableRowElement {
    const p = `controls[${i}]`;
    const r = this.register;
    if (!isRecord(control)) return h('tr', {}, malformedCell(p, 'a control', control, 6, r), this.removeButton(i));
    const trigger = triggerOf(control);
    const at: Record<Trigger, () => HTMLElement> = {
      altitude: () => numberCell(`${p}.at_altitude_m`, `Control ${i + 1} altitude`, 'altitude', control.at_altitude_m ?? 0, this.units, (v) => this.change(i, { ...control, at_altitude_m: v }), r, controlAltitudeRange_m),
      time: () => numberCell(`${p}.at_time_s`, `Control ${i + 1} time`, 'time', control.at_time_s ?? 0, this.units, (v) => this.change(i, { ...control, at_time_s: v }), r, [0, maxStopTime_s]),
      // The balloon's own sunset or sunrise: where the sun crosses the horizon seen from its altitude.
      // The first after release, or every one (each day's drop of a long flight).
      sun: () => choiceCell(`${p}.at_sun`, `Control ${i + 1} sun`, [['sunset', 'sunset'], ['sunrise', 'sunrise'], ['every sunset', 'each sunset'], ['every sunrise', 'each sunrise']], sunChoiceOf(control), (v) => this.change(i, withSunChoice(control, v as SunChoice)), r),
    };
    const when: Record<Trigger, () => HTMLElement> = {
      altitude: () => choiceCell(`${p}.when`, `Control ${i + 1} when`, [['ascending', 'rising'], ['descending', 'falling']], control.when ?? 'ascending', (v) => this.change(i, { ...control, when: v as Control['when'] }), r),
      time: () => h('td', {}, '—'),
      sun: () => numberCell(`${p}.delay_s`, `Control ${i + 1} delay after the sun`, 'time', control.delay_s ?? 0, this.units, (v) => this.change(i, { ...control, delay_s: v }), r, [0, control.every ? maxEverySunDelay_s : maxSunDelay_s]),
    };
    const cells: HTMLElement[] = [
      choiceCell(`${p}.kind`, `Control ${i + 1} action`, [['ballast', 'ballast'], ['valve', 'valve']], control.kind, (v) => this.change(i, rekind(control, v as Control['kind'])), r),
      choiceCell(`${p}.trigger`, `Control ${i + 1} trigger`, [['time', 'time'], ['altitude', 'altitude'], ['sun', 'sun']], trigger, (v) => this.change(i, retrigger(control, v as Trigger)), r),
      at[trigger](),
      when[trigger](),
    ];
    if (control.kind === 'ballast') {
      cells.push(
        numberCell(`${p}.mass_kg`, `Control ${i + 1} mass`, 'mass', control.mass_kg ?? 0, this.units, (v) => this.change(i, { ...control, mass_kg: v }), r, undefined,
          (w) => `above ${w.amount(0)} and at most the ballast on board, ${w.amount(this.ballast_kg)}`),
        numberCell(`${p}.rate_kgps`, `Control ${i + 1} rate`, 'mass_rate', control.rate_kgps ?? 0, this.units, (v) => this.change(i, { ...control, rate_kgps: v }), r, [0, 1000]),
      );
    } else {
      cells.push(
        numberCell(`${p}.duration_s`, `Control ${i + 1} duration`, 'time', control.duration_s ?? 0, this.units, (v) => this.change(i, { ...control, duration_s: v }), r, undefined,
          (w) => `above ${w.amount(0)} and at most ${w.amount(maxStopTime_s)}`),
        h('td', {}, '—'),
      );
    }
    cells.push(this.removeButton(i));
    return h('tr', {}, ...cells);
  }
}
