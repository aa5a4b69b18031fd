// The scalar inputs of the form: scenario path, label, quantity (for units)
// and, for choices, the options. Pure data, unit-tested against the default
// scenario.
import type { Quantity } from '../lib/units';
import { defaultStopTime_s } from './field-notes';

export interface NumberField {
  kind: 'number';
  path: string;
  label: string;
  quantity: Quantity;
  hint?: string;
  optional?: boolean;
  // The range the core accepts (SI), where it is a fixed one; the form uses it
  // only to word a value too large for a number ("out of range"): the core
  // still checks every value. tests/web/app-logic.test.ts checks each against the core.
  range?: readonly [number, number];
  // What is allowed, in words, for a field without a fixed range (QA: an
  // empty gore length said only "enter a finite number"), as the core checks
  // it: its amounts are SI, written in the units shown (QA: "0 ... or more"
  // for a gore length whose 0.5 m the core then refused, "must be between 1 m
  // and 1000 m"). tests/web/qa-page-fixes.test.ts checks each against the core.
  allowed?: (words: AllowedWords) => string | undefined;
  // What an optional field left empty means, for the page's message on a
  // refused value ("nothing for the default 3 h").
  empty?: string;
}

// How an allowed text writes its SI amounts in the units shown:
// amount(100000) "100000 m", span(1, 1000) "1 to 1000 m".
export interface AllowedWords {
  amount(si: number): string;
  span(lo: number, hi: number): string;
}
export interface TextField {
  kind: 'text';
  path: string;
  label: string;
  hint?: string;
}
export interface ChoiceField {
  kind: 'choice';
  path: string;
  label: string;
  options: readonly string[];
}
export interface FlagField {
  kind: 'flag';
  path: string;
  label: string;
}
export type Field = NumberField | TextField | ChoiceField | FlagField;

export interface FieldGroup {
  id: string;
  title: string;
  fields: Field[];
}

// The core's limit on flight times (max_stop_time_s in simulation.hpp): 30 days.
export const maxStopTime_s = 30 * 86400;

const n = (path: string, label: string, quantity: Quantity, extra: Partial<NumberField> = {}): NumberField => ({
  kind: 'number',
  path,
  label,
  quantity,
  ...extra,
});

const gasFilmCorrelations = [
  'dwyer_1985',
  'carlson_horn_1981',
  'germeles_1966',
  'fujii_1973',
  'kreith_kreider_1974',
  'balis_crema_1978',
] as const;
const freeCorrelations = [
  'dwyer_1985',
  'carlson_horn_1981',
  'hall_1952',
  'germeles_1966',
  'fujii_1973',
  'kreith_kreider_1974',
  'balis_crema_1978',
] as const;
const forcedCorrelations = [
  'dwyer_1985',
  'carlson_horn_1981',
  'carlson_horn_1981_large',
  'germeles_1966',
  'fujii_1973',
  'kreith_kreider_1974',
] as const;

export const correctionFactorPaths = Array.from(
  { length: 11 },
  (_, i) => `model.heat_transfer.correction_factors.q${i + 1}`,
);

