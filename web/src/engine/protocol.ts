// The messages between the page and the engine worker: one request per call,
// one response per request, matched by id.
import type {
  DeckFiles,
  ImportResult,
  ScenarioDocument,
  SimulateOptions,
  SimulateResult,
} from '../generated/ascent.mjs';
import type {
  AppliedEffect,
  CatalogResult,
  CompareOptions,
  CompareResult,
  DiagnoseOptions,
  DiagnoseResult,
  DiagnosedEffect,
  DiagnosisProgress,
  InvertResult,
  Measured,
  ModelFileKind,
  MeasuredOptions,
  ParseMeasuredResult,
  ScenarioResult,
} from './types';

// What each engine call takes and gives; the worker forwards it to the module.
export interface EngineCalls {
  simulate: { args: [scenario: ScenarioDocument | string, options?: SimulateOptions]; result: SimulateResult };
  defaultScenario: { args: []; result: ScenarioDocument };
  importDeck: { args: [flyText: string, files?: DeckFiles]; result: ImportResult };
  compare: { args: [scenario: ScenarioDocument, measured?: Measured, options?: CompareOptions]; result: CompareResult };
  invertDrag: { args: [scenario: ScenarioDocument, measured?: Measured]; result: InvertResult };
  diagnose: { args: [scenario: ScenarioDocument, measured?: Measured, options?: DiagnoseOptions]; result: DiagnoseResult };
  applyEffect: { args: [scenario: ScenarioDocument, effect: DiagnosedEffect | AppliedEffect]; result: ScenarioResult };
  effectCatalog: { args: [scenario?: ScenarioDocument]; result: CatalogResult };
  parseMeasured: {
    args: [csvText: string, scenario?: ScenarioDocument | null, options?: MeasuredOptions];
    result: ParseMeasuredResult;
  };
  applyModelFile: {
    args: [scenario: ScenarioDocument, kind: ModelFileKind, text: string, name?: string];
    result: ImportResult;
  };
  version: { args: []; result: string };
}
export type Method = keyof EngineCalls;

// The calls that report progress as they go, and after how many arguments
// the worker passes its callback (the module's diagnose(scenario, measured,
// options, progress)).
export const progressArgument: Partial<Record<Method, number>> = { diagnose: 3 };

export interface Request<M extends Method = Method> {
  id: number;
  method: M;
  args: EngineCalls[M]['args'];
  // Whether to post the call's progress (a call of progressArgument).
  progress?: boolean;
}

// failure: the worker could not run the call at all (the module did not
// load, or it lacks the function); errors in the input come back inside
// result as {ok: false}. progress: how far the call has come, before its
// result.
export type Response =
  | { id: number; result: unknown }
  | { id: number; failure: string }
  | { id: number; progress: DiagnosisProgress };
