// The ascent command-line tool. Its flags, CSV columns and JSON fields are a
// contract (README, "Command line"): keep them.
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <algorithm>
#include <map>
#include <new>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ascent/deck_io.hpp"
#include "ascent/diagnosis.hpp"
#include "ascent/drag_inversion.hpp"
#include "ascent/drag_regression.hpp"
#include "ascent/flight_data.hpp"
#include "ascent/error.hpp"
#include "ascent/result_json.hpp"
#include "ascent/scenario_json.hpp"
#include "ascent/simulation.hpp"
#include "ascent/text_file.hpp"

namespace {

using namespace ascent;

const char* usage = R"(usage:
  ascent simulate FILE [--rfv F.rfv] [--cmv F.cmv] [--gaf F.gaf] [--agas 0|1]
                       [--until SECONDS] [--out trajectory.csv] [--json]
  ascent compare FILE [...] [--measured M.csv] [--noise METRES] [--json]
  ascent invert-drag FILE [...] [--measured M.csv] [--json]
  ascent diagnose FILE [...] [--measured M.csv] [--noise METRES] [--model-accuracy METRES]
                       [--effects ID,ID] [--json] [--apply ID --out scenario.json]
  ascent effects [FILE [...]] [--json]
  ascent synthesize FILE [...] [--effect ID:NAME=VALUE[,NAME=VALUE]]... [--noise METRES]
                       [--interval SECONDS] [--until SECONDS] [--seed N] [--pad SECONDS] --out measured.csv
  ascent convert FILE.fly [--rfv F.rfv] [--cmv F.cmv] [--gaf F.gaf] [--agas 0|1] --to scenario.json
  ascent example [default] [--to scenario.json]

FILE is a scenario JSON document or a .FLY deck; "-" reads standard input.
[...] stands for --rfv, --cmv, --gaf and --agas, as simulate shows them.
The measured flight comes from --measured (CSV), else from the scenario's
"measured" block or the deck's flight points. For a log whose altitude
column has no unit ("altitude", "GPS altitude"), give --altitude-unit m|ft
(and --altitude-column NAME to pick the column). Times are seconds from
release; all outputs are SI.
)";

// Indented JSON text. A title read from a deck may hold bytes that are not
// UTF-8 (an old editor's code page); they become U+FFFD, as in the WASM API,
// rather than failing the whole document.
template <class Json>
std::string json_text(const Json& j) {
  return j.dump(2, ' ', false, Json::error_handler_t::replace);
}

struct Arguments {
  std::string command;
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;
  bool json = false;
};

Arguments parse(int argc, char** argv) {
  Arguments a;
  if (argc < 2) throw InputError("", "no command given\n" + std::string(usage));
  a.command = argv[1];
  static const std::vector<std::string> with_value = {"--rfv",      "--cmv",   "--gaf",   "--agas",  "--until",
                                                      "--out",      "--to",    "--measured", "--noise", "--apply",
                                                      "--effects",  "--effect", "--interval", "--seed", "--pad", "--model-accuracy",
                                                      "--altitude-unit", "--altitude-column"};
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--json") {
      if (a.json) throw InputError(arg, "is given twice: give it once");
      a.json = true;
    } else if (arg.rfind("--", 0) == 0) {
      bool known = false;
      for (const std::string& w : with_value) known = known || w == arg;
      if (!known) throw InputError(arg, "unknown option\n" + std::string(usage));
      if (i + 1 >= argc) throw InputError(arg, "needs a value");
      const std::string value = argv[++i];
      // --effect may be repeated: the values are kept in order, separated by
      // ';'. Any other option given twice is an error (the last one once won
      // without a word: --effects drag.froude --effects gas_leak fitted one).
      if (arg == "--effect" && a.options.count(arg)) a.options[arg] += ";" + value;
      else if (a.options.count(arg))
        throw InputError(arg, "is given twice (" + ascent::quoted(a.options[arg]) + " and " + ascent::quoted(value) +
                                  "): give it once" + (arg == "--effects" ? ", with the ids separated by commas" : ""));
      else a.options[arg] = value;
    } else {
      a.positional.push_back(arg);
    }
  }
  return a;
}

void refuse_overwriting_an_input(const Arguments& a);

