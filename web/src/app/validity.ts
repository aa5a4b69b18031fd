// The page's own refusals of typed values (pure apart from the event name):
// "not a number", "empty", or "out of range" for a number beyond what a
// number can hold (1e400, Infinity), each saying what the field takes.
import { fromDisplay, unit, type Quantity, type UnitSystem } from '../lib/units';
import type { AllowedWords, NumberField } from './fields';
import { formatInput, readNumber, type ReadNumber } from './numbers';

// The event an input (the form's own or a table cell) sends when the page
// starts or stops refusing its value.
export const validityEvent = 'ascent-validity';

// A typed number in the units shown, read as its SI value. One whose
// conversion is not a finite number is out of range, as 1e400 is (QA: 1e308
// hPa, 1e310 Pa, became Infinity, which the scenario's JSON writes as null:
// the flight ran with the pressure from the atmosphere without a word, and
// the share link carried launch.pressure_Pa: null).
export function readInUnits(text: string, quantity: Quantity, units: UnitSystem): ReadNumber {
  const read = readNumber(text);
  if (read.kind !== 'number') return read;
  const si = fromDisplay(quantity, read.value, units);
  return Number.isFinite(si) ? { kind: 'number', value: si } : { kind: 'out_of_range', negative: read.value < 0 };
}

// Why a typed number is refused: "not a number", or "out of range" for one
// beyond what a number can hold (1e400, Infinity; 1e308 hPa in Pa), with
// what the core accepts when the field knows it.
export function numberProblem(read: ReadNumber, field: Pick<NumberField, 'quantity' | 'range' | 'allowed' | 'empty'>, units: UnitSystem): string | null {
  const u = unit(field.quantity, units);
  const symbol = u.symbol ? ` ${u.symbol}` : '';
  const shown = (si: number) => formatInput(u.toDisplay(si));
  const words: AllowedWords = { amount: (si) => `${shown(si)}${symbol}`, span: (lo, hi) => `${shown(lo)} to ${shown(hi)}${symbol}` };
  const orEmpty = field.empty ? `, or nothing for ${field.empty}` : '';
  const allowed = () => {
    if (!field.range) {
      const text = field.allowed?.(words);
      return text ? `a number: ${text}${orEmpty}` : `a finite number${orEmpty}`;
    }
    const [lo, hi] = field.range.map(shown);
    return `a number between ${lo} and ${hi}${symbol}${orEmpty}`;
  };
  if (read.kind === 'not_a_number') return `not a number: enter ${allowed()}`;
  if (read.kind === 'empty') return `empty: enter ${allowed()}`;
  if (read.kind === 'out_of_range') return `out of range: ${read.negative ? 'below' : 'beyond'} the allowed range; enter ${allowed()}`;
  return null;
}
