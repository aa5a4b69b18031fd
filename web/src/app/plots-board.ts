// The trajectory charts of the page, each with a PNG button, and the
// trajectory CSV download; updated in place after every run.
import type { SimulationSuccess } from '../generated/ascent.mjs';
import type { UnitSystem } from '../lib/units';
import { Chart, download, type ChartSpec } from '../plots';
import { byTestId } from './dom';
import * as charts from './charts';

type Builder = (run: SimulationSuccess, units: UnitSystem, overlay: charts.Overlay) => ChartSpec | null;

const builders: [testid: string, build: Builder][] = [
  ['altitude-plot', (r, u, o) => charts.altitudeChart(r, u, o)],
  ['residual-plot', (_r, u, o) => (o.comparison ? charts.residualChart(o.comparison, u) : null)],
  ['rate-plot', (r, u, o) => charts.rateChart(r, u, o.comparison)],
  ['rate-altitude-plot', (r, u) => charts.rateVsAltitudeChart(r, u)],
  ['temperature-plot', (r, u, o) => charts.temperatureChart(r, u, o.measured)],
  ['superheat-plot', (r, u, o) => charts.superheatChart(r, u, o.comparison)],
  ['volume-plot', (r, u) => charts.volumeChart(r, u)],
  ['drag-plot', (r) => charts.dragChart(r)],
  ['reynolds-plot', (r) => charts.reynoldsChart(r)],
  ['heat-plot', (r, u) => charts.heatChart(r, u)],
];

// The chart in the figure around data-testid, its PNG button wired.
export function figureChart(testid: string): Chart {
  const container = byTestId(testid);
  const chart = new Chart(container, testid.replace('-plot', ''));
  container.closest('figure')?.querySelector('.png')?.addEventListener('click', () => chart.downloadPNG());
  return chart;
}

export class PlotsBoard {
  private readonly charts = new Map<string, Chart>();
  private run: SimulationSuccess | null = null;
  private units: UnitSystem = 'si';

  constructor() {
    for (const [testid] of builders) {
      this.charts.set(testid, figureChart(testid));
    }
    byTestId('download-csv').addEventListener('click', () => {
      if (!this.run) return;
      // In the units shown: the CLI's columns in SI, named by their imperial units otherwise.
      const blob = new Blob([charts.trajectoryCsv(this.run, this.units)], { type: 'text/csv' });
      const url = URL.createObjectURL(blob);
      download(url, this.units === 'si' ? 'trajectory.csv' : 'trajectory-imperial.csv');
      setTimeout(() => URL.revokeObjectURL(url), 1000);
    });
  }

  draw(run: SimulationSuccess, units: UnitSystem, overlay: charts.Overlay): void {
    this.run = run;
    this.units = units;
    const note = charts.modelEndNote(run, overlay.comparison);
    const altitudeNote = byTestId('altitude-note');
    altitudeNote.textContent = note ?? '';
    altitudeNote.hidden = note === null;
    // Shown or hidden first, then every width read (one layout), then drawn:
    // a width read after a chart was drawn laid the page out again, once per chart.
    const planned = builders.map(([testid, build]) => ({ chart: this.charts.get(testid), spec: build(run, units, overlay), figure: byTestId(testid).closest('figure') }));
    for (const { chart, spec, figure } of planned) {
      if (figure instanceof HTMLElement) figure.hidden = spec === null;
      if (!spec) chart?.clear();
    }
    const widths = planned.map(({ chart, spec }) => (chart && spec ? chart.width() : 0));
    planned.forEach(({ chart, spec }, k) => {
      if (chart && spec) chart.update(spec, widths[k]);
    });
  }
}