// The options each command reads: any other is an error, not ignored (a
// script that passes --until to compare must learn that it has no effect).
void check_options(const Arguments& a) {
  const std::vector<std::string> model = {"--rfv", "--cmv", "--gaf", "--agas"};
  const std::vector<std::string> measured = {"--measured", "--altitude-unit", "--altitude-column"};
  const auto join = [](std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  const std::map<std::string, std::vector<std::string>> allowed = {
      {"simulate", join(model, {"--until", "--out", "--json"})},
      {"compare", join(join(model, measured), {"--noise", "--json"})},
      {"invert-drag", join(join(model, measured), {"--json"})},
      {"diagnose", join(join(model, measured), {"--noise", "--model-accuracy", "--effects", "--apply", "--out", "--json"})},
      {"synthesize", join(model, {"--effect", "--noise", "--interval", "--until", "--seed", "--pad", "--out"})},
      {"effects", join(model, {"--json"})},
      {"convert", join(model, {"--to"})},
      {"example", {"--to"}},
  };
  const auto it = allowed.find(a.command);
  if (it == allowed.end()) return;  // an unknown command is reported as such
  const auto takes = [&](const std::string& option) {
    return std::find(it->second.begin(), it->second.end(), option) != it->second.end();
  };
  const auto refuse = [&](const std::string& option) {
    std::string list;
    for (const std::string& o : it->second) list += (list.empty() ? "" : ", ") + o;
    throw InputError(option, "is not an option of " + a.command + " (it takes " + list + ")");
  };
  for (const auto& [option, value] : a.options)
    if (!takes(option)) refuse(option);
  if (a.json && !takes("--json")) refuse("--json");
  if (a.positional.size() > 1)
    throw InputError(a.positional[1], "is a second FILE: " + a.command + " reads one");
  if (a.options.count("--measured") && a.options.at("--measured") == "-" && !a.positional.empty() && a.positional[0] == "-")
    throw InputError("--measured", "\"-\" (standard input) is already FILE: give one of them a file");
  if (a.command == "diagnose" && a.options.count("--out") && !a.options.count("--apply"))
    throw InputError("--out", "writes the scenario with an effect added: give --apply ID with it");
  if (a.command == "simulate" && a.json && a.options.count("--out") && a.options.at("--out") == "-")
    throw InputError("--out", "\"-\" and --json would both write to standard output: give --out a file");
  for (const char* file : {"--rfv", "--cmv", "--gaf"})
    if (a.options.count(file) && a.options.at(file) == "-")
      throw InputError(file, "reads a file: standard input (\"-\") is for FILE or --measured");
  refuse_overwriting_an_input(a);
}

// An output that is one of the command's own inputs (the same path, a link
// to it) is refused before anything is written: QA's `simulate self.fly
// --out self.fly` replaced the deck with its trajectory.
void refuse_overwriting_an_input(const Arguments& a) {
  std::vector<std::pair<std::string, std::string>> inputs;  // what names it, the path
  if (!a.positional.empty() && a.positional[0] != "-") inputs.push_back({"FILE", a.positional[0]});
  for (const char* option : {"--rfv", "--cmv", "--gaf", "--measured"})
    if (a.options.count(option) && a.options.at(option) != "-") inputs.push_back({option, a.options.at(option)});
  for (const char* output : {"--out", "--to"}) {
    if (!a.options.count(output) || a.options.at(output) == "-") continue;
    const std::string& path = a.options.at(output);
    for (const auto& [name, input] : inputs) {
      std::error_code ec;
      if (std::filesystem::equivalent(path, input, ec) && !ec)
        throw InputError(output, "\"" + path + "\" is " + (name == "FILE" ? "the input FILE" : "the " + name + " file") +
                                     ": writing it would overwrite the input; give another path");
    }
  }
}

// The scenario FILE as its messages name it.
std::string scenario_name(const Arguments& a) { return a.positional[0] == "-" ? "stdin" : a.positional[0]; }

// Runs body; an error about a scenario field ("controls[0].mass_kg") is
// named at the file the scenario came from, as the reader names its own,
// and at the line a deck gave it on (`origins`, Scenario::field_origins).
template <class Body>
void in_scenario_file(const std::string& name, const std::map<std::string, std::string>& origins, Body&& body) {
  try {
    body();
  } catch (const InputError& e) {
    throw e.at_file(name, origins);
  }
}

Scenario load(const Arguments& a) {
  if (a.positional.empty()) throw InputError("FILE", "is missing (a scenario .json or a .FLY deck)");
  const std::string& path = a.positional[0];
  Scenario s = path == "-" ? read_scenario_text(read_text_stream(std::cin, "stdin"), "stdin") : read_scenario_file(path);
  if (auto it = a.options.find("--gaf"); it != a.options.end()) apply_gaf_file(s, it->second);
  if (auto it = a.options.find("--cmv"); it != a.options.end()) apply_cmv_file(s, it->second);
  if (auto it = a.options.find("--rfv"); it != a.options.end()) apply_rfv_file(s, it->second);
  for (const std::string& note : s.import_notes) std::cerr << "ascent: note: " << note << '\n';
  if (auto it = a.options.find("--agas"); it != a.options.end()) {
    if (it->second != "0" && it->second != "1") throw InputError("--agas", "must be 0 or 1 (got " + quoted(it->second) + ")");
    s.model.heat.gas_absorption = it->second == "1";
  }
  // The model's own checks (ranges, the sounding, the optics) and a run's
  // (the controls, the integration), with the file they came from: a deck's
  // values are named by their scenario fields, in SI.
  in_scenario_file(scenario_name(a), s.field_origins, [&] {
    const FlightModel checked(s);
    SimulationOptions run;
    run.sample_interval_s = s.integration.output_interval_s;
    run.record = false;  // the output grid is checked by simulate, with --until
    check_run(s, run);
  });
  return s;
}

// Numeric flags are decimal numbers, as the CSV reader's cells: strtod
// alone took --until 0x10 as 16 s.
double seconds_option(const Arguments& a, const std::string& name) {
  const std::string& text = a.options.at(name);
  double v = 0.0;
  if (!parse_decimal(text, v) || !(v > 0.0))
    throw InputError(name, "must be a positive number of seconds, in decimal (got " + quoted(text) + ")");
  return v;
}

// --until: the stop time, from 1 s to 30 days as the scenario's.
double until_option(const Arguments& a) {
  const double v = seconds_option(a, "--until");
  require_range("--until", v, 1.0, max_stop_time_s, "s");
  return v;
}

// Writes to path ("-": standard output) what write(stream) writes.
template <class Write>
void write_to(const std::string& path, Write&& write) {
  if (path == "-") {
    write(std::cout);
    return;
  }
  errno = 0;
  std::ofstream out(path);
  if (!out) throw InputError(path, std::string("cannot be written") + (errno ? " (" + std::string(std::strerror(errno)) + ")" : ""));
  write(out);
  if (!out) throw InputError(path, "could not be written completely");
}

void write_text(const std::string& path, const std::string& text) {
  write_to(path, [&](std::ostream& out) { out << text; });
}

// The trajectory CSV, written as it is formatted.
void write_trajectory(const std::string& path, const Trajectory& trajectory) {
  write_to(path, [&](std::ostream& out) { trajectory.write_csv(out); });
}

// Rounds values that print as -0.00 to zero.
double tidy(double v) { return std::abs(v) < 0.005 ? 0.0 : v; }

void print_summary(const Scenario& s, const SimulationResult& r) {
  const FlightSummary& f = r.summary;
  std::printf("%s\n", s.title.empty() ? "(untitled scenario)" : s.title.c_str());
  if (f.time_to_float_s)
    std::printf("  float: %.0f m after %.0f s (%.2f h)%s\n", *f.float_altitude_m, *f.time_to_float_s,
                *f.time_to_float_s / 3600.0, f.envelope_full ? ", envelope full" : ", envelope never filled");
  else if (f.termination == event_name(FlightEvent::Kind::landed) && f.final_time_s <= 1.0) {
    // Down at release: say why, as the page does (QA: "float: not reached by 0 s").
    const double free_lift = s.load.free_lift_fraction;
    std::printf("  float: none, landed at release: it is too heavy to rise%s\n",
                free_lift < 0.0    ? (": the free lift is negative (" + format_number(free_lift * 100.0) + " %)").c_str()
                : free_lift == 0.0 ? ": the free lift is zero"
                                   : " (its lift does not exceed its weight)");
  } else
    std::printf("  float: not reached by %.0f s\n", f.final_time_s);
  std::printf("  ascent rate: %.2f to %.2f m/s\n", tidy(f.min_ascent_rate_mps), tidy(f.max_ascent_rate_mps));
  std::printf("  maximum altitude: %.0f m; at %.0f s: %.0f m\n", f.max_altitude_m, f.final_time_s, f.final_altitude_m);
  // The gas let out, through the ducts and the valve, and by a leak the
  // gas_leak effect adds (QA: a leak's loss read as "vented" by a balloon
  // that never filled).
  const bool leaks = std::any_of(s.model.effects.begin(), s.model.effects.end(),
                                 [](const AppliedEffect& e) { return e.id == "gas_leak"; });
  std::printf("  gas %s: %.2f kg of %.2f kg; ballast used: %.2f kg\n", leaks ? "vented or leaked" : "vented",
              tidy(f.gas_vented_kg), f.initial_gas_mass_kg, tidy(f.ballast_used_kg));
  const int solar_minutes = static_cast<int>(std::lround(f.local_solar_time_at_release_h * 60.0)) % 1440;
  std::printf("  sun at release: %.1f deg %s the horizon, %02d:%02d local solar time",
              std::abs(f.sun_elevation_at_release_deg), f.sun_elevation_at_release_deg >= 0.0 ? "above" : "below",
              solar_minutes / 60, solar_minutes % 60);
  for (const FlightSummary::SunCrossing& c : f.sunsets_and_sunrises)
    std::printf("; %s at %.0f s (%.2f h), %.0f m", c.sunrise ? "sunrise" : "sunset", c.time_s, c.time_s / 3600.0,
                c.altitude_m);
  std::printf("\n");
  // The float's oscillation (ten or more fills and slacks an hour) is one
  // line between its first and its last event; --json lists them all.
  const auto print_event = [](const FlightEvent& e) {
    std::printf("  %-13s t=%9.1f s  z=%8.1f m  %s\n", event_name(e.kind), e.time_s, e.altitude_m, e.description.c_str());
  };
  const std::vector<Oscillation> oscillations = float_oscillations(r.events);
  auto next = oscillations.begin();
  for (std::size_t i = 0; i < r.events.size();) {
    if (next != oscillations.end() && i == next->begin) {
      std::printf("  %-13s t=%9.1f s to %.1f s  z=%8.1f to %.1f m  in turn, %zu times (the float's oscillation)\n",
                  "full/slack", next->time_s, next->to_time_s, next->lowest_m, next->highest_m, next->count());
      i = next->end;
      ++next;
      continue;
    }
    print_event(r.events[i++]);
  }
  if (const auto& above = f.above_atmosphere)
    std::printf("  above the atmosphere's top level (%.0f m) from %.0f s, up to %.0f m: the air there is taken at "
                "the top level's %.1f K (the seed's VIRON has no rule there); give levels up to the flight's top\n",
                above->top_m, above->time_s, f.max_altitude_m, above->top_temperature_K);
  for (const FlightSummary::ControlNotDone& c : f.controls_not_done) {
    if (c.effect.empty())
      std::printf("  not done: controls[%zu]: %s\n", c.index, c.reason.c_str());
    else
      std::printf("  not done: the %s effect's control: %s\n", c.effect.c_str(), c.reason.c_str());
  }
}

// The flight up to a model failure, or up to an input error the flight
// found partway, written as a whole one would be: the JSON summary says where
// it ended ("termination": "model_error" or "input_error", with the message
// as "error"), and standard error says what the CSV holds.
void write_partial(const Arguments& a, const SimulationResult& r, const std::string& error) {
  const auto out = a.options.find("--out");
  if (out != a.options.end()) {
    write_trajectory(out->second, r.trajectory);
    std::cerr << "ascent: " << (out->second == "-" ? std::string("standard output") : out->second) << " holds the "
              << r.trajectory.size() << " rows up to t = " << format_number(r.summary.final_time_s)
              << " s, the last sound state (altitude " << format_number(std::round(r.summary.final_altitude_m))
              << " m)\n";
  }
  if (a.json) {
    auto summary = summary_to_json(r);
    summary["error"] = error;
    std::cout << json_text(summary) << '\n';
  }
}

int simulate_command(const Arguments& a) {
  Scenario s = load(a);
  FlightModel model(s);
  SimulationOptions o;
  o.sample_interval_s = s.integration.output_interval_s;
  if (a.options.count("--until")) {
    o.stop_time_s = until_option(a);
    o.stop_time_field = "--until";
  }
  in_scenario_file(scenario_name(a), s.field_origins, [&] { check_run(s, o); });  // the output grid over this stop time
  const auto out = a.options.find("--out");
  try {
    const SimulationResult r = simulate(model, o);
    if (out != a.options.end()) write_trajectory(out->second, r.trajectory);
    if (a.json) std::cout << json_text(summary_to_json(r)) << '\n';
    else if (!(out != a.options.end() && out->second == "-")) print_summary(s, r);
    return 0;
  } catch (const FlightFailure& failure) {
    std::cerr << "ascent: the model failed: " << failure.what() << '\n';
    write_partial(a, failure.partial(), failure.what());
    return 3;
  } catch (const FlightInputError& refused) {
    std::cerr << "ascent: " << refused.what() << '\n';
    write_partial(a, refused.partial(), refused.what());
    return 2;
  }
}

// A record with too few points after release to compare is refused at the
// file it came from (QA: "measured: needs at least 5 points" named none).
void require_compared_points(const MeasuredFlight& m, const std::string& file, const std::string& field) {
  const std::size_t n = flight_points(m).size();
  if (n >= min_compared_points) return;
  const InputError e(field, "needs at least " + std::to_string(min_compared_points) +
                                " points after release to compare (got " + std::to_string(n) + ")");
  throw file.empty() ? e : e.at_file(file);
}

// The measured flight, and in record_notes what the reader said of its
// times (also on stderr), for the JSON outputs. compared: the record is to be
// compared with the model (compare, diagnose), and needs its points for that.
MeasuredFlight measured_flight(const Arguments& a, const Scenario& s, bool compared,
                               std::vector<std::string>* record_notes = nullptr) {
  if (auto it = a.options.find("--measured"); it != a.options.end()) {
    const Atmosphere atmosphere = build_atmosphere(s);
    MeasuredReadOptions o = read_options_for(s, atmosphere);
    if (auto u = a.options.find("--altitude-unit"); u != a.options.end()) {
      if (u->second != "m" && u->second != "ft")
        throw InputError("--altitude-unit", "must be m or ft (got " + quoted(u->second) + ")");
      o.altitude_unit = u->second;
    }
    if (auto c = a.options.find("--altitude-column"); c != a.options.end()) o.altitude_column = c->second;
    const MeasuredReadReport report =
        it->second == "-" ? read_measured_csv(read_text_stream(std::cin, "stdin"), "stdin", o) : read_measured_csv_file(it->second, o);
    const std::string shown = it->second == "-" ? "stdin" : it->second;  // as its errors name it
    for (const std::string& w : report.warnings) std::cerr << "ascent: " << shown << ": " << w << '\n';
    if (const int unlisted = report.skipped_rows + report.merged_rows + report.skipped_cells -
                             static_cast<int>(report.warnings.size());
        unlisted > 0)
      std::cerr << "ascent: " << shown << ": " << unlisted << " more rows or cells skipped or merged, not listed ("
                << report.skipped_rows << " rows skipped, " << report.merged_rows << " merged, "
                << report.skipped_cells << " cells skipped in all)\n";
    std::vector<std::string> notes = report.notes;
    // QA: --altitude-unit ft on a log with altitude_m was passed over without a word.
    if (!o.altitude_unit.empty() && !report.altitude_unit_used)
      notes.push_back("--altitude-unit " + o.altitude_unit + " is not used: the altitudes come from " +
                      (report.altitude_source == "pressure" ? std::string("the pressure")
                                                            : report.altitude_source + ", which names its unit"));
    for (const std::string& n : notes) std::cerr << "ascent: " << shown << ": note: " << n << '\n';
    if (record_notes) *record_notes = notes;
    if (compared) require_compared_points(report.flight, "", shown);
    return report.flight;
  }
  if (!s.measured)
    throw InputError("--measured", "no measured flight: give --measured M.csv, or a scenario or deck with flight points");
  if (compared) require_compared_points(*s.measured, scenario_name(a), "measured");
  return *s.measured;
}

// --seed: the noise generator's seed, a whole number from 0 to 4294967295.
unsigned seed_option(const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0])) || *end != '\0' || errno == ERANGE ||
      v > std::numeric_limits<unsigned>::max())
    throw InputError("--seed", "must be a whole number from 0 to 4294967295, in decimal (got " + quoted(text) + ")");
  return static_cast<unsigned>(v);
}

