// README, "Adding a physical effect": its worked example (film_ice), compiled
// from the README's own code block (tests/CMakeLists.txt extracts it), is an
// Effect that the model flies through its Perturbation hooks as the README
// says: the ice weighs on the early ascent and its sublimation cools the film.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "ascent/dynamics.hpp"
#include "ascent/effects.hpp"
#include "ascent/scenario.hpp"
#include "ascent/simulation.hpp"

namespace ascent {
std::unique_ptr<Effect> make_film_ice_effect();  // the README's example, not in the catalog
}

namespace {

using namespace ascent;

double at(const Trajectory& t, Channel c, double time_s) {
  const auto& times = t.column(Channel::time_s);
  const auto i = std::lower_bound(times.begin(), times.end(), time_s) - times.begin();
  return t.column(c).at(static_cast<std::size_t>(i));
}

SimulationResult fly(const Scenario& s, const Effect& effect, const std::vector<double>& values) {
  FlightModel model(s);
  for (auto& p : effect.perturbations(values)) model.add_perturbation(std::move(p));
  SimulationOptions o;
  o.sample_interval_s = 60.0;
  return simulate(model, o);
}

TEST(EffectExample, TheReadmesFilmIceIsAnEffectWhoseNominalChangesNothing) {
  const auto effect = make_film_ice_effect();
  EXPECT_EQ(effect->id(), "film_ice");
  EXPECT_FALSE(effect->physics().empty());
  const Scenario s = default_scenario();
  const std::vector<EffectParameter> params = effect->parameters(s);
  ASSERT_EQ(params.size(), 2u);
  std::vector<double> nominal;
  for (const EffectParameter& p : params) {
    EXPECT_LE(p.lower, p.nominal) << p.name;
    EXPECT_GE(p.upper, p.nominal) << p.name;
    EXPECT_GT(p.step, 0.0) << p.name;
    nominal.push_back(p.nominal);
  }
  EXPECT_TRUE(effect->perturbations(nominal).empty());
}

TEST(EffectExample, TheIcesWeightSlowsTheAscentAndItsSublimationCoolsTheFilm) {
  const auto effect = make_film_ice_effect();
  Scenario s = default_scenario();
  s.launch.time_utc = "2026-09-15T13:10:00Z";  // a dawn launch, 06:18 local solar time
  s.integration.stop_time_s = 10800.0;
  const SimulationResult plain = fly(s, *effect, {0.0, 1800.0});
  const SimulationResult iced = fly(s, *effect, {40.0, 1800.0});

  // At release the ice is 40 kg more weight: the net lift is 40 kg*g less.
  EXPECT_NEAR(at(plain.trajectory, Channel::net_lift_N, 0.0) - at(iced.trajectory, Channel::net_lift_N, 0.0),
              40.0 * 9.80665, 1e-6);
  // It slows the first kilometres, and its latent heat (2.83 MJ/kg over
  // 1800 s: 63 kW at release) cools the film.
  EXPECT_LT(at(iced.trajectory, Channel::altitude_m, 1200.0), at(plain.trajectory, Channel::altitude_m, 1200.0) - 100.0);
  EXPECT_LT(at(iced.trajectory, Channel::film_temperature_K, 300.0),
            at(plain.trajectory, Channel::film_temperature_K, 300.0) - 0.5);
  // Once it has gone (e^-6 of it at 3 h), the balloon floats as the model's does.
  ASSERT_TRUE(iced.summary.time_to_float_s && plain.summary.time_to_float_s);
  EXPECT_GT(*iced.summary.time_to_float_s, *plain.summary.time_to_float_s);
  EXPECT_NEAR(iced.summary.final_altitude_m, plain.summary.final_altitude_m, 200.0);
}

TEST(EffectExample, TheFilmLosesTheLatentHeatOfTheIceThatGoes) {
  const auto effect = make_film_ice_effect();
  const auto perturbations = effect->perturbations({20.0, 1200.0});
  ASSERT_EQ(perturbations.size(), 1u);
  const Perturbation& ice = *perturbations.front();
  PerturbationContext c{};
  c.launched = false;
  EXPECT_EQ(ice.carried_mass_kg(c), 20.0);
  EXPECT_EQ(ice.film_heat_W(c), 0.0);
  c.launched = true;
  for (const double t : {0.0, 600.0, 3000.0}) {
    const double h = 1.0;
    c.time_s = t + h;
    const double later = ice.carried_mass_kg(c);
    c.time_s = t - h;
    const double earlier = ice.carried_mass_kg(c);
    c.time_s = t;
    // Q = L * dm/dt, with dm/dt < 0 as the ice goes.
    EXPECT_NEAR(ice.film_heat_W(c), 2.83e6 * (later - earlier) / (2 * h), 1e-3 * std::abs(ice.film_heat_W(c))) << t;
  }
}

}  // namespace
