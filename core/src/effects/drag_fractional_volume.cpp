// Effect drag.fractional_volume: the drag coefficient depends on the fractional volume (Section 1.3.3).
#include <algorithm>
#include <cmath>
#include <memory>

#include "ascent/effects.hpp"
#include "ascent/scenario.hpp"

namespace ascent {
namespace {

// CD is multiplied by (VB/VB0)^c with VB0 = 0.2.
constexpr double reference_fraction = 0.2;

class FractionalVolumeDrag : public Perturbation {
 public:
  explicit FractionalVolumeDrag(double exponent) : exponent_(exponent) {}
  double drag_coefficient_factor(const PerturbationContext& c) const override {
    return std::pow(std::clamp(c.fractional_volume, 1e-4, 1.0) / reference_fraction, exponent_);
  }

 private:
  double exponent_;
};

class DragFractionalVolumeEffect : public Effect {
 public:
  std::string id() const override { return "drag.fractional_volume"; }
  std::string title() const override { return "Drag depends on the fractional volume"; }
  std::string physics() const override {
    return "A partly inflated balloon is a bubble over a long tail of undeployed film (Figures 1, 2, 13); as "
           "the fractional volume V/VT grows from about 1 % at launch to 1 at float, the tail shortens and the "
           "shape changes from a teardrop on a rope to the natural shape, so one characteristic length cannot "
           "carry the drag at all stages (Dwyer, Section 1.3.3). The effect tilts the drag coefficient with "
           "V/VT: a negative exponent gives the small early bubble relatively more drag.";
  }
  std::vector<std::string> partners() const override { return {"drag.scale"}; }
  std::vector<EffectParameter> parameters(const Scenario&) const override {
    return {{"fractional_volume_exponent", "", 0.0, -1.5, 1.5, 0.02,
             "CD is multiplied by (VB/0.2)^fractional_volume_exponent"}};
  }
  std::vector<std::shared_ptr<const Perturbation>> perturbations(const std::vector<double>& v) const override {
    return {std::make_shared<FractionalVolumeDrag>(v[0])};
  }
};

}  // namespace

std::unique_ptr<Effect> make_drag_fractional_volume_effect() { return std::make_unique<DragFractionalVolumeEffect>(); }

}  // namespace ascent
