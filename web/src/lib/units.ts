// Display units: values are SI inside the app; the page shows them in SI or imperial units.

export type UnitSystem = 'si' | 'imperial';
export type Quantity =
  | 'altitude' | 'length' | 'area' | 'volume' | 'mass' | 'thickness' | 'temperature' | 'temperature_difference'
  | 'pressure' | 'ascent_rate' | 'wind_speed' | 'mass_rate' | 'volume_rate' | 'time' | 'angle' | 'fraction'
  | 'dimensionless' | 'heat_rate' | 'density';

export interface UnitInfo {
  symbol: string;
  toDisplay: (si: number) => number;
  fromDisplay: (shown: number) => number;
  decimals: number;
}

/** Exact conversion factors. */
export const M_PER_FT = 0.3048;
export const KG_PER_LB = 0.45359237;
export const MPS_PER_KNOT = 1852 / 3600;
export const M_PER_MIL = 25.4e-6;
export const PA_PER_HPA = 100;
export const ZERO_CELSIUS_K = 273.15;

/** A unit shown as si / factor (factor = SI amount of one display unit). */
function scaled(symbol: string, factor: number, decimals: number): UnitInfo {
  return { symbol, toDisplay: (si) => si / factor, fromDisplay: (shown) => shown * factor, decimals };
}

const identity = (symbol: string, decimals: number): UnitInfo => scaled(symbol, 1, decimals);

const fahrenheit: UnitInfo = {
  symbol: '°F',
  toDisplay: (kelvin) => (kelvin - ZERO_CELSIUS_K) * 1.8 + 32,
  fromDisplay: (f) => (f - 32) / 1.8 + ZERO_CELSIUS_K,
  decimals: 1,
};

const UNITS: Record<UnitSystem, Record<Quantity, UnitInfo>> = {
  si: {
    altitude: identity('m', 0),
    length: identity('m', 2),
    area: identity('m²', 1),
    volume: identity('m³', 1),
    mass: identity('kg', 2),
    thickness: scaled('µm', 1e-6, 1),
    temperature: identity('K', 2),
    temperature_difference: identity('K', 2),
    pressure: scaled('hPa', PA_PER_HPA, 2),
    ascent_rate: identity('m/s', 2),
    wind_speed: identity('m/s', 1),
    mass_rate: identity('kg/s', 4),
    volume_rate: identity('m³/s', 3),
    time: identity('s', 0),
    angle: identity('°', 4),
    fraction: identity('', 3),
    dimensionless: identity('', 3),
    heat_rate: identity('W', 1),
    density: identity('kg/m³', 4),
  },
  imperial: {
    altitude: scaled('ft', M_PER_FT, 0),
    length: scaled('ft', M_PER_FT, 2),
    area: scaled('ft²', M_PER_FT ** 2, 0),
    volume: scaled('ft³', M_PER_FT ** 3, 0),
    mass: scaled('lb', KG_PER_LB, 2),
    thickness: scaled('mil', M_PER_MIL, 2),
    temperature: fahrenheit,
    temperature_difference: scaled('°F', 1 / 1.8, 2),
    pressure: scaled('mb', PA_PER_HPA, 2),
    ascent_rate: scaled('ft/min', M_PER_FT / 60, 0),
    wind_speed: scaled('kt', MPS_PER_KNOT, 1),
    mass_rate: scaled('lb/s', KG_PER_LB, 4),
    volume_rate: scaled('ft³/s', M_PER_FT ** 3, 2),
    time: identity('s', 0),
    angle: identity('°', 4),
    fraction: identity('', 3),
    dimensionless: identity('', 3),
    heat_rate: identity('W', 1),
    density: scaled('lb/ft³', KG_PER_LB / M_PER_FT ** 3, 5),
  },
};

export const QUANTITIES = Object.keys(UNITS.si) as Quantity[];

export function unit(q: Quantity, system: UnitSystem): UnitInfo {
  return UNITS[system][q];
}

export function toDisplay(q: Quantity, si: number, system: UnitSystem): number {
  return unit(q, system).toDisplay(si);
}

export function fromDisplay(q: Quantity, shown: number, system: UnitSystem): number {
  return unit(q, system).fromDisplay(shown);
}

/** The value in display units with the unit's decimals, no symbol ("" for a non-finite value). */
export function formatValue(q: Quantity, si: number, system: UnitSystem): string {
  const u = unit(q, system);
  const shown = u.toDisplay(si);
  if (!Number.isFinite(shown)) return '';
  const text = shown.toFixed(u.decimals);
  return /^-0(\.0*)?$/.test(text) ? text.slice(1) : text;
}

/** The value with its symbol, e.g. "1234 ft" (no space before "°"). */
export function formatWithUnit(q: Quantity, si: number, system: UnitSystem): string {
  const u = unit(q, system);
  const value = formatValue(q, si, system);
  if (!u.symbol || !value) return value;
  return u.symbol === '°' ? `${value}°` : `${value} ${u.symbol}`;
}

/** The unit each quantity's amounts carry in the core's messages (SI, ASCII). */
const CORE_SYMBOL: Partial<Record<Quantity, string>> = {
  altitude: 'm',
  length: 'm',
  thickness: 'm',
  area: 'm2',
  volume: 'm3',
  mass: 'kg',
  pressure: 'Pa',
  ascent_rate: 'm/s',
  wind_speed: 'm/s',
  mass_rate: 'kg/s',
};

/** A core message about a field of quantity q ("must be between 0.01 kg and
 *  50000 kg (got -2.26796 kg)") with its amounts in the units the field shows
 *  ("… 0.0220462 lb and 110231 lb (got -5 lb)"). Other text is left alone. */
// `decimals`: the converted amounts to that many decimals (altitudes as the
// summary writes them, "65617 ft"), else to six significant digits.
export function messageInDisplayUnits(message: string, q: Quantity, system: UnitSystem, decimals?: number): string {
  const core = CORE_SYMBOL[q];
  const u = unit(q, system);
  if (!core || u.symbol === core) return message;
  const amount = new RegExp(`([-+]?(?:\\d+\\.?\\d*|\\.\\d+)(?:e[-+]?\\d+)?) ${core.replace('/', '\\/')}(?![\\w/])`, 'g');
  const shown = (v: number) => (decimals === undefined ? String(Number(v.toPrecision(6))) : v.toFixed(decimals).replace(/^-(0\.?0*)$/, '$1'));
  return message.replace(amount, (_, value: string) => `${shown(u.toDisplay(Number(value)))} ${u.symbol}`);
}
