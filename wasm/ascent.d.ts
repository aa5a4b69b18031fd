// Types of the WebAssembly core (ascent.mjs, built from wasm/). Hand-written,
// as Emscripten 3.1.6 cannot emit them; tests/web/contract.test.js checks them
// against the real module. The build copies this file next to ascent.mjs as
// ascent.d.mts. All values are plain JS values: no handles to delete.

export interface ModuleOptions {
  // The bytes of ascent.wasm. Pass them everywhere: emscripten 3.1.6's own
  // loader fails under Node and in module workers.
  wasmBinary?: ArrayBuffer | Uint8Array;
}

export default function createAscent(options?: ModuleOptions): Promise<AscentModule>;

export interface AscentModule {
  // Runs a flight. Never throws: bad input comes back as {ok: false}.
  simulate(scenario: ScenarioDocument | string, options?: SimulateOptions): SimulateResult;
  // The built-in scenario (what `ascent example default` writes).
  defaultScenario(): ScenarioDocument;
  // A .FLY deck's text and its optional companion files, as a scenario.
  importDeck(flyText: string, files?: DeckFiles): ImportResult;
  // The scenario with a seed file applied: .RFV sets the drag model, .CMV
  // CQ1..CQ11, GN1..GN3, CM and VL, .GAF the gas and film constants; the
  // notes say which null values of a .GAF or .CMV kept FROUDE's DATA values.
  applyModelFile(scenario: ScenarioDocument | string, kind: 'rfv' | 'cmv' | 'gaf', text: string, fileName?: string): ImportResult;
  // A measured-flight CSV read by the core (units in the header, bad rows
  // reported by line); the scenario gives the atmosphere for pressure altitudes.
  parseMeasured(csvText: string, scenario?: ScenarioDocument | string | null, options?: MeasuredOptions): Outcome<MeasuredParse>;
  // Model against measurement; measured defaults to the scenario's own block.
  // A model that fails (or finds an input error) before the record's end
  // gives {ok: false} with the comparison up to there as partial (its
  // model_failure says where).
  compare(scenario: ScenarioDocument | string, measured?: MeasuredFlight | null, options?: CompareOptions): CompareResult;
  // FINDCD's per-interval drag coefficients and the Section 3.3 regression.
  invertDrag(scenario: ScenarioDocument | string, measured?: MeasuredFlight | null): Outcome<DragInversion>;
  // Every catalog effect fitted to the measurement, ranked best first.
  // progress is called after each fit, as the diagnosis goes (a page's worker posts it on).
  diagnose(
    scenario: ScenarioDocument | string,
    measured?: MeasuredFlight | null,
    options?: DiagnoseOptions,
    progress?: (now: DiagnosisProgress) => void,
  ): Outcome<Diagnosis>;
  // The scenario with a diagnosed effect (its "applied" list) or {id, params} added to model.effects.
  applyEffect(scenario: ScenarioDocument | string, effect: DiagnosedEffect | AppliedEffect): ScenarioResult;
  // The effect catalog; nominal parameter values for the scenario when given.
  effectCatalog(scenario?: ScenarioDocument | string): { ok: true; effects: CatalogEffect[] } | Failure;
  // The core's version, "major.minor.patch".
  version(): string;
}

export type Outcome<T> = { ok: true; result: T } | Failure;
export type CompareResult = { ok: true; result: Comparison } | (Failure & { partial?: Comparison });
export type ScenarioResult = { ok: true; scenario: ScenarioDocument } | Failure;

// A measured flight: time from release and altitude, optional temperatures.
export interface MeasuredFlight {
  source?: string;
  time_s: number[];
  altitude_m: number[];
  gas_temperature_K?: number[];
  film_temperature_K?: number[];
  ascent_rate_mps?: number[];
  // When the reader found the release from the record's rows on the pad:
  // the record times (from that release) between which a comparison places
  // the model's release, where the model's climb meets the record's.
  release_range?: { earliest_s: number; latest_s: number };
}

// How far a diagnosis has come: the fits of its stage finished and queued so
// far (pairs are queued in rounds, each after the last one's results).
export interface DiagnosisProgress {
  stage: 'single effects' | 'pairs';
  done: number;
  total: number;
}