// --noise: a record's noise for compare and diagnose (above 0), or the noise
// synthesize adds, where 0 is none, as without the flag (QA: refused).
std::optional<double> noise_option(const Arguments& a, bool zero_allowed = false) {
  if (!a.options.count("--noise")) return std::nullopt;
  const std::string& text = a.options.at("--noise");
  double v = 0.0;
  // Up to 10 km: a noisier altitude record says nothing (1e300 wrote
  // 300-digit altitudes that no reader takes).
  if (!parse_decimal(text, v) || !(zero_allowed ? v >= 0.0 : v > 0.0) || !(v <= 10000.0))
    throw InputError("--noise", std::string("must be a number of metres ") + (zero_allowed ? "from 0" : "above 0") +
                                    " and at most 10000, in decimal (got " + quoted(text) + ")");
  return v;
}

// The model's own accuracy for the diagnosis (DiagnosisOptions::model_accuracy_m).
std::optional<double> model_accuracy_option(const Arguments& a, std::optional<double> fallback) {
  if (!a.options.count("--model-accuracy")) return fallback;
  const std::string& text = a.options.at("--model-accuracy");
  double v = 0.0;
  if (!parse_decimal(text, v) || !(v >= 0.0) || !(v <= 1000.0))
    throw InputError("--model-accuracy",
                     "must be a number of metres from 0 to 1000, in decimal (got " + quoted(text) + ")");
  return v;
}

