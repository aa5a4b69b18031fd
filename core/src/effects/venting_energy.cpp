// Effect venting_energy: the flow work of the gas vented through the ducts, Eq. (6a) (the oracle's KVENT).
#include <memory>

#include "ascent/effects.hpp"
#include "ascent/scenario.hpp"

namespace ascent {
namespace {

class VentingEnergyEffect : public Effect {
 public:
  std::string id() const override { return "venting_energy"; }
  std::string title() const override { return "Flow work of the vented gas"; }
  std::string physics() const override {
    return "While the full balloon vents, the gas that stays inside pushes the vented gas out through the ducts "
           "and does work on it, so it cools as it expands, as in any open system whose gas escapes. Eq. (6a) "
           "and FROUDE's listing have the opposite sign, -PE*D[Wg]/SWG, which heats the gas while it vents: one "
           "of the seed's uncertain readings (model.readings.venting_energy). It acts only while the ducts are "
           "open, at float: with the cooling the gas stays denser, less of it is vented, and the balloon floats "
           "higher after its first overshoot (the oracle's case a vents 4.5 lb instead of 15.2 lb).";
  }
  std::vector<EffectParameter> parameters(const Scenario& s) const override {
    // Nominal: the scenario's own reading, or the factor a venting_energy effect
    // already in its model set, so that the nominal values change nothing.
    return {{"flow_work_factor", "",
             s.model.venting_flow_work_factor.value_or(s.model.readings.venting_heats_gas ? -1.0 : 1.0), -2.0, 2.0, 0.1,
             "Eq. (6a)'s flow work is Pg*D[Wg]/SWG times this: +1 the open-system balance (the gas cools as it "
             "vents), -1 FROUDE's printed sign (it heats)"}};
  }
  // At float the flow work shifts the oscillation's phase, and the misfit
  // has valleys: on the default flight, read as the seed prints it, the fit
  // from the open system stayed there. Every 0.25 of the range.
  std::vector<std::vector<double>> starting_points(const Scenario&, const RecordResidual&) const override {
    return grid_starts(-2.0, 2.0, 0.25);
  }
  void configure(const std::vector<double>& v, Scenario& s) const override {
    s.model.venting_flow_work_factor = v[0];
  }
};

}  // namespace

std::unique_ptr<Effect> make_venting_energy_effect() { return std::make_unique<VentingEnergyEffect>(); }

}  // namespace ascent
