// Inputs inside table rows (controls, drag terms): a labelled cell whose
// input is named by its scenario path and commits a parsed SI value.
import { toDisplay, unit, type Quantity, type UnitSystem } from '../lib/units';
import { h, uniqueId } from './dom';
import type { AllowedWords, Field } from './fields';
import { formatInput } from './numbers';
import { describeValue } from './paths';
import { numberProblem, readInUnits, validityEvent } from './validity';

export interface Registered {
  field: Field;
  // None for an entry shown only as malformed (its error slot alone).
  input?: HTMLInputElement | HTMLSelectElement;
  error: HTMLElement;
  // The cells a message in this slot is about, marked invalid with it (a
  // drag term's message is about its exponents, which have their own cells).
  marks?: string[];
}
export type Register = (entry: Registered) => void;

// A number cell: label (visually hidden in tables: the header names it), input, error slot.
export function numberCell(
  path: string,
  label: string,
  quantity: Quantity,
  value: number,
  units: UnitSystem,
  commit: (si: number) => void,
  register: Register,
  // The core's allowed range in SI, for the page's message on a refused value.
  range?: readonly [number, number],
  // What is allowed, in words, where no fixed range says it (read when a value is refused).
  allowed?: (words: AllowedWords) => string | undefined,
): HTMLElement {
  const id = uniqueId('cell');
  const symbol = unit(quantity, units).symbol;
  const input = h('input', {
    id,
    name: path,
    type: 'text',
    inputmode: 'decimal',
    autocomplete: 'off',
    value: formatInput(toDisplay(quantity, value, units)),
    'aria-describedby': `${id}-error`,
  });
  const error = h('span', { class: 'field-error', 'data-error-for': path, id: `${id}-error`, role: 'alert' });
  input.addEventListener('change', () => {
    const read = readInUnits(input.value, quantity, units);
    const problem = read.kind === 'number' ? null : (numberProblem(read, { quantity, range, allowed }, units) ?? 'not a number');
    const wasRefused = error.dataset.source === 'page';
    if (problem !== null) {
      error.textContent = problem;
      error.dataset.source = 'page';
      input.setAttribute('aria-invalid', 'true');
      input.dispatchEvent(new CustomEvent(validityEvent, { bubbles: true }));
      return;
    }
    error.textContent = '';
    delete error.dataset.source;
    input.removeAttribute('aria-invalid');
    if (wasRefused) input.dispatchEvent(new CustomEvent(validityEvent, { bubbles: true }));
    if (read.kind === 'number') commit(read.value);
  });
  register({ field: { kind: 'number', path, label, quantity, range }, input, error });
  return h(
    'td',
    { class: 'field' },
    h('label', { for: id, class: 'sr-only' }, `${label}${symbol ? ` (${symbol})` : ''}`),
    input,
    error,
  );
}

export function choiceCell(
  path: string,
  label: string,
  options: readonly (readonly [value: string, text: string])[],
  value: string,
  commit: (value: string) => void,
  register: Register,
): HTMLElement {
  const id = uniqueId('cell');
  const select = h('select', { id, name: path });
  for (const [v, text] of options) select.append(h('option', { value: v }, text));
  select.value = value;
  select.addEventListener('change', () => commit(select.value));
  const error = h('span', { class: 'field-error', 'data-error-for': path, role: 'alert' });
  register({ field: { kind: 'choice', path, label, options: options.map(([v]) => v) }, input: select, error });
  return h('td', { class: 'field' }, h('label', { for: id, class: 'sr-only' }, label), select, error);
}

// An entry that is not what its list holds (null, a number, a list in a
// link or an uploaded file): said in place, with a slot for the core's
// message about it, so that the rest of the form still shows and the entry
// can be removed. Such an entry once threw and left a broken form.
export function malformedCell(path: string, what: string, value: unknown, colspan: number, register: Register): HTMLElement {
  const error = h('span', { class: 'field-error', 'data-error-for': path, role: 'alert' });
  register({ field: { kind: 'choice', path, label: path, options: [] }, error });
  return h('td', { class: 'field malformed', colspan }, h('span', {}, `${path} is not ${what} (it holds ${describeValue(value)})`), error);
}

// A slot for the core's messages about a whole row (a drag term), in a row
// of its own under it, across the table: empty, it takes no room.
export function rowErrorRow(path: string, label: string, colspan: number, marks: string[], register: Register): HTMLTableRowElement {
  const error = h('span', { class: 'field-error', 'data-error-for': path, role: 'alert' });
  register({ field: { kind: 'choice', path, label, options: [] }, error, marks });
  return h('tr', { class: 'row-error' }, h('td', { class: 'field', colspan }, error));
}

export function headerRow(...labels: string[]): HTMLTableRowElement {
  return h('tr', {}, ...labels.map((label) => h('th', { scope: 'col' }, label)));
}

// Where a row's inputs go when the table is drawn again: the same name, or
// another (a row above was removed), or nowhere (the row itself was removed).
export type Rename = (name: string) => string | null;

// After removing row `removed` of the list at `prefix` ("controls"): the rows
// below move up one.
export function afterRemoval(prefix: string, removed: number): Rename {
  return (name) => {
    const match = name.startsWith(`${prefix}[`) ? /^\[(\d+)\](.*)$/.exec(name.slice(prefix.length)) : null;
    if (!match) return name;
    const row = Number(match[1]);
    return row === removed ? null : `${prefix}[${row > removed ? row - 1 : row}]${match[2]}`;
  };
}

// Text the page refused in a cell drawn no more (by the cell's path), for the log.
export interface LostText {
  path: string;
  text: string;
}

// Re-renders inside root and gives the focus back to the input of the same
// name. A value the page refused keeps its text and is checked again, in the
// units now shown (a unit toggle, an edit of another cell, a row added or
// removed above it; it once went back to the old value without a word).
// Returned: the refused texts whose cell is drawn no more, though its row
// is (another drag model, a control's other trigger or action: they once
// went without a word); a removed row's go with it.
export function keepFocus(root: HTMLElement, render: () => void, rename: Rename = (name) => name): LostText[] {
  const active = document.activeElement;
  const name = active instanceof HTMLInputElement || active instanceof HTMLSelectElement ? active.name : '';
  const inside = active !== null && root.contains(active);
  const refused = new Map<string, LostText>();
  for (const slot of root.querySelectorAll<HTMLElement>('.field-error[data-source="page"]')) {
    const input = root.querySelector<HTMLInputElement>(`input[name="${CSS.escape(slot.dataset.errorFor ?? '')}"]`);
    const target = input && slot.textContent ? rename(input.name) : null;
    if (input && target) refused.set(target, { path: input.name, text: input.value });
  }
  render();
  const lost: LostText[] = [];
  for (const [path, was] of refused) {
    const input = root.querySelector<HTMLInputElement>(`input[name="${CSS.escape(path)}"]`);
    if (!input) {
      lost.push(was);
      continue;
    }
    input.value = was.text;
    input.dispatchEvent(new Event('change'));
  }
  const focus = name ? rename(name) : null;
  if (inside && focus) root.querySelector<HTMLElement>(`[name="${CSS.escape(focus)}"]`)?.focus();
  return lost;
}