// A comparison as text, or as JSON with the reader's notes on the record.
void print_comparison(const Arguments& a, const Comparison& c, const std::vector<std::string>& record_notes) {
  if (a.json) {
    nlohmann::ordered_json j = comparison_to_json(c);
    j["record_notes"] = record_notes;
    std::cout << json_text(j) << '\n';
    return;
  }
  const ComparisonMetrics& mt = c.metrics;
  std::printf("%zu points, noise %.1f m\n  altitude: rmse %.1f m, max %.1f m, mean %+.1f m (model minus measured)\n",
              mt.points, c.noise_m, mt.rmse_altitude_m, mt.max_abs_altitude_error_m, mt.mean_altitude_error_m);
  std::printf("  ascent rate: rmse %.3f m/s\n", mt.rmse_ascent_rate_mps);
  // The record's temperatures, as --json gives them (QA: the text left them out).
  if (mt.rmse_gas_temperature_K) std::printf("  gas temperature: rmse %.2f K\n", *mt.rmse_gas_temperature_K);
  if (mt.rmse_film_temperature_K) std::printf("  film temperature: rmse %.2f K\n", *mt.rmse_film_temperature_K);
  if (mt.float_altitude_error_m)
    std::printf("  float: altitude %+.0f m, time %+.0f s\n", *mt.float_altitude_error_m, *mt.time_to_float_error_s);
  for (const SegmentStats& g : c.segments)
    std::printf("  %-18s %-17s %5zu points  rmse %8.1f m  mean %+8.1f m  rate rmse %.3f m/s\n", g.kind.c_str(),
                g.name.c_str(), g.points, g.rmse_altitude_m, g.mean_altitude_error_m, g.rmse_ascent_rate_mps);
  for (const ExceedanceSpan& e : c.exceedances)
    std::printf("  error above %.0f m from %.0f s to %.0f s (max %.1f m)\n", 3.0 * c.noise_m, e.start_s, e.end_s,
                e.max_abs_error_m);
  for (const std::string& note : c.notes) std::printf("  note: %s\n", note.c_str());
}

