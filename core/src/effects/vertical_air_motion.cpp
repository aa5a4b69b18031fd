// Effect vertical_air_motion: a vertical wind, e.g. a gravity wave (not in the seed).
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "ascent/effects.hpp"
#include "ascent/scenario.hpp"
#include "ascent/units.hpp"

namespace ascent {
namespace {

class VerticalWind : public Perturbation {
 public:
  VerticalWind(double amplitude, double period, double phase)
      : amplitude_(amplitude), omega_(2.0 * units::pi / period), phase_(phase) {}
  double vertical_air_velocity_mps(const PerturbationContext& c) const override {
    return c.launched ? amplitude_ * std::sin(omega_ * c.time_s + phase_) : 0.0;
  }

 private:
  double amplitude_, omega_, phase_;
};

struct Wave {
  double amplitude_mps, period_s, phase_rad, power_m2;
};

// The altitude the wind w = A sin(wt + phase) adds, for a balloon that drifts
// with its air: -(A/w) cos(wt + phase), so the residual (model minus
// measured) carries (A/w) cos(wt + phase). A periodogram of the residual
// (least squares of a cos + b sin + c at each frequency, 1/(4T) apart over
// periods from 2 min to 3 h, or to the record's length T) gives the
// strongest such waves, local peaks of the fit's sum-of-squares reduction.
std::vector<Wave> strongest_waves(const RecordResidual& r, std::size_t count) {
  const std::vector<double>& t = r.time_s;
  const std::vector<double>& e = r.altitude_error_m;
  const std::size_t n = std::min(t.size(), e.size());
  if (n < 8) return {};
  const double span_s = t[n - 1] - t[0];
  if (!(span_s > 0.0)) return {};
  // The wave of one frequency, fitted by least squares.
  const auto wave_at = [&](double f) -> std::optional<Wave> {
    const double omega = 2.0 * units::pi * f;
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector3d x(std::cos(omega * t[k]), std::sin(omega * t[k]), 1.0);
      m += x * x.transpose();
      v += x * e[k];
    }
    const Eigen::Vector3d c = m.ldlt().solve(v);
    if (!c.allFinite()) return std::nullopt;
    // R cos(wt + phase) = R cos(phase) cos(wt) - R sin(phase) sin(wt); the sum
    // of squares it takes off a constant's is c.v - (sum e)^2/n.
    return Wave{std::clamp(std::hypot(c[0], c[1]) * omega, 0.05, 5.0), 1.0 / f, std::atan2(-c[1], c[0]),
                c.dot(v) - v[2] * v[2] / static_cast<double>(n)};
  };
  std::vector<Wave> spectrum;
  // At most 2,000 frequencies: a record of days would ask for 10^5.
  const double f_low = 1.0 / std::min(10800.0, span_s), f_high = 1.0 / 120.0;
  const double df = std::max(1.0 / (4.0 * span_s), (f_high - f_low) / 2000.0);
  for (double f = f_low; f <= f_high; f += df)
    if (const std::optional<Wave> w = wave_at(f)) spectrum.push_back(*w);
  std::vector<Wave> peaks;
  for (std::size_t i = 0; i < spectrum.size(); ++i) {
    const bool left = i == 0 || spectrum[i].power_m2 >= spectrum[i - 1].power_m2;
    const bool right = i + 1 == spectrum.size() || spectrum[i].power_m2 >= spectrum[i + 1].power_m2;
    if (!(left && right)) continue;
    // The peak between its neighbours (a parabola in frequency): over many
    // cycles a period off by a second shifts the wave's phase by much.
    Wave peak = spectrum[i];
    if (i > 0 && i + 1 < spectrum.size()) {
      const double p0 = spectrum[i - 1].power_m2, p1 = spectrum[i].power_m2, p2 = spectrum[i + 1].power_m2;
      const double curvature = p0 - 2.0 * p1 + p2;
      if (curvature < 0.0) {
        const double shift = 0.5 * (p0 - p2) / curvature;  // in steps of df, within +-0.5
        if (const std::optional<Wave> w = wave_at(1.0 / spectrum[i].period_s + shift * df)) peak = *w;
      }
    }
    peaks.push_back(peak);
  }
  std::sort(peaks.begin(), peaks.end(), [](const Wave& a, const Wave& b) { return a.power_m2 > b.power_m2; });
  if (peaks.size() > count) peaks.resize(count);
  return peaks;
}

class VerticalAirMotionEffect : public Effect {
 public:
  std::string id() const override { return "vertical_air_motion"; }
  std::string title() const override { return "Vertical air motion"; }
  std::string physics() const override {
    return "The model's air is still, but gravity waves, convection and flow over mountains move it up and "
           "down by tenths of a metre to metres per second with periods from the Brunt-Vaisala period (about "
           "5 min in the stratosphere, Massman 1978) to an hour. The balloon drifts with the air it is in, so "
           "the altitude record carries an oscillation of amplitude A*P/(2*pi) that no change of lift or drag "
           "produces; here it is one sinusoid in time.";
  }
  std::vector<EffectParameter> parameters(const Scenario&) const override {
    return {{"amplitude_mps", "m/s", 0.0, 0.0, 5.0, 0.05, "vertical wind amplitude A"},
            {"period_s", "s", 900.0, 120.0, 10800.0, 2.0, "period P"},
            {"phase_rad", "rad", 0.0, -2.0 * units::pi, 2.0 * units::pi, 0.05, "w = A*sin(2*pi*t/P + phase)"}};
  }
  // A grid of periods and phases, and the strongest periods of the record's
  // residual: on a long record the grid's periods lie too far apart (a 30 min
  // wave over 5 h was fitted as a 63 min one, 139 m left of 10 m of noise).
  std::vector<std::vector<double>> starting_points(const Scenario&, const RecordResidual& r) const override {
    std::vector<std::vector<double>> starts;
    for (double period : {300.0, 600.0, 900.0, 1200.0, 1800.0, 2700.0, 3600.0})
      for (double phase : {0.0, 0.5 * units::pi, units::pi, -0.5 * units::pi}) starts.push_back({0.3, period, phase});
    // The drift gives the phase only on the way up: at float, the balloon's
    // restoring force shifts it, so each period is tried at four phases.
    std::vector<Wave> waves = strongest_waves(r, 3);
    // And of the ascent alone: at float the balloon no longer drifts with its
    // air, and over the whole record the float's offsets drown the ascent's
    // wave (0.7 m/s of 40 min over 5 h was fitted as 46 min, 87 m left of
    // 10 m of noise; the ascent's residual alone peaks at 39 min).
    if (r.measured_float_time_s) {
      std::size_t end = 0;
      while (end < r.time_s.size() && r.time_s[end] <= *r.measured_float_time_s) ++end;
      if (end + 8 < r.time_s.size()) {
        const std::vector<double> t(r.time_s.begin(), r.time_s.begin() + static_cast<long>(end));
        const std::vector<double> e(r.altitude_error_m.begin(), r.altitude_error_m.begin() + static_cast<long>(end));
        for (const Wave& w : strongest_waves(RecordResidual{t, e}, 3)) waves.push_back(w);
      }
    }
    for (const Wave& w : waves)
      for (int quarter = 0; quarter < 4; ++quarter)
        starts.push_back({std::max(w.amplitude_mps, 0.1), w.period_s,
                          std::remainder(w.phase_rad + 0.5 * units::pi * quarter, 2.0 * units::pi)});
    return starts;
  }
  std::vector<std::shared_ptr<const Perturbation>> perturbations(const std::vector<double>& v) const override {
    if (v[0] == 0.0) return {};
    return {std::make_shared<VerticalWind>(v[0], v[1], v[2])};
  }
};

}  // namespace

std::unique_ptr<Effect> make_vertical_air_motion_effect() { return std::make_unique<VerticalAirMotionEffect>(); }

}  // namespace ascent
