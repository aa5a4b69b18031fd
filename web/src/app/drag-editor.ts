// The drag model: constant CD, a power sum CD = sum c * Re^a * Fr^b * VB^c
// (a terms table) or the sphere curve.
import type { ScenarioDocument } from '../engine/types';
import { button, h, uniqueId } from './dom';
import { afterRemoval, headerRow, keepFocus, malformedCell, numberCell, rowErrorRow, type LostText, type Register } from './cells';
import type { Edit } from './form';
import { describeValue, getPath, isRecord } from './paths';

export interface DragTerm {
  coefficient: number;
  reynolds_exponent?: number;
  froude_exponent?: number;
  fractional_volume_exponent?: number;
}

export type DragModel =
  | { kind: 'constant'; drag_coefficient: number }
  | { kind: 'power_sum'; terms: DragTerm[]; title?: string }
  | { kind: 'sphere' };

const termKeys = ['coefficient', 'reynolds_exponent', 'froude_exponent', 'fractional_volume_exponent'] as const;
const termLabels = ['Coefficient', 'Re exponent', 'Fr exponent', 'VB exponent'];

export function dragOf(scenario: ScenarioDocument): DragModel {
  const drag = getPath(scenario, 'model.drag') as DragModel | undefined;
  return drag ? structuredClone(drag) : { kind: 'constant', drag_coefficient: 0.6 };
}

// The terms of a power sum as far as they are a list (a link or a file may hold anything there).
export function termsOf(drag: DragModel): DragTerm[] {
  return drag.kind === 'power_sum' && Array.isArray(drag.terms) ? drag.terms : [];
}

// The same drag as nearly as the other kind can carry it.
export function convertDrag(drag: DragModel, kind: DragModel['kind']): DragModel {
  const first: unknown = termsOf(drag)[0];
  const firstCoefficient = isRecord(first) && typeof first.coefficient === 'number' ? first.coefficient : 0.6;
  const level = drag.kind === 'constant' && typeof drag.drag_coefficient === 'number' ? drag.drag_coefficient : drag.kind === 'power_sum' ? firstCoefficient : 0.6;
  if (kind === 'constant') return { kind, drag_coefficient: level };
  if (kind === 'power_sum') return drag.kind === 'power_sum' && Array.isArray(drag.terms) ? drag : { kind, terms: [{ coefficient: level }] };
  return { kind: 'sphere' };
}

export class DragEditor {
  readonly element: HTMLElement;
  private readonly select: HTMLSelectElement;
  private readonly detail: HTMLElement;
  private drag: DragModel = { kind: 'constant', drag_coefficient: 0.6 };
  private rendered = '';
  // The term a Remove button took out, until the table is drawn without it.
  private removed: number | null = null;

  constructor(
    private readonly edit: Edit,
    private readonly register: Register,
  ) {
    const id = uniqueId('drag');
    this.select = h('select', { id, name: 'model.drag.kind' });
    for (const [value, text] of [['constant', 'constant CD'], ['power_sum', 'power sum of Re, Fr, VB'], ['sphere', 'sphere curve']])
      this.select.append(h('option', { value }, text));
    this.select.addEventListener('change', () => this.edit('model.drag', convertDrag(this.drag, this.select.value as DragModel['kind'])));
    const error = h('span', { class: 'field-error', 'data-error-for': 'model.drag.kind', role: 'alert' });
    this.register({ field: { kind: 'choice', path: 'model.drag.kind', label: 'Drag model', options: [] }, input: this.select, error });
    this.detail = h('div', { class: 'drag-detail' });
    this.element = h(
      'div',
      { class: 'subgroup' },
      h('div', { class: 'field' }, h('label', { for: id }, 'Drag model'), this.select, error),
      this.detail,
    );
  }

  // The refused texts whose cells it no longer draws (keepFocus).
  show(scenario: ScenarioDocument): LostText[] {
    this.drag = dragOf(scenario);
    const key = JSON.stringify(this.drag);
    if (key === this.rendered) return [];
    this.rendered = key;
    this.select.value = this.drag.kind;
    const removed = this.removed;
    this.removed = null;
    return keepFocus(this.detail, () => this.detail.replaceChildren(...this.render()), removed === null ? undefined : afterRemoval('model.drag.terms', removed));
  }