export interface MeasuredOptions {
  // Names the file in messages ("flight.csv: line 12: ...").
  file_name?: string;
  // The unit of an altitude column that names none ("altitude", "GPS altitude"); without it such a file is refused.
  altitude_unit?: 'm' | 'ft';
  // Read the altitudes from this column.
  altitude_column?: string;
}

export interface MeasuredParse {
  measured: MeasuredFlight;
  // "line N: ..." for the rows that were skipped or merged and the cells skipped, the first 50.
  warnings: string[];
  // How many rows were skipped (bad values) and merged (a repeated time), all of them.
  skipped_rows: number;
  merged_rows: number;
  // How many optional readings (gas_temperature_K, film_temperature_K, ascent_rate_mps,
  // pressure_Pa) were skipped, not a number or out of range, their rows kept.
  skipped_cells: number;
  // How the times were placed: the release found on the ground, the clock
  // counted from launch.time_utc, a ground far from the launch site's.
  notes: string[];
  // The record's release instant (ISO 8601 UTC) when its clock is UTC
  // timestamps, else null: the launch.time_utc that flies under its sun.
  release_utc: string | null;
  // Seconds removed from the record's clock so that time 0 is release.
  launch_offset_s: number;
  // The column the altitudes came from (altitude_m, altitude_ft, pressure_Pa, ...).
  altitude_source: string;
}

export interface CompareOptions {
  // Measurement noise (m); estimated from the data when absent.
  noise_m?: number;
  // Half width of the window of the noise-robust ascent-rate derivative (s).
  rate_half_window_s?: number;
}

export interface ComparisonMetrics {
  points: number;
  rmse_altitude_m: number;
  max_abs_altitude_error_m: number;
  mean_altitude_error_m: number;
  rmse_ascent_rate_mps: number;
  float_altitude_error_m: number | null;
  time_to_float_error_s: number | null;
  rmse_gas_temperature_K: number | null;
  rmse_film_temperature_K: number | null;
}

export interface Segment {
  // phase (ascent/float), tropopause, daylight, envelope (slack/full), fractional_volume.
  kind: 'phase' | 'tropopause' | 'daylight' | 'envelope' | 'fractional_volume';
  name: string;
  points: number;
  rmse_altitude_m: number;
  mean_altitude_error_m: number;
  rmse_ascent_rate_mps: number;
  first_time_s: number;
  last_time_s: number;
}

// A time span where |model - measured| exceeds 3x the noise.
export interface Exceedance {
  start_s: number;
  end_s: number;
  max_abs_error_m: number;
  mean_error_m: number;
}

export interface Comparison {
  metrics: ComparisonMetrics;
  noise_m: number;
  segments: Segment[];
  exceedances: Exceedance[];
  measured_float: { time_s: number; altitude_m: number } | null;
  model_float: { time_s: number; altitude_m: number } | null;
  // What the comparison cannot do with the record (a burst or cut-down: no float, the fall a phase "descent").
  notes: string[];
  // Where the model failed before the record's end (the comparison covers the
  // points up to its last sound state; points_after were not compared); null
  // when it flew the whole record.
  // code: the error's ('model', or 'input' for an input error the flight
  // found partway, drag terms below zero where it goes).
  model_failure: { code: 'model' | 'input'; message: string; time_s: number; altitude_m: number; points_after: number } | null;
  // Where the model's release was placed in a record whose release the reader
  // found from its pad rows (measured.release_range): time_s in the record's
  // times from that release, at_bound when the climb asked for more than the
  // range allows; null for a record that counts from release. The series'
  // time_s are then on the model's clock (the record's less release.time_s).
  release: { time_s: number; standard_error_s: number; earliest_s: number; latest_s: number; at_bound: boolean } | null;
  // At the measurement times; errors are model - measured.
  series: {
    time_s: number[];
    measured_altitude_m: number[];
    model_altitude_m: number[];
    altitude_error_m: number[];
    measured_rate_mps: number[];
    model_rate_mps: number[];
    // A record with gas temperatures: its gas less the air at its own
    // altitude, in the flight's atmosphere (null where it has no reading).
    measured_superheat_K?: (number | null)[];
  };
}

