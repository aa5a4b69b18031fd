// Effect gas_ir: Carlson's absorbing and emitting lifting gas, Q7-Q11 (Sections 2.2.7-2.2.11).
#include <memory>

#include "ascent/effects.hpp"
#include "ascent/scenario.hpp"

namespace ascent {
namespace {

class GasIrEffect : public Effect {
 public:
  std::string id() const override { return "gas_ir"; }
  std::string title() const override { return "Gas absorbs and emits radiation (Carlson)"; }
  std::string physics() const override {
    return "Carlson (1979) found that flight temperatures are better explained if the lifting gas itself, or "
           "impurities in it, absorbs and emits: radiative exchange with the film (Q7), direct and reflected "
           "sunlight absorbed by the gas (Q8, Q9), and IR emitted and absorbed (Q10, Q11). The seed rejects it "
           "by default (AGAS = 0). It warms the gas by day and couples it to the IR field at night, so it shows "
           "mostly at float and in daytime ascents.";
  }
  std::vector<EffectParameter> parameters(const Scenario& s) const override {
    return {{"gas_ir_factor", "", s.model.heat.gas_absorption ? 1.0 : 0.0, 0.0, 20.0, 0.2,
             "multiplies Carlson's gas absorptivity AYRG and emissivity EYRG, and so Q7-Q11 (0: no gas absorption)"}};
  }
  // Off, the seed's own AGAS = 1, and either side: the misfit need not fall
  // steadily from off to on (QA: an oracle night flight with AGAS = 1 gave
  // 206 m at 0, 262 m at 0.3 and 10 m at 1, and the fit from 0 stayed there).
  std::vector<std::vector<double>> starting_points(const Scenario&, const RecordResidual&) const override {
    return {{0.0}, {0.5}, {1.0}, {2.0}, {5.0}};
  }
  // On the gas's absorptivity and emissivity, not on Q7-Q11 alone: with the
  // gas absorbing, the film's own AV and ER take in the light and IR that the
  // gas sends back, so that a factor on Q7-Q11 jumped at 0 (QA: 1e-9 flew
  // 5.3 s later to float than 0, and "0 +- 0.0053" was a fit).
  void configure(const std::vector<double>& v, Scenario& s) const override {
    HeatTransferOptions& h = s.model.heat;
    if (!h.gas_absorption) {
      if (v[0] <= 0.0) return;
      h.gas_absorption = true;
      h.gas_absorption_factor = v[0];
      return;
    }
    h.gas_absorption_factor *= v[0];
  }
};

}  // namespace

std::unique_ptr<Effect> make_gas_ir_effect() { return std::make_unique<GasIrEffect>(); }

}  // namespace ascent
