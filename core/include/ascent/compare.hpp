// Model against measurement: the flight simulated with the measured flight's
// launch conditions, residuals (model minus measured) at the measurement
// times, metrics, where the model fails (by flight segment and as time spans
// where the residual exceeds the measurement noise).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ascent/simulation.hpp"

namespace ascent {

struct ComparisonOptions {
  double rate_half_window_s = 90.0;     // ascent rates by local regression over +-this
  double exceedance_sigmas = 3.0;       // a span is reported where |residual| > this * noise
  std::optional<double> noise_m;        // measurement noise; estimated from the record if absent
};

struct ComparisonMetrics {
  std::size_t points = 0;
  double rmse_altitude_m = 0.0;
  double max_abs_altitude_error_m = 0.0;
  double mean_altitude_error_m = 0.0;
  double rmse_ascent_rate_mps = 0.0;
  std::optional<double> float_altitude_error_m;
  std::optional<double> time_to_float_error_s;
  std::optional<double> rmse_gas_temperature_K;
  std::optional<double> rmse_film_temperature_K;
};

// A float point found the same way in the model and in the record: the first
// time the altitude is within 2 % of the climb from its maximum and stays
// there for float_hold_s (none if the record ends sooner).
inline constexpr double float_hold_s = 600.0;
struct FloatPoint {
  double time_s;
  double altitude_m;  // median over the following 30 minutes
};
std::optional<FloatPoint> find_float(const std::vector<double>& time_s, const std::vector<double>& altitude_m);

struct SegmentStats {
  std::string kind;   // "tropopause", "daylight", "envelope", "fractional_volume", "phase"
  std::string name;   // e.g. "above_tropopause", "night", "full", "0.1-0.3"; phase "ascent", "float" or "descent"
  std::size_t points = 0;
  double rmse_altitude_m = 0.0;
  double mean_altitude_error_m = 0.0;
  double rmse_ascent_rate_mps = 0.0;
  double first_time_s = 0.0;
  double last_time_s = 0.0;
};

// The model's release placed in a record whose release the reader found
// from its rows on the pad (MeasuredFlight::release_range): the rows place it
// to a few seconds (3.2 s rms for 10 m of noise every 60 s), and on a fast
// climb a few seconds are tens of metres (MeasuredCsv.AComparisonPlaces...:
// 2.8 s left the truth itself 25.0 m from its record, 10 m of noise every
// 36 s at 62 % free lift). The record's
// times are moved so that the model's climb meets the record's best, within
// the range the rows allow, by least squares to first order in the shift
// (the model's altitude at t - shift is z(t) - v(t) shift, and the ground
// before its release).
struct ReleaseFit {
  double time_s = 0.0;            // the model's release in the record's times from the release found
  double standard_error_s = 0.0;  // from the residual's scatter and the climb's speed
  double earliest_s = 0.0;        // the range allowed, as the record's
  double latest_s = 0.0;
  bool at_bound = false;          // the least-squares shift lay beyond the range
};
// The shift for model altitudes and vertical velocities at the record's times
// (ground_m before its release), and the model's altitudes at the shifted
// times (to first order) in shifted_altitude_m.
ReleaseFit place_release(const std::vector<double>& time_s, const std::vector<double>& model_altitude_m,
                         const std::vector<double>& model_velocity_mps, const std::vector<double>& measured_altitude_m,
                         const ReleaseRange& range, double ground_m, std::vector<double>& shifted_altitude_m);

struct ExceedanceSpan {
  double start_s;
  double end_s;
  double max_abs_error_m;
  double mean_error_m;
};

struct Comparison {
  ComparisonMetrics metrics;
  double noise_m = 0.0;
  std::vector<SegmentStats> segments;
  std::vector<ExceedanceSpan> exceedances;
  std::optional<FloatPoint> measured_float;
  std::optional<FloatPoint> model_float;
  // Where the record's fall begins: its top, for a record without a float
  // that falls after it (a burst or a cut-down), or the last time it holds
  // its float's band, for one that falls from its float (the night's sink,
  // a cut-down at float). The phase segment "descent" follows it.
  std::optional<double> measured_descent_from_s;
  std::vector<std::string> notes;  // what the comparison cannot do with the record, in words
  // Where the model's flight was cut short before the record's end, by a
  // model failure or by an input error it found partway (drag terms below
  // zero where it goes): the comparison is then over the points up to its
  // last sound state only.
  struct ModelFailure {
    std::string code;  // "model" or "input", as the error's
    std::string message;
    double time_s;      // the last sound state's
    double altitude_m;
    std::size_t points_after;  // the record's points after it, not compared
  };
  std::optional<ModelFailure> model_failure;
  // Where the model's release was placed in a record whose release was found
  // from its pad rows; time_s below is then the record's time less
  // release->time_s, on the model's clock.
  std::optional<ReleaseFit> release;
  // At each measurement time inside the simulated flight.
  std::vector<double> time_s, measured_altitude_m, model_altitude_m, altitude_error_m;
  std::vector<double> measured_rate_mps, model_rate_mps, rate_error_mps;
  std::vector<double> froude_number, reynolds_number, fractional_volume, solar_elevation_deg, venting;
  // The record's superheat: its gas temperature less the air's at its own
  // altitude, in the flight's atmosphere (NaN where it has no gas reading);
  // empty for a record without gas temperatures.
  std::vector<double> measured_superheat_K;
  SimulationResult simulation;  // sampled at the measurement times, with diagnostics
};

// A model failure before the record's end, with the comparison over the
// points up to it (at least 5; model_failure says where it failed), so that
// the flight can be compared as far as the model flies it. A ModelError to
// all who need only the message (the diagnosis, which needs the whole
// nominal flight).
using ComparisonFailure = WithPartial<ModelError, Comparison>;
// An input error the flight finds partway, likewise.
using ComparisonInputError = WithPartial<InputError, Comparison>;

// The fewest measured points a comparison is made over, the whole record's
// or those before the model's flight was cut short.
inline constexpr std::size_t min_compared_points = 5;

// Throws InputError when the record has fewer than 5 points after release;
// ComparisonFailure (ComparisonInputError) when the model fails (finds an
// input error) before its end, or the flight's own error when that comes
// before its fifth point.
Comparison compare_flight(const FlightModel& model, const MeasuredFlight& measured,
                          const ComparisonOptions& options = {});

// Residuals only (model minus measured altitude at the measured times), for fits.
std::vector<double> altitude_errors(const FlightModel& model, const MeasuredFlight& measured);

// The measurement times at or after release (the ones a comparison uses).
std::vector<std::size_t> flight_points(const MeasuredFlight& measured);

}  // namespace ascent
