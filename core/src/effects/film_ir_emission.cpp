// Effect film_ir_emission: the IR the film emits (Q5) alone.
#include <memory>

#include "ascent/effects.hpp"
#include "ascent/scenario.hpp"

namespace ascent {
namespace {

class FilmIrEmissionEffect : public Effect {
 public:
  std::string id() const override { return "film_ir_emission"; }
  std::string title() const override { return "Film IR emission alone off by a factor"; }
  std::string physics() const override {
    return "The film emits (Q5) at its own temperature, near 220 K aloft, with its peak near 13 um, but "
           "absorbs (Q3) the Earth's radiation, near 290 K and 10 um. Polyethylene's few absorption bands "
           "weight the two spectra differently, so its effective emissivity (the .GAF's EYR) need not equal "
           "its absorptivity (AYR), as the seed's defaults (0.031 both) assume. A larger emission alone cools "
           "the film, and through it the gas, all the time, most where the film is warm: by day at float.";
  }
  std::vector<EffectParameter> parameters(const Scenario&) const override {
    return {{"film_ir_emission_factor", "", 1.0, 0.1, 10.0, 0.05, "multiplies Q5 (CQ5)"}};
  }
  // Q5, Section 2.2.5: CQ5 scales the IR emitted by the wall.
  void configure(const std::vector<double>& v, Scenario& s) const override { s.model.heat.correction[4] *= v[0]; }
};

}  // namespace

std::unique_ptr<Effect> make_film_ir_emission_effect() { return std::make_unique<FilmIrEmissionEffect>(); }

}  // namespace ascent
