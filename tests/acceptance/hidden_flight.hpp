// Synthetic "measured" flights for the hidden-effect tests: a scenario with
// an effect the nominal model lacks, sampled like a flight record and given
// Gaussian measurement noise from a fixed seed.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <random>
#include <vector>

#include "ascent/simulation.hpp"

namespace ascent::test {

// Box-Muller on mt19937 (fully specified), so every platform draws the same noise.
class Noise {
 public:
  explicit Noise(std::uint32_t seed) : engine_(seed) {}
  double gaussian(double sigma) {
    const double u1 = (static_cast<double>(engine_()) + 1.0) / 4294967297.0;
    const double u2 = static_cast<double>(engine_()) / 4294967296.0;
    return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  std::mt19937 engine_;
};

inline MeasuredFlight measured_from(const std::vector<double>& times, const std::vector<double>& altitudes,
                                    double sigma, std::uint32_t seed) {
  MeasuredFlight m;
  m.source = "synthetic";
  Noise noise(seed);
  for (std::size_t i = 0; i < times.size() && i < altitudes.size(); ++i) {
    m.time_s.push_back(times[i]);
    m.altitude_m.push_back(altitudes[i] + noise.gaussian(sigma));
  }
  return m;
}

// The truth flown with `points` samples over `duration_s` after release.
inline MeasuredFlight synthesize(const Scenario& truth, double sigma, std::uint32_t seed, std::size_t points = 300,
                                 double duration_s = 10800.0) {
  std::vector<double> times;
  for (std::size_t i = 0; i < points; ++i) times.push_back(duration_s * static_cast<double>(i) / static_cast<double>(points - 1));
  SimulationOptions o;
  o.sample_times_s = times;
  o.diagnostics = false;
  o.stop_time_s = duration_s;
  const SimulationResult r = simulate(FlightModel(truth), o);
  return measured_from(times, r.trajectory.column(Channel::altitude_m), sigma, seed);
}

// A record on a regular clock, rows every interval_s from time 0, that sits
// on the pad (at the launch elevation, with noise) until release_s, not on
// a row, and then flies the truth until duration_s after release: the CSV
// text of time_s and altitude_m.
inline std::string pad_record_csv(const Scenario& truth, double interval_s, double release_s, double duration_s,
                                  double sigma, std::uint32_t seed) {
  std::vector<double> flight_times;
  for (double t = 0.0; t <= release_s + duration_s; t += interval_s)
    if (t > release_s) flight_times.push_back(t - release_s);
  SimulationOptions o;
  o.sample_times_s = flight_times;
  o.diagnostics = false;
  o.stop_time_s = duration_s;
  const std::vector<double> z = simulate(FlightModel(truth), o).trajectory.column(Channel::altitude_m);
  Noise noise(seed);
  std::string csv = "time_s,altitude_m\n";
  char line[64];
  for (double t = 0.0; t <= release_s; t += interval_s) {
    std::snprintf(line, sizeof line, "%.3f,%.3f\n", t, truth.launch.elevation_m + noise.gaussian(sigma));
    csv += line;
  }
  for (std::size_t k = 0; k < flight_times.size() && k < z.size(); ++k) {
    std::snprintf(line, sizeof line, "%.3f,%.3f\n", flight_times[k] + release_s, z[k] + noise.gaussian(sigma));
    csv += line;
  }
  return csv;
}

inline Scenario with_effect(Scenario s, const std::string& id, const std::map<std::string, double>& params) {
  s.model.effects.push_back({id, params});
  return s;
}

}  // namespace ascent::test
