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
