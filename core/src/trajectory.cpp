#include "ascent/trajectory.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#if ASCENT_THREADS
#include <exception>
#include <thread>
#endif

#include "ascent/error.hpp"
#include "ascent/sun.hpp"
#include "ascent/units.hpp"

namespace ascent {

const std::array<ChannelInfo, channel_count>& trajectory_channels() {
  static const std::array<ChannelInfo, channel_count> channels = {{
      {"time_s", "Time from release", "s", false},
      {"phase", "Phase (0 before release, 1 in flight)", "flag", false},
      {"altitude_m", "Altitude above MSL", "m", false},
      {"velocity_mps", "Ascent rate", "m/s", false},
      {"gas_temperature_K", "Gas temperature", "K", false},
      {"film_temperature_K", "Film temperature", "K", false},
      {"air_temperature_K", "Air temperature", "K", true},
      {"superheat_K", "Superheat (gas - air)", "K", true},
      {"volume_m3", "Gas volume", "m3", false},
      {"fractional_volume", "Fractional volume V/VT", "", true},
      {"max_volume_m3", "Maximum volume VT", "m3", true},
      {"gas_mass_kg", "Lifting gas", "kg", false},
      {"vented_gas_kg", "Gas vented", "kg", false},
      {"ballast_kg", "Ballast remaining", "kg", false},
      {"drag_coefficient", "Drag coefficient", "", true},
      {"reynolds_number", "Reynolds number", "", true},
      {"froude_number", "Froude number", "", true},
      {"q1_W", "Q1 gas-film convection (film gain)", "W", true},
      {"q2_W", "Q2 direct solar, film", "W", true},
      {"q3_W", "Q3 IR absorbed, film", "W", true},
      {"q4_W", "Q4 air-film convection (film gain)", "W", true},
      {"q5_W", "Q5 IR emitted, film", "W", true},
      {"q6_W", "Q6 reflected solar, film", "W", true},
      {"q7_W", "Q7 gas-film radiation (film gain)", "W", true},
      {"q8_W", "Q8 direct solar, gas", "W", true},
      {"q9_W", "Q9 reflected solar, gas", "W", true},
      {"q10_W", "Q10 IR emitted, gas", "W", true},
      {"q11_W", "Q11 IR absorbed, gas", "W", true},
      {"venting", "Envelope full, ducts open", "flag", false},
      {"valve_open", "Apex valve open", "flag", false},
      {"air_pressure_Pa", "Air pressure", "Pa", true},
      {"gas_pressure_Pa", "Gas pressure", "Pa", false},
      {"overpressure_Pa", "Gas minus air pressure", "Pa", true},
      {"air_density_kgpm3", "Air density", "kg/m3", true},
      {"gas_density_kgpm3", "Gas density", "kg/m3", true},
      {"diameter_m", "Bubble diameter DM", "m", true},
      {"cross_section_m2", "Bubble cross-section HC", "m2", true},
      {"surface_area_m2", "Bubble surface SA", "m2", true},
      {"ir_area_m2", "IR receptor area SR", "m2", true},
      {"film_mass_kg", "Film around the bubble WE", "kg", true},
      {"ir_temperature_K", "IR radiation temperature TI", "K", true},
      {"solar_elevation_deg", "Solar elevation", "deg", true},
      {"direct_solar_Wpm2", "Direct solar flux FV", "W/m2", true},
      {"duct_flow_m3ps", "Duct outflow", "m3/s", true},
      {"valve_flow_m3ps", "Valve outflow", "m3/s", true},
      {"drag_N", "Drag", "N", true},
      {"net_lift_N", "Buoyancy minus weight", "N", true},
      {"vertical_air_velocity_mps", "Vertical wind", "m/s", true},
  }};
  return channels;
}

Trajectory::Trajectory(bool diagnostics) : diagnostics_(diagnostics) {}

void Trajectory::reserve(std::size_t rows) {
  for (int i = 0; i < channel_count; ++i)
    if (has(static_cast<Channel>(i))) columns_[i].reserve(rows);
}

void Trajectory::truncate(std::size_t rows) {
  for (auto& c : columns_)
    if (c.size() > rows) c.resize(rows);
}

bool Trajectory::has(Channel c) const {
  return diagnostics_ || !trajectory_channels()[static_cast<int>(c)].needs_diagnostics;
}

std::vector<Channel> Trajectory::available() const {
  std::vector<Channel> out;
  for (int i = 0; i < channel_count; ++i)
    if (has(static_cast<Channel>(i))) out.push_back(static_cast<Channel>(i));
  return out;
}

const std::vector<double>& Trajectory::column(std::string_view id) const {
  for (int i = 0; i < channel_count; ++i)
    if (trajectory_channels()[i].id == id && has(static_cast<Channel>(i))) return columns_[i];
  std::string ids;
  for (Channel c : available()) ids += (ids.empty() ? "" : ", ") + std::string(trajectory_channels()[static_cast<int>(c)].id);
  throw InputError("channel", "unknown channel " + quoted(std::string(id)) + " (available: " + ids + ")");
}

void Trajectory::append(double t, const StateVector& y, const FlightMode& mode, const Diagnostics* d,
                        double payload_mass_kg, double air_pressure_Pa) {
  auto put = [this](Channel c, double v) { columns_[static_cast<int>(c)].push_back(v); };
  put(Channel::time_s, t);
  put(Channel::phase, mode.launched ? 1.0 : 0.0);
  put(Channel::altitude_m, y[kAltitude]);
  put(Channel::velocity_mps, y[kVelocity]);
  put(Channel::gas_temperature_K, y[kGasTemperature]);
  put(Channel::film_temperature_K, y[kFilmTemperature]);
  put(Channel::volume_m3, y[kVolume]);
  put(Channel::gas_mass_kg, y[kGasMass]);
  put(Channel::vented_gas_kg, y[kVentedGas]);
  put(Channel::ballast_kg, y[kSuspendedMass] - payload_mass_kg);
  put(Channel::venting, mode.full ? 1.0 : 0.0);
  put(Channel::valve_open, mode.valve_open ? 1.0 : 0.0);
  put(Channel::gas_pressure_Pa, air_pressure_Pa + y[kOverpressure]);
  if (!diagnostics_ || d == nullptr) return;
  put(Channel::air_temperature_K, d->air.temperature_K);
  put(Channel::superheat_K, y[kGasTemperature] - d->air.temperature_K);
  put(Channel::fractional_volume, d->envelope.fractional_volume);
  put(Channel::max_volume_m3, d->max_volume_m3);
  put(Channel::drag_coefficient, d->drag_coefficient);
  put(Channel::reynolds_number, d->reynolds_number);
  put(Channel::froude_number, d->froude_number);
  for (int i = 0; i < 11; ++i) columns_[static_cast<int>(Channel::q1_W) + i].push_back(d->heat.q[static_cast<std::size_t>(i)]);
  put(Channel::air_pressure_Pa, d->air.pressure_Pa);
  put(Channel::overpressure_Pa, y[kOverpressure]);
  put(Channel::air_density_kgpm3, d->air.density_kgpm3);
  put(Channel::gas_density_kgpm3, d->gas_density_kgpm3);
  put(Channel::diameter_m, d->envelope.bubble.diameter_m);
  put(Channel::cross_section_m2, d->envelope.bubble.cross_section_m2);
  put(Channel::surface_area_m2, d->envelope.surface_area_m2);
  put(Channel::ir_area_m2, d->ir_area_m2);
  put(Channel::film_mass_kg, d->envelope.film_mass_kg);
  put(Channel::ir_temperature_K, d->air.ir_temperature_K);
  put(Channel::solar_elevation_deg, solar_elevation_deg(d->sun.cos_zenith));
  put(Channel::direct_solar_Wpm2, d->sun.direct_flux_Wpm2);
  put(Channel::duct_flow_m3ps, d->duct_flow_m3ps);
  put(Channel::valve_flow_m3ps, d->valve_flow_m3ps);
  put(Channel::drag_N, d->drag_N);
  put(Channel::net_lift_N, d->buoyancy_N - d->weight_N);
  put(Channel::vertical_air_velocity_mps, d->vertical_air_velocity_mps);
}

namespace {

// Rows [first, last) of the columns as CSV text, appended to text: 15
// significant digits (as %.15g), flags as integers. std::to_chars where the
// library has it for doubles (libstdc++; not Emscripten's libc++): the CSV
// of a 3-hour flight is some 50 000 numbers, and snprintf takes longer than
// the flight.
void append_rows(const std::vector<const std::vector<double>*>& data, const std::vector<bool>& is_flag,
                 std::size_t first, std::size_t last, std::string& text) {
  text.reserve(text.size() + (last - first) * data.size() * 18);
  char buffer[32];
  for (std::size_t row = first; row < last; ++row) {
    for (std::size_t i = 0; i < data.size(); ++i) {
      const double v = (*data[i])[row];
      std::size_t length = 0;
      if (is_flag[i]) {
        length = static_cast<std::size_t>(std::snprintf(buffer, sizeof buffer, "%d", static_cast<int>(v)));
      } else {
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
        length = static_cast<std::size_t>(
            std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 15).ptr - buffer);
#else
        length = static_cast<std::size_t>(std::snprintf(buffer, sizeof buffer, "%.15g", v));
#endif
      }
      if (i) text += ',';
      text.append(buffer, length);
    }
    text += '\n';
  }
}

}  // namespace

