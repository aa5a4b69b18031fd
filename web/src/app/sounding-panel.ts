// The sounding panel: upload or paste a sounding, see its temperature
// against height next to the 1962 standard atmosphere, the lines that were
// skipped, and go back to the standard atmosphere.
import type { ScenarioDocument } from '../engine/types';
import { parseSounding, type Sounding } from '../lib/sounding';
import { notASoundingReason } from '../lib/upload';
import type { UnitSystem } from '../lib/units';
import { soundingChart } from './charts';
import { figureChart } from './plots-board';
import { byTestId, h } from './dom';
import { getPath } from './paths';

export interface SoundingActions {
  // Puts the sounding into the scenario; the lines for the upload log.
  useSounding(sounding: Sounding, warnings: string[]): string[];
  standardAtmosphere(): void;
  problem(message: string): void;
}

// The scenario's levels as [geopotential m, K] pairs (none for the standard atmosphere).
export function scenarioLevels(scenario: ScenarioDocument): [number, number][] {
  const levels = getPath(scenario, 'atmosphere.levels');
  if (getPath(scenario, 'atmosphere.kind') !== 'sounding' || !Array.isArray(levels)) return [];
  return levels.filter((l): l is [number, number] => Array.isArray(l) && l.length >= 2 && l.every((v) => typeof v === 'number'));
}

export class SoundingPanel {
  private readonly chart = figureChart('sounding-plot');
  private readonly warnings = byTestId('sounding-warnings');
  private readonly source = byTestId('sounding-source');
  private readonly paste = byTestId<HTMLTextAreaElement>('sounding-paste');
  // What the reader said about the last sounding read, listed while the
  // scenario's atmosphere is the one it became (`atmosphere`: null until it
  // is shown; undefined for a sounding that was not read, always listed).
  private parsed: { messages: string[]; atmosphere?: string | null } | null = null;
  // The core's refusal of the atmosphere in the last run, until a run takes it.
  // It once replaced the reader's warnings, and stayed after the field was fixed.
  private core: string | null = null;
  // The last file or paste that was not read: listed before the warnings of
  // the sounding still in use (it once replaced them).
  private refused: string | null = null;
  private atmosphere = '';

  constructor(private readonly actions: SoundingActions) {
    const upload = byTestId<HTMLInputElement>('sounding-upload');
    upload.addEventListener('change', async () => {
      const file = upload.files?.[0];
      if (file) this.read(await file.text(), file.name);
      upload.value = '';
    });
    byTestId('sounding-use').addEventListener('click', () => this.read(this.paste.value, undefined));
    byTestId('standard-atmosphere').addEventListener('click', () => {
      this.parsed = null;
      this.core = null;
      this.refused = null;
      this.render();
      actions.standardAtmosphere();
    });
  }

  // Parses text as a sounding and hands it on; lists the skipped lines.
  // Gives the upload log's lines (an error when it was not read).
  read(text: string, fileName: string | undefined): { ok: boolean; lines: string[] } {
    const parsed = parseSounding(text, fileName);
    if (!parsed.ok) {
      // Another slot's file, or an empty one, says so, and which slot takes it.
      const reason = notASoundingReason(fileName ?? '', text) ?? parsed.error.message;
      const line = `${fileName ? `${fileName}: ` : ''}the sounding was not read: ${reason}`;
      this.refused = `${line}; the atmosphere in use is kept`;
      this.render();
      this.actions.problem(line);
      return { ok: false, lines: [line] };
    }
    const warnings = parsed.warnings.map((w) => w.message);
    // A new atmosphere: the core's word on the one before goes, and the next run says its own.
    this.parsed = { messages: warnings, atmosphere: null };
    this.core = null;
    this.refused = null;
    this.render();
    return { ok: true, lines: this.actions.useSounding(parsed.sounding, warnings) };
  }

  // The core's refusal of the atmosphere in the last run (where = atmosphere…), or null once a run takes it.
  coreError(message: string | null): void {
    this.core = message;
    this.render();
  }

  // A file not read, the reader's warnings on the sounding in use, then the core's refusal of it.
  private render(): void {
    const read = this.parsed && (this.parsed.atmosphere === undefined || this.parsed.atmosphere === this.atmosphere) ? this.parsed.messages : [];
    const messages = [...(this.refused ? [this.refused] : []), ...read, ...(this.core ? [this.core] : [])];
    this.warnings.replaceChildren(...messages.slice(0, 50).map((m) => h('li', {}, m)));
    if (messages.length > 50) this.warnings.append(h('li', {}, `… and ${messages.length - 50} more`));
  }

  show(scenario: ScenarioDocument, units: UnitSystem): void {
    this.atmosphere = JSON.stringify(getPath(scenario, 'atmosphere') ?? null);
    if (this.parsed?.atmosphere === null) this.parsed.atmosphere = this.atmosphere;
    this.render();
    const levels = scenarioLevels(scenario);
    const src = getPath(scenario, 'atmosphere.source');
    this.source.textContent = levels.length
      ? `Sounding: ${typeof src === 'string' && src ? src : 'uploaded'} (${levels.length} levels)`
      : 'U.S. Standard Atmosphere 1962';
    this.chart.update(soundingChart(levels, units));
  }
}