  private render(): HTMLElement[] {
    const drag = this.drag;
    // Not a model the page knows: said, and the menu above chooses one.
    const held: unknown = drag;
    if (!isRecord(held)) return [h('p', { class: 'hint malformed' }, `model.drag is not a drag model (it holds ${describeValue(held)}); choose one above.`)];
    if (held.kind !== 'sphere' && held.kind !== 'constant' && held.kind !== 'power_sum')
      return [h('p', { class: 'hint malformed' }, `model.drag.kind ${describeValue(held.kind)} is not a drag model this page knows; choose one above.`)];
    if (drag.kind === 'sphere') return [h('p', { class: 'hint' }, 'CD of a smooth sphere as a function of Re.')];
    if (drag.kind === 'constant') {
      const row = h('table', { class: 'rows' }, h('tbody', {}, h('tr', {}, h('th', { scope: 'row' }, 'CD'),
        numberCell('model.drag.drag_coefficient', 'Drag coefficient', 'dimensionless', drag.drag_coefficient, 'si', (v) => this.edit('model.drag', { kind: 'constant', drag_coefficient: v }), this.register, [0, 10]))));
      return [row];
    }
    const body = h('tbody');
    const terms = termsOf(drag);
    const removeTerm = (i: number) => button('Remove', () => {
      this.removed = i;
      this.setTerms(terms.filter((_, j) => j !== i));
    }, { 'aria-label': `Remove drag term ${i + 1}`, disabled: terms.length <= 1 });
    terms.forEach((term, i) => {
      if (!isRecord(term)) {
        body.append(h('tr', {}, malformedCell(`model.drag.terms[${i}]`, 'a drag term', term, termKeys.length, this.register), h('td', {}, removeTerm(i))));
        return;
      }
      const cells = termKeys.map((key, k) =>
        numberCell(`model.drag.terms[${i}].${key}`, `Term ${i + 1} ${termLabels[k]}`, 'dimensionless', term[key] ?? 0, 'si', (v) => this.setTerm(i, key, v), this.register, key === 'coefficient' ? [-1e6, 1e6] : undefined),
      );
      body.append(h('tr', {}, ...cells, h('td', {}, removeTerm(i))));
      // The core's message about the term as a whole (its drag must grow at
      // least as fast as the speed: 2 + a + 2b >= 1) under its row, with its
      // exponents marked; it once showed in the status and the summary alone.
      const exponents = [`model.drag.terms[${i}].reynolds_exponent`, `model.drag.terms[${i}].froude_exponent`];
      body.append(rowErrorRow(`model.drag.terms[${i}]`, `Drag term ${i + 1}`, termKeys.length, exponents, this.register));
    });
    const table = h('table', { class: 'rows' }, h('thead', {}, headerRow(...termLabels, '')), body);
    const notList = Array.isArray(drag.terms)
      ? []
      : [h('p', { class: 'hint malformed' }, `model.drag.terms is not a list of terms (it holds ${describeValue(drag.terms)}); Add term starts one.`)];
    // The core's message about the terms together (they sum to a negative CD somewhere), with the coefficients marked.
    const listError = h('span', { class: 'field-error', 'data-error-for': 'model.drag.terms', role: 'alert' });
    this.register({ field: { kind: 'choice', path: 'model.drag.terms', label: 'Drag terms', options: [] }, error: listError, marks: terms.map((_, i) => `model.drag.terms[${i}].coefficient`) });
    return [
      h('p', { class: 'hint' }, 'CD = Σ coefficient · Re^a · Fr^b · VB^c'),
      ...notList,
      // Its own sideways scroll, as the controls table has: at 390 px it once pushed the page wider, Remove off-screen.
      h('div', { class: 'scroll-x' }, table),
      h('div', { class: 'field' }, listError),
      h('div', { class: 'row-buttons' }, button('Add term', () => this.setTerms([...terms, { coefficient: 0.1 }]), { disabled: terms.length >= 20 })),
    ];
  }

  private setTerm(i: number, key: (typeof termKeys)[number], value: number): void {
    if (this.drag.kind !== 'power_sum') return;
    const terms = termsOf(this.drag).map((t) => (isRecord(t) ? { ...t } : t));
    terms[i][key] = value;
    this.setTerms(terms);
  }

  private setTerms(terms: DragTerm[]): void {
    const title = this.drag.kind === 'power_sum' ? this.drag.title : undefined;
    this.edit('model.drag', title ? { kind: 'power_sum', terms, title } : { kind: 'power_sum', terms });
  }
}