export interface DragInterval {
  t0_s: number;
  t1_s: number;
  reynolds_number: number;
  froude_number: number;
  fractional_volume: number;
  drag_coefficient: number;
  closure_error_m: number;
  altitude_gain_m: number;
  above_tropopause: boolean;
  converged: boolean;
}

export interface Estimate {
  value: number;
  sigma: number;
}

// CD = offset + coefficient * Re^a * Fr^b * VB^c, fitted to the intervals.
export interface DragFit {
  method: 'log_linear' | 'nonlinear';
  segment: 'all' | 'below_tropopause' | 'above_tropopause';
  points: number;
  offset: Estimate;
  coefficient: Estimate;
  reynolds_exponent: Estimate;
  froude_exponent: Estimate;
  fractional_volume_exponent: Estimate;
  r_squared: number;
  rms_residual: number;
  // R^2 of each group alone, and what each adds to the other two.
  variance_explained: Record<'reynolds_number' | 'froude_number' | 'fractional_volume', number>;
  unique_variance: Record<'reynolds_number' | 'froude_number' | 'fractional_volume', number>;
  dominant_group: 'reynolds_number' | 'froude_number' | 'fractional_volume';
  // The fit as a scenario drag model (model.drag).
  drag: { kind: 'power_sum'; terms: unknown[] };
  // Why it is no drag law to use, however high its R^2 (a drag that grows
  // slower than the speed, exponents beyond +-5); empty for a usable fit.
  warnings: string[];
}

export interface DragInversion {
  intervals: DragInterval[];
  fits: DragFit[];
  // Why the inversion ended before the last measurement, if it did.
  stopped?: string;
  fit_note?: string;
}

export interface DiagnoseOptions {
  noise_m?: number;
  // The model's own accuracy, added to the noise in quadrature (default: 2 m per
  // hour of the record, at least 5 m).
  model_accuracy_m?: number;
  // Only these catalog ids (default: all).
  effects?: string[];
  // Try pairs when no single effect explains the residual (default true).
  try_pairs?: boolean;
}

export interface AppliedEffect {
  id: string;
  params?: Record<string, number>;
}

export interface FittedParameter {
  value: number;
  // null when undetermined, and at a bound of the range.
  sigma: number | null;
  nominal: number;
  unit: string;
  // 'lower' or 'upper' when the fit stopped at that bound of the effect's range.
  at_bound: 'lower' | 'upper' | null;
  // At a bound: true when the record asks for a value beyond it (2 or more
  // standard errors, and more than 5 % off the rmse), false when the bound
  // holds the fit back by little (all of a load's ballast dropped); else null.
  bound_stops_fit: boolean | null;
}

export interface DiagnosedEffect {
  // A catalog id, or "a+b" for a pair.
  id: string;
  members: string[];
  title: string;
  significant: boolean;
  explains_residual: boolean;
  rmse_before_m: number;
  rmse_after_m: number;
  reduction: number;
  bic_delta: number;
  // The lag-1 autocorrelation of what the fit leaves (near 0 for noise).
  residual_correlation: number;
  // For a fit that explains the residual but leaves it correlated: the
  // independent points the record is worth and the BIC change over them,
  // which decides significant; null otherwise.
  effective_points: number | null;
  effective_bic_delta: number | null;
  params: Record<string, FittedParameter>;
  // What applyEffect adds to model.effects.
  applied: AppliedEffect[];
  reason: string;
  // A ballast drop fitted at the balloon's sunset or sunrise in the nominal
  // flight: the control at the sun that describes it (an entry for
  // scenario.controls, in place of the effect); null for any other effect,
  // and for a pair with the drop (whose reason still names the sunset).
  sun_control: SunControl | null;
  physics: string;
  simulations: number;
}

export interface SunControl {
  kind: 'ballast';
  at_sun: 'sunset' | 'sunrise';
  delay_s: number;
  mass_kg: number;
  rate_kgps: number;
}

export interface ResidualCorrelation {
  variable: 'froude_number' | 'reynolds_number' | 'fractional_volume' | 'solar_elevation_deg' | 'time_s';
  r: number;
  words: string;
}

