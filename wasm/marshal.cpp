#include "marshal.hpp"

#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <emscripten/em_js.h>
#include <emscripten/em_macros.h>
#include <nlohmann/json.hpp>

#include "ascent/compare.hpp"
#include "ascent/deck_io.hpp"
#include "ascent/diagnosis.hpp"
#include "ascent/drag_inversion.hpp"
#include "ascent/drag_regression.hpp"
#include "ascent/flight_data.hpp"
#include "ascent/error.hpp"
#include "ascent/result_json.hpp"
#include "ascent/scenario_json.hpp"
#include "ascent/simulation.hpp"

namespace ascent::wasm {

using emscripten::val;
using nlohmann::json;
using nlohmann::ordered_json;

namespace {

val failure(const char* code, const std::string& where, const std::string& message) {
  val error = val::object();
  error.set("code", std::string(code));
  error.set("where", where);
  error.set("message", message);
  val out = val::object();
  out.set("ok", false);
  out.set("error", error);
  return out;
}

// An input error, with every other field refused in the same pass as
// "errors" (the first included), so that the page can mark them all.
val input_failure(const InputError& e) {
  val out = failure("input", e.where(), e.what());
  if (e.others().empty()) return out;
  val errors = val::array();
  errors.call<void>("push", out["error"]);
  for (const InputError& other : e.others()) {
    val error = val::object();
    error.set("code", std::string("input"));
    error.set("where", other.where());
    error.set("message", std::string(other.what()));
    errors.call<void>("push", error);
  }
  out.set("errors", errors);
  return out;
}

// Runs body and turns whatever it throws into a failure result: nothing may
// cross into JavaScript as an exception.
template <typename Body>
val guarded(Body&& body) {
  try {
    return body();
  } catch (const InputError& e) {
    return input_failure(e);
  } catch (const ModelError& e) {
    return failure("model", "", e.what());
  } catch (const std::exception& e) {
    return failure("internal", "", e.what());
  } catch (...) {
    return failure("internal", "", "an unexpected C++ exception");
  }
}

bool is_plain_object(const val& v) {
  return v.typeOf().as<std::string>() == "object" && !v.isNull() && !v.isArray();
}

}  // namespace
}  // namespace ascent::wasm

// The JSON text of a JavaScript value, or what keeps it from having one, as
// {ok, text} or {ok: false, where, message}. JSON.stringify writes NaN and
// Infinity as null, which the core reads as "not given" (QA: a stop time of
// -Infinity flew the default 3 h), and throws on a cycle, a BigInt, a getter
// that throws or a nesting too deep for its stack: an exception that would
// cross the API; a lone UTF-16 surrogate in a string made the whole document
// "not valid JSON". `where` is the path of the value inside the argument.
EM_JS(emscripten::EM_VAL, ascent_json_text, (emscripten::EM_VAL handle), {
  const value = Emval.toValue(handle);
  const paths = new WeakMap();
  let problem = null;
  let text;
  try {
    text = JSON.stringify(value, function(key, v) {
      if (problem) return undefined;
      const base = paths.get(this);
      const path = base === undefined ? "" : Array.isArray(this) ? base + "[" + key + "]" : base ? base + "." + key : key;
      if (typeof v === "number" && !Number.isFinite(v)) {
        problem = {where : path, message : "must be a finite number (got " + String(v) + ")"};
        return undefined;
      }
      if (typeof v === "bigint") {
        problem = {where : path, message : "must be a number (got the BigInt " + String(v) + "n)"};
        return undefined;
      }
      if (typeof v === "string") {
        for (let i = 0; i < v.length; ++i) {
          const c = v.charCodeAt(i);
          if (c < 0xD800 || c > 0xDFFF) continue;
          if (c <= 0xDBFF && i + 1 < v.length && v.charCodeAt(i + 1) >= 0xDC00 && v.charCodeAt(i + 1) <= 0xDFFF) {
            ++i;
            continue;
          }
          problem = {where : path, message : "holds half of a UTF-16 surrogate pair at character " + String(i + 1) +
                                             ", which no UTF-8 text can hold"};
          return undefined;
        }
      }
      if (v !== null && typeof v === "object") paths.set(v, path);
      return v;
    });
  } catch (e) {
    const why = e instanceof RangeError ? "is nested too deeply to read"
              : /circular|cyclic/i.test(String(e && e.message)) ? "refers to itself (a cycle), which a JSON document cannot hold"
              : "could not be read: " + String(e && e.message || e);
    problem = {where : "", message : why};
  }
  return Emval.toHandle(problem ? {ok : false, where : problem.where, message : problem.message} : {ok : true, text : text});
});

