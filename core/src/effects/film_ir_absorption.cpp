// Effect film_ir_absorption: the IR the film absorbs from below and around it (Q3) alone.
#include <memory>

#include "ascent/effects.hpp"
#include "ascent/scenario.hpp"

namespace ascent {
namespace {

class FilmIrAbsorptionEffect : public Effect {
 public:
  std::string id() const override { return "film_ir_absorption"; }
  std::string title() const override { return "Film IR absorption alone off by a factor"; }
  std::string physics() const override {
    return "The IR the film absorbs on its receptor area (Q3) is its absorptivity (the .GAF's AYR) times the "
           "IR field from the Earth and the lower atmosphere, which the IR temperature model (TIRO, TIR1, DTI) "
           "only estimates from the sounding. Cloud below the balloon, whose cold tops radiate far less than "
           "the ground, or a surface warmer or colder than the sounding's, changes this alone and not what the "
           "film emits (Q5): less of it cools the film, and the gas, by day and by night, most at float.";
  }
  std::vector<EffectParameter> parameters(const Scenario&) const override {
    return {{"film_ir_absorption_factor", "", 1.0, 0.1, 10.0, 0.05, "multiplies Q3 (CQ3)"}};
  }
  // Q3, Section 2.2.3: CQ3 scales the IR absorbed by the wall.
  void configure(const std::vector<double>& v, Scenario& s) const override { s.model.heat.correction[2] *= v[0]; }
};

}  // namespace

std::unique_ptr<Effect> make_film_ir_absorption_effect() { return std::make_unique<FilmIrAbsorptionEffect>(); }

}  // namespace ascent
