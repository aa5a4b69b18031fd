// Axis ranges that are safe for uPlot (pure). uPlot splits an axis into
// ticks by stepping from min to max; a range of zero width, or one so narrow
// that a step no longer moves a float (1260 to 1260.0000000000002 m), makes
// that loop run until the array overflows. A flight that lands at release
// gives such data (one row, a constant altitude), and so can any constant
// series. Such a range is widened here; null means "use uPlot's own range".

/** Relative width below which a range counts as flat. */
export const FLAT_RELATIVE = 1e-9;

function finite(v: number | null | undefined): v is number {
  return typeof v === 'number' && Number.isFinite(v);
}

/** True when [min, max] is too narrow (or not finite) to be split into ticks. */
export function isFlatRange(min: number | null | undefined, max: number | null | undefined): boolean {
  if (!finite(min) || !finite(max)) return true;
  const scale = Math.max(Math.abs(min), Math.abs(max));
  return !(max - min > FLAT_RELATIVE * scale) || max - min < 1e-300;
}

/** A range around a flat (or missing) one: null when the data has no value
 *  at all (uPlot leaves such a scale empty), otherwise about 10 % of the value
 *  either side (1 either side of zero; a decade either side on a log axis). */
export function flatRange(min: number | null | undefined, max: number | null | undefined, log = false): [number, number] | null {
  const values = [min, max].filter(finite);
  if (values.length === 0) return null;
  const v = (Math.min(...values) + Math.max(...values)) / 2;
  if (log) return v > 0 ? [v / 10, v * 10] : [1, 10];
  const pad = v === 0 ? 1 : Math.abs(v) * 0.1;
  return [v - pad, v + pad];
}

/** The range for an axis: a widened one when the data is flat or missing,
 *  null when uPlot's own range may be used. `log` also refuses values <= 0. */
export function safeRange(min: number | null | undefined, max: number | null | undefined, log = false): [number, number] | null | 'default' {
  if (log && finite(min) && finite(max) && min > 0 && max > 0) {
    // A log range rounds out to whole decades: flat only when both sit on one power of ten.
    return isFlatRange(min, max) || Math.floor(Math.log10(min)) === Math.ceil(Math.log10(max)) ? flatRange(min, max, true) : 'default';
  }
  if (log) return finite(min) || finite(max) ? [1, 10] : null;
  return isFlatRange(min, max) ? flatRange(min, max) : 'default';
}
