// The module's exports. Only bindings live here; the work is in marshal.cpp.
// Optional trailing arguments are overloads by arity, as embind dispatches on
// the argument count.
#include <emscripten/bind.h>

#include "marshal.hpp"

EMSCRIPTEN_BINDINGS(ascent) {
  using emscripten::function;
  using emscripten::optional_override;
  using emscripten::val;
  namespace api = ascent::wasm;

  function("simulate", &api::simulate);
  function("simulate", optional_override([](const val& scenario) { return api::simulate(scenario, val::undefined()); }));
  function("defaultScenario", &api::default_scenario);
  function("importDeck", &api::import_deck);
  function("importDeck", optional_override([](const val& fly) { return api::import_deck(fly, val::undefined()); }));
  function("compare", &api::compare);
  function("compare", optional_override([](const val& s, const val& m) { return api::compare(s, m, val::undefined()); }));
  function("compare", optional_override([](const val& s) { return api::compare(s, val::undefined(), val::undefined()); }));
  function("invertDrag", &api::invert_drag);
  function("invertDrag", optional_override([](const val& s) { return api::invert_drag(s, val::undefined()); }));
  function("diagnose", &api::diagnose);
  function("diagnose", optional_override([](const val& s, const val& m, const val& o) {
             return api::diagnose(s, m, o, val::undefined());
           }));
  function("diagnose", optional_override([](const val& s, const val& m) {
             return api::diagnose(s, m, val::undefined(), val::undefined());
           }));
  function("diagnose", optional_override([](const val& s) {
             return api::diagnose(s, val::undefined(), val::undefined(), val::undefined());
           }));
  function("applyEffect", &api::apply_effect);
  function("effectCatalog", &api::effect_catalog);
  function("effectCatalog", optional_override([]() { return api::effect_catalog(val::undefined()); }));
  function("parseMeasured", &api::parse_measured);
  function("parseMeasured", optional_override([](const val& csv, const val& s) {
             return api::parse_measured(csv, s, val::undefined());
           }));
  function("parseMeasured", optional_override([](const val& csv) {
             return api::parse_measured(csv, val::undefined(), val::undefined());
           }));
  function("applyModelFile", &api::apply_model_file);
  function("applyModelFile", optional_override([](const val& s, const val& k, const val& t) {
             return api::apply_model_file(s, k, t, val::undefined());
           }));
  function("version", &api::version);
}
