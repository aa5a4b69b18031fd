// Number parsing and formatting of input values (pure).

// A user-typed number: accepts "1e3", " 12.5 ", "-3"; null when it is not one.
export function parseNumber(text: string): number | null {
  const trimmed = text.trim();
  if (trimmed === '' || !/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(trimmed)) return null;
  const value = Number(trimmed);
  return Number.isFinite(value) ? value : null;
}

// What a typed value is: a finite number, nothing, a number too large for
// the page (1e400, Infinity: "out of range"), or not a number at all.
export type ReadNumber = { kind: 'number'; value: number } | { kind: 'empty' } | { kind: 'out_of_range'; negative: boolean } | { kind: 'not_a_number' };

export function readNumber(text: string): ReadNumber {
  const trimmed = text.trim();
  if (trimmed === '') return { kind: 'empty' };
  const value = parseNumber(trimmed);
  if (value !== null) return { kind: 'number', value };
  if (/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(trimmed) || /^[-+]?(inf|infinity|∞)$/i.test(trimmed))
    return { kind: 'out_of_range', negative: trimmed.startsWith('-') };
  return { kind: 'not_a_number' };
}

// Enough digits to round-trip what a person typed, without float noise.
export function formatInput(value: number): string {
  if (!Number.isFinite(value)) return '';
  if (value === 0) return '0';
  const a = Math.abs(value);
  if (a >= 1e9 || a < 1e-6) return value.toExponential(6).replace(/\.?0+e/, 'e');
  return String(Number(value.toPrecision(8)));
}

export function fixed(value: number | null | undefined, digits: number): string {
  return value === null || value === undefined || !Number.isFinite(value) ? '–' : value.toFixed(digits);
}

// A fitted value and its standard error as a measurement is written, by the
// core's rule (format_with_error): the error to two significant digits and the
// value to the same decimal place ("1.964 ± 0.019", "-1975 ± 21",
// "6020 ± 130"). An error that is not positive and finite, or outside
// 1e-9..1e6, leaves the value to five significant digits and the error to two
// ("5.0e+8").
export function formatWithError(value: number, sigma: number): { value: string; error: string } {
  if (!Number.isFinite(value) || !Number.isFinite(sigma) || !(sigma >= 1e-9 && sigma < 1e6) || !(Math.abs(value) < 1e12))
    return {
      value: String(Number(value.toPrecision(5))),
      error: Math.abs(sigma) >= 1e6 || (sigma !== 0 && Math.abs(sigma) < 1e-3) ? sigma.toExponential(1) : String(Number(sigma.toPrecision(2))),
    };
  let decimals = 1 - Math.floor(Math.log10(sigma));
  if (Math.round(sigma * 10 ** decimals) >= 100) decimals -= 1;
  let shown: string;
  let error: string;
  if (decimals >= 0) {
    shown = value.toFixed(decimals);
    error = sigma.toFixed(decimals);
  } else {
    const step = 10 ** -decimals;
    shown = (Math.round(value / step) * step).toFixed(0);
    error = (Math.round(sigma / step) * step).toFixed(0);
  }
  // A value that rounds to zero is "0.00", not "-0.00".
  if (/^-[0.]+$/.test(shown)) shown = shown.slice(1);
  return { value: shown, error };
}

// A flight time in words: hours to two decimals, or seconds under 0.1 h (a
// flight that stopped 12 s after release once read "after 0.00 h").
export function flightTime(time_s: number): string {
  return Math.abs(time_s) < 360 ? `${Math.round(time_s)} s` : `${(time_s / 3600).toFixed(2)} h`;
}
