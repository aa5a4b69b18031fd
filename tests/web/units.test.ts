import { describe, expect, it } from 'vitest';
import { QUANTITIES, formatValue, formatWithUnit, fromDisplay, messageInDisplayUnits, toDisplay, unit, type UnitSystem } from '../../web/src/lib/units';

describe('units', () => {
  it('uses the exact imperial factors', () => {
    expect(toDisplay('altitude', 0.3048, 'imperial')).toBe(1);
    expect(fromDisplay('mass', 1, 'imperial')).toBe(0.45359237);
    expect(toDisplay('wind_speed', 1852 / 3600, 'imperial')).toBeCloseTo(1, 15);
    expect(fromDisplay('thickness', 1, 'imperial')).toBeCloseTo(25.4e-6, 18);
    expect(toDisplay('thickness', 25.4e-6, 'si')).toBeCloseTo(25.4, 12);
    expect(fromDisplay('ascent_rate', 1000, 'imperial')).toBeCloseTo(5.08, 12);
    expect(fromDisplay('volume', 1, 'imperial')).toBeCloseTo(0.028316846592, 15);
    expect(toDisplay('density', 1, 'imperial')).toBeCloseTo(0.062427960576, 10);
  });

  it('shows temperatures in K / °F and differences as ×1.8', () => {
    expect(toDisplay('temperature', 273.15, 'imperial')).toBeCloseTo(32, 12);
    expect(toDisplay('temperature', 373.15, 'imperial')).toBeCloseTo(212, 12);
    expect(fromDisplay('temperature', -40, 'imperial')).toBeCloseTo(233.15, 12);
    expect(toDisplay('temperature_difference', 10, 'imperial')).toBeCloseTo(18, 12);
    expect(toDisplay('temperature', 250, 'si')).toBe(250);
  });

  it('shows pressure in hPa and mb', () => {
    expect(toDisplay('pressure', 101325, 'si')).toBeCloseTo(1013.25, 12);
    expect(toDisplay('pressure', 101325, 'imperial')).toBeCloseTo(1013.25, 12);
    expect(unit('pressure', 'si').symbol).toBe('hPa');
    expect(unit('pressure', 'imperial').symbol).toBe('mb');
  });

  it('has the expected symbols', () => {
    const si = QUANTITIES.map((q) => unit(q, 'si').symbol);
    const imperial = QUANTITIES.map((q) => unit(q, 'imperial').symbol);
    expect(Object.fromEntries(QUANTITIES.map((q, i) => [q, si[i]]))).toMatchObject({
      altitude: 'm', area: 'm²', volume: 'm³', mass: 'kg', thickness: 'µm', temperature: 'K', pressure: 'hPa',
      ascent_rate: 'm/s', mass_rate: 'kg/s', volume_rate: 'm³/s', time: 's', angle: '°', fraction: '', heat_rate: 'W', density: 'kg/m³',
    });
    expect(Object.fromEntries(QUANTITIES.map((q, i) => [q, imperial[i]]))).toMatchObject({
      altitude: 'ft', area: 'ft²', volume: 'ft³', mass: 'lb', thickness: 'mil', temperature: '°F', pressure: 'mb',
      ascent_rate: 'ft/min', wind_speed: 'kt', mass_rate: 'lb/s', volume_rate: 'ft³/s', heat_rate: 'W', density: 'lb/ft³',
    });
  });

  it('round-trips every quantity to 1e-12 relative in both systems', () => {
    const samples = [1e-7, 0.0123, 1, 216.65, 30480, 101325, 5.142e6, -57.3];
    // Temperature is affine (an offset), so it is checked over physical temperatures.
    const kelvinSamples = [1, 180, 216.65, 255.372, 288.15, 400, 6000];
    for (const system of ['si', 'imperial'] as UnitSystem[])
      for (const q of QUANTITIES)
        for (const x of q === 'temperature' ? kelvinSamples : samples) {
          const back = fromDisplay(q, toDisplay(q, x, system), system);
          expect(Math.abs(back - x) / Math.abs(x), `${q} ${system} ${x}`).toBeLessThan(1e-12);
          const forth = toDisplay(q, fromDisplay(q, x, system), system);
          expect(Math.abs(forth - x) / Math.abs(x), `${q} ${system} ${x} (display first)`).toBeLessThan(1e-12);
        }
  });

  it('formats with the unit decimals and no symbol', () => {
    expect(formatValue('altitude', 30480, 'imperial')).toBe('100000');
    expect(formatValue('pressure', 101325, 'si')).toBe('1013.25');
    expect(formatValue('temperature', 273.15, 'imperial')).toBe('32.0');
    expect(formatValue('fraction', 0.12, 'si')).toBe('0.120');
    expect(formatValue('altitude', -0.2, 'si')).toBe('0');
    expect(formatValue('altitude', Number.NaN, 'si')).toBe('');
    expect(formatWithUnit('altitude', 30480, 'imperial')).toBe('100000 ft');
    expect(formatWithUnit('angle', 12.5, 'si')).toBe('12.5000°');
  });
});

describe('core messages in display units', () => {
  it('converts the amounts of the field quantity, and nothing else', () => {
    const core = 'must be between 0.01 kg and 50000 kg (got -2.26796 kg)';
    expect(messageInDisplayUnits(core, 'mass', 'si')).toBe(core);
    expect(messageInDisplayUnits(core, 'mass', 'imperial')).toBe('must be between 0.0220462 lb and 110231 lb (got -5 lb)');
    expect(messageInDisplayUnits('must be between 0 m and 0.001 m (got -1e-06 m)', 'thickness', 'si')).toBe(
      'must be between 0 µm and 1000 µm (got -1 µm)',
    );
    expect(messageInDisplayUnits('must be between 30000 Pa and 110000 Pa (got -100 Pa)', 'pressure', 'si')).toBe(
      'must be between 300 hPa and 1100 hPa (got -1 hPa)',
    );
    // Metres, not m/s or m3; a rate in kg/s, not kg.
    expect(messageInDisplayUnits('got 9144 m at 3 m/s, 10 m3', 'altitude', 'imperial')).toBe('got 30000 ft at 3 m/s, 10 m3');
    expect(messageInDisplayUnits('between 0 kg/s and 1000 kg/s, 5 kg', 'mass_rate', 'imperial')).toBe(
      'between 0 lb/s and 2204.62 lb/s, 5 kg',
    );
    expect(messageInDisplayUnits('must be between 0 and 5 (got 7)', 'dimensionless', 'imperial')).toBe('must be between 0 and 5 (got 7)');
  });
});
