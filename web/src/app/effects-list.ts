// model.effects: the catalog effects switched on in the model. Each shows
// its parameters as inputs and a remove button; a menu of the catalog adds
// one at its nominal values (no change until a parameter is edited).
import type { AppliedEffect, CatalogEffect, ScenarioDocument } from '../engine/types';
import { button, h, uniqueId } from './dom';
import { afterRemoval, keepFocus, numberCell, type LostText, type Register } from './cells';
import { formatInput } from './numbers';
import type { Edit } from './form';
import { describeValue, getPath, isRecord } from './paths';

export function effectsOf(scenario: ScenarioDocument): AppliedEffect[] {
  const list = getPath(scenario, 'model.effects');
  return Array.isArray(list) ? (structuredClone(list) as AppliedEffect[]) : [];
}

// The catalog entry as an effect at its nominal parameter values.
export function nominalEffect(entry: CatalogEffect): AppliedEffect {
  return { id: entry.id, params: Object.fromEntries(entry.params.map((p) => [p.name, p.nominal])) };
}

export class EffectsList {
  readonly element: HTMLElement;
  private readonly list: HTMLUListElement;
  private readonly menu: HTMLSelectElement;
  private catalog: CatalogEffect[] = [];
  private effects: AppliedEffect[] = [];
  private scenario: ScenarioDocument | null = null;
  // The catalog for a scenario (its nominal values are that scenario's), or null when it cannot be had.
  catalogFor: ((scenario: ScenarioDocument) => Promise<CatalogEffect[] | null>) | null = null;
  private rendered = '';
  // The effect a Remove button took out, until the list is drawn without it.
  private removed: number | null = null;

  constructor(
    private readonly edit: Edit,
    private readonly register: Register,
  ) {
    this.list = h('ul', { class: 'effects-list', 'data-testid': 'model-effects' });
    const id = uniqueId('catalog');
    this.menu = h('select', { id, name: 'effect_catalog', 'data-testid': 'effect-catalog' });
    // The nominal values come from the catalog for the scenario shown: two
    // effects' nominals are the scenario's own readings (venting_energy,
    // reflected_solar_at_night), so the default scenario's would change the flight.
    const add = button('Add effect', async () => {
      const id = this.menu.value;
      const scenario = this.scenario;
      const catalog = (scenario && this.catalogFor ? await this.catalogFor(scenario) : null) ?? this.catalog;
      if (scenario !== this.scenario) return; // the scenario changed meanwhile: nothing is added to another one
      const entry = catalog.find((e) => e.id === id);
      if (entry) this.edit('model.effects', [...this.effects, nominalEffect(entry)]);
    });
    this.element = h(
      'div',
      { class: 'subgroup' },
      h('h3', {}, 'Effects in the model'),
      this.list,
      h('div', { class: 'field' }, h('label', { for: id }, 'Catalog'), this.menu),
      h('div', { class: 'row-buttons' }, add),
    );
  }

  // The menu, and the titles of the effects shown, in place: drawing the
  // list again here threw away the core's message under a cell (the catalog
  // arrives after the first run; QA: a link's refused flow_work_factor = 5
  // was said in the status only, its cell not aria-invalid).
  setCatalog(catalog: CatalogEffect[]): void {
    this.catalog = catalog;
    this.menu.replaceChildren(...catalog.map((e) => h('option', { value: e.id, title: e.physics }, `${e.title} (${e.id})`)));
    for (const title of this.list.querySelectorAll<HTMLElement>('[data-effect-title]')) {
      const entry = catalog.find((e) => e.id === title.dataset.effectTitle);
      if (entry) title.textContent = entry.title;
    }
  }

  // The refused texts whose cells it no longer draws (keepFocus).
  show(scenario: ScenarioDocument): LostText[] {
    this.scenario = scenario;
    this.effects = effectsOf(scenario);
    const key = JSON.stringify(this.effects);
    if (key === this.rendered) return [];
    this.rendered = key;
    const removed = this.removed;
    this.removed = null;
    return keepFocus(this.list, () => this.render(), removed === null ? undefined : afterRemoval('model.effects', removed));
  }

  // A parameter's range in the catalog for the scenario shown, in its unit
  // (QA: an unreadable value was told only "enter a finite number").
  private allowedParam(id: unknown, name: string): string | undefined {
    const p = this.catalog.find((e) => e.id === id)?.params.find((q) => q.name === name);
    if (!p) return undefined;
    const unit = p.unit ? ` ${p.unit}` : '';
    return `from ${formatInput(p.lower)}${unit} to ${formatInput(p.upper)}${unit} (${p.meaning})`;
  }

  private render(): void {
    if (!this.effects.length) {
      this.list.replaceChildren(h('li', { class: 'empty' }, 'none: add one from the catalog or the diagnosis'));
      return;
    }
    const remove = (i: number, name: string) => button('Remove', () => {
      this.removed = i;
      this.edit('model.effects', this.effects.filter((_, j) => j !== i));
    }, { 'aria-label': `Remove effect ${name}` });
    this.list.replaceChildren(
      ...this.effects.map((effect, i) => {
        // Not an effect (null, a number in a link or a file): said, with its slot for the core's message, and removable.
        if (!isRecord(effect)) {
          const path = `model.effects[${i}]`;
          const error = h('span', { class: 'field-error', 'data-error-for': path, role: 'alert' });
          this.register({ field: { kind: 'choice', path, label: path, options: [] }, error });
          return h('li', { class: 'malformed' }, h('div', { class: 'effect-head' }, h('span', {}, `${path} is not an effect (it holds ${describeValue(effect)})`), remove(i, String(i + 1))), error);
        }
        const id = String(effect.id);
        const title = this.catalog.find((e) => e.id === effect.id)?.title ?? id;
        const params = Object.entries(isRecord(effect.params) ? effect.params : {}).map(([name, value]) =>
          h('tr', {}, h('th', { scope: 'row' }, name), numberCell(`model.effects[${i}].params.${name}`, `${effect.id} ${name}`, 'dimensionless', value, 'si', (v) => this.setParam(i, name, v), this.register, undefined, () => this.allowedParam(effect.id, name))),
        );
        return h(
          'li',
          { 'data-effect-id': id },
          h('div', { class: 'effect-head' }, h('span', { 'data-effect-title': id }, title), h('code', {}, id), remove(i, id)),
          h('table', { class: 'rows' }, h('tbody', {}, ...params)),
        );
      }),
    );
  }

  private setParam(i: number, name: string, value: number): void {
    const effects = this.effects.map((e) => (isRecord(e) ? { ...e, params: { ...(isRecord(e.params) ? e.params : {}) } } : e));
    const target = effects[i];
    if (!isRecord(target)) return;
    target.params = { ...target.params, [name]: value };
    this.edit('model.effects', effects);
  }
}
