// The page's own refusals of typed values (pure apart from the event name):
// "not a number", "empty", or "out of range" for a number beyond what a
// number can hold (1e400, Infinity), each saying what the field takes.
import { unit, type UnitSystem } from '../lib/units';
import type { NumberField } from './fields';
import { formatInput, type ReadNumber } from './numbers';

// The event an input (the form's own or a table cell) sends when the page
// starts or stops refusing its value.
export const validityEvent = 'ascent-validity';

// Why a typed number is refused: "not a number", or "out of range" for one
// beyond what a number can hold (1e400, Infinity), with the range the core
// accepts when the field knows it.
export function numberProblem(read: ReadNumber, field: Pick<NumberField, 'quantity' | 'range' | 'allowed'>, units: UnitSystem): string | null {
  const allowed = () => {
    if (!field.range) return field.allowed ? `a number: ${field.allowed}` : 'a finite number';
    const u = unit(field.quantity, units);
    const [lo, hi] = field.range.map((v) => formatInput(u.toDisplay(v)));
    return `a number between ${lo} and ${hi}${u.symbol ? ` ${u.symbol}` : ''}`;
  };
  if (read.kind === 'not_a_number') return `not a number: enter ${allowed()}`;
  if (read.kind === 'empty') return `empty: enter ${allowed()}`;
  if (read.kind === 'out_of_range') return `out of range: ${read.negative ? 'below' : 'beyond'} the allowed range; enter ${allowed()}`;
  return null;
}