export interface Diagnosis {
  metrics: ComparisonMetrics;
  noise_m: number;
  // The model's own accuracy, and hypot(noise_m, model_accuracy_m): a residual
  // within 1.2 times this needs no explaining, one within twice it is explained.
  model_accuracy_m: number;
  tolerance_m: number;
  effects: DiagnosedEffect[];
  // The best-ranked effect that is significant and explains the residual.
  explained_by: string | null;
  // Others that explain it as well (BIC within 10 of its): the record cannot tell them apart.
  also_explained_by: string[];
  why: string;
  correlations: ResidualCorrelation[];
  // What the comparison cannot do with the record, in words (a burst, a cut-down).
  notes: string[];
  simulations: number;
  comparison: Comparison;
}

export interface CatalogParameter {
  name: string;
  unit: string;
  nominal: number;
  lower: number;
  upper: number;
  meaning: string;
}

export interface CatalogEffect {
  id: string;
  title: string;
  physics: string;
  params: CatalogParameter[];
}

// The scenario JSON document (format "ascent-scenario"). SI units, unit-suffixed
// field names; the core validates it strictly and names the field at fault.
export interface ScenarioDocument {
  // Both checked when given, and taken as these when left out (the files
  // Ascent writes carry them).
  format?: 'ascent-scenario';
  version?: number;
  title?: string;
  [section: string]: unknown;
}

export interface SimulateOptions {
  // Output rows every this many seconds (default: integration.output_interval_s).
  sample_interval_s?: number;
  // Stop time in seconds from release (default: integration.stop_time_s).
  until_s?: number;
  // false: the state channels only (faster). Default true.
  diagnostics?: boolean;
  // Output rows at these flight times instead of on a grid.
  sample_times_s?: readonly number[];
}

export interface DeckFiles {
  rfv?: string;
  cmv?: string;
  gaf?: string;
  // Absorption of radiation by the gas (the CLI's --agas).
  agas?: 0 | 1 | boolean;
}

export type ErrorCode = 'input' | 'model' | 'internal';

export interface AscentError {
  // input: the scenario, the options or a deck is wrong; model: the
  // integration failed; internal: a bug.
  code: ErrorCode;
  // The field path ("balloon.max_volume_m3") or "file:line", "" when global.
  where: string;
  message: string;
}

export interface Failure {
  ok: false;
  error: AscentError;
  // When the scenario's checks refused more than one field in one pass:
  // all of them, error first, in the order checked.
  errors?: AscentError[];
}

// Channels that every run returns.
export type StateChannelId =
  | 'time_s'
  | 'phase'
  | 'altitude_m'
  | 'velocity_mps'
  | 'gas_temperature_K'
  | 'film_temperature_K'
  | 'volume_m3'
  | 'gas_mass_kg'
  | 'vented_gas_kg'
  | 'ballast_kg'
  | 'venting'
  | 'valve_open'
  | 'gas_pressure_Pa';

// Channels returned only with diagnostics (the default).
export type DiagnosticChannelId =
  | 'air_temperature_K'
  | 'superheat_K'
  | 'fractional_volume'
  | 'max_volume_m3'
  | 'drag_coefficient'
  | 'reynolds_number'
  | 'froude_number'
  | 'q1_W'
  | 'q2_W'
  | 'q3_W'
  | 'q4_W'
  | 'q5_W'
  | 'q6_W'
  | 'q7_W'
  | 'q8_W'
  | 'q9_W'
  | 'q10_W'
  | 'q11_W'
  | 'air_pressure_Pa'
  | 'overpressure_Pa'
  | 'air_density_kgpm3'
  | 'gas_density_kgpm3'
  | 'diameter_m'
  | 'cross_section_m2'
  | 'surface_area_m2'
  | 'ir_area_m2'
  | 'film_mass_kg'
  | 'ir_temperature_K'
  | 'solar_elevation_deg'
  | 'direct_solar_Wpm2'
  | 'duct_flow_m3ps'
  | 'valve_flow_m3ps'
  | 'drag_N'
  | 'net_lift_N'
  | 'vertical_air_velocity_mps';

export type ChannelId = StateChannelId | DiagnosticChannelId;

export interface ChannelInfo {
  id: ChannelId;
  label: string;
  // SI unit; "" when dimensionless, "flag" for 0/1 values.
  unit: string;
}

export type Columns = Record<StateChannelId, Float64Array> & Partial<Record<DiagnosticChannelId, Float64Array>>;

