// Effect launch_pressure: the station pressure at the launch off (VIRON's PO, from which the sounding's pressures hang).
#include <algorithm>
#include <memory>

#include "ascent/dynamics.hpp"
#include "ascent/effects.hpp"
#include "ascent/scenario.hpp"

namespace ascent {
namespace {

// The scenario's own pressure at the launch site: the launch's, else the sounding's at that height.
double launch_pressure_Pa(const Scenario& s) {
  return s.launch.pressure_Pa ? *s.launch.pressure_Pa : build_atmosphere(s).pressure_Pa(s.launch.elevation_m);
}

class LaunchPressureEffect : public Effect {
 public:
  std::string id() const override { return "launch_pressure"; }
  std::string title() const override { return "Launch-site pressure off"; }
  std::string physics() const override {
    return "The sounding's pressures hang from one measured value, the station pressure at the launch (FROUDE's "
           "PO), from which VIRON integrates the hydrostatic equation up through the temperatures. A barometer "
           "some hectopascals off, or the sea-level pressure entered for the station's, scales the pressure and "
           "so the air's density at every altitude by the same fraction. The float, where the full balloon "
           "displaces its weight, moves by about one scale height (7 km) times that fraction, as a mass error "
           "of the same fraction would; the drag and the film's exchange with the air feel the density all the "
           "way up.";
  }
  std::vector<EffectParameter> parameters(const Scenario& s) const override {
    const double p = launch_pressure_Pa(s);
    // launch.pressure_Pa is held to 30 to 110 kPa; a sounding's own launch
    // pressure may lie beyond (a launch below sea level), and 0 stays allowed.
    const double lower = std::min(0.0, std::max(-10000.0, 30000.0 - p));
    const double upper = std::max(0.0, std::min(10000.0, 110000.0 - p));
    return {{"launch_pressure_change_Pa", "Pa", 0.0, lower, upper, 100.0, "added to the pressure at the launch site"}};
  }
  // VIRON: P from PX at the launch, hydrostatic above and below it.
  void configure(const std::vector<double>& v, Scenario& s) const override {
    if (v[0] != 0.0) s.launch.pressure_Pa = launch_pressure_Pa(s) + v[0];
  }
};

}  // namespace

std::unique_ptr<Effect> make_launch_pressure_effect() { return std::make_unique<LaunchPressureEffect>(); }

}  // namespace ascent
