// A whole flight: the thermal stabilisation before release, the ascent, the
// switch to the full, venting balloon and back, ballast and valve commands,
// and the stop conditions, integrated with event location. Time 0 is release.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ascent/dynamics.hpp"
#include "ascent/error.hpp"
#include "ascent/flight_events.hpp"
#include "ascent/integrator.hpp"
#include "ascent/trajectory.hpp"

namespace ascent {

struct FlightSummary {
  bool reached_float = false;            // the envelope filled (or the first ascent topped out)
  bool envelope_full = false;            // the ducts vented at some time
  // The first fill, or a ceiling before it within 2 % of the climb of the
  // fill's altitude; else the first ascent's top, or the flight's top if it
  // climbed on from there by more than 2 % of its climb (a stall).
  std::optional<double> time_to_float_s;
  std::optional<double> float_altitude_m;
  double max_altitude_m = 0.0;
  double max_altitude_time_s = 0.0;      // when it was reached (at a step's end)
  double max_ascent_rate_mps = 0.0;      // from 120 s after release to float (from release if it stops sooner)
  double min_ascent_rate_mps = 0.0;
  double gas_vented_kg = 0.0;
  double ballast_used_kg = 0.0;
  double initial_gas_mass_kg = 0.0;
  double final_time_s = 0.0;
  double final_altitude_m = 0.0;
  std::string termination;               // event name that ended the run
  // Controls the flight never reached (QA: a drop at 40 km on a balloon that
  // floats at 32 km ran unsaid): the index into scenario.controls and why.
  struct ControlNotDone {
    std::size_t index;   // in the scenario's controls, then those the effects add
    std::string reason;
    std::string effect;  // the effect that added the control, "" for the scenario's own
  };
  std::vector<ControlNotDone> controls_not_done;
  SunAngles sun_at_release{};            // from launch.time_utc, or the angles as given
  double sun_elevation_at_release_deg = 0.0;  // at the launch site, above the level
  double local_solar_time_at_release_h = 0.0;  // apparent: 12 h + the local hour angle, 0 to 24 h
  // The balloon's sunsets and sunrises: where the sun crosses the horizon
  // seen from its altitude (FROUDE's QB), which at float lies a few degrees
  // below the level, so that the balloon sees the sun set later than the
  // ground does. Located in the integrator's dense output to 1 ms.
  struct SunCrossing {
    bool sunrise;        // false: sunset
    double time_s;
    double altitude_m;
  };
  std::vector<SunCrossing> sunsets_and_sunrises;
  // The flight above its atmosphere's top level, where the core holds the
  // air at that level's temperature; VIRON has no rule there (QA: a sounding
  // that ended at 10.5 km held the air at 220.7 K up to float at 33 km, and
  // nothing said so).
  struct AboveAtmosphere {
    double top_m;              // the top level, geometric altitude
    double top_temperature_K;  // the air's temperature above it
    double time_s;             // when the balloon first rose above it (a step's end)
  };
  std::optional<AboveAtmosphere> above_atmosphere;
};

struct SimulationOptions {
  // Output at these flight times (sorted) if given, else every sample_interval_s.
  std::vector<double> sample_times_s;
  double sample_interval_s = 10.0;
  bool diagnostics = true;            // false: state channels only (faster)
  bool include_prelaunch = true;      // rows before release (negative times)
  bool record = true;                 // false: no trajectory rows at all (fits, inversions)
  std::optional<double> stop_time_s;  // overrides the scenario's
  // Where the caller took stop_time_s, sample_interval_s and sample_times_s
  // from, for messages (an option, a measured record): the scenario's own
  // fields unless set (QA: WASM's options.until_s was refused as
  // integration.stop_time_s).
  std::string stop_time_field = "integration.stop_time_s";
  std::string interval_field = "integration.output_interval_s";
  std::string sample_times_field = "sample_times_s";
};

struct SimulationResult {
  Trajectory trajectory;
  std::vector<FlightEvent> events;
  FlightSummary summary;
  IntegratorStats stats;
};

// A model failure partway through a flight, with the flight up to its last
// sound state: the rows and events until then, a row at that state, and a
// summary whose termination is "model_error" and whose final time and
// altitude are that state's. simulate() and FlightRun::finish() throw it, so
// that the flight up to the failure can be shown and written (QA: the CLI
// wrote no trajectory when the model failed); it is a ModelError to all
// who need only the message.
using FlightFailure = WithPartial<ModelError, SimulationResult>;
// An input error that the flight finds partway (drag terms that sum below
// zero where it goes), with the flight up to its last sound state as above,
// its termination "input_error".
using FlightInputError = WithPartial<InputError, SimulationResult>;

// Rows an output grid may give (some 200 MB with every diagnostic column): an
// interval that would give more is an input error, not a run that exhausts
// the memory (8 hours at 0.1 s are 288,000). Explicit sample times (a
// measured flight's) are as many as the data they come from.
inline constexpr double max_trajectory_rows = 500000;
// The longest flight a run follows: 30 days.
inline constexpr double max_stop_time_s = 30.0 * 86400.0;
// The longest delay of a command after the balloon's sunset or sunrise (Control::delay_s).
inline constexpr double max_sun_delay_s = 86400.0;
// The longest for a command at every sunset or sunrise: half a day, so that
// each one's command comes before the next (Control::every).
inline constexpr double max_every_sun_delay_s = 43200.0;

SimulationResult simulate(const FlightModel& model, const SimulationOptions& options = {});

// What a run checks before it starts, each named by its scenario field: the
// stop time, the tolerances, the output grid (at most max_trajectory_rows
// rows) and the controls. InputError. The CLI checks them as it reads a
// scenario, so that the message names the file.
void check_run(const Scenario& scenario, const SimulationOptions& options);

// A flight that can be advanced piecewise, saved and restored: what the drag
// inversion needs to try a drag coefficient over one measured interval.
class FlightRun {
 public:
  struct Snapshot;
  FlightRun(const FlightModel& model, const SimulationOptions& options);
  ~FlightRun();
  FlightRun(FlightRun&&) noexcept;

  // Integrates until the flight time (or until the flight ends).
  void advance_to(double flight_time_s);
  double time() const;
  const StateVector& state() const;
  const FlightMode& mode() const;
  bool finished() const;

  std::shared_ptr<const Snapshot> snapshot() const;
  void restore(const Snapshot& snapshot);

  // Flies to the stop time and hands over the result; FlightFailure if the
  // model fails on the way.
  SimulationResult finish();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// Tolerances and options the flight integrator uses for a scenario; the
// Jacobian is formed in kJacobianColumns of the state's columns.
constexpr int kJacobianColumns = 6;
using FlightIntegratorOptions = IntegratorOptions<kStateSize, kJacobianColumns>;
FlightIntegratorOptions integrator_options(const FlightModel& model);

}  // namespace ascent