int compare_command(const Arguments& a) {
  const Scenario s = load(a);
  std::vector<std::string> record_notes;
  const MeasuredFlight m = measured_flight(a, s, true, &record_notes);
  ComparisonOptions o;
  o.noise_m = noise_option(a);
  try {
    print_comparison(a, compare_flight(FlightModel(s), m, o), record_notes);
    return 0;
  } catch (const ComparisonFailure& failure) {
    // The comparison up to the failure, printed as a whole one would be (its
    // notes and "model_failure" say where it stops); the exit status is 3,
    // or 2 for an input error the flight found partway.
    std::cerr << "ascent: the model failed: " << failure.what() << '\n';
    print_comparison(a, failure.partial(), record_notes);
    return 3;
  } catch (const ComparisonInputError& refused) {
    std::cerr << "ascent: " << refused.what() << '\n';
    print_comparison(a, refused.partial(), record_notes);
    return 2;
  }
}

int invert_drag_command(const Arguments& a) {
  const Scenario s = load(a);
  const MeasuredFlight m = measured_flight(a, s, false);
  const DragInversion inv = invert_drag(s, m);
  std::vector<DragFit> fits;
  std::string fit_note;
  try {
    fits = fit_drag_models(inv.intervals);
  } catch (const InputError& e) {
    fit_note = e.what();
  }
  if (a.json) {
    auto j = inversion_to_json(inv, fits);
    if (!fit_note.empty()) j["fit_note"] = fit_note;
    std::cout << json_text(j) << '\n';
    return 0;
  }
  std::printf("%8s %8s %12s %10s %8s %8s %9s\n", "t0_s", "t1_s", "Re", "Fr", "VB", "CD", "closure_m");
  for (const DragInterval& i : inv.intervals)
    std::printf("%8.0f %8.0f %12.4g %10.4g %8.4f %8.4f %9.3f%s\n", i.t0_s, i.t1_s, i.reynolds_number, i.froude_number,
                i.fractional_volume, i.drag_coefficient, i.closure_error_m, i.converged ? "" : "  (not closed)");
  if (!inv.stopped.empty()) std::printf("stopped: %s\n", inv.stopped.c_str());
  for (const DragFit& f : fits) {
    std::printf("%s %s (%zu points): CD = %.4g + %.4g Re^%.4f Fr^%.4f VB^%.4f, R^2 %.3f, mostly %s\n",
                f.method.c_str(), f.segment.c_str(), f.points, f.offset.value, f.coefficient.value,
                f.reynolds_exponent.value, f.froude_exponent.value, f.fractional_volume_exponent.value, f.r_squared,
                f.dominant_group.c_str());
    for (const std::string& w : f.warnings) std::printf("  not a drag law to use: %s\n", w.c_str());
  }
  if (!fit_note.empty()) std::printf("no regression: %s\n", fit_note.c_str());
  return 0;
}

