// Effect payload_mass: the suspended load heavier or lighter than the scenario says (WP).
#include <algorithm>
#include <memory>

#include "ascent/effects.hpp"
#include "ascent/scenario.hpp"

namespace ascent {
namespace {

class PayloadMassEffect : public Effect {
 public:
  std::string id() const override { return "payload_mass"; }
  std::string title() const override { return "Payload heavier or lighter than entered"; }
  std::string physics() const override {
    return "The suspended load (payload, parachute, ladder, ballast hoppers) is weighed before the flight, but "
           "late changes, wet or iced gear and book-keeping errors leave it some percent off. The launch fills "
           "the balloon for the free lift of the true gross load, as FROUDE's V0 = (1 + FL)(WB + WP + WT)/BE "
           "does, so a heavier load carries more gas at the same free lift: it climbs at nearly the same rate "
           "but floats lower, where the air is dense enough to carry it, by about 7 km times the fraction of "
           "the gross load. A fill to the entered load instead is this effect with a free-lift error.";
  }
  std::vector<std::string> partners() const override { return {"free_lift"}; }
  std::vector<EffectParameter> parameters(const Scenario& s) const override {
    const double load_kg = s.load.payload_mass_kg + s.load.ballast_mass_kg + s.balloon.balloon_mass_kg;
    const double span_kg = std::max(0.3 * load_kg, 1.0);
    return {{"payload_mass_change_kg", "kg", 0.0, std::max(-span_kg, -0.9 * s.load.payload_mass_kg), span_kg,
             0.005 * std::max(load_kg, 10.0), "added to the irreducible payload WP"}};
  }
  // Eq. (1): the suspended weight WP + WT; V0 from the gross load at launch.
  void configure(const std::vector<double>& v, Scenario& s) const override { s.load.payload_mass_kg += v[0]; }
};

}  // namespace

std::unique_ptr<Effect> make_payload_mass_effect() { return std::make_unique<PayloadMassEffect>(); }

}  // namespace ascent
