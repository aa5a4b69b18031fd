// The JavaScript face of the core: plain JS values in and out (JSON documents,
// Float64Array columns), no class handles. Every function returns a result
// object and never throws: Emscripten 3.1.6 hands C++ exceptions to JS as
// bare pointers, so each one is caught here and turned into
// {ok: false, error: {code, where, message}}.
#pragma once

#include <string>

#include <emscripten/val.h>

namespace ascent::wasm {

// scenario: a scenario JSON document as text or as a plain object.
// options: undefined, null or {sample_interval_s, until_s, diagnostics, sample_times_s}.
emscripten::val simulate(const emscripten::val& scenario, const emscripten::val& options);

// The built-in scenario as a plain object (the document `ascent example default` writes).
emscripten::val default_scenario();

// A .FLY deck's text, with the optional texts of its companion files
// {rfv, cmv, gaf} and the gas-absorption switch {agas: 0 | 1 | boolean}.
emscripten::val import_deck(const emscripten::val& fly_text, const emscripten::val& files);

// Model against measurement. measured: {time_s:[...], altitude_m:[...], ...}
// or null/undefined for the scenario's own "measured" block.
// options: {noise_m, rate_half_window_s}.
emscripten::val compare(const emscripten::val& scenario, const emscripten::val& measured, const emscripten::val& options);
// FINDCD's drag inversion and the Section 3.3 regression of its result.
emscripten::val invert_drag(const emscripten::val& scenario, const emscripten::val& measured);
// The effect catalog fitted to the measurement, ranked. options: {noise_m, effects: [ids], try_pairs}.
// progress: undefined, or a function called with {stage, done, total} after each fit.
emscripten::val diagnose(const emscripten::val& scenario, const emscripten::val& measured, const emscripten::val& options,
                         const emscripten::val& progress);
// The scenario with effects added to model.effects: effect is one diagnosed
// entry (its "applied" list) or {id, params}.
emscripten::val apply_effect(const emscripten::val& scenario, const emscripten::val& effect);
// The catalog: ids, titles, physics and parameters (nominal values for the scenario, if given).
emscripten::val effect_catalog(const emscripten::val& scenario);
// A measured-flight CSV (the core's reader: units in the header, bad rows by line).
// options: {file_name, altitude_unit: "m" | "ft", altitude_column} for logs whose altitude column has no unit.
emscripten::val parse_measured(const emscripten::val& csv_text, const emscripten::val& scenario,
                               const emscripten::val& options);

// The scenario with a seed file applied: kind "rfv" (drag model), "cmv"
// (CQ1..CQ11, GN1..GN3, CM, VL) or "gaf" (gas and film constants); name labels errors.
emscripten::val apply_model_file(const emscripten::val& scenario, const emscripten::val& kind,
                                 const emscripten::val& text, const emscripten::val& name);

std::string version();

}  // namespace ascent::wasm