// --effects ID,ID: known ids, none empty ("" and ",," once fitted the whole catalog).
std::vector<std::string> effect_ids_option(const std::string& text) {
  std::vector<std::string> ids;
  std::stringstream in(text);
  std::string id;
  bool empty = text.empty() || text.back() == ',';
  while (std::getline(in, id, ',')) {
    if (id.empty()) empty = true;
    else ids.push_back(id);
  }
  if (empty) {
    std::string known;
    for (const auto& e : effect_catalog()) known += (known.empty() ? "" : ", ") + e->id();
    throw InputError("--effects", "must list effect ids separated by commas, none of them empty (got " + quoted(text) +
                                      "; known: " + known + "; `ascent effects` describes them)");
  }
  for (const std::string& i : ids) find_effect(i, "--effects");
  return ids;
}

int diagnose_command(const Arguments& a) {
  const Scenario s = load(a);
  std::vector<std::string> record_notes;
  const MeasuredFlight m = measured_flight(a, s, true, &record_notes);
  DiagnosisOptions o;
  o.comparison.noise_m = noise_option(a);
  o.model_accuracy_m = model_accuracy_option(a, o.model_accuracy_m);
  if (a.options.count("--effects")) o.only = effect_ids_option(a.options.at("--effects"));
  if (a.options.count("--apply") && !a.options.count("--out"))
    throw InputError("--apply", "needs --out scenario.json: where to write the scenario with the effect added");
  const Diagnosis d = diagnose(s, m, o);
  if (auto it = a.options.find("--apply"); it != a.options.end()) {
    const auto found = std::find_if(d.effects.begin(), d.effects.end(),
                                    [&](const EffectDiagnosis& e) { return e.id == it->second; });
    if (found == d.effects.end()) {
      std::string ids;
      for (const EffectDiagnosis& e : d.effects) ids += (ids.empty() ? "" : ", ") + e.id;
      throw InputError("--apply", quoted(it->second) + " was not diagnosed (diagnosed: " + ids + ")");
    }
    Scenario updated = apply_diagnosed_effect(s, *found);
    if (updated.model.effects.size() == s.model.effects.size())
      std::cerr << "ascent: note: " << found->id << " does not improve on the model (rmse "
                << found->rmse_before_m << " m either way): the scenario is written without it\n";
    updated.measured = m;
    write_text(a.options.at("--out"), json_text(scenario_to_json(updated)) + "\n");
  }
  if (a.json) {
    nlohmann::ordered_json j = diagnosis_to_json(d);
    j["record_notes"] = record_notes;
    std::cout << json_text(j) << '\n';
    return 0;
  }
  std::printf("%s\n", d.why.c_str());
  for (const EffectDiagnosis& e : d.effects)
    std::printf("  %-42s %s rmse %8.1f -> %8.1f m  BIC %+9.1f  %s\n", e.id.c_str(),
                e.significant ? (e.explains_residual ? "EXPLAINS   " : "significant") : "           ",
                e.rmse_before_m, e.rmse_after_m, e.bic_delta, e.reason.c_str());
  return 0;
}

