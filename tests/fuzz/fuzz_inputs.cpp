// libFuzzer target for everything a user can hand the core: the seed's
// .FLY, .RFV, .CMV and .GAF files, the scenario JSON and measured-flight CSV
// logs, each followed by what the program does with it (a short flight, a
// comparison, FINDCD's inversion). The first byte of an input picks the
// path; the rest is the file. Bad input must end in InputError or ModelError:
// any other exception, a sanitizer report or a hang (libFuzzer's -timeout)
// is a defect. `make fuzz` builds it with Clang and runs it on seeds made
// from tests/fixtures (tools/fuzz_seeds.sh).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <sstream>
#include <string>

#include "ascent/compare.hpp"
#include "ascent/deck_io.hpp"
#include "ascent/drag_inversion.hpp"
#include "ascent/dynamics.hpp"
#include "ascent/error.hpp"
#include "ascent/flight_data.hpp"
#include "ascent/scenario.hpp"
#include "ascent/scenario_json.hpp"
#include "ascent/simulation.hpp"

namespace {

using namespace ascent;

enum class Path : std::uint8_t { fly, scenario_json, rfv, cmv, gaf, measured_csv, fly_inversion, count };

// Long enough to leave the ground, release and climb through the lowest
// layers; short enough that a fuzzing run tries hundreds of inputs a second.
constexpr double flight_s = 900.0;

void fly(const Scenario& s) {
  SimulationOptions o;
  o.stop_time_s = flight_s;
  o.sample_interval_s = 60.0;
  simulate(FlightModel(s), o);
}

// Keeps the measured points of the first `limit_s` (a fuzzed clock may run for years).
void keep_first(MeasuredFlight& m, double limit_s) {
  std::size_t n = 0;
  while (n < m.time_s.size() && m.time_s[n] <= limit_s) ++n;
  for (auto* column : {&m.time_s, &m.altitude_m, &m.gas_temperature_K, &m.film_temperature_K, &m.pressure_Pa,
                       &m.ascent_rate_mps})
    if (column->size() > n) column->resize(n);
}

void run(Path path, const std::string& text) {
  std::istringstream in(text);
  switch (path) {
    case Path::fly: fly(read_fly(in, "fuzz.fly")); return;
    case Path::scenario_json: fly(scenario_from_json_text(text)); return;
    case Path::rfv: {
      Scenario s = default_scenario();
      s.model.drag = read_rfv(in, "fuzz.rfv");
      fly(s);
      return;
    }
    case Path::cmv: {
      Scenario s = default_scenario();
      read_cmv(in, "fuzz.cmv", s.model);
      fly(s);
      return;
    }
    case Path::gaf: {
      Scenario s = default_scenario();
      read_gaf(in, "fuzz.gaf", s.model);
      fly(s);
      return;
    }
    case Path::measured_csv: {
      // As the CLI and the page read it: with the scenario's launch site,
      // time and release acceleration (the climb-from-rest fit, the pad rule).
      static const Scenario scenario = [] {
        Scenario s = default_scenario();
        s.launch.time_utc = "2026-09-15T20:40:00Z";
        return s;
      }();
      static const Atmosphere atmosphere = build_atmosphere(scenario);
      MeasuredReadReport r = read_measured_csv(text, "fuzz.csv", read_options_for(scenario, atmosphere));
      keep_first(r.flight, 2.0 * flight_s);
      compare_flight(FlightModel(default_scenario()), r.flight);
      return;
    }
    case Path::fly_inversion: {
      Scenario s = read_fly(in, "fuzz.fly");
      if (!s.measured) return;
      keep_first(*s.measured, 2.0 * flight_s);
      invert_drag(s, *s.measured);
      return;
    }
    case Path::count: return;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const auto path = static_cast<Path>(data[0] % static_cast<std::uint8_t>(Path::count));
  try {
    run(path, std::string(reinterpret_cast<const char*>(data + 1), size - 1));
  } catch (const InputError&) {
  } catch (const ModelError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "an exception that is neither InputError nor ModelError: %s\n", e.what());
    __builtin_trap();
  }
  return 0;
}
