// Effect air_temperature: the air warmer or colder than the sounding (not in the seed; VIRON's levels offset).
#include <memory>

#include "ascent/effects.hpp"
#include "ascent/scenario.hpp"

namespace ascent {
namespace {

class AirTemperatureEffect : public Effect {
 public:
  std::string id() const override { return "air_temperature"; }
  std::string title() const override { return "Air warmer or colder than the sounding"; }
  std::string physics() const override {
    return "The sounding was flown hours before the launch, or from another station, and the air the balloon "
           "meets is some kelvin off it: the troposphere warms through the day, and the tropopause and the "
           "stratosphere above it move with the weather. Warmer air is thinner, so the balloon climbs a little "
           "faster and, as each pressure level lies higher, floats higher: by about dT/T times the float altitude "
           "less one scale height (3 K warmer: some 330 m at 32 km). It also changes the gas's and the film's exchange "
           "with the air. The offset is 0 at the launch site, where the temperature is measured, reaches the "
           "troposphere's value 500 m above it and the stratosphere's over the 1,000 m above the tropopause.";
  }
  std::vector<EffectParameter> parameters(const Scenario&) const override {
    return {{"troposphere_offset_K", "K", 0.0, -15.0, 15.0, 0.5, "added to the sounding from 500 m above the launch to the tropopause"},
            {"stratosphere_offset_K", "K", 0.0, -15.0, 15.0, 0.5, "added to the sounding from 1,000 m above the tropopause"}};
  }
  // A grid of the two offsets: over 3 h of float the misfit has narrow
  // valleys (QA: the oracle's sounding 5 K warmer was fitted as 4.6 K and
  // 0.6 K from the nominal start, 36 m left where 5 K and 5 K leave 12 m).
  std::vector<std::vector<double>> starting_points(const Scenario&, const RecordResidual&) const override {
    std::vector<std::vector<double>> starts;
    for (double troposphere : {-6.0, -3.0, 0.0, 3.0, 6.0})
      for (double stratosphere : {-6.0, -3.0, 0.0, 3.0, 6.0}) starts.push_back({troposphere, stratosphere});
    return starts;
  }
  void configure(const std::vector<double>& v, Scenario& s) const override {
    s.atmosphere.troposphere_offset_K += v[0];
    s.atmosphere.stratosphere_offset_K += v[1];
  }
};

}  // namespace

std::unique_ptr<Effect> make_air_temperature_effect() { return std::make_unique<AirTemperatureEffect>(); }

}  // namespace ascent