// "drag.froude:froude_exponent=0.3" -> AppliedEffect.
AppliedEffect parse_effect(const std::string& text) {
  const std::size_t colon = text.find(':');
  AppliedEffect e;
  e.id = text.substr(0, colon);
  find_effect(e.id, "--effect");
  // An effect at its nominal values changes nothing: a forgotten value must not pass as one.
  if (colon == std::string::npos || colon + 1 == text.size())
    throw InputError("--effect", "expected ID:NAME=VALUE[,NAME=VALUE] (got " + quoted(text) +
                                     ": without a value the effect would change nothing)");
  std::stringstream params(text.substr(colon + 1));
  std::string item;
  while (std::getline(params, item, ',')) {
    const std::size_t eq = item.find('=');
    double v = 0.0;
    if (eq == std::string::npos || !parse_decimal(item.substr(eq + 1), v))
      throw InputError("--effect", "expected ID:NAME=VALUE[,NAME=VALUE], each VALUE a decimal number (got " +
                                       quoted(text) + ")");
    const std::string name = item.substr(0, eq);
    if (e.params.count(name))
      throw InputError("--effect", name + " is given twice in " + quoted(text) + ": give each parameter once");
    e.params[name] = v;
  }
  return e;
}

int synthesize_command(const Arguments& a) {
  // A synthetic flight record: the scenario (with any --effect added) sampled
  // like a flight log, with Gaussian altitude noise from a fixed seed.
  Scenario s = load(a);
  if (a.options.count("--effect")) {
    std::stringstream list(a.options.at("--effect"));
    std::string one;
    while (std::getline(list, one, ';')) {
      AppliedEffect e = parse_effect(one);
      // Checked here against the scenario's ranges, so that a refused value
      // is named at the flag the user typed, not at model.effects[N] of a
      // document they never wrote (QA).
      try {
        effect_values(find_effect(e.id, "--effect"), e, s, "");
      } catch (const InputError& refused) {
        const std::string name = refused.where().substr(refused.where().rfind('.') + 1);  // ".params.NAME"
        throw InputError("--effect", name + " in " + ascent::quoted(one) + " " + refused.message());
      }
      s.model.effects.push_back(std::move(e));
    }
  }
  const double interval = a.options.count("--interval") ? seconds_option(a, "--interval") : 36.0;
  const double until = a.options.count("--until") ? until_option(a) : s.integration.stop_time_s;
  const double noise = noise_option(a, true).value_or(0.0);
  const unsigned seed = a.options.count("--seed") ? seed_option(a.options.at("--seed")) : 1u;
  // --pad: the record sits this long on the pad before release, its rows
  // every --interval from its first, so that the release falls between rows
  // unless the pad is a whole number of intervals, as a log's does.
  double pad_s = 0.0;
  if (a.options.count("--pad")) {
    const std::string& text = a.options.at("--pad");
    if (!parse_decimal(text, pad_s) || !(pad_s >= 0.0 && pad_s <= 86400.0))
      throw InputError("--pad", "must be a number of seconds from 0 to 86400, in decimal (got " + quoted(text) + ")");
  }
  if (!a.options.count("--out")) throw InputError("--out", "is required: the measured.csv to write");
  if ((until + pad_s) / interval > max_trajectory_rows)
    throw InputError("--interval", format_number(interval) + " s would give more than " +
                                       format_number(max_trajectory_rows) + " points over " + format_number(until) +
                                       " s (use at least " + format_number(until / max_trajectory_rows) +
                                       " s, or a shorter --until)");
  // The record's times from its first row: on the pad before pad_s, the
  // flight at t - pad_s after.
  std::vector<double> record_s;
  for (std::size_t k = 0;; ++k) {
    const double t = static_cast<double>(k) * interval;
    if (t > pad_s + until + 1e-9) break;
    record_s.push_back(t);
  }
  SimulationOptions o;
  for (double t : record_s)
    if (t >= pad_s) o.sample_times_s.push_back(t - pad_s);
  o.diagnostics = false;
  o.stop_time_s = until;
  const SimulationResult r = simulate(FlightModel(s), o);
  // A balloon that never leaves the ground gives no record (QA: a film IR
  // emission of 5 wrote one row and exited 0, and diagnose then said it
  // needs 5 points).
  if (r.summary.max_altitude_m < s.launch.elevation_m + 1.0)
    throw InputError(a.options.count("--effect") ? "--effect" : "load.free_lift_fraction",
                     "the balloon does not lift off (it " +
                         std::string(r.summary.termination == "landed" ? "is on the ground" : "has not risen") +
                         " at " + format_number(std::round(r.summary.final_time_s)) +
                         " s): no record is written; a smaller change leaves it some free lift");
  if ((r.summary.termination == "landed" || r.summary.termination == "gas_exhausted") &&
      r.summary.final_time_s < until - interval)
    std::fprintf(stderr, "ascent: note: the flight %s at %.0f s, so the record ends there, before --until %s s\n",
                 r.summary.termination == "landed" ? "landed" : "lost its gas", r.summary.final_time_s,
                 format_number(until).c_str());
  std::mt19937 engine(seed);
  std::normal_distribution<double> gaussian(0.0, 1.0);
  std::ostringstream csv;
  csv << "time_s,altitude_m,gas_temperature_K\n";
  const auto& t = r.trajectory.column(Channel::time_s);
  const auto& z = r.trajectory.column(Channel::altitude_m);
  const auto& tg = r.trajectory.column(Channel::gas_temperature_K);
  char line[96];
  // On the pad: the launch site, and the gas as at release.
  for (std::size_t k = 0; k < record_s.size() && record_s[k] < pad_s && !tg.empty(); ++k) {
    std::snprintf(line, sizeof line, "%.1f,%.2f,%.2f\n", record_s[k], s.launch.elevation_m + noise * gaussian(engine), tg[0]);
    csv << line;
  }
  for (std::size_t i = 0; i < t.size(); ++i) {
    std::snprintf(line, sizeof line, "%.1f,%.2f,%.2f\n", t[i] + pad_s, z[i] + noise * gaussian(engine), tg[i]);
    csv << line;
  }
  write_text(a.options.at("--out"), csv.str());
  return 0;
}