// Calls f(arg) and returns what it threw, as text, or null when it did not throw.
EM_JS(emscripten::EM_VAL, ascent_call_catching, (emscripten::EM_VAL f, emscripten::EM_VAL arg), {
  try {
    Emval.toValue(f)(Emval.toValue(arg));
    return Emval.toHandle(null);
  } catch (e) {
    return Emval.toHandle(String(e && e.message || e));
  }
});

namespace ascent::wasm {
namespace {

// JSON text of a plain object given as the argument `where`; a value no JSON holds is refused at its path.
std::string stringify(const val& v, const std::string& where) {
  const val r = val::take_ownership(ascent_json_text(v.as_handle()));
  if (r["ok"].as<bool>()) return r["text"].as<std::string>();
  const std::string path = r["where"].as<std::string>();
  throw InputError(path.empty() ? where : where == "document" ? path : where + "." + path,
                   r["message"].as<std::string>());
}

// A JSON document given as text or as a plain object, as text.
std::string document_text(const val& v, const std::string& where) {
  if (v.isString()) return v.as<std::string>();
  if (is_plain_object(v)) return stringify(v, where);
  throw InputError(where, "must be a JSON document, as text or as a plain object");
}

// An optional plain-object argument ({} when undefined or null).
json object_argument(const val& v, const std::string& where) {
  if (v.isUndefined() || v.isNull()) return json::object();
  if (!is_plain_object(v)) throw InputError(where, "must be a plain object");
  return json::parse(stringify(v, where));
}

std::string text_argument(const val& v, const std::string& where) {
  if (!v.isString()) throw InputError(where, "must be text (got " + v.typeOf().as<std::string>() + ")");
  return v.as<std::string>();
}

val to_js(const ordered_json& j) {
  return val::global("JSON").call<val>("parse", j.dump(-1, ' ', false, json::error_handler_t::replace));
}

double positive_seconds(const std::string& where, const json& v) {
  if (!v.is_number()) throw InputError(where, "must be a number of seconds (got " + std::string(v.type_name()) + ")");
  const double seconds = v.get<double>();
  require_above(where, seconds, 0.0, "s");
  return seconds;
}

SimulationOptions simulation_options(const val& options, const Scenario& scenario) {
  SimulationOptions o;
  o.sample_interval_s = scenario.integration.output_interval_s;
  const json given = object_argument(options, "options");
  for (const auto& [key, value] : given.items()) {
    const std::string where = "options." + key;
    if (key == "sample_interval_s") {
      o.sample_interval_s = positive_seconds(where, value);
      o.interval_field = where;
    } else if (key == "until_s") {
      o.stop_time_s = positive_seconds(where, value);
      o.stop_time_field = where;
    } else if (key == "diagnostics") {
      if (!value.is_boolean()) throw InputError(where, "must be true or false");
      o.diagnostics = value.get<bool>();
    } else if (key == "sample_times_s") {
      if (!value.is_array()) throw InputError(where, "must be an array of flight times in seconds");
      o.sample_times_field = where;
      for (std::size_t i = 0; i < value.size(); ++i) {
        if (!value[i].is_number()) throw InputError(where + "[" + std::to_string(i) + "]", "must be a number");
        o.sample_times_s.push_back(value[i].get<double>());
      }
    } else {
      throw InputError(where, "is not an option (known: sample_interval_s, until_s, diagnostics, sample_times_s)");
    }
  }
  return o;
}

// The trajectory as a channel list and one owned Float64Array per channel.
void put_columns(const Trajectory& trajectory, val& out) {
  val channels = val::array();
  val columns = val::object();
  for (const Channel c : trajectory.available()) {
    const ChannelInfo& info = trajectory_channels()[static_cast<int>(c)];
    val channel = val::object();
    channel.set("id", std::string(info.id));
    channel.set("label", std::string(info.label));
    channel.set("unit", std::string(info.unit));
    channels.call<void>("push", channel);
    const std::vector<double>& values = trajectory.column(c);
    // slice() copies out of the wasm heap, which may move when memory grows.
    columns.set(std::string(info.id), val(emscripten::typed_memory_view(values.size(), values.data())).call<val>("slice"));
  }
  out.set("channels", channels);
  out.set("columns", columns);
}

}  // namespace

val simulate(const val& scenario, const val& options) {
  return guarded([&] {
    const FlightModel model(scenario_from_json_text(document_text(scenario, "document")));
    const auto success = [](const SimulationResult& result) {
      val out = val::object();
      out.set("ok", true);
      out.set("summary", to_js(summary_to_json(result)));
      put_columns(result.trajectory, out);
      return out;
    };
    try {
      return success(ascent::simulate(model, simulation_options(options, model.scenario())));
    } catch (const FlightFailure& e) {
      // The model's failure, with the flight up to it as "partial".
      val out = failure("model", "", e.what());
      out.set("partial", success(e.partial()));
      return out;
    } catch (const FlightInputError& e) {
      // An input error the flight found partway, likewise.
      val out = failure("input", e.where(), e.what());
      out.set("partial", success(e.partial()));
      return out;
    }
  });
}

val default_scenario() {
  return guarded([] { return to_js(scenario_to_json(ascent::default_scenario())); });
}

val import_deck(const val& fly_text, const val& files) {
  return guarded([&] {
    std::istringstream fly(text_argument(fly_text, "deck.fly"));
    Scenario scenario = read_fly(fly, "deck.fly");
    const json companions = object_argument(files, "files");
    for (const auto& [key, value] : companions.items())
      if (key != "rfv" && key != "cmv" && key != "gaf" && key != "agas")
        throw InputError("files." + key, "is not a companion file (known: rfv, cmv, gaf, agas)");
    // Reads files.<key> when given, naming it deck.<key> in messages.
    auto with_file = [&](const std::string& key, auto&& read) {
      if (!companions.contains(key) || companions[key].is_null()) return;
      if (!companions[key].is_string()) throw InputError("files." + key, "must be the file's text");
      std::istringstream in(companions[key].get<std::string>());
      read(in, "deck." + key);
    };
    // The same order as the CLI's --gaf, --cmv, --rfv, --agas.
    with_file("gaf", [&](std::istream& in, const std::string& name) { read_gaf(in, name, scenario.model, &scenario.import_notes); });
    with_file("cmv", [&](std::istream& in, const std::string& name) { read_cmv(in, name, scenario.model, &scenario.import_notes); });
    with_file("rfv", [&](std::istream& in, const std::string& name) { scenario.model.drag = read_rfv(in, name); });
    if (companions.contains("agas") && !companions["agas"].is_null()) {
      const json& agas = companions["agas"];
      if (agas.is_boolean()) scenario.model.heat.gas_absorption = agas.get<bool>();
      else if (agas.is_number() && (agas.get<double>() == 0.0 || agas.get<double>() == 1.0))
        scenario.model.heat.gas_absorption = agas.get<double>() == 1.0;
      else throw InputError("files.agas", "must be 0, 1, true or false");
    }
    const FlightModel check(scenario);  // an imported deck must describe a flight that can run
    val out = val::object();
    out.set("ok", true);
    out.set("scenario", to_js(scenario_to_json(scenario)));
    out.set("notes", to_js(json(scenario.import_notes)));
    return out;
  });
}

namespace {

Scenario scenario_argument(const val& scenario) { return scenario_from_json_text(document_text(scenario, "document")); }

MeasuredFlight measured_argument(const val& measured, const Scenario& scenario) {
  if (measured.isUndefined() || measured.isNull()) {
    if (!scenario.measured) throw InputError("measured", "no measured flight given and the scenario has none");
    return *scenario.measured;
  }
  if (!is_plain_object(measured)) throw InputError("measured", "must be {time_s: [...], altitude_m: [...]}");
  return measured_from_json(json::parse(stringify(measured, "measured")), "measured");
}

std::optional<double> noise_option(const json& options) {
  if (!options.contains("noise_m") || options["noise_m"].is_null()) return std::nullopt;
  if (!options["noise_m"].is_number() || !(options["noise_m"].get<double>() > 0.0))
    throw InputError("options.noise_m", "must be a positive number of metres");
  return options["noise_m"].get<double>();
}

void only_known(const json& options, std::initializer_list<const char*> known) {
  for (const auto& item : options.items()) {
    bool ok = false;
    std::string list;
    for (const char* k : known) {
      ok = ok || item.key() == k;
      list += (list.empty() ? "" : ", ") + std::string(k);
    }
    if (!ok) throw InputError("options." + item.key(), "is not an option (known: " + list + ")");
  }
}

val success(const char* key, const ordered_json& result) {
  val out = val::object();
  out.set("ok", true);
  out.set(key, to_js(result));
  return out;
}

}  // namespace

val compare(const val& scenario_value, const val& measured_value, const val& options_value) {
  return guarded([&] {
    const Scenario scenario = scenario_argument(scenario_value);
    const MeasuredFlight measured = measured_argument(measured_value, scenario);
    const json options = object_argument(options_value, "options");
    only_known(options, {"noise_m", "rate_half_window_s"});
    ComparisonOptions o;
    o.noise_m = noise_option(options);
    if (options.contains("rate_half_window_s"))
      o.rate_half_window_s = positive_seconds("options.rate_half_window_s", options["rate_half_window_s"]);
    try {
      return success("result", comparison_to_json(compare_flight(FlightModel(scenario), measured, o), true));
    } catch (const ComparisonFailure& e) {
      // The model's failure, with the comparison up to it as "partial".
      val out = failure("model", "", e.what());
      out.set("partial", to_js(comparison_to_json(e.partial(), true)));
      return out;
    } catch (const ComparisonInputError& e) {
      // An input error the flight found partway, likewise.
      val out = failure("input", e.where(), e.what());
      out.set("partial", to_js(comparison_to_json(e.partial(), true)));
      return out;
    }
  });
}

val invert_drag(const val& scenario_value, const val& measured_value) {
  return guarded([&] {
    const Scenario scenario = scenario_argument(scenario_value);
    const DragInversion inversion = ascent::invert_drag(scenario, measured_argument(measured_value, scenario));
    std::vector<DragFit> fits;
    std::string note;
    try {
      fits = fit_drag_models(inversion.intervals);
    } catch (const InputError& e) {
      note = e.what();
    }
    ordered_json result = inversion_to_json(inversion, fits);
    if (!note.empty()) result["fit_note"] = note;
    return success("result", result);
  });
}

val diagnose(const val& scenario_value, const val& measured_value, const val& options_value, const val& progress) {
  return guarded([&] {
    const Scenario scenario = scenario_argument(scenario_value);
    const MeasuredFlight measured = measured_argument(measured_value, scenario);
    const json options = object_argument(options_value, "options");
    only_known(options, {"noise_m", "model_accuracy_m", "effects", "try_pairs"});
    DiagnosisOptions o;
    o.comparison.noise_m = noise_option(options);
    if (options.contains("model_accuracy_m")) {
      const json& a = options["model_accuracy_m"];
      if (!a.is_number() || !(a.get<double>() >= 0.0 && a.get<double>() <= 1000.0))
        throw InputError("options.model_accuracy_m", "must be a number of metres from 0 to 1000");
      o.model_accuracy_m = a.get<double>();
    }
    if (options.contains("effects")) {
      if (!options["effects"].is_array() || options["effects"].empty())
        throw InputError("options.effects", "must be an array of one or more effect ids (leave it out for the whole catalog)");
      for (const auto& id : options["effects"]) {
        if (!id.is_string()) throw InputError("options.effects", "must be an array of effect ids");
        o.only.push_back(find_effect(id.get<std::string>(), "options.effects").id());
      }
    }
    if (options.contains("try_pairs")) {
      if (!options["try_pairs"].is_boolean()) throw InputError("options.try_pairs", "must be true or false");
      o.try_pairs = options["try_pairs"].get<bool>();
    }
    if (!progress.isUndefined() && !progress.isNull()) {
      if (progress.typeOf().as<std::string>() != "function")
        throw InputError("progress", "must be a function of {stage, done, total}, or left out");
      o.progress = [&progress](const DiagnosisProgress& p) {
        val now = val::object();
        now.set("stage", p.stage);
        now.set("done", static_cast<double>(p.done));
        now.set("total", static_cast<double>(p.total));
        const val threw = val::take_ownership(ascent_call_catching(progress.as_handle(), now.as_handle()));
        if (!threw.isNull()) throw InputError("progress", "the progress function threw: " + threw.as<std::string>());
      };
    }
    const Diagnosis d = ascent::diagnose(scenario, measured, o);
    ordered_json result = diagnosis_to_json(d);
    result["comparison"] = comparison_to_json(d.baseline, true);
    return success("result", result);
  });
}

val apply_effect(const val& scenario_value, const val& effect_value) {
  return guarded([&] {
    Scenario scenario = scenario_argument(scenario_value);
    const json effect = object_argument(effect_value, "effect");
    std::vector<json> entries;
    if (effect.contains("applied")) {
      if (!effect["applied"].is_array()) throw InputError("effect.applied", "must be an array of {id, params}");
      for (const auto& e : effect["applied"]) entries.push_back(e);
    } else {
      entries.push_back(effect);
    }
    EffectDiagnosis diagnosed;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const std::string where = "effect" + (entries.size() > 1 ? ".applied[" + std::to_string(i) + "]" : std::string());
      const json& e = entries[i];
      if (!e.contains("id") || !e["id"].is_string()) throw InputError(where + ".id", "is required (an effect id)");
      AppliedEffect applied;
      applied.id = e["id"].get<std::string>();
      const Effect& definition = find_effect(applied.id, where + ".id");
      if (e.contains("params")) {
        if (!e["params"].is_object()) throw InputError(where + ".params", "must be an object of parameter values");
        for (const auto& [name, v] : e["params"].items()) {
          // A diagnosed entry carries {value, sigma, ...}; a plain one the number.
          const json& number = v.is_object() && v.contains("value") ? v["value"] : v;
          if (!number.is_number()) throw InputError(where + ".params." + name, "must be a number");
          applied.params[name] = number.get<double>();
        }
      }
      effect_values(definition, applied, scenario, where);
      diagnosed.applied.push_back(applied);
    }
    // As the CLI's --apply: members left at their nominal values are not written.
    scenario = apply_diagnosed_effect(scenario, diagnosed);
    const FlightModel check(scenario);
    return success("scenario", scenario_to_json(scenario));
  });
}

