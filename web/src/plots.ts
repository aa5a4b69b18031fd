// Charts with uPlot (small, canvas-based). A Chart keeps its uPlot instance
// and updates it in place (setData) while the series stay the same; it joins
// tables with different x values (model and measurement) into one, draws
// shaded spans under the series, follows its container's width and exports
// itself as PNG. Drag to zoom, double-click to reset, hover for the legend.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { safeRange } from './lib/ranges';

export interface Series {
  label: string;
  color: string;
  values: ArrayLike<number | null>;
  // Points only (a measurement), no line.
  points?: boolean;
  dash?: number[];
  // 'y' (left axis, default) or 'y2' (right axis).
  scale?: 'y' | 'y2';
}

// Series sharing one x array (sorted ascending).
export interface Table {
  x: ArrayLike<number>;
  series: Series[];
}

export interface Span {
  from: number;
  to: number;
  // 'exceedance' (default): where the model fails, in red; 'night': the
  // balloon's night, in a faint blue under everything else.
  kind?: 'exceedance' | 'night';
}

// A moment marked on the plot: a thin vertical line with a label at its top
// (a ballast drop, a valve opening).
export interface Mark {
  at: number;
  label: string;
}

export interface ChartSpec {
  xLabel: string;
  yLabel: string;
  y2Label?: string;
  logY?: boolean;
  // Compact x labels (2M, 4M) for large numbers.
  compactX?: boolean;
  tables: Table[];
  spans?: Span[];
  marks?: Mark[];
}

const height_px = 300;
const spanFill = 'rgba(200, 40, 40, 0.13)';
const nightFill = 'rgba(40, 60, 140, 0.08)';
const markColor = '#6b4e16';

function signature(spec: ChartSpec): string {
  const series = spec.tables.flatMap((t) => t.series.map((s) => `${s.label}|${s.scale ?? 'y'}|${s.points ? 1 : 0}`));
  return JSON.stringify([spec.xLabel, spec.yLabel, spec.y2Label ?? '', spec.logY ?? false, spec.compactX ?? false, series]);
}

function toArray(values: ArrayLike<number | null>): (number | null)[] {
  return Array.from(values, (v) => (v === null || Number.isFinite(v) ? v : null));
}

// One aligned data set: the union of the tables' x values, nulls where a
// table has no value.
export function joinTables(tables: Table[]): uPlot.AlignedData {
  const parts = tables.map((t) => [Array.from(t.x), ...t.series.map((s) => toArray(s.values))] as uPlot.AlignedData);
  if (parts.length === 1) return parts[0];
  return uPlot.join(parts);
}

export class Chart {
  private plot: uPlot | null = null;
  private key = '';
  private spans: Span[] = [];
  private marks: Mark[] = [];
  private readonly resize: ResizeObserver;
  private data: uPlot.AlignedData = [[]];

  constructor(
    private readonly container: HTMLElement,
    private readonly exportName: string,
  ) {
    this.resize = new ResizeObserver(() =>
      this.plot?.setSize({ width: this.width(), height: height_px }),
    );
    this.resize.observe(container);
  }

  // width_px: the container's width when the caller has read it (a board
  // reads all its charts' widths at once, in one layout, before drawing any).
  update(spec: ChartSpec, width_px?: number): void {
    this.spans = spec.spans ?? [];
    this.marks = spec.marks ?? [];
    this.data = joinTables(spec.tables);
    const key = signature(spec);
    if (this.plot && key === this.key) {
      this.plot.setData(this.data);
      return;
    }
    this.plot?.destroy();
    this.container.replaceChildren();
    this.key = key;
    this.plot = new uPlot(this.options(spec, width_px ?? this.width()), this.data, this.container);
  }

  clear(): void {
    this.plot?.destroy();
    this.plot = null;
    this.key = '';
    this.container.replaceChildren();
  }

  get drawn(): boolean {
    return this.plot !== null;
  }

  // The chart (axes, series, spans) as a PNG on a white background.
  toPNG(): string | null {
    if (!this.plot) return null;
    const source = this.plot.ctx.canvas;
    const canvas = document.createElement('canvas');
    canvas.width = source.width;
    canvas.height = source.height;
    const ctx = canvas.getContext('2d');
    if (!ctx) return null;
    ctx.fillStyle = '#ffffff';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.drawImage(source, 0, 0);
    return canvas.toDataURL('image/png');
  }

  downloadPNG(): void {
    const url = this.toPNG();
    if (url) download(url, `${this.exportName}.png`);
  }

  // The width a new plot takes (reading it lays the page out).
  width(): number {
    return Math.max(240, this.container.clientWidth || 800);
  }

