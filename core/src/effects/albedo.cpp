// Effect albedo: the sunlight reflected from below (Q6, Q9) off the seed's latitude albedo.
#include <memory>

#include "ascent/effects.hpp"
#include "ascent/scenario.hpp"
#include "ascent/sun.hpp"

namespace ascent {
namespace {

// The albedo RL that Q6 and Q9 act on: FROUDE's for the launch latitude, unless an albedo effect set it.
double albedo_of(const Scenario& s) { return s.model.albedo.value_or(albedo_for_latitude(s.launch.latitude_deg)); }

class AlbedoEffect : public Effect {
 public:
  std::string id() const override { return "albedo"; }
  std::string title() const override { return "Albedo below the balloon unlike the latitude model's"; }
  std::string physics() const override {
    return "FROUDE takes the Earth's albedo RL from the latitude alone (0.10 to 0.53, ref. 15 of the seed), "
           "for the sunlight reflected from below onto the film (Q6) and the gas (Q9). A cloud deck below the "
           "balloon reflects 0.4 to 0.8 of it, snow more, open sea 0.06. Unlike the film's absorptance "
           "(solar_absorption), which scales the direct sunlight too, this changes only what comes from below: "
           "it grows with the sun's height and not with the air mass, it heats the lower half of the bubble, "
           "and in FROUDE's printed reading of Q6 and Q9 it cools the balloon at night as much as it heats it "
           "by day at the same angle.";
  }
  std::vector<EffectParameter> parameters(const Scenario& s) const override {
    return {{"albedo", "", albedo_of(s), 0.0, 1.0, 0.02,
             "the albedo RL that Q6 and Q9 act on (nominal: FROUDE's for the launch latitude)"}};
  }
  // Q6, Q9, Section 2.2.6 and 2.2.9: both are proportional to RL (CQ6 and CQ9 still scale them).
  void configure(const std::vector<double>& v, Scenario& s) const override {
    if (v[0] != albedo_of(s)) s.model.albedo = v[0];
  }
};

}  // namespace

std::unique_ptr<Effect> make_albedo_effect() { return std::make_unique<AlbedoEffect>(); }

}  // namespace ascent
