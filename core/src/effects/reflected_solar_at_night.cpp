// Effect reflected_solar_at_night: the seed's Q6 and Q9 below the horizon, where they go negative (the oracle's KQ6).
#include <memory>

#include "ascent/effects.hpp"
#include "ascent/scenario.hpp"

namespace ascent {
namespace {

class ReflectedSolarAtNightEffect : public Effect {
 public:
  std::string id() const override { return "reflected_solar_at_night"; }
  std::string title() const override { return "Reflected sunlight while the sun is down"; }
  std::string physics() const override {
    return "Q6 and Q9, the sunlight the Earth and its clouds reflect onto the film and the gas, are proportional "
           "to the cosine of the sun's zenith angle QA in both printed copies of FROUDE, so once the sun sets they "
           "turn negative and cool the balloon all night, by as much as they heated it at the same angle by day. "
           "Nothing is reflected when the sun is down: this is one of the seed's uncertain readings "
           "(model.readings.reflected_solar_at_night). A night flight read the printed way sinks lower and "
           "vents more; one read with none floats higher (the oracle's case a vents 24.9 lb instead of 15.2).";
  }
  std::vector<EffectParameter> parameters(const Scenario& s) const override {
    // Nominal: the scenario's own reading, or the factor a reflected_solar_at_night
    // effect already in its model set, so that the nominal values change nothing.
    return {{"night_reflected_factor", "",
             s.model.night_reflected_solar_factor.value_or(s.model.readings.reflected_solar_at_night ? 1.0 : 0.0),
             -1.0, 2.0, 0.05,
             "the share of the printed Q6 and Q9 kept while the sun is below the horizon: 1 FROUDE's (negative), "
             "0 none"}};
  }
  void configure(const std::vector<double>& v, Scenario& s) const override {
    s.model.night_reflected_solar_factor = v[0];
  }
};

}  // namespace

std::unique_ptr<Effect> make_reflected_solar_at_night_effect() {
  return std::make_unique<ReflectedSolarAtNightEffect>();
}

}  // namespace ascent