val effect_catalog(const val& scenario_value) {
  return guarded([&] {
    const Scenario scenario = scenario_value.isUndefined() || scenario_value.isNull()
                                  ? ascent::default_scenario()
                                  : scenario_argument(scenario_value);
    return success("effects", effect_catalog_to_json(scenario));
  });
}

val parse_measured(const val& csv_text, const val& scenario_value, const val& options_value) {
  return guarded([&] {
    const Scenario scenario = scenario_value.isUndefined() || scenario_value.isNull()
                                  ? ascent::default_scenario()
                                  : scenario_argument(scenario_value);
    const Atmosphere atmosphere = build_atmosphere(scenario);
    MeasuredReadOptions o = read_options_for(scenario, atmosphere);
    const json options = object_argument(options_value, "options");
    only_known(options, {"file_name", "altitude_unit", "altitude_column"});
    const auto text_option = [&](const char* key) {
      if (!options.contains(key) || options[key].is_null()) return std::string();
      if (!options[key].is_string()) throw InputError(std::string("options.") + key, "must be text");
      return options[key].get<std::string>();
    };
    const std::string name = options.contains("file_name") ? text_option("file_name") : "measured.csv";
    o.altitude_unit = text_option("altitude_unit");
    if (!o.altitude_unit.empty() && o.altitude_unit != "m" && o.altitude_unit != "ft")
      throw InputError("options.altitude_unit", "must be \"m\" or \"ft\" (got \"" + o.altitude_unit + "\")");
    o.altitude_column = text_option("altitude_column");
    const MeasuredReadReport report = read_measured_csv(text_argument(csv_text, name), name, o);
    ordered_json result = {{"measured", measured_to_json(report.flight)},
                           {"warnings", report.warnings},
                           {"skipped_rows", report.skipped_rows},
                           {"merged_rows", report.merged_rows},
                           {"skipped_cells", report.skipped_cells},
                           {"notes", report.notes},
                           {"release_utc", report.release_utc ? ordered_json(*report.release_utc) : ordered_json(nullptr)},
                           {"launch_offset_s", report.launch_offset_s},
                           {"altitude_source", report.altitude_source}};
    return success("result", result);
  });
}

val apply_model_file(const val& scenario_value, const val& kind_value, const val& text_value, const val& name_value) {
  return guarded([&] {
    Scenario scenario = scenario_argument(scenario_value);
    const std::string kind = text_argument(kind_value, "kind");
    const std::string name = name_value.isString() ? name_value.as<std::string>() : "file." + kind;
    std::istringstream in(text_argument(text_value, name));
    std::vector<std::string> notes;  // the .GAF's or .CMV's null values, each kept at FROUDE's DATA value
    if (kind == "gaf") read_gaf(in, name, scenario.model, &notes);
    else if (kind == "cmv") read_cmv(in, name, scenario.model, &notes);
    else if (kind == "rfv") scenario.model.drag = read_rfv(in, name);
    else throw InputError("kind", "must be \"rfv\", \"cmv\" or \"gaf\" (got \"" + kind + "\")");
    const FlightModel check(scenario);
    val out = success("scenario", scenario_to_json(scenario));
    out.set("notes", to_js(json(notes)));
    return out;
  });
}

std::string version() { return ASCENT_VERSION; }

}  // namespace ascent::wasm
