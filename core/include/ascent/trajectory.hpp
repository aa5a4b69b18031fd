// Flight data: the registry of output channels (id with its unit, label and
// meaning) that drives the CSV, the WASM columns and the plots, and the
// column store of a simulated trajectory.
#pragma once

#include <array>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "ascent/dynamics.hpp"

namespace ascent {

enum class Channel : int {
  time_s, phase, altitude_m, velocity_mps, gas_temperature_K, film_temperature_K, air_temperature_K, superheat_K,
  volume_m3, fractional_volume, max_volume_m3, gas_mass_kg, vented_gas_kg, ballast_kg, drag_coefficient,
  reynolds_number, froude_number, q1_W, q2_W, q3_W, q4_W, q5_W, q6_W, q7_W, q8_W, q9_W, q10_W, q11_W, venting,
  valve_open, air_pressure_Pa, gas_pressure_Pa, overpressure_Pa, air_density_kgpm3, gas_density_kgpm3,
  diameter_m, cross_section_m2, surface_area_m2, ir_area_m2, film_mass_kg, ir_temperature_K, solar_elevation_deg,
  direct_solar_Wpm2, duct_flow_m3ps, valve_flow_m3ps, drag_N, net_lift_N, vertical_air_velocity_mps,
  count
};
inline constexpr int channel_count = static_cast<int>(Channel::count);

struct ChannelInfo {
  std::string_view id;
  std::string_view label;
  std::string_view unit;     // SI unit, "" when dimensionless, "flag" for 0/1
  bool needs_diagnostics;    // computed from the model's auxiliary values
};
const std::array<ChannelInfo, channel_count>& trajectory_channels();

class Trajectory {
 public:
  explicit Trajectory(bool diagnostics = true);
  // air_pressure_Pa: the air's at the balloon, to which y holds the gas's excess.
  void append(double time_s, const StateVector& y, const FlightMode& mode, const Diagnostics* d,
              double payload_mass_kg, double air_pressure_Pa);

  std::size_t size() const { return columns_[0].size(); }
  // Room for `rows` rows in every column, so that appending them does not
  // reallocate (a 3-hour flight's columns would otherwise grow a dozen times).
  void reserve(std::size_t rows);
  // Drops the rows after the first `rows` (a restored flight run).
  void truncate(std::size_t rows);
  bool has(Channel c) const;
  const std::vector<double>& column(Channel c) const { return columns_[static_cast<int>(c)]; }
  // Throws InputError naming the channel and the ids that exist.
  const std::vector<double>& column(std::string_view id) const;
  std::vector<Channel> available() const;

  // The trajectory as CSV text: one header row of channel ids, SI, 15 digits.
  std::string csv() const;
  // The same, written as it is formatted (without the copy that joins its parts).
  void write_csv(std::ostream& out) const;

 private:
  // The CSV text in consecutive parts: the header and the rows, or, natively
  // for a long trajectory, the header and the first half of the rows, then
  // the second half (formatted on another thread).
  std::vector<std::string> csv_parts() const;

  std::array<std::vector<double>, channel_count> columns_;
  bool diagnostics_;
};

}  // namespace ascent
