// Effect ballast_drop: ballast dropped that the scenario's controls do not list (Eq. (2), D[WP] at the rate DB).
#include <algorithm>
#include <cmath>
#include <memory>

#include "ascent/effects.hpp"
#include "ascent/scenario.hpp"
#include "ascent/simulation.hpp"

namespace ascent {
namespace {

// The times at which the residual (model minus measured) best turns down as
// a hinge, a + b max(0, t - tc) with b < 0, or steps down, a + d H(t - tc)
// with d < 0: after a drop the balloon climbs faster, or floats higher, than
// the model. The best `count`, apart by a twentieth of the record at least.
std::vector<double> change_points(const RecordResidual& r, std::size_t count) {
  const std::size_t n = r.time_s.size();
  std::vector<std::pair<double, double>> scored;  // rss reduction, time
  if (n < 8) return {};
  double mean = 0.0;
  for (double e : r.altitude_error_m) mean += e;
  mean /= static_cast<double>(n);
  double total = 0.0;
  for (double e : r.altitude_error_m) total += (e - mean) * (e - mean);
  const std::size_t stride = std::max<std::size_t>(1, n / 120);
  for (std::size_t k = 2; k + 2 < n; k += stride) {
    const double tc = r.time_s[k];
    for (int hinge = 0; hinge < 2; ++hinge) {
      // Least squares of e on [1, g(t)]: the reduction is cov(e, g)^2 / var(g).
      double gm = 0.0;
      for (double t : r.time_s) gm += hinge ? std::max(0.0, t - tc) : (t > tc ? 1.0 : 0.0);
      gm /= static_cast<double>(n);
      double sgg = 0.0, seg = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        const double g = (hinge ? std::max(0.0, r.time_s[i] - tc) : (r.time_s[i] > tc ? 1.0 : 0.0)) - gm;
        sgg += g * g;
        seg += (r.altitude_error_m[i] - mean) * g;
      }
      if (sgg > 0.0 && seg < 0.0) scored.push_back({seg * seg / sgg, tc});
    }
  }
  std::sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  const double apart = (r.time_s.back() - r.time_s.front()) / 20.0;
  std::vector<double> times;
  for (const auto& candidate : scored) {
    const double tc = candidate.second;
    if (times.size() == count || candidate.first < 0.05 * total) break;
    if (std::all_of(times.begin(), times.end(), [&](double t) { return std::abs(t - tc) > apart; })) times.push_back(tc);
  }
  return times;
}

class BallastDropEffect : public Effect {
 public:
  std::string id() const override { return "ballast_drop"; }
  std::string title() const override { return "Ballast dropped that the controls do not list"; }
  std::string physics() const override {
    return "A drop the flight log missed: commanded by hand, by a timer or by a low-altitude safety, or ballast "
           "that ran out of a leaking hopper. The load is lighter from then on, so the balloon climbs faster, "
           "and at float it rises to where the thinner air carries the lighter system (some 7 km times the "
           "fraction of the gross load) and the gas has to cool that much more to bring it down at night. The "
           "record departs from the model at one time, the drop's.";
  }
  std::vector<EffectParameter> parameters(const Scenario& s) const override {
    const double stop_s = std::max(s.integration.stop_time_s, 60.0);
    const double ballast_kg = std::max(s.load.ballast_mass_kg, 1.0);
    return {{"drop_mass_kg", "kg", 0.0, 0.0, ballast_kg, 0.01 * ballast_kg, "ballast dropped (at most the load's)"},
            // Up to the longest flight, not this one's stop: a shorter stop
            // time leaves the drop not done, and says so, rather than refused.
            {"drop_time_s", "s", 0.5 * stop_s, 0.0, max_stop_time_s, stop_s / 200.0, "flight time the drop starts"}};
  }
  // A grid of times over the record and the residual's change points, each
  // with a small and a large drop: at zero mass the time moves nothing.
  std::vector<std::vector<double>> starting_points(const Scenario& s, const RecordResidual& r) const override {
    const double ballast_kg = std::max(s.load.ballast_mass_kg, 1.0);
    std::vector<std::vector<double>> starts;
    if (r.time_s.size() < 2) return starts;
    const double from = r.time_s.front(), to = r.time_s.back();
    for (int i = 0; i < 12; ++i) starts.push_back({0.3 * ballast_kg, from + (to - from) * (i + 0.5) / 12.0});
    for (double tc : change_points(r, 3))
      for (double share : {0.1, 0.3, 0.7}) starts.push_back({share * ballast_kg, tc});
    return starts;
  }
  void configure(const std::vector<double>& v, Scenario& s) const override {
    if (v[0] <= 0.0) return;
    Control drop;
    drop.kind = Control::Kind::ballast;
    drop.at_time_s = v[1];
    drop.mass_kg = v[0];
    // Poured within a minute, whatever the load's rate.
    drop.rate_kgps = std::max(s.load.ballast_rate_kgps, v[0] / 60.0);
    drop.effect = id();
    s.controls.push_back(drop);
  }
};

}  // namespace

std::unique_ptr<Effect> make_ballast_drop_effect() { return std::make_unique<BallastDropEffect>(); }

}  // namespace ascent