export type EventKind =
  | 'release'
  | 'full'
  | 'slack'
  | 'ballast_start'
  | 'ballast_end'
  | 'valve_open'
  | 'valve_close'
  | 'stop_time'
  | 'stop_altitude'
  | 'landed'
  // The gas fell to 1 % of the gas at the start (a valve left open, a leak): the flight ends.
  | 'gas_exhausted';

export interface FlightEvent {
  kind: EventKind;
  time_s: number;
  altitude_m: number;
  description?: string;
  // ballast_start: the mass the drop lets go (what the command asked, or
  // what was left when that was less) and its rate.
  drop_kg?: number;
  drop_rate_kgps?: number;
  // valve_open: how long the command holds the valve open.
  open_s?: number;
}

// The float's oscillation: a run of more than four fills and slacks in a
// row, without its first and last event (events[first_event] to
// events[last_event], count of them), and the altitudes it spans.
export interface FloatOscillation {
  first_event: number;
  last_event: number;
  count: number;
  time_s: number;
  to_time_s: number;
  lowest_m: number;
  highest_m: number;
}

export interface IntegrationStats {
  steps: number;
  rejected_steps: number;
  evaluations: number;
}

// The summary `ascent simulate --json` prints.
export interface FlightSummary {
  time_to_float_s: number | null;
  float_altitude_m: number | null;
  reached_float: boolean;
  envelope_full: boolean;
  max_ascent_rate_mps: number;
  min_ascent_rate_mps: number;
  max_altitude_m: number;
  // When the highest altitude was reached (at a step's end), s after release.
  max_altitude_time_s: number;
  gas_vented_kg: number;
  ballast_used_kg: number;
  initial_gas_mass_kg: number;
  final_time_s: number;
  final_altitude_m: number;
  // How the flight ended: the event that ended it, or "model_error" or
  // "input_error" for the partial flight of a SimulationFailure.
  termination: EventKind | 'model_error' | 'input_error';
  // Controls the flight never reached: the index into scenario.controls, and why.
  // effect: the effect in model.effects that added the control (ballast_drop), null for the scenario's own
  controls_not_done: { index: number; reason: string; effect: string | null }[];
  // The sun's angles at release (time 0): from launch.time_utc, or as given;
  // its elevation above the level at the launch site, and the apparent local
  // solar time there (12 h + the local hour angle, 0 to 24 h).
  sun_at_release: { greenwich_hour_angle_deg: number; declination_deg: number; elevation_deg: number; local_solar_time_h: number };
  // The balloon's sunsets and sunrises: where the sun crosses the horizon seen
  // from its altitude (later than the ground's sunset at float), in time order.
  sunsets_and_sunrises: { kind: 'sunset' | 'sunrise'; time_s: number; altitude_m: number }[];
  // The flight above its atmosphere's top level (geometric top_m), where the
  // air is held at that level's temperature (VIRON has no rule there): when the
  // balloon first rose above it (at a step's end). null when it stayed below.
  above_atmosphere: { top_m: number; top_temperature_K: number; time_s: number } | null;
  events: FlightEvent[];
  float_oscillations: FloatOscillation[];
  integration: IntegrationStats;
}

export interface SimulationSuccess {
  ok: true;
  summary: FlightSummary;
  // In column order; every listed channel has a column of the same length.
  channels: ChannelInfo[];
  columns: Columns;
}

// A flight the model failed on partway (code "model"), or that found an
// input error partway (code "input": drag terms that sum below zero where it
// goes), carries the flight up to its last sound state: its rows, a row at
// that state, and a summary whose termination is "model_error" or
// "input_error".
export interface SimulationFailure extends Failure {
  partial?: SimulationSuccess;
}

export type SimulateResult = SimulationSuccess | SimulationFailure;

export interface ImportSuccess {
  ok: true;
  scenario: ScenarioDocument;
  // What the reader said of the files beside their values, each naming its
  // line ("deck.fly:28 XIN = 11: the flight reads all 30 sounding levels, ...",
  // "deck.gaf:5: value 4 CV is a null value ('/'): FROUDE keeps its DATA value 0.32").
  notes: string[];
}

export type ImportResult = ImportSuccess | Failure;
