// Effect tropopause: the tropopause higher or lower than the sounding's (not in the seed; VIRON's levels moved).
#include <algorithm>
#include <cmath>
#include <memory>

#include "ascent/dynamics.hpp"
#include "ascent/effects.hpp"
#include "ascent/error.hpp"
#include "ascent/scenario.hpp"

namespace ascent {
namespace {

constexpr double max_shift_m = 3000.0;

class TropopauseEffect : public Effect {
 public:
  std::string id() const override { return "tropopause"; }
  std::string title() const override { return "Tropopause higher or lower than the sounding's"; }
  std::string physics() const override {
    return "The tropopause moves a kilometre or more with the weather between the sounding and the flight, or "
           "between the station and the launch site: it stands higher, and colder, under a warm air mass, and "
           "lower, and warmer, under a cold one. What moves is the cold point, the coldest level up to 3 km above "
           "the sounding's tropopause. Higher, the troposphere's lapse rate goes on to the new tropopause (2 km "
           "higher with 6.5 K/km: 13 K colder there); lower, the air above the new tropopause keeps its "
           "temperature up to as far above the old one. Above either, the profile rejoins the sounding's over "
           "2 km. The air between is colder (higher) or warmer (lower), so every pressure "
           "level above lies lower or higher: the float altitude moves by about the layer's mean temperature "
           "change over T times its depth, and the ascent rate changes through the layer, where the gas and the "
           "film meet other air temperatures. A uniform offset (air_temperature) changes the whole column instead.";
  }
  std::vector<EffectParameter> parameters(const Scenario& s) const override {
    // The new tropopause stays 1,000 m above the launch (and the sounding's first level).
    double lower = -max_shift_m;
    try {
      const Atmosphere air = build_atmosphere(s);
      const double site = geopotential_from_geometric(s.launch.elevation_m);
      const double lowest = std::max(site, air.levels().front().geopotential_altitude_m) + 1000.0;
      lower = std::min(0.0, std::max(lower, std::ceil(lowest - air.cold_point_geopotential_m())));
    } catch (const InputError&) {
      // A scenario the model refuses keeps the whole range; its run names the field.
    }
    return {{"tropopause_shift_m", "m", 0.0, lower, max_shift_m, 100.0,
             "the tropopause this much higher (+, colder) or lower (-, warmer) than the sounding's"}};
  }
  void configure(const std::vector<double>& v, Scenario& s) const override { s.atmosphere.tropopause_shift_m += v[0]; }
};

}  // namespace

std::unique_ptr<Effect> make_tropopause_effect() { return std::make_unique<TropopauseEffect>(); }

}  // namespace ascent
