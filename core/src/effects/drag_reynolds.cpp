// Effect drag.reynolds: the drag coefficient depends on the Reynolds number.
#include <algorithm>
#include <cmath>
#include <memory>

#include "ascent/effects.hpp"
#include "ascent/scenario.hpp"

namespace ascent {
namespace {

// CD is multiplied by (Re/Re0)^a with Re0 = 3E6, mid ascent of a large balloon.
constexpr double reference_reynolds = 3e6;

class ReynoldsDrag : public Perturbation {
 public:
  explicit ReynoldsDrag(double exponent) : exponent_(exponent) {}
  double drag_coefficient_factor(const PerturbationContext& c) const override {
    return std::pow(std::max(c.reynolds_number, 1e3) / reference_reynolds, exponent_);
  }

 private:
  double exponent_;
};

class DragReynoldsEffect : public Effect {
 public:
  std::string id() const override { return "drag.reynolds"; }
  std::string title() const override { return "Drag depends on the Reynolds number"; }
  std::string physics() const override {
    return "The boundary layer on the bubble, and with it the separation point and the wake, changes with the "
           "Reynolds number DM*rho*v/mu, as for a sphere through its drag crisis. During the ascent Re falls by "
           "about a factor of ten as the air thins faster than the bubble grows, so a Reynolds dependence shows "
           "as a drag coefficient that drifts steadily with altitude: with a negative exponent the balloon "
           "slows down more aloft than the model predicts.";
  }
  std::vector<std::string> partners() const override { return {"drag.scale"}; }
  std::vector<EffectParameter> parameters(const Scenario&) const override {
    return {{"reynolds_exponent", "", 0.0, -1.5, 1.5, 0.02, "CD is multiplied by (Re/3E6)^reynolds_exponent"}};
  }
  std::vector<std::shared_ptr<const Perturbation>> perturbations(const std::vector<double>& v) const override {
    return {std::make_shared<ReynoldsDrag>(v[0])};
  }
};

}  // namespace

std::unique_ptr<Effect> make_drag_reynolds_effect() { return std::make_unique<DragReynoldsEffect>(); }

}  // namespace ascent
