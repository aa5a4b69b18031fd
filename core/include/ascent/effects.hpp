// The effect catalog: each physical effect the model can be missing is a
// named, switchable component with free parameters, their prior ranges and a
// paragraph on its physics. An effect either changes the scenario's model
// (coefficients, switches) or adds physics the seed lacks (Perturbation).
//
// To add an effect: write one file in core/src/effects/ that implements
// Effect and defines `std::unique_ptr<Effect> make_<name>_effect()`, declare
// it and add it to the list in core/src/effects/registry.cpp, and add the
// file to core/CMakeLists.txt (README, "Adding a physical effect").
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ascent/perturbation.hpp"

namespace ascent {

struct Scenario;

struct EffectParameter {
  std::string name;   // JSON key, unit-suffixed where it has a unit
  std::string unit;   // "" when dimensionless
  double nominal;     // the value that leaves the model as it is
  double lower;       // prior range
  double upper;
  double step;        // a typical change, for finite differences and starting points
  std::string meaning;
};

// The measured record's residual against the nominal model, for effects that
// start their fits from its shape.
struct RecordResidual {
  const std::vector<double>& time_s;
  const std::vector<double>& altitude_error_m;  // model minus measured
  // When the record reaches float (compare.hpp's find_float), if it does.
  std::optional<double> measured_float_time_s = std::nullopt;
};

class Effect {
 public:
  virtual ~Effect() = default;
  virtual std::string id() const = 0;
  virtual std::string title() const = 0;
  // One paragraph: what the effect is physically and how it shows in a flight.
  virtual std::string physics() const = 0;
  // The free parameters for this scenario (nominal values may depend on it).
  virtual std::vector<EffectParameter> parameters(const Scenario& scenario) const = 0;
  // Starting points for a fit beyond the nominal one (multimodal effects),
  // which may read the record's residual against the nominal model.
  virtual std::vector<std::vector<double>> starting_points(const Scenario&, const RecordResidual&) const {
    return {};
  }
  // Effects this one is incomplete without: the diagnosis fits it with each
  // of them as a pair, whatever their single fits' ranks. A power law in a
  // similarity number, CD*(Re/Re0)^a, needs its coefficient as Section 3's
  // A*Re^a*Fr^b*VB^c does: a dependence referred to another Re0 is the law
  // times a constant factor (drag.scale).
  virtual std::vector<std::string> partners() const { return {}; }
  // Changes the scenario's model for these parameter values (in parameters() order).
  virtual void configure(const std::vector<double>& values, Scenario& scenario) const;
  // Physics the seed lacks, for these parameter values.
  virtual std::vector<std::shared_ptr<const Perturbation>> perturbations(const std::vector<double>& values) const;
};

// Starting points for a one-parameter effect whose misfit has many valleys
// (a float oscillation's phase, a leak that decides when the balloon comes
// down): a grid from `from` to `to` by `step`, or from `first` to `last`
// in ratios of `ratio`, with `also` in front.
std::vector<std::vector<double>> grid_starts(double from, double to, double step);
std::vector<std::vector<double>> geometric_starts(double also, double first, double last, double ratio);

// An effect added to a scenario (the scenario document's model.effects).
struct AppliedEffect {
  std::string id;
  std::map<std::string, double> params;
};

const std::vector<std::unique_ptr<Effect>>& effect_catalog();
// Throws InputError naming the field and listing the ids when unknown.
const Effect& find_effect(const std::string& id, const std::string& field);

// The scenario with its model.effects' configure() applied to its model, in
// order, each effect's values read against the scenario the ones before it
// left (as FlightModel does); the list itself stays. An effect added after
// them reads its parameters (nominal values, ranges) against this: an albedo
// of 0.3 already in the model is the nominal albedo of one more.
Scenario with_effects_applied(const Scenario& s);

// The parameter values of an applied effect in parameters() order: missing
// ones take their nominal value; unknown names and out-of-range values throw.
std::vector<double> effect_values(const Effect& effect, const AppliedEffect& applied, const Scenario& scenario,
                                  const std::string& field);

}  // namespace ascent
