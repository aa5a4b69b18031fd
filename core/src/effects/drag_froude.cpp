// Effect drag.froude: the drag coefficient depends on the Froude number (Section 1.3.3.2).
#include <algorithm>
#include <cmath>
#include <memory>

#include "ascent/effects.hpp"
#include "ascent/scenario.hpp"

namespace ascent {
namespace {

// CD is multiplied by (Fr/Fr0)^b; Fr0 = 0.05 is the Froude number of a large
// balloon in mid ascent, so b tilts CD without changing its mid-ascent level.
constexpr double reference_froude = 0.05;

class FroudeDrag : public Perturbation {
 public:
  explicit FroudeDrag(double exponent) : exponent_(exponent) {}
  double drag_coefficient_factor(const PerturbationContext& c) const override {
    return std::pow(std::max(c.froude_number, 1e-4) / reference_froude, exponent_);
  }

 private:
  double exponent_;
};

class DragFroudeEffect : public Effect {
 public:
  std::string id() const override { return "drag.froude"; }
  std::string title() const override { return "Drag depends on the Froude number"; }
  std::string physics() const override {
    return "The bubble is a deformable free surface: the dynamic pressure of the ascent, relative to the "
           "hydrostatic pressure differences in the gas, flattens its crown, so its drag depends on the Froude "
           "number v^2/(g*DM) as well as on the Reynolds number (Dwyer, Section 1.3.3.2). Fr is largest just "
           "after launch, when the bubble is small and fast, and falls as the bubble grows; a positive exponent "
           "makes the early ascent slower and the late ascent faster than a constant drag coefficient does.";
  }
  std::vector<std::string> partners() const override { return {"drag.scale"}; }
  std::vector<EffectParameter> parameters(const Scenario&) const override {
    return {{"froude_exponent", "", 0.0, -1.5, 1.5, 0.02, "CD is multiplied by (Fr/0.05)^froude_exponent"}};
  }
  std::vector<std::shared_ptr<const Perturbation>> perturbations(const std::vector<double>& v) const override {
    return {std::make_shared<FroudeDrag>(v[0])};
  }
};

}  // namespace

std::unique_ptr<Effect> make_drag_froude_effect() { return std::make_unique<DragFroudeEffect>(); }

}  // namespace ascent