export const fieldGroups: FieldGroup[] = [
  {
    id: 'balloon',
    title: 'Balloon',
    fields: [
      n('balloon.max_volume_m3', 'Maximum volume', 'volume', { range: [10, 5e6] }),
      // Ranges the core checks after it derives a 0 (envelope.cpp, resolve_balloon).
      n('balloon.gore_length_m', 'Gore length', 'length', { hint: '0 = derived', allowed: (w) => `0 (derived from the other balloon values), or ${w.span(1, 1000)}` }),
      n('balloon.design_sigma', 'Design sigma', 'dimensionless', { hint: '0 = natural shape', allowed: (w) => `0 (the natural shape) to ${w.amount(1.25)}` }),
      n('balloon.film_thickness_m', 'Film thickness', 'thickness', { range: [0, 1e-3] }),
      n('balloon.cap_length_m', 'Cap length', 'length', { allowed: () => '0 or more, up to 0.7 of the gore length' }),
      n('balloon.cap_thickness_m', 'Cap thickness', 'thickness', { range: [0, 1e-3] }),
      n('balloon.balloon_mass_kg', 'Balloon mass', 'mass', { hint: '0 = derived', allowed: (w) => `0 (derived from the other balloon values), or ${w.span(0.01, 20000)}` }),
      n('balloon.duct_area_m2', 'Duct area', 'area', { range: [0, 1000] }),
    ],
  },
  {
    id: 'load',
    title: 'Load',
    fields: [
      n('load.payload_mass_kg', 'Payload', 'mass', { range: [0.01, 50000] }),
      n('load.ballast_mass_kg', 'Ballast', 'mass', { range: [0, 50000] }),
      n('load.free_lift_fraction', 'Free lift', 'fraction', { range: [-0.5, 3] }),
      n('load.ballast_rate_kgps', 'Ballast rate', 'mass_rate', { range: [0, 1000] }),
    ],
  },
  {
    id: 'launch',
    title: 'Launch',
    fields: [
      { kind: 'text', path: 'launch.site', label: 'Site' },
      n('launch.elevation_m', 'Elevation', 'altitude', { range: [-500, 6000] }),
      n('launch.pressure_Pa', 'Ground pressure', 'pressure', { optional: true, hint: 'empty = from the atmosphere', range: [30000, 110000], empty: "the atmosphere's pressure at the launch" }),
      n('launch.latitude_deg', 'Latitude', 'angle', { range: [-90, 90] }),
      n('launch.longitude_deg', 'Longitude', 'angle', { range: [-360, 360] }),
      { kind: 'text', path: 'launch.time_utc', label: 'Release time (UTC)', hint: 'YYYY-MM-DDThh:mm:ssZ' },
      n('launch.greenwich_hour_angle_deg', 'Greenwich hour angle', 'angle', { optional: true, range: [-720, 720] }),
      n('launch.declination_deg', 'Solar declination', 'angle', { optional: true, range: [-23.5, 23.5] }),
      n('launch.ground_wind_mps', 'Ground wind', 'wind_speed', { range: [0, 60] }),
      n('launch.stabilization_s', 'Stabilisation time', 'time', { range: [0, 86400] }),
    ],
  },
  {
    // The run's end: the stop time was hidden, and flights were cut at 8 h
    // without a word; a stop altitude from a link or a file could not be
    // seen or cleared.
    id: 'integration',
    title: 'End of the run',
    fields: [
      // Empty is the core's default, as a file or a link without it is (QA:
      // the field typed empty was refused while a file's empty one ran 3 h).
      n('integration.stop_time_s', 'Stop time', 'time', {
        optional: true,
        hint: 'from release; at most 30 days (2592000 s)',
        range: [1, maxStopTime_s],
        empty: `the default ${defaultStopTime_s / 3600} h`,
      }),
      n('integration.stop_altitude_m', 'Stop altitude', 'altitude', { optional: true, hint: 'empty = none', allowed: (w) => `an altitude above the launch elevation, up to ${w.amount(100000)}, or nothing for none` }),
    ],
  },
  {
    id: 'model',
    title: 'Model',
    fields: [
      n('model.added_mass_coefficient', 'Added-mass coefficient', 'dimensionless', { range: [0, 5] }),
      { kind: 'flag', path: 'model.heat_transfer.gas_absorption', label: 'Gas absorbs radiation' },
      {
        kind: 'choice',
        path: 'model.heat_transfer.correlations.gas_film',
        label: 'Nusselt: gas to film',
        options: gasFilmCorrelations,
      },
      {
        kind: 'choice',
        path: 'model.heat_transfer.correlations.film_air_free',
        label: 'Nusselt: film to air, free',
        options: freeCorrelations,
      },
      {
        kind: 'choice',
        path: 'model.heat_transfer.correlations.film_air_forced',
        label: 'Nusselt: film to air, forced',
        options: forcedCorrelations,
      },
      ...correctionFactorPaths.map((path, i) => n(path, `CQ${i + 1}`, 'dimensionless', { range: [0, 100] })),
    ],
  },
];

export const allFields: Field[] = fieldGroups.flatMap((group) => group.fields);