  private options(spec: ChartSpec, width_px: number): uPlot.Options {
    const series: uPlot.Series[] = [{ label: spec.xLabel }];
    for (const table of spec.tables)
      for (const s of table.series)
        series.push({
          label: s.label,
          stroke: s.color,
          width: s.points ? 1 : 2,
          dash: s.dash,
          scale: s.scale ?? 'y',
          spanGaps: !s.points,
          paths: s.points ? () => null : undefined,
          points: s.points ? { show: true, size: 3, width: 0, fill: s.color, stroke: s.color } : { show: false },
          value: (_u, v) => (v === null || v === undefined ? '–' : formatNumber(v)),
        });
    const compact = new Intl.NumberFormat('en', { notation: 'compact', maximumSignificantDigits: 3 });
    const xAxis: uPlot.Axis = spec.compactX ? { label: spec.xLabel, space: 50, values: (_u, splits) => splits.map((v) => compact.format(v)) } : { label: spec.xLabel };
    const axes: uPlot.Axis[] = [xAxis, { label: spec.yLabel, scale: 'y', size: 64 }];
    const scales: uPlot.Scales = {
      x: { time: false, range: xRange },
      y: spec.logY ? { distr: 3, range: logRange } : { range: yRange },
    };
    if (spec.y2Label) {
      axes.push({ label: spec.y2Label, scale: 'y2', side: 1, grid: { show: false }, size: 64 });
      scales.y2 = { range: yRange };
    }
    return {
      width: width_px,
      height: height_px,
      scales,
      axes,
      series,
      cursor: { drag: { x: true, y: false } },
      hooks: { drawClear: [(u) => this.drawSpans(u)], draw: [(u) => this.drawMarks(u)] },
    };
  }

  // Over the series, so that a mark in a dense stretch stays visible; its
  // label beside it at the top, stepped down when it would run into the last.
  private drawMarks(u: uPlot): void {
    if (!this.marks.length) return;
    const { ctx, bbox } = u;
    const px = devicePixelRatio || 1;
    ctx.save();
    ctx.strokeStyle = markColor;
    ctx.fillStyle = markColor;
    ctx.lineWidth = px;
    ctx.setLineDash([4 * px, 3 * px]);
    ctx.font = `${11 * px}px system-ui, sans-serif`;
    ctx.textBaseline = 'top';
    ctx.textAlign = 'left';  // uPlot's axes leave theirs set
    let lastEnd = -Infinity;
    let row = 0;
    for (const mark of [...this.marks].sort((a, b) => a.at - b.at)) {
      const x = u.valToPos(mark.at, 'x', true);
      if (!(x >= bbox.left && x <= bbox.left + bbox.width)) continue;
      ctx.beginPath();
      ctx.moveTo(x, bbox.top);
      ctx.lineTo(x, bbox.top + bbox.height);
      ctx.stroke();
      const width = ctx.measureText(mark.label).width;
      const left = x + 3 * px + width > bbox.left + bbox.width ? x - 3 * px - width : x + 3 * px;
      row = left < lastEnd ? (row + 1) % 4 : 0;
      ctx.fillText(mark.label, left, bbox.top + (2 + 13 * row) * px);
      lastEnd = left + width + 4 * px;
    }
    ctx.restore();
  }

  private drawSpans(u: uPlot): void {
    if (!this.spans.length) return;
    const { ctx, bbox } = u;
    ctx.save();
    const nightFirst = [...this.spans].sort((a, b) => Number(b.kind === 'night') - Number(a.kind === 'night'));
    for (const span of nightFirst) {
      ctx.fillStyle = span.kind === 'night' ? nightFill : spanFill;
      const left = u.valToPos(span.from, 'x', true);
      const right = u.valToPos(span.to, 'x', true);
      const x0 = Math.max(bbox.left, Math.min(left, right));
      const x1 = Math.min(bbox.left + bbox.width, Math.max(left, right));
      if (x1 > x0) ctx.fillRect(x0, bbox.top, Math.max(1, x1 - x0), bbox.height);
    }
    ctx.restore();
  }
}

// Scale ranges: uPlot's own, except where the data is flat or missing
// (a flight that lands at release, a constant series), where uPlot's tick
// loop would never end (lib/ranges.ts).
type MinMax = [number | null, number | null];
const none: MinMax = [null, null];
function guarded(min: number | null, max: number | null, log: boolean, otherwise: () => MinMax): MinMax {
  const safe = safeRange(min, max, log);
  if (safe === 'default') return otherwise();
  return safe ?? none;
}
const xRange = (_u: uPlot, min: number | null, max: number | null): MinMax => guarded(min, max, false, () => [min, max]);
const yRange = (_u: uPlot, min: number | null, max: number | null): MinMax =>
  guarded(min, max, false, () => uPlot.rangeNum(min as number, max as number, 0.1, true));
const logRange = (_u: uPlot, min: number | null, max: number | null): MinMax =>
  guarded(min, max, true, () => uPlot.rangeLog(min as number, max as number, 10, false));

export function formatNumber(v: number): string {
  const a = Math.abs(v);
  if (a !== 0 && (a >= 1e6 || a < 1e-3)) return v.toExponential(3);
  return Number(v.toPrecision(5)).toString();
}

export function download(url: string, fileName: string): void {
  const link = document.createElement('a');
  link.href = url;
  link.download = fileName;
  document.body.append(link);
  link.click();
  link.remove();
}
