// The engine's analysis types, from the module's declarations (wasm/ascent.d.ts),
// under the names the page uses, and the results of each call.
import type {
  CatalogEffect,
  Diagnosis,
  DragInversion,
  Failure,
  MeasuredFlight,
  MeasuredParse,
  Outcome,
  ScenarioResult,
} from '../generated/ascent.mjs';

export type {
  AppliedEffect,
  CatalogEffect,
  CatalogParameter,
  CompareOptions,
  CompareResult,
  Comparison,
  DiagnoseOptions,
  DiagnosedEffect,
  Diagnosis,
  DiagnosisProgress,
  DragFit,
  DragInterval,
  DragInversion,
  Estimate,
  Exceedance,
  Failure,
  FittedParameter,
  MeasuredFlight,
  MeasuredOptions,
  ScenarioDocument,
  ScenarioResult,
  Segment,
} from '../generated/ascent.mjs';

export type ModelFileKind = 'rfv' | 'cmv' | 'gaf';
export type ParsedMeasured = MeasuredParse;
export type InvertResult = Outcome<DragInversion>;
export type DiagnoseResult = Outcome<Diagnosis>;
export type ParseMeasuredResult = Outcome<MeasuredParse>;
export type CatalogResult = { ok: true; effects: CatalogEffect[] } | Failure;
export type { ScenarioResult as ModelFileResult };
export type Measured = MeasuredFlight | null | undefined;