int effects_command(const Arguments& a) {
  const Scenario s = a.positional.empty() ? default_scenario() : load(a);
  const auto catalog = effect_catalog_to_json(s);
  if (a.json) {
    std::cout << json_text(catalog) << '\n';
    return 0;
  }
  for (const auto& e : catalog) {
    std::printf("%s: %s\n", e["id"].get<std::string>().c_str(), e["title"].get<std::string>().c_str());
    // Its physics, in lines of at most 80 characters, above its parameters.
    std::istringstream words(e["physics"].get<std::string>());
    std::string line;
    for (std::string word; words >> word;) {
      if (!line.empty() && line.size() + 1 + word.size() > 78) {
        std::printf("  %s\n", line.c_str());
        line.clear();
      }
      line += (line.empty() ? "" : " ") + word;
    }
    if (!line.empty()) std::printf("  %s\n", line.c_str());
    for (const auto& p : e["params"])
      std::printf("    %s [%s]: nominal %g, range %s to %s, %s\n", p["name"].get<std::string>().c_str(),
                  p["unit"].get<std::string>().c_str(), p["nominal"].get<double>(),
                  format_range_end(p["lower"].get<double>(), RangeEnd::lower).c_str(),
                  format_range_end(p["upper"].get<double>(), RangeEnd::upper).c_str(), p["meaning"].get<std::string>().c_str());
  }
  return 0;
}

int convert_command(const Arguments& a) {
  const Scenario s = load(a);
  FlightModel check(s);  // a converted document must describe a flight that can run
  if (!a.options.count("--to")) throw InputError("--to", "is required: the scenario .json to write");
  write_text(a.options.at("--to"), json_text(scenario_to_json(s)) + "\n");
  return 0;
}

int example_command(const Arguments& a) {
  const std::string name = a.positional.empty() ? "default" : a.positional[0];
  if (name != "default") throw InputError(name, "unknown example (available: default)");
  const std::string text = json_text(scenario_to_json(default_scenario())) + "\n";
  write_text(a.options.count("--to") ? a.options.at("--to") : "-", text);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc >= 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
      std::cout << usage;
      return 0;
    }
    const Arguments a = parse(argc, argv);
    check_options(a);
    if (a.command == "simulate") return simulate_command(a);
    if (a.command == "convert") return convert_command(a);
    if (a.command == "compare") return compare_command(a);
    if (a.command == "invert-drag") return invert_drag_command(a);
    if (a.command == "diagnose") return diagnose_command(a);
    if (a.command == "effects") return effects_command(a);
    if (a.command == "synthesize") return synthesize_command(a);
    if (a.command == "example") return example_command(a);
    throw InputError(a.command, "unknown command\n" + std::string(usage));
  } catch (const ascent::InputError& e) {
    std::cerr << "ascent: " << e.what() << '\n';
    for (const ascent::InputError& other : e.others()) std::cerr << "ascent: also " << other.what() << '\n';
    return 2;
  } catch (const ascent::ModelError& e) {
    std::cerr << "ascent: the model failed: " << e.what() << '\n';
    return 3;
  } catch (const std::bad_alloc&) {
    std::cerr << "ascent: out of memory (is an input far larger than a flight's?)\n";
    return 4;
  } catch (const std::exception& e) {
    std::cerr << "ascent: " << e.what() << '\n';
    return 4;
  }
}
