// Effect added_mass: the added (virtual) mass coefficient CM of Eq. (1) is off.
#include <algorithm>
#include <memory>
#include <vector>

#include "ascent/effects.hpp"
#include "ascent/scenario.hpp"

namespace ascent {
namespace {

class AddedMassEffect : public Effect {
 public:
  std::string id() const override { return "added_mass"; }
  std::string title() const override { return "Added mass coefficient"; }
  std::string physics() const override {
    return "Accelerating the balloon also accelerates the air around it and, in a partly full envelope, the air "
           "trapped in pockets of undeployed film (Section 1.3.4); Eq. (1) carries this as CM times the "
           "displaced air. It changes only how quickly the balloon responds to a change of net lift, not the "
           "terminal ascent rate, so it shows in an altitude record only through transients: launch, the "
           "tropopause, ballast drops and float oscillations.";
  }
  std::vector<EffectParameter> parameters(const Scenario&) const override {
    return {{"added_mass_change", "", 0.0, -0.5, 3.0, 0.1, "added to CM"}};
  }
  // Its signature is the float oscillation's phase, which wraps: the misfit
  // has a valley at each (QA: a change of 1.0 over 6.7 h was fitted as 0.547,
  // 16 m left where the truth leaves 9.8 m). The fit starts from every 0.1
  // of the range: +1.5 and +2.5 lie in valleys 0.2 and 0.4 wide (QA: from 0,
  // 0.5, 1 and 2 they were fitted as 0.94 and 1.34, 17.6 and 33 m left where
  // the truth leaves 9.2 m).
  std::vector<std::vector<double>> starting_points(const Scenario&, const RecordResidual&) const override {
    return grid_starts(-0.4, 3.0, 0.1);
  }
  void configure(const std::vector<double>& v, Scenario& s) const override {
    s.model.added_mass_coefficient = std::max(0.0, s.model.added_mass_coefficient + v[0]);
  }
};

}  // namespace

std::unique_ptr<Effect> make_added_mass_effect() { return std::make_unique<AddedMassEffect>(); }

}  // namespace ascent