std::vector<std::string> Trajectory::csv_parts() const {
  const std::vector<Channel> channels = available();
  std::vector<const std::vector<double>*> data;
  std::vector<bool> is_flag;
  std::vector<std::string> parts(1);
  parts.reserve(2);  // text stays where it is when the second part is added
  std::string& text = parts[0];
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const ChannelInfo& info = trajectory_channels()[static_cast<int>(channels[i])];
    text += (i ? "," : "");
    text += info.id;
    data.push_back(&column(channels[i]));
    is_flag.push_back(info.unit == "flag");
  }
  text += '\n';
#if ASCENT_THREADS
  // The second half of a long trajectory is formatted on another core: the
  // numbers took 3 to 5 ms of the CLI's 20 ms for the oracle's case a
  // (1,141 rows of 48 columns). Not worth a thread below some 20,000 numbers.
  if (size() * data.size() >= 20000) {
    const std::size_t half = size() / 2;
    parts.emplace_back();
    std::string& second = parts[1];
    std::exception_ptr failed;  // (the memory for half a 500,000-row file), rethrown here
    std::thread other([&] {
      try {
        append_rows(data, is_flag, half, size(), second);
      } catch (...) {
        failed = std::current_exception();
      }
    });
    try {
      append_rows(data, is_flag, 0, half, text);
    } catch (...) {
      other.join();
      throw;
    }
    other.join();
    if (failed) std::rethrow_exception(failed);
    return parts;
  }
#endif
  append_rows(data, is_flag, 0, size(), text);
  return parts;
}

std::string Trajectory::csv() const {
  std::vector<std::string> parts = csv_parts();
  if (parts.size() == 1) return std::move(parts[0]);
  std::string text;
  std::size_t length = 0;
  for (const std::string& part : parts) length += part.size();
  text.reserve(length);
  for (const std::string& part : parts) text += part;
  return text;
}

void Trajectory::write_csv(std::ostream& out) const {
  for (const std::string& part : csv_parts()) out.write(part.data(), static_cast<std::streamsize>(part.size()));
}

}  // namespace ascent
