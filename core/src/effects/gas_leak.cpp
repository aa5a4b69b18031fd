// Effect gas_leak: lifting gas lost through pinholes, seams or fittings (not in the seed).
#include <memory>

#include "ascent/effects.hpp"
#include "ascent/scenario.hpp"

namespace ascent {
namespace {

class Leak : public Perturbation {
 public:
  explicit Leak(double fraction_per_hour) : rate_per_s_(fraction_per_hour / 3600.0) {}
  double gas_loss_kgps(const PerturbationContext& c) const override {
    return c.launched ? rate_per_s_ * c.gas_mass_kg : 0.0;
  }

 private:
  double rate_per_s_;
};

class GasLeakEffect : public Effect {
 public:
  std::string id() const override { return "gas_leak"; }
  std::string title() const override { return "Gas leak"; }
  std::string physics() const override {
    return "Pinholes from handling, a leaking seam or a fitting let gas out continuously, here at a fixed "
           "fraction of the gas per hour. A slack balloon shrinks without heating or cooling the gas, so its "
           "lift falls steadily: the ascent slows more and more, the balloon floats lower or not at all, and at "
           "float it sinks at a rate that no change of drag or heat transfer reproduces.";
  }
  std::vector<EffectParameter> parameters(const Scenario&) const override {
    return {{"leak_fraction_per_hour", "1/h", 0.0, 0.0, 0.5, 0.002, "fraction of the gas lost per hour"}};
  }
  // A leak decides when the balloon comes down at night, so a record that
  // starts late has a misfit with valleys: 1652 m at none, 2307 m at 1 %/h,
  // 10.6 m at the truth of 2 %/h and 6926 m at 2.5 %/h (QA, a record from
  // 2.5 to 5 h), and the fit from none stayed there. It starts from none
  // and from 0.05 %/h to 50 %/h in steps of 12 %.
  std::vector<std::vector<double>> starting_points(const Scenario&, const RecordResidual&) const override {
    return geometric_starts(0.0, 0.001, 0.5, 1.2);
  }
  std::vector<std::shared_ptr<const Perturbation>> perturbations(const std::vector<double>& v) const override {
    if (v[0] == 0.0) return {};
    return {std::make_shared<Leak>(v[0])};
  }
};

}  // namespace

std::unique_ptr<Effect> make_gas_leak_effect() { return std::make_unique<GasLeakEffect>(); }

}  // namespace ascent
