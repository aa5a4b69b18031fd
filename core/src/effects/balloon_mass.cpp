// Effect balloon_mass: the envelope heavier or lighter than the scenario says (WB).
#include <algorithm>
#include <memory>

#include "ascent/effects.hpp"
#include "ascent/envelope.hpp"
#include "ascent/scenario.hpp"

namespace ascent {
namespace {

class BalloonMassEffect : public Effect {
 public:
  std::string id() const override { return "balloon_mass"; }
  std::string title() const override { return "Balloon heavier or lighter than entered"; }
  std::string physics() const override {
    return "The envelope's weight is the manufacturer's, from the film's nominal thickness and the gores' "
           "area; film gauge runs some percent off, and tapes, load lines and fittings are not always "
           "counted. The true weight WB enters everything the seed derives from it: the gross load that the "
           "fill lifts at the entered free lift (V0 = (1 + FL)(WB + WP + WT)/BE), the film's heat capacity "
           "(WE, Eq. 4) and the load ratio that sets the flight sigma and so the natural shape's volume VT. "
           "The design (sigma, gore length, cap) stays the entered one: the balloon is the same, only "
           "heavier. Like a payload error it mostly moves the float; unlike one it changes the film's "
           "thermal lag and, on a balloon that is not filled to its design volume, the volume at float.";
  }
  std::vector<std::string> partners() const override { return {"free_lift"}; }
  std::vector<EffectParameter> parameters(const Scenario& s) const override {
    const BalloonSpec b = resolve_balloon(s.balloon, s.load, s.model.film.density_kgpm3);
    const double mass_kg = b.balloon_mass_kg;
    return {{"balloon_mass_change_kg", "kg", 0.0, -0.5 * mass_kg, 0.5 * mass_kg, 0.005 * mass_kg,
             "added to the balloon mass WB"}};
  }
  // V0 = (1 + FL)(WB + WP + WT)/BE, WE (Eq. 4) and the flight sigma from WB.
  void configure(const std::vector<double>& v, Scenario& s) const override {
    // The design derived from the entered mass stays: resolve it first.
    s.balloon = resolve_balloon(s.balloon, s.load, s.model.film.density_kgpm3);
    s.balloon.balloon_mass_kg += v[0];
  }
};

}  // namespace

std::unique_ptr<Effect> make_balloon_mass_effect() { return std::make_unique<BalloonMassEffect>(); }

}  // namespace ascent
