// Measured flights: reading a profile from CSV (or the flight points of a
// .FLY deck), cleaning it (duplicates, gaps, launch offset), the altitude
// correction DATAFORM applies to pressure altitudes, the noise level of the
// record, and a noise-robust ascent rate.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ascent/scenario.hpp"

namespace ascent {

// The altitudes a measured flight may hold, from any source (CSV, a deck's
// flight points, the scenario's measured block): 1 km below sea level to 100 km.
constexpr double min_measured_altitude_m = -1000.0;
constexpr double max_measured_altitude_m = 100000.0;
// A CSV record in metres that rises above this gets a note asking whether its
// altitudes are in feet: the highest balloon flight reached 53.0 km.
constexpr double beyond_balloon_reach_m = 55000.0;

// The other readings it may hold, from a CSV (a cell outside is skipped with
// a warning, the row's altitude kept) or the scenario's measured block (an
// InputError naming the value): temperatures as a sounding's, an ascent rate
// either way, a pressure above 0.
constexpr double min_measured_temperature_K = 100.0;
constexpr double max_measured_temperature_K = 400.0;
constexpr double max_measured_ascent_rate_mps = 100.0;
constexpr double max_measured_pressure_Pa = 110000.0;

class Atmosphere;

// The measured reader lists at most this many skipped or merged rows.
constexpr std::size_t max_measured_warnings = 50;

struct MeasuredReadReport {
  MeasuredFlight flight;
  std::vector<std::string> warnings;  // "line 17: ..." for rows skipped or merged and cells skipped, the first max_measured_warnings
  int skipped_rows = 0;               // rows left out (bad values, times beyond 30 days), all of them
  int merged_rows = 0;                // rows averaged into another of the same time
  int skipped_cells = 0;              // optional readings left out (not a number, out of range), rows kept
  std::vector<std::string> notes;     // how the times were placed: the release found, the clock used
  double launch_offset_s = 0.0;       // subtracted from the file's times so that release is t = 0
  // The record's release instant (ISO 8601, to the second), when its clock is
  // UTC timestamps: what launch.time_utc should be to fly under its sun.
  std::optional<std::string> release_utc;
  std::string altitude_source;        // "altitude_m", "altitude_ft", "pressure" ...
  bool altitude_unit_used = false;    // the altitudes were read in MeasuredReadOptions::altitude_unit
};

struct MeasuredReadOptions {
  // When the record sits on the ground before its first sustained climb,
  // find release there and count the times from it.
  bool detect_release = true;
  // The launch site's elevation, if known: a record that starts well above
  // it started after release, and a note says so.
  std::optional<double> launch_elevation_m;
  // The balloon's acceleration at release (FlightModel::release_acceleration_mps2),
  // if known: the first seconds of the climb curve upwards, and a line through
  // the first airborne rows meets the ground late by about ln 2 times the
  // time to reach the climbing speed. With it the release is fitted to that
  // curve instead (3 to 9 s earlier for the default balloon).
  std::optional<double> release_acceleration_mps2;
  // The scenario's release instant (launch.time_utc), if it has one: ISO 8601
  // timestamps that start within 12 h of it count from it, so that a record
  // which starts after release keeps its place in the flight.
  std::optional<double> release_unix_s;
  // Atmosphere used to turn pressures into altitudes when no altitude column exists.
  const Atmosphere* atmosphere = nullptr;
  // For logs whose altitude column carries no unit ("altitude", "alt",
  // "GPS altitude", "height"): "m" or "ft". Without it such a file is an
  // InputError that says so; the reader never guesses a unit.
  std::string altitude_unit;
  // Read altitudes from this column (case-insensitive) instead of searching.
  std::string altitude_column;
};

class Atmosphere;
// What a scenario tells the reader: its launch site and time, its atmosphere
// (for pressures; it must outlive the options) and, when the model takes the
// scenario, the balloon's acceleration at release. A measurement is read
// even while the scenario holds a value the model refuses.
MeasuredReadOptions read_options_for(const Scenario& scenario, const Atmosphere& atmosphere);

// Columns (header names carry units): time_s or a UTC timestamp column
// (time_utc / timestamp / datetime / time: ISO 8601 with T or a space, or a
// clock time hh:mm:ss that may pass midnight); altitude_m or altitude_ft (or
// pressure_altitude_ft, altitudes read off a standard table, which are
// corrected to the local atmosphere); optional gas_temperature_K,
// film_temperature_K, pressure_Pa or pressure_hPa, ascent_rate_mps. Bad rows
// are skipped and reported by line number, and so are optional cells that are
// not a number or out of range (the row kept); a file with no usable row, or
// with more bad rows than good ones, is an InputError.
MeasuredReadReport read_measured_csv(const std::string& text, const std::string& name,
                                     const MeasuredReadOptions& options = {});
MeasuredReadReport read_measured_csv_file(const std::string& path, const MeasuredReadOptions& options = {});

// DATAFORM: an altitude read off the 1962 standard table for a measured
// pressure, corrected to the local atmosphere (the altitude where the local
// sounding has that pressure).
double corrected_pressure_altitude_m(double standard_altitude_m, const Atmosphere& local);
// The altitude at which the atmosphere has this pressure.
double altitude_for_pressure_m(double pressure_Pa, const Atmosphere& atmosphere);

// Standard deviation of the measurement noise of a record, from the residuals
// of each point against the line through its neighbours (robust: median of
// absolute deviations), in the record's units.
double estimate_noise(const std::vector<double>& time_s, const std::vector<double>& value);

// Derivative by local linear least squares over +-half_window_s (at least two
// neighbours each side), robust to noise and irregular sampling.
std::vector<double> smoothed_derivative(const std::vector<double>& time_s, const std::vector<double>& value,
                                        double half_window_s);

}  // namespace ascent
