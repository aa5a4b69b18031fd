// Hidden-effect tests (issue 3, item 9): "measured" flights made with one
// effect that the nominal model lacks, plus measurement noise, are diagnosed
// against the nominal model over the whole catalog. The true effect must rank
// first, be significant and bring the error within twice the noise. Some
// flights are made by our own model with the effect switched on, some by the
// oracle (../shared/oracle, FROUDE) through its own inputs, so the generator
// is not the code under test. A flight without a hidden effect must not be
// explained by one, and a flight with two must not be reported as solved by one.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "ascent/compare.hpp"
#include "ascent/deck_io.hpp"
#include "ascent/diagnosis.hpp"
#include "ascent/error.hpp"
#include "ascent/fitting.hpp"
#include "ascent/flight_data.hpp"
#include "ascent/result_json.hpp"
#include "ascent/scenario_json.hpp"
#include "ascent/simulation.hpp"
#include "ascent/sun.hpp"
#include "hidden_flight.hpp"
#include "test_support.hpp"

namespace ascent {
namespace {

constexpr double sigma_m = 10.0;

void print_ranking(const std::string& name, const Diagnosis& d) {
  std::printf("  %s: baseline %.1f m rms, noise %.1f m, %d simulations\n", name.c_str(),
              d.baseline.metrics.rmse_altitude_m, d.noise_m, d.simulations);
  for (std::size_t i = 0; i < d.effects.size() && i < 3; ++i)
    std::printf("    %zu. %-30s rmse %.1f -> %.1f m, BIC %+.1f%s\n", i + 1, d.effects[i].id.c_str(),
                d.effects[i].rmse_before_m, d.effects[i].rmse_after_m, d.effects[i].bic_delta,
                d.effects[i].significant ? " significant" : "");
  for (const std::string& id : d.also_explained_by) std::printf("    as well: %s\n", id.c_str());
  // A pair whose member stays at its nominal values is that other member's
  // single fit again, not a pair (QA: its row repeated the single's).
  for (const EffectDiagnosis& e : d.effects)
    for (const AppliedEffect& a : e.applied) {
      if (e.members.size() < 2) continue;
      const bool changes = std::any_of(a.params.begin(), a.params.end(), [&](const auto& kv) {
        return std::any_of(e.params.begin(), e.params.end(),
                           [&](const FittedParameter& p) { return p.name == kv.first && kv.second != p.nominal; });
      });
      EXPECT_TRUE(changes) << name << ": the pair " << e.id << " leaves " << a.id << " at nominal";
    }
}

void expect_found(const Diagnosis& d, const std::string& id, double sigma) {
  ASSERT_FALSE(d.effects.empty());
  const EffectDiagnosis& top = d.effects.front();
  EXPECT_EQ(top.id, id);
  EXPECT_TRUE(top.significant);
  EXPECT_LE(top.rmse_after_m, 2.0 * sigma);
  ASSERT_TRUE(d.explained_by.has_value());
  EXPECT_EQ(*d.explained_by, id);
}

struct SyntheticCase {
  const char* name;
  const char* id;
  std::map<std::string, double> params;
};

class SyntheticHiddenEffect : public ::testing::TestWithParam<SyntheticCase> {};

// Truth: the default scenario (a daytime flight, 3 hours of it) with the
// effect; 300 altitudes every 36 s with 10 m noise.
TEST_P(SyntheticHiddenEffect, TrueEffectRanksFirstAndExplainsTheError) {
  const SyntheticCase& c = GetParam();
  Scenario nominal = default_scenario();
  nominal.integration.stop_time_s = 10800.0;
  const MeasuredFlight measured = test::synthesize(test::with_effect(nominal, c.id, c.params), sigma_m, 20261212);
  const Diagnosis d = diagnose(nominal, measured);
  print_ranking(c.name, d);
  expect_found(d, c.id, sigma_m);
  // The fitted parameters come back (within 10 % of the change, or 0.01 absolute).
  const EffectDiagnosis& top = d.effects.front();
  for (const FittedParameter& p : top.params) {
    const auto truth = c.params.find(p.name);
    if (truth == c.params.end()) continue;
    EXPECT_NEAR(p.value, truth->second,
                std::max({0.1 * std::abs(truth->second - p.nominal), 0.01 * std::abs(truth->second), 0.01}))
        << p.name;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Catalog, SyntheticHiddenEffect,
    ::testing::Values(SyntheticCase{"drag_scale", "drag.scale", {{"factor", 1.3}}},
                      SyntheticCase{"drag_froude", "drag.froude", {{"froude_exponent", 0.3}}},
                      SyntheticCase{"drag_reynolds", "drag.reynolds", {{"reynolds_exponent", -0.3}}},
                      SyntheticCase{"drag_fractional_volume", "drag.fractional_volume",
                                    {{"fractional_volume_exponent", -0.15}}},
                      SyntheticCase{"gas_ir", "gas_ir", {{"gas_ir_factor", 3.0}}},
                      SyntheticCase{"solar_absorption", "solar_absorption", {{"solar_factor", 1.6}}},
                      // A cloud deck below: RL 0.3 where the latitude model has 0.12.
                      SyntheticCase{"albedo", "albedo", {{"albedo", 0.3}}},
                      SyntheticCase{"film_ir", "film_ir", {{"film_ir_factor", 1.5}}},
                      SyntheticCase{"film_ir_absorption", "film_ir_absorption", {{"film_ir_absorption_factor", 0.6}}},
                      SyntheticCase{"film_ir_emission", "film_ir_emission", {{"film_ir_emission_factor", 1.4}}},
                      SyntheticCase{"convection_gas_film", "convection.gas_film", {{"gas_film_factor", 0.5}}},
                      SyntheticCase{"convection_film_air", "convection.film_air", {{"film_air_factor", 2.0}}},
                      SyntheticCase{"film_mass", "film_mass", {{"envelope_fraction", 0.6}}},
                      SyntheticCase{"free_lift", "free_lift", {{"free_lift_change", -0.03}}},
                      SyntheticCase{"payload_mass", "payload_mass", {{"payload_mass_change_kg", 60.0}}},
                      // The envelope 10 % heavier (the default's is 300 kg, from its film gauge).
                      SyntheticCase{"balloon_mass", "balloon_mass", {{"balloon_mass_change_kg", 30.0}}},
                      // The station pressure 8 hPa low (of 870 hPa at the launch).
                      SyntheticCase{"launch_pressure", "launch_pressure", {{"launch_pressure_change_Pa", -800.0}}},
                      SyntheticCase{"air_temperature", "air_temperature",
                                    {{"troposphere_offset_K", -2.0}, {"stratosphere_offset_K", 3.0}}},
                      // The tropopause 1.5 km higher (and 10 K colder) than the sounding's.
                      SyntheticCase{"tropopause", "tropopause", {{"tropopause_shift_m", 1500.0}}},
                      SyntheticCase{"gas_leak", "gas_leak", {{"leak_fraction_per_hour", 0.02}}},
                      SyntheticCase{"ballast_drop_ascent", "ballast_drop", {{"drop_mass_kg", 30.0}, {"drop_time_s", 4000.0}}},
                      SyntheticCase{"ballast_drop_float", "ballast_drop", {{"drop_mass_kg", 40.0}, {"drop_time_s", 9500.0}}},
                      SyntheticCase{"vertical_air_motion", "vertical_air_motion",
                                    {{"amplitude_mps", 0.8}, {"period_s", 900.0}, {"phase_rad", 0.5}}},
                      // Found by trying the CLI: LM from the single best start ended in a 62 min
                      // wave of 0.33 m/s (157 m left), ranked 19th.
                      SyntheticCase{"vertical_air_motion_30_min", "vertical_air_motion",
                                    {{"amplitude_mps", 1.0}, {"period_s", 1800.0}, {"phase_rad", 0.5}}},
                      // Found by QA: a misfit with a valley at each phase of the float
                      // oscillation; from the nominal start alone it stopped at 0.22.
                      SyntheticCase{"added_mass_plus_one", "added_mass", {{"added_mass_change", 1.0}}},
                      // The default's open-system venting read as the seed prints it.
                      SyntheticCase{"venting_energy", "venting_energy", {{"flow_work_factor", -1.0}}}),
    [](const ::testing::TestParamInfo<SyntheticCase>& info) { return std::string(info.param.name); });

// The oracle's case (a) night flight, the first 90 minutes (the ascent, where
// the two models agree to about 2 m rms; later they differ by up to a third of
// the oracle tolerance, as much as the noise).
Scenario oracle_nominal(const std::string& deck, double duration_s = 5400.0) {
  Scenario s = read_fly_file(test::fixture_path("oracle/" + deck));
  apply_rfv_file(s, test::fixture_path("oracle/cd_const.rfv"));
  s.integration.stop_time_s = duration_s;
  return s;
}

MeasuredFlight oracle_flight(const std::string& name, double sigma, std::uint32_t seed) {
  const auto rows = test::read_csv(test::fixture_path("oracle/hidden/" + name + ".csv"));
  std::vector<double> t, z;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    t.push_back(std::stod(rows[i][0]));
    z.push_back(std::stod(rows[i][1]));
  }
  return test::measured_from(t, z, sigma, seed);
}

struct OracleHiddenCase {
  const char* flight;  // tests/fixtures/oracle/hidden/<flight>.csv
  const char* deck;
  const char* id;
  double duration_s = 5400.0;
};

class OracleHiddenEffect : public ::testing::TestWithParam<OracleHiddenCase> {};

TEST_P(OracleHiddenEffect, TrueEffectRanksFirstAndExplainsTheError) {
  const OracleHiddenCase& c = GetParam();
  const Diagnosis d = diagnose(oracle_nominal(c.deck, c.duration_s), oracle_flight(c.flight, sigma_m, 1985));
  print_ranking(std::string("oracle ") + c.flight, d);
  expect_found(d, c.id, sigma_m);
}

INSTANTIATE_TEST_SUITE_P(Oracle, OracleHiddenEffect,
                         ::testing::Values(OracleHiddenCase{"drag_froude", "night.fly", "drag.froude"},
                                           OracleHiddenCase{"convection_gas_film", "night.fly", "convection.gas_film"},
                                           OracleHiddenCase{"film_ir", "night.fly", "film_ir"},
                                           // The film's IR emission alone (CQ5 = 1.4), which nothing
                                           // explained (31 m left of 467 m), and its absorption alone
                                           // (CQ3 = 0.7), which a free-lift error "explained" (17 m
                                           // left under 10 m of noise) before the two effects.
                                           OracleHiddenCase{"film_ir_emission", "night.fly", "film_ir_emission"},
                                           OracleHiddenCase{"film_ir_absorption", "night.fly", "film_ir_absorption"},
                                           OracleHiddenCase{"free_lift", "night.fly", "free_lift"},
                                           // Input errors in the deck: the payload 5 % heavier than
                                           // entered, which a Reynolds law "explained" (16 m left under
                                           // 10 m of noise), and the sounding 3 K warmer above the
                                           // launch, blamed on the Reynolds number too (12 m).
                                           OracleHiddenCase{"payload_mass", "night.fly", "payload_mass"},
                                           OracleHiddenCase{"air_temperature", "night.fly", "air_temperature"},
                                           OracleHiddenCase{"convection_film_air", "night.fly", "convection.film_air"},
                                           // The seed's AGAS = 1 at night over 3 h: the misfit is not
                                           // monotone from off to on, and the fit from 0 stayed at 0 (QA).
                                           OracleHiddenCase{"gas_ir", "night.fly", "gas_ir", 10800.0},
                                           // The seed's uncertain venting sign read as the open
                                           // system (KVENT = 1): 134 m of misfit at float, which
                                           // no effect explained (a 15 min wave left 31 m).
                                           OracleHiddenCase{"venting_energy", "night.fly", "venting_energy", 10800.0},
                                           // Over 3 h the misfit has narrow valleys at float, and the
                                           // fits from nominal went the wrong way (QA): CQ3 = 0.7 was
                                           // fitted as 1.09 (298 m left), GN2 = GN3 = 0.5 as 2.99
                                           // (3563 m), the sounding 5 K warmer as 4.6 K and 0.6 K (36 m).
                                           OracleHiddenCase{"film_ir_absorption_3h", "night.fly", "film_ir_absorption", 10800.0},
                                           OracleHiddenCase{"convection_film_air_3h", "night.fly", "convection.film_air", 10800.0},
                                           OracleHiddenCase{"air_temperature_3h", "night.fly", "air_temperature", 10800.0},
                                           // The balloon 10 % heavier than the deck's WB (QA: over 90 min
                                           // of the day flight WB x 0.9 was blamed on the air's
                                           // temperature, 16.5 m left, and over 3 h WB x 1.1 on a
                                           // payload error with the film's emission, 14.1 m, before
                                           // the balloon_mass effect).
                                           OracleHiddenCase{"balloon_mass", "day.fly", "balloon_mass"},
                                           // The deck's launch pressure PO 10 mb under the true one (QA:
                                           // over 90 min blamed on a fractional-volume drag law, 10.8 m
                                           // left, over 3 h on a payload error, 12.1 m, before the
                                           // launch_pressure effect).
                                           OracleHiddenCase{"launch_pressure", "night.fly", "launch_pressure"},
                                           // The deck's tropopause 2 km higher, its 13 km level 13 K
                                           // colder (QA's tpup13: "something else is missing", 31.9 to
                                           // 37.1 m left by the best pairs, before the tropopause effect).
                                           OracleHiddenCase{"tropopause", "night.fly", "tropopause"}),
                         [](const ::testing::TestParamInfo<OracleHiddenCase>& info) {
                           return std::string(info.param.flight);
                         });

// The seed's other uncertain reading, Q6 and Q9 zero while the sun is down
// (the oracle's KQ6 = 1), on its night flight: solar_absorption at 0, pinned
// at its bound and "may not be the cause", was all that explained it (68 m).
// Over a night ascent the two are alike, and the diagnosis says so.
TEST(HiddenEffect, TheOraclesNightReflectedSolarReadingIsFound) {
  const Diagnosis d = diagnose(oracle_nominal("night.fly", 10800.0), oracle_flight("reflected_solar_at_night", sigma_m, 1985));
  print_ranking("oracle reflected_solar_at_night (KQ6 = 1)", d);
  const auto found = std::find_if(d.effects.begin(), d.effects.end(),
                                  [](const EffectDiagnosis& e) { return e.id == "reflected_solar_at_night"; });
  ASSERT_NE(found, d.effects.end());
  EXPECT_LE(found - d.effects.begin(), 1);
  EXPECT_TRUE(found->significant);
  EXPECT_TRUE(found->explains_residual);
  EXPECT_NEAR(found->params.at(0).value, 0.0, 0.1);
  ASSERT_TRUE(d.explained_by.has_value());
  const bool named = *d.explained_by == "reflected_solar_at_night" ||
                     std::count(d.also_explained_by.begin(), d.also_explained_by.end(), "reflected_solar_at_night") == 1;
  EXPECT_TRUE(named) << *d.explained_by;
}

// A bright cloud deck below the oracle's day flight: CQ6 = 4, RL 0.457 where
// FROUDE's latitude model has 0.114 at 32.85 deg (3 h). On the seed's printed
// defaults the sunlight from below and the direct sunlight act on the altitude
// alike, and the two models' own difference (about 5 m rms over 3 h) is as
// large as what tells them apart: albedo fitted at its true RL leaves 10.2 to
// 10.3 m, solar_absorption at 1.5 10.1 m, their BIC about 10 apart, where the
// diagnosis names the second with the first. So the albedo must rank first or
// second, explain the record and come back at its true value; which of the two
// is named first, or both, the noise decides (another draw of it named albedo
// first, 10.70 against 10.87 m). Before the albedo effect, QA's CQ6 = 2 was
// blamed on the direct sunlight (solar_absorption at 1.17, 13 m left under
// 10 m of noise). On the default flight they are 9.8 against 45 m apart (the
// synthetic case above).
TEST(HiddenEffect, TheOraclesCloudDeckIsFoundAtItsAlbedo) {
  const Diagnosis d = diagnose(oracle_nominal("day.fly", 10800.0), oracle_flight("albedo", sigma_m, 1985));
  print_ranking("oracle albedo (CQ6 = 4)", d);
  const auto found =
      std::find_if(d.effects.begin(), d.effects.end(), [](const EffectDiagnosis& e) { return e.id == "albedo"; });
  ASSERT_NE(found, d.effects.end());
  EXPECT_LE(found - d.effects.begin(), 1);
  EXPECT_TRUE(found->significant);
  EXPECT_TRUE(found->explains_residual);
  EXPECT_NEAR(found->params.at(0).value, 4.0 * albedo_for_latitude(32.85), 0.03);
  EXPECT_LT(found->rmse_after_m, d.effects.front().rmse_after_m + 0.5);
  ASSERT_TRUE(d.explained_by.has_value());
  EXPECT_TRUE(*d.explained_by == "albedo" || *d.explained_by == "solar_absorption") << *d.explained_by;
}

// A record from t0_s to t1_s every dt_s of the truth, with noise.
MeasuredFlight record_between(const Scenario& truth, double t0_s, double t1_s, double dt_s, double sigma,
                              std::uint32_t seed) {
  std::vector<double> times;
  for (double t = t0_s; t <= t1_s + 1e-9; t += dt_s) times.push_back(t);
  SimulationOptions o;
  o.sample_times_s = times;
  o.diagnostics = false;
  o.stop_time_s = t1_s;
  const SimulationResult r = simulate(FlightModel(truth), o);
  return test::measured_from(times, r.trajectory.column(Channel::altitude_m), sigma, seed);
}

// Misfits with valleys, found by QA: the fit started from a few points and
// stopped in the wrong valley. Added mass +1.5 over 4 h every 60 s was
// fitted as 0.94 (17.6 m left where the truth leaves 9.2 m), between the
// starts 0, 0.5, 1 and 2; a leak of 2 %/h on a record from 2.5 to 5 h,
// whose misfit rises from none (1652 m) to 1 %/h (2307 m) before it falls
// to 10.6 m at the truth, stayed at none. Both now start from a grid.
TEST(HiddenEffect, FitsWhoseMisfitHasValleysStartFromAGrid) {
  Scenario nominal = default_scenario();
  nominal.integration.stop_time_s = 18000.0;
  {
    const Scenario truth = test::with_effect(nominal, "added_mass", {{"added_mass_change", 1.5}});
    const Diagnosis d = diagnose(nominal, record_between(truth, 0.0, 14400.0, 60.0, sigma_m, 1));
    print_ranking("added mass +1.5, 4 h every 60 s", d);
    expect_found(d, "added_mass", sigma_m);
    EXPECT_NEAR(d.effects.front().params.at(0).value, 1.5, 0.05);
  }
  {
    const Scenario truth = test::with_effect(nominal, "gas_leak", {{"leak_fraction_per_hour", 0.02}});
    const Diagnosis d = diagnose(nominal, record_between(truth, 9000.0, 18000.0, 60.0, sigma_m, 9));
    print_ranking("leak 2 %/h, a record from 2.5 to 5 h", d);
    expect_found(d, "gas_leak", sigma_m);
    EXPECT_NEAR(d.effects.front().params.at(0).value, 0.02, 0.001);
  }
}

// Two drag laws at once, made by the oracle: CD = 0.8 (Fr/0.2)^0.3
// (VB/0.5)^-0.3, which the catalog writes as drag.froude 0.3 and
// drag.fractional_volume -0.3 with drag.scale 0.869. QA: without drag.scale
// as a third member it was blamed on the fractional volume and film IR.
TEST(HiddenEffect, TwoDragLawsReferredElsewhereAreFoundWithTheirCoefficient) {
  const Diagnosis d = diagnose(oracle_nominal("night.fly"), oracle_flight("drag_froude_fv", sigma_m, 1985));
  print_ranking("oracle drag_froude_fv (Fr/0.2)^0.3 (VB/0.5)^-0.3", d);
  const auto truth = std::find_if(d.effects.begin(), d.effects.end(), [](const EffectDiagnosis& e) {
    std::vector<std::string> m = e.members;
    std::sort(m.begin(), m.end());
    return m == std::vector<std::string>{"drag.fractional_volume", "drag.froude", "drag.scale"};
  });
  ASSERT_NE(truth, d.effects.end());
  EXPECT_LE(truth - d.effects.begin(), 1);
  EXPECT_TRUE(truth->significant);
  EXPECT_LE(truth->rmse_after_m, 2.0 * sigma_m);
  ASSERT_TRUE(d.explained_by.has_value());
  const bool named = *d.explained_by == truth->id ||
                     std::count(d.also_explained_by.begin(), d.also_explained_by.end(), truth->id) == 1;
  EXPECT_TRUE(named) << *d.explained_by;
  for (const FittedParameter& p : truth->params) {
    if (p.name == "froude_exponent") EXPECT_NEAR(p.value, 0.3, 0.03);
    if (p.name == "fractional_volume_exponent") EXPECT_NEAR(p.value, -0.3, 0.03);
  }
}

// venting_energy spans the seed's two readings of Eq. (6a)'s flow work: at
// its nominal value it is the scenario's own reading, and at +1 from the
// seed's it is model.readings.venting_energy = open_system, exactly; and
// reflected_solar_at_night those of Q6 and Q9 at night, at 0 = zero.
TEST(HiddenEffect, TheReadingEffectsSpanTheSeedsTwoReadings) {
  const Scenario seed = oracle_nominal("night.fly", 10800.0);
  ASSERT_TRUE(seed.model.readings.venting_heats_gas);
  Scenario open = seed;
  open.model.readings.venting_heats_gas = false;
  const auto fly = [](const Scenario& s) { return simulate(FlightModel(s)).summary; };
  const FlightSummary printed = fly(seed), open_system = fly(open);
  const FlightSummary at_nominal = fly(test::with_effect(seed, "venting_energy", {}));
  const FlightSummary at_plus_one = fly(test::with_effect(seed, "venting_energy", {{"flow_work_factor", 1.0}}));
  const FlightSummary open_at_nominal = fly(test::with_effect(open, "venting_energy", {}));
  EXPECT_EQ(at_nominal.gas_vented_kg, printed.gas_vented_kg);
  EXPECT_EQ(at_nominal.final_altitude_m, printed.final_altitude_m);
  EXPECT_EQ(at_plus_one.gas_vented_kg, open_system.gas_vented_kg);
  EXPECT_EQ(at_plus_one.final_altitude_m, open_system.final_altitude_m);
  EXPECT_EQ(open_at_nominal.gas_vented_kg, open_system.gas_vented_kg);
  // The oracle's README: case a vents 15.2 lb as printed, 4.5 lb as the open system.
  std::printf("  vented: printed %.2f kg, open system %.2f kg\n", printed.gas_vented_kg, open_system.gas_vented_kg);
  EXPECT_GT(printed.gas_vented_kg, 2.0 * open_system.gas_vented_kg);
  // And reflected_solar_at_night spans the two readings of Q6 and Q9 at night.
  Scenario none = seed;
  none.model.readings.reflected_solar_at_night = false;
  const FlightSummary zero_at_night = fly(none);
  const FlightSummary night_at_nominal = fly(test::with_effect(seed, "reflected_solar_at_night", {}));
  const FlightSummary night_at_zero =
      fly(test::with_effect(seed, "reflected_solar_at_night", {{"night_reflected_factor", 0.0}}));
  EXPECT_EQ(night_at_nominal.final_altitude_m, printed.final_altitude_m);
  EXPECT_EQ(night_at_zero.final_altitude_m, zero_at_night.final_altitude_m);
  EXPECT_EQ(night_at_zero.gas_vented_kg, zero_at_night.gas_vented_kg);
  // The oracle's README: case a vents 24.9 lb with KQ6 = 1 against 15.2 lb as printed.
  std::printf("  vented: Q6, Q9 zero at night %.2f kg\n", zero_at_night.gas_vented_kg);
  EXPECT_GT(zero_at_night.gas_vented_kg, 1.3 * printed.gas_vented_kg);
}

// A Reynolds dependence as the seed writes a drag law, A*Re^a, made by the
// oracle: CD = 0.8 (Re/1E7)^0.1. The catalog refers its exponent to Re =
// 3E6, so the law is drag.reynolds 0.1 with drag.scale (3E6/1E7)^0.1 =
// 0.887. drag.reynolds alone ranked 20th (QA: 814 m left of 832 m) and was
// never paired with drag.scale; the pair is tried as partners now.
TEST(HiddenEffect, APowerLawReferredElsewhereIsFoundWithItsCoefficient) {
  const Diagnosis d = diagnose(oracle_nominal("night.fly"), oracle_flight("drag_reynolds", sigma_m, 1985));
  print_ranking("oracle drag_reynolds (Re/1E7)^0.1", d);
  ASSERT_FALSE(d.effects.empty());
  const EffectDiagnosis& top = d.effects.front();
  std::vector<std::string> members = top.members;
  std::sort(members.begin(), members.end());
  EXPECT_EQ(members, (std::vector<std::string>{"drag.reynolds", "drag.scale"}));
  EXPECT_TRUE(top.significant);
  EXPECT_LE(top.rmse_after_m, 2.0 * sigma_m);
  ASSERT_TRUE(d.explained_by.has_value());
  EXPECT_EQ(*d.explained_by, top.id);
  for (const FittedParameter& p : top.params) {
    if (p.name == "reynolds_exponent") EXPECT_NEAR(p.value, 0.1, 0.01);
    if (p.name == "factor") EXPECT_NEAR(p.value, std::pow(3e6 / 1e7, 0.1), 0.01);
  }
}

TEST(HiddenEffect, NoEffectIsClaimedWhenNothingIsHidden) {
  // Our own nominal flight, and the oracle's nominal flight (the two models
  // agree to about 2 m rms over this ascent, well inside the noise).
  Scenario nominal = default_scenario();
  nominal.integration.stop_time_s = 10800.0;
  const Diagnosis ours = diagnose(nominal, test::synthesize(nominal, sigma_m, 7));
  print_ranking("null (ours)", ours);
  const Diagnosis oracle = diagnose(oracle_nominal("night.fly"), oracle_flight("none_night", sigma_m, 11));
  print_ranking("null (oracle)", oracle);
  for (const Diagnosis* d : {&ours, &oracle}) {
    EXPECT_FALSE(d->explained_by.has_value());
    for (const EffectDiagnosis& e : d->effects) EXPECT_FALSE(e.significant) << e.id;
  }
  // The oracle's whole case (a), 3 h every 10 s, under 5 m of noise: the two
  // models differ by 5.6 m rms, within the model's own accuracy, and a 5 %
  // change of the solar heating on a night flight was claimed (QA).
  {
    const auto rows = test::read_csv(test::fixture_path("oracle/a_night_constcd.ref.csv"));
    std::vector<double> t, z;
    for (std::size_t i = 1; i < rows.size(); ++i) {
      t.push_back(std::stod(rows[i][0]));
      z.push_back(std::stod(rows[i][1]));
    }
    const Diagnosis precise = diagnose(oracle_nominal("night.fly", 10800.0), test::measured_from(t, z, 5.0, 5));
    print_ranking("null (oracle case a, 3 h, 5 m of noise every 10 s)", precise);
    EXPECT_FALSE(precise.explained_by.has_value());
    for (const EffectDiagnosis& e : precise.effects) EXPECT_FALSE(e.significant) << e.id;
    // The model's accuracy by default: 2 m per hour of the record, 5 m at least.
    EXPECT_NEAR(precise.model_accuracy_m, 6.0, 0.01);
    EXPECT_NEAR(precise.tolerance_m, std::hypot(precise.noise_m, precise.model_accuracy_m), 1e-9);
  }
  // Over 5 h the oracle's night flight and ours drift 10.5 m rms apart at
  // float, and a leak of 0.008 %/h was claimed with 5 m for the model's
  // accuracy (QA, 10 m of noise every 60 s); with 10 m for 5 h nothing is.
  {
    const Diagnosis five = diagnose(oracle_nominal("night.fly", 18000.0), oracle_flight("none_night_5h", sigma_m, 5));
    print_ranking("null (oracle case a, 5 h, 10 m of noise every 36 s)", five);
    EXPECT_FALSE(five.explained_by.has_value()) << *five.explained_by;
    for (const EffectDiagnosis& e : five.effects) EXPECT_FALSE(e.significant) << e.id;
    EXPECT_NEAR(five.model_accuracy_m, 2.0 * 5.0, 0.05);
  }
  // What Add applies is what the row reports (found by QA: a fit that did not
  // improve reported the nominal rmse with its starting point, 10.0 m, and
  // applying that start gave 17.6 m). A fit that does not improve is no change.
  const MeasuredFlight measured = test::synthesize(nominal, sigma_m, 7);
  for (const EffectDiagnosis& e : ours.effects) {
    if (e.members.size() != 1) continue;
    const Comparison after = compare_flight(FlightModel(apply_diagnosed_effect(nominal, e)), measured);
    EXPECT_NEAR(after.metrics.rmse_altitude_m, e.rmse_after_m, 1e-9 * e.rmse_after_m) << e.id;
    if (e.rmse_after_m == e.rmse_before_m)
      for (const FittedParameter& p : e.params) {
        EXPECT_EQ(p.value, p.nominal) << e.id << " " << p.name;
        EXPECT_TRUE(std::isnan(p.sigma)) << e.id << " " << p.name;
      }
  }
}

TEST(HiddenEffect, TwoEffectsAtOnceAreNotReportedAsSolvedByOne) {
  Scenario nominal = default_scenario();
  nominal.integration.stop_time_s = 10800.0;
  Scenario truth = test::with_effect(nominal, "drag.froude", {{"froude_exponent", 0.3}});
  truth = test::with_effect(truth, "gas_leak", {{"leak_fraction_per_hour", 0.02}});
  const Diagnosis d = diagnose(nominal, test::synthesize(truth, sigma_m, 42));
  print_ranking("two effects", d);
  for (const EffectDiagnosis& e : d.effects)
    if (e.members.size() == 1) EXPECT_FALSE(e.explains_residual) << e.id << " alone";
  // The pair is tried and explains it.
  ASSERT_TRUE(d.explained_by.has_value());
  EXPECT_EQ(*d.explained_by, "drag.froude+gas_leak");  // in the catalog's order
  // An effect that earns its BIC but takes less than 5 % of a 2.9 km misfit
  // says so (QA: "There was no error worth explaining" of a model 4.3 km off).
  int small = 0;
  for (const EffectDiagnosis& e : d.effects) {
    EXPECT_EQ(e.reason.find("no error worth explaining"), std::string::npos) << e.reason;
    if (!e.significant && e.bic_delta < -10.0) {
      ++small;
      EXPECT_NE(e.reason.find("too little to count (more than 5 % is needed)"), std::string::npos) << e.reason;
    }
  }
  EXPECT_GE(small, 1);
}

// QA: the pair drag.froude 0.3 + a 2 %/h leak was stopped short of its
// minimum (0.2935 and 0.019967, 10.49 m left where the truth leaves
// 10.21 m) by the fit's 15 iterations. Now within 0.1 m of the truth's rmse.
// Its standard errors are still too small: seeds scatter by 3 to 8 of them
// (the search tolerance's roughness; the README says so).
TEST(HiddenEffect, APairIsFittedToItsMinimum) {
  Scenario nominal = default_scenario();
  nominal.integration.stop_time_s = 10800.0;
  Scenario truth = test::with_effect(nominal, "drag.froude", {{"froude_exponent", 0.3}});
  truth = test::with_effect(truth, "gas_leak", {{"leak_fraction_per_hour", 0.02}});
  DiagnosisOptions o;
  o.only = {"drag.froude", "gas_leak"};
  for (const unsigned seed : {2u, 3u, 4u, 5u}) {
    const MeasuredFlight measured = test::synthesize(truth, sigma_m, seed);
    const Diagnosis d = diagnose(nominal, measured, o);
    ASSERT_TRUE(d.explained_by.has_value()) << seed << ": " << d.why;
    const EffectDiagnosis& pair = d.effects.front();
    ASSERT_EQ(pair.id, "drag.froude+gas_leak");
    const double at_truth_m = compare_flight(FlightModel(truth), measured).metrics.rmse_altitude_m;
    std::printf("  seed %u: %.3f m left, the truth %.3f m\n", seed, pair.rmse_after_m, at_truth_m);
    EXPECT_LT(pair.rmse_after_m, at_truth_m + 0.1) << seed;
    for (const FittedParameter& p : pair.params) {
      const double true_value = p.name == "froude_exponent" ? 0.3 : 0.02;
      std::printf("  seed %u: %s = %.5f +- %.5f\n", seed, p.name.c_str(), p.value, p.sigma);
      EXPECT_NEAR(p.value, true_value, 0.02 * true_value) << seed << " " << p.name;
    }
  }
}

// Found by QA: two effects neither of which is among the best two singles.
// A free lift 0.03 over with the film's IR emission x1.5 was fitted as solar
// absorption with the free lift (44.6 m left under 10 m of noise): the film's
// emission was never tried with the free lift. Now the best pair's members
// are each paired with every other effect while the pair leaves too much.
// So are a drag 30 % over and the solar heating 50 % over (56.8 m left, as a
// vertical wind with the gas's IR).
TEST(HiddenEffect, TwoEffectsNeitherAmongTheBestSinglesAreFoundByTheirPair) {
  Scenario nominal = default_scenario();
  nominal.integration.stop_time_s = 10800.0;
  struct Two {
    const char* a;
    std::map<std::string, double> pa;
    const char* b;
    std::map<std::string, double> pb;
    const char* named;  // the pair's id: its members in the catalog's order
  };
  for (const Two& c : {Two{"free_lift", {{"free_lift_change", 0.03}}, "film_ir_emission", {{"film_ir_emission_factor", 1.5}},
                           "film_ir_emission+free_lift"},
                       Two{"drag.scale", {{"factor", 1.3}}, "solar_absorption", {{"solar_factor", 1.5}},
                           "drag.scale+solar_absorption"}}) {
    const Scenario truth = test::with_effect(test::with_effect(nominal, c.a, c.pa), c.b, c.pb);
    const Diagnosis d = diagnose(nominal, test::synthesize(truth, sigma_m, 7));
    print_ranking(std::string(c.a) + " with " + c.b, d);
    ASSERT_TRUE(d.explained_by.has_value()) << c.a << " with " << c.b;
    EXPECT_EQ(*d.explained_by, c.named);
    EXPECT_LT(d.effects.front().rmse_after_m, 2.0 * sigma_m) << *d.explained_by;
  }
}

// Found by QA: on records longer than 3 h a vertical wind was not found (5 h:
// fitted as a 63 min wave, 130 m left of 10 m of noise; the whole flight: a
// 6 min one). The fit now starts from the residual's strongest periods too,
// and steps the period finely enough for many cycles.
// Found by QA: a 3 %/h leak with the film-air convection doubled, over 3 h,
// was blamed on solar absorption with a payload error (93.8 m left): the leak
// alone ranked fourth and the film-air factor alone went the wrong way (0.42),
// so neither the first pairs nor the swaps from the best one reached the
// truth. The next singles as anchors do.
TEST(HiddenEffect, APairTheSwapsDoNotReachIsFoundFromTheNextSingles) {
  Scenario nominal = default_scenario();
  nominal.integration.stop_time_s = 10800.0;
  Scenario truth = test::with_effect(nominal, "gas_leak", {{"leak_fraction_per_hour", 0.03}});
  truth = test::with_effect(truth, "convection.film_air", {{"film_air_factor", 2.0}});
  const Diagnosis d = diagnose(nominal, test::synthesize(truth, sigma_m, 4, 361, 10800.0));
  print_ranking("a leak with the film-air convection doubled", d);
  const auto rank_of = [&](const std::string& id) {
    std::size_t k = 0;
    for (const EffectDiagnosis& e : d.effects)
      if (e.members.size() == 1) {
        if (e.id == id) return k;
        ++k;
      }
    return k;
  };
  EXPECT_GE(rank_of("gas_leak"), 2u);  // not one of the first two anchors
  ASSERT_TRUE(d.explained_by.has_value()) << d.why;
  EXPECT_EQ(*d.explained_by, "convection.film_air+gas_leak");
  const EffectDiagnosis& pair = d.effects.front();
  const auto value = [&](const std::string& id, const std::string& name) {
    for (const AppliedEffect& a : pair.applied)
      if (a.id == id) return a.params.at(name);
    return std::nan("");
  };
  EXPECT_NEAR(value("gas_leak", "leak_fraction_per_hour"), 0.03, 0.001);
  EXPECT_NEAR(value("convection.film_air", "film_air_factor"), 2.0, 0.05);
}

// Found by QA: over the oracle's 3-hour night flight, the film's emission
// x0.8 with 20 kg more payload was fitted at the search's tolerance as
// 0.79919 and 20.98 +- 0.11 kg, 11.3 m left where the truth leaves 10.1 m:
// the two tolerances' sums of squares differed by 16 %, under the 20 % that
// sent a fit on at the scenario's own. A difference of 4 sigma^2 does, with
// steps of a few errors, and the errors still from the typical steps (over
// a few errors they read the integration's roughness: 0.007 kg).
TEST(HiddenEffect, AFitNearTheNoiseGoesOnAtTheScenariosOwnTolerance) {
  const Scenario nominal = oracle_nominal("night.fly", 10800.0);
  Scenario truth = test::with_effect(nominal, "film_ir_emission", {{"film_ir_emission_factor", 0.8}});
  truth = test::with_effect(truth, "payload_mass", {{"payload_mass_change_kg", 20.0}});
  DiagnosisOptions o;
  o.only = {"film_ir_emission", "payload_mass"};
  const MeasuredFlight measured = test::synthesize(truth, sigma_m, 8, 361, 10800.0);
  const Diagnosis d = diagnose(nominal, measured, o);
  print_ranking("night: film emission x0.8, payload +20 kg", d);
  ASSERT_TRUE(d.explained_by.has_value()) << d.why;
  ASSERT_EQ(*d.explained_by, "film_ir_emission+payload_mass");
  const EffectDiagnosis& pair = d.effects.front();
  const double at_truth_m = compare_flight(FlightModel(truth), measured).metrics.rmse_altitude_m;
  std::printf("  at the truth %.2f m; fitted %.2f m\n", at_truth_m, pair.rmse_after_m);
  // Within 0.2 m of the truth's rmse (10.24 m); the search's fit, not gone on, left 10.76 m.
  EXPECT_LT(pair.rmse_after_m, at_truth_m + 0.2);
  for (const FittedParameter& p : pair.params) std::printf("  %s = %.5f +- %.5f\n", p.name.c_str(), p.value, p.sigma);
  const bool payload_first = pair.params[0].name == "payload_mass_change_kg";
  const FittedParameter& payload = pair.params[payload_first ? 0 : 1];
  const FittedParameter& emission = pair.params[payload_first ? 1 : 0];
  // 20.58 +- 0.18 kg for this seed; the search's fit was 20.89, and 20.98 for the CLI's seed 8.
  EXPECT_NEAR(payload.value, 20.0, 0.7);
  EXPECT_NEAR(emission.value, 0.8, 0.0015);
  EXPECT_GT(payload.sigma, 0.05);  // seeds of the payload alone scatter by 0.11 kg
  EXPECT_LT(payload.sigma, 0.5);
}

TEST(HiddenEffect, AVerticalWindIsFoundOnARecordLongerThanThreeHours) {
  Scenario nominal = default_scenario();
  nominal.integration.stop_time_s = 18000.0;
  const Scenario truth = test::with_effect(
      nominal, "vertical_air_motion", {{"amplitude_mps", 1.0}, {"period_s", 1800.0}, {"phase_rad", 0.5}});
  const Diagnosis d = diagnose(nominal, test::synthesize(truth, sigma_m, 3, 301, 18000.0));
  print_ranking("vertical wind, 5 h", d);
  expect_found(d, "vertical_air_motion", sigma_m);
  EXPECT_NEAR(d.effects.front().params[1].value, 1800.0, 5.0);
  // A 40 min wave: over the whole record the float's offsets drowned it
  // (fitted as 46 min, 87 m left); the ascent's residual alone finds it.
  const Scenario slow = test::with_effect(
      nominal, "vertical_air_motion", {{"amplitude_mps", 0.7}, {"period_s", 2400.0}, {"phase_rad", 0.5}});
  DiagnosisOptions wind_only;
  wind_only.only = {"vertical_air_motion"};
  const Diagnosis e = diagnose(nominal, test::synthesize(slow, sigma_m, 3, 301, 18000.0), wind_only);
  print_ranking("vertical wind of 40 min, 5 h", e);
  ASSERT_FALSE(e.effects.empty());
  EXPECT_LE(e.effects.front().rmse_after_m, 2.0 * sigma_m);
  EXPECT_NEAR(e.effects.front().params[1].value, 2400.0, 10.0);
}

// The drop crews make at sunset, missing from the scenario's controls: found
// at its time, and the diagnosis says it came at the balloon's sunset and
// which command describes it. A drop an hour before says nothing of the sun.
TEST(HiddenEffect, ADropAtTheBalloonsSunsetIsNamedAsOne) {
  Scenario nominal = default_scenario();
  nominal.integration.stop_time_s = 21600.0;
  const double sunset_s = simulate(FlightModel(nominal), {}).summary.sunsets_and_sunrises.at(0).time_s;
  DiagnosisOptions drops;
  drops.only = {"ballast_drop"};
  for (const double before_s : {0.0, 3600.0}) {
    const Scenario truth =
        test::with_effect(nominal, "ballast_drop", {{"drop_mass_kg", 60.0}, {"drop_time_s", sunset_s + 120.0 - before_s}});
    const Diagnosis d = diagnose(nominal, test::synthesize(truth, sigma_m, 11, 361, 21600.0), drops);
    print_ranking(before_s > 0.0 ? "ballast drop an hour before sunset" : "ballast drop at sunset", d);
    ASSERT_FALSE(d.effects.empty());
    const EffectDiagnosis& drop = d.effects.front();
    EXPECT_TRUE(drop.significant);
    EXPECT_NEAR(drop.params[1].value, sunset_s + 120.0 - before_s, 60.0);
    const std::string named = "s after the balloon's sunset in the nominal flight (" +
                              format_number(std::round(sunset_s)) + " s): a drop at sunset, which a control at the "
                              "sun describes: {\"kind\":\"ballast\",\"at_sun\":\"sunset\",\"delay_s\":";
    if (before_s > 0.0) {
      EXPECT_EQ(drop.reason.find("the balloon's sunset"), std::string::npos) << drop.reason;
      EXPECT_FALSE(drop.sun_control);
      continue;
    }
    const std::size_t at = drop.reason.find(named);
    ASSERT_NE(at, std::string::npos) << drop.reason;
    // The control it gives is one the scenario reads, and flies the drop where the fit put it.
    ASSERT_TRUE(drop.sun_control);
    EXPECT_EQ(drop.sun_control->at_sun, Control::Sun::sunset);
    EXPECT_NEAR(drop.sun_control->delay_s, 120.0, 60.0);
    EXPECT_NEAR(drop.sun_control->mass_kg, 60.0, 3.0);
    const std::size_t open = drop.reason.find('{', at), close = drop.reason.find('}', at);
    ASSERT_NE(close, std::string::npos) << drop.reason;
    const nlohmann::json control = nlohmann::json::parse(drop.reason.substr(open, close + 1 - open));
    EXPECT_EQ(control, nlohmann::json(control_to_json(*drop.sun_control)));
    nlohmann::json doc = scenario_to_json(nominal);
    doc["controls"].push_back(control);
    const SimulationResult flown = simulate(FlightModel(scenario_from_json(doc)), {});
    const auto start = std::find_if(flown.events.begin(), flown.events.end(),
                                    [](const FlightEvent& ev) { return ev.kind == FlightEvent::Kind::ballast_start; });
    ASSERT_NE(start, flown.events.end());
    EXPECT_NEAR(start->time_s, drop.params[1].value, 1.0);
  }
}

// Found by QA: 50 kg dropped at 9000 s, rows every 60 s over 3 h, against the
// default scenario, whose 8 h stop time makes the drop time's difference
// step 144 s. From its start at the change point 9060 s, the record's next
// row after the drop, the differences over 144 s gave the slope in time the
// wrong sign (a drop's residuals change within a sample interval), and the
// fit crawled to 45 kg at 9060 s, 25 m left where the truth leaves 10 m,
// still "explaining" the record, whose noise the jump had made read up to
// 1.6 m high. Promised a tenth of its misfit by its slopes and gaining
// nothing, a fit now retries with shorter steps: 9000 +- 2 s, 50 +- 0.4 kg.
TEST(HiddenEffect, ADropsTimeIsFoundWhenItsDifferenceStepSpansTheRecordsRows) {
  const Scenario nominal = default_scenario();  // stop time 8 h: a step of 144 s in the drop's time
  const Scenario truth = test::with_effect(nominal, "ballast_drop", {{"drop_mass_kg", 50.0}, {"drop_time_s", 9000.0}});
  DiagnosisOptions drops;
  drops.only = {"ballast_drop"};
  for (const std::uint32_t seed : {7u, 8u, 9u}) {  // the seeds whose fits had stopped at 9060 s
    const Diagnosis d = diagnose(nominal, test::synthesize(truth, sigma_m, seed, 181, 10800.0), drops);
    ASSERT_EQ(d.effects.size(), 1u);
    const EffectDiagnosis& drop = d.effects.front();
    std::printf("  seed %u: %s\n", seed, drop.reason.c_str());
    EXPECT_NEAR(drop.params[0].value, 50.0, 1.5) << "seed " << seed;
    EXPECT_NEAR(drop.params[1].value, 9000.0, 10.0) << "seed " << seed;
    EXPECT_LE(drop.rmse_after_m, 1.15 * sigma_m) << "seed " << seed;
    EXPECT_TRUE(drop.significant && drop.explains_residual) << "seed " << seed;
  }
}

// Found by QA: over the whole flight (6.7 h) the solar factor's valley is so
// narrow that the fit's finite differences led nowhere: it stopped at 2.004
// for a truth of 2, 23 m left of 10 m of noise, and a pair with a zero gas
// leak was reported instead. A stalled fit retries with shorter steps.
TEST(HiddenEffect, ASolarFactorIsFoundOnTheWholeFlight) {
  Scenario nominal = default_scenario();
  nominal.integration.stop_time_s = 24000.0;
  const Scenario truth = test::with_effect(nominal, "solar_absorption", {{"solar_factor", 2.0}});
  const Diagnosis d = diagnose(nominal, test::synthesize(truth, sigma_m, 5, 401, 24000.0));
  print_ranking("solar factor 2, 6.7 h", d);
  expect_found(d, "solar_absorption", sigma_m);
}

// The single fits run on several threads (DiagnosisOptions::threads, one
// per core by default); each fit depends on its effect and the record alone,
// so the diagnosis is the same to the last bit with one thread or three, on
// a record whose singles do not explain it (the pairs then start from them).
TEST(HiddenEffect, TheDiagnosisIsTheSameOnOneThreadOrSeveralAndSaysHowFarItHasCome) {
  Scenario nominal = default_scenario();
  nominal.integration.stop_time_s = 5400.0;
  Scenario truth = test::with_effect(nominal, "drag.froude", {{"froude_exponent", 0.3}});
  truth = test::with_effect(truth, "gas_leak", {{"leak_fraction_per_hour", 0.02}});
  const MeasuredFlight measured = test::synthesize(truth, sigma_m, 7, 271, 5400.0);
  // Progress too (a page's worker posts it on): each fit, one call at a time.
  std::vector<DiagnosisProgress> told_one, told_three;
  DiagnosisOptions one;
  one.threads = 1;
  one.progress = [&](const DiagnosisProgress& p) { told_one.push_back(p); };
  DiagnosisOptions three;
  three.threads = 3;
  three.progress = [&](const DiagnosisProgress& p) { told_three.push_back(p); };
  const Diagnosis a = diagnose(nominal, measured, one);
  const Diagnosis b = diagnose(nominal, measured, three);
  for (const auto* told : {&told_one, &told_three}) {
    std::size_t singles = 0, pairs = 0;
    for (std::size_t i = 0; i < told->size(); ++i) {
      const DiagnosisProgress& p = (*told)[i];
      EXPECT_LE(p.done, p.total) << i;
      if (p.stage == "single effects") {
        EXPECT_EQ(pairs, 0u) << "the singles come first";
        EXPECT_EQ(p.done, ++singles);
        EXPECT_EQ(p.total, effect_catalog().size());
      } else {
        EXPECT_EQ(p.stage, "pairs");
        EXPECT_EQ(p.done, ++pairs);
      }
    }
    EXPECT_EQ(singles, effect_catalog().size());
    EXPECT_GE(pairs, 4u) << "the pairs ran";
    EXPECT_EQ(told->back().done, told->back().total) << "every fit queued was told";
  }
  EXPECT_EQ(told_one.size(), told_three.size());
  EXPECT_EQ(a.simulations, b.simulations);
  EXPECT_EQ(a.explained_by, b.explained_by);
  EXPECT_EQ(a.why, b.why);
  ASSERT_EQ(a.effects.size(), b.effects.size());
  EXPECT_GT(a.effects.size(), effect_catalog().size()) << "the pairs ran";
  for (std::size_t i = 0; i < a.effects.size(); ++i) {
    const EffectDiagnosis& x = a.effects[i];
    const EffectDiagnosis& y = b.effects[i];
    EXPECT_EQ(x.id, y.id) << i;
    EXPECT_EQ(x.rmse_after_m, y.rmse_after_m) << x.id;
    EXPECT_EQ(x.simulations, y.simulations) << x.id;
    EXPECT_EQ(x.reason, y.reason) << x.id;
    ASSERT_EQ(x.params.size(), y.params.size()) << x.id;
    for (std::size_t j = 0; j < x.params.size(); ++j) {
      EXPECT_EQ(x.params[j].value, y.params[j].value) << x.id << " " << x.params[j].name;
      EXPECT_EQ(std::isnan(x.params[j].sigma), std::isnan(y.params[j].sigma)) << x.id;
      if (!std::isnan(x.params[j].sigma)) EXPECT_EQ(x.params[j].sigma, y.params[j].sigma) << x.id;
    }
  }
}

// Found by QA: on a sparse record (every 600 s, 4.5 h to the night descent)
// twice the solar heating stalled at 2.05 in its jagged valley, 351 m left,
// and pairs with a second member near nominal (a fractional-volume exponent
// of 0.0001) "explained" it. A pair whose member alone does as well is that
// member's single fit at a better point, and the single fit goes on from it.
TEST(HiddenEffect, ASparseRecordsSolarFactorIsNotExplainedByAPairWithANearNominalMember) {
  Scenario nominal = default_scenario();
  nominal.integration.stop_time_s = 16200.0;
  const Scenario truth = test::with_effect(nominal, "solar_absorption", {{"solar_factor", 2.0}});
  for (std::uint32_t seed : {5u}) {
    const Diagnosis d = diagnose(nominal, test::synthesize(truth, sigma_m, seed, 28, 16200.0));
    print_ranking("solar factor 2, every 600 s, seed " + std::to_string(seed), d);
    expect_found(d, "solar_absorption", sigma_m);
    EXPECT_NEAR(d.effects.front().params[0].value, 2.0, 0.01);
  }
}

// Found by QA: a fit stopped by its prior's range reported an error bar
// ("free_lift_change = 0.5 +- 0.0029", pinned at 0.5 by a latex record). It
// now says where it stopped, with no sigma, and what that suggests.
TEST(HiddenEffect, AFitStoppedAtItsRangesBoundSaysSo) {
  Scenario nominal = default_scenario();
  nominal.integration.stop_time_s = 5400.0;
  Scenario truth = nominal;
  truth.load.free_lift_fraction += 0.8;  // beyond the free-lift change's range (0.5)
  DiagnosisOptions o;
  o.only = {"free_lift"};
  o.try_pairs = false;
  const Diagnosis d = diagnose(nominal, test::synthesize(truth, sigma_m, 9, 150, 5400.0), o);
  ASSERT_EQ(d.effects.size(), 1u);
  const FittedParameter& p = d.effects[0].params[0];
  EXPECT_EQ(p.at_bound, "upper");
  EXPECT_TRUE(std::isnan(p.sigma));
  EXPECT_NE(d.effects[0].reason.find("free_lift_change = 0.5 (at the upper bound of its range)"), std::string::npos)
      << d.effects[0].reason;
  EXPECT_TRUE(p.bound_stops_fit);
  EXPECT_NE(d.effects[0].reason.find("may not be the cause"), std::string::npos) << d.effects[0].reason;
}

// Found by QA: all of the load's ballast dropped at sunset (150 kg) was fitted
// as 150 kg, the top of the drop's range, and the fit was said to stop there,
// "the record asks for more than this effect plausibly gives, so it may not
// be the cause", of the effect that explains the record to its noise. Beyond
// the bound the record asked for 0.04 kg more, 4 errors of 0.01 kg, which
// would take 1 % off the rmse: a bound that holds the fit back by so little
// does not stop it. (The fit now goes on at the scenario's own tolerance and
// ends within the range, 150.0000 +- 0.0089 kg; a free lift just beyond its
// range's end is held at the bound.)
TEST(HiddenEffect, AFitMetAtItsRangesBoundIsNotSaidToBeStoppedThere) {
  Scenario nominal = default_scenario();
  nominal.integration.stop_time_s = 43200.0;
  const double ballast_kg = nominal.load.ballast_mass_kg;
  const Scenario truth = test::with_effect(nominal, "ballast_drop", {{"drop_mass_kg", ballast_kg}, {"drop_time_s", 17137.0}});
  DiagnosisOptions o;
  o.only = {"ballast_drop"};
  o.try_pairs = false;
  const Diagnosis d = diagnose(nominal, test::synthesize(truth, sigma_m, 3, 721, 43200.0), o);
  ASSERT_EQ(d.effects.size(), 1u);
  const EffectDiagnosis& drop = d.effects[0];
  EXPECT_TRUE(drop.explains_residual) << drop.reason;
  const FittedParameter& mass = drop.params[0];
  EXPECT_NEAR(mass.value, ballast_kg, 0.05);
  EXPECT_FALSE(mass.bound_stops_fit);
  EXPECT_EQ(drop.reason.find("may not be the cause"), std::string::npos) << drop.reason;

  Scenario short_flight = default_scenario();
  short_flight.integration.stop_time_s = 5400.0;
  Scenario lifted = short_flight;
  lifted.load.free_lift_fraction += 0.5001;  // 0.0001 beyond the free-lift change's range
  DiagnosisOptions lift;
  lift.only = {"free_lift"};
  lift.try_pairs = false;
  const Diagnosis l = diagnose(short_flight, test::synthesize(lifted, sigma_m, 9, 150, 5400.0), lift);
  ASSERT_EQ(l.effects.size(), 1u);
  std::printf("  %s\n", l.effects[0].reason.c_str());
  const FittedParameter& p = l.effects[0].params[0];
  EXPECT_EQ(p.at_bound, "upper");
  EXPECT_FALSE(p.bound_stops_fit);
  EXPECT_TRUE(std::isnan(p.sigma));
  EXPECT_NE(l.effects[0].reason.find("free_lift_change = 0.5 (at the upper bound of its range; beyond it the rmse "
                                     "would fall by less than 5 %)"),
            std::string::npos)
      << l.effects[0].reason;
  EXPECT_EQ(l.effects[0].reason.find("may not be the cause"), std::string::npos) << l.effects[0].reason;
  const nlohmann::json j = diagnosis_to_json(l);
  EXPECT_EQ(j["effects"][0]["params"]["free_lift_change"]["bound_stops_fit"], false);
  EXPECT_TRUE(diagnosis_to_json(d)["effects"][0]["params"]["drop_time_s"]["bound_stops_fit"].is_null());
}

// The fit's estimate of how far beyond a bound the record would put a value:
// the mean of the residuals' offsets is 1.005 and its standard error about
// 0.02, so a bound at 1 holds the fit back by a quarter of an error. One at
// 0.5 holds it back by 4.3 errors, as the misfit at the bound widens the
// error to 0.12. A bound the optimum lies inside of does not at all.
// QA: 90 minutes of the default at 52 % free lift (the scenario's 12 % and
// 0.4 more), 10 m of noise every 36 s from 600 s on the pad. The pad's rows
// put the release seconds off, and the free-lift fit, the truth, left more
// than the noise. Each fit places the release in the range the rows allow,
// as the comparison does.
TEST(HiddenEffect, APadRecordsReleaseIsPlacedInEveryFit) {
  Scenario nominal = default_scenario();
  nominal.integration.stop_time_s = 5400.0;
  const Scenario truth = test::with_effect(nominal, "free_lift", {{"free_lift_change", 0.4}});
  const FlightModel model(nominal);
  DiagnosisOptions o;
  o.only = {"free_lift", "drag.scale"};
  o.try_pairs = false;
  int seen_off = 0;
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    const double release_s = 600.0 + 7.0 * seed;
    const MeasuredReadReport r = read_measured_csv(test::pad_record_csv(truth, 36.0, release_s, 5400.0, sigma_m, seed),
                                                   "pad.csv", read_options_for(nominal, model.atmosphere()));
    ASSERT_TRUE(r.flight.release_range);
    const Diagnosis d = diagnose(nominal, r.flight, o);
    ASSERT_FALSE(d.effects.empty());
    const EffectDiagnosis& lift = d.effects.front();
    MeasuredFlight as_found = r.flight;
    as_found.release_range.reset();
    const Diagnosis unplaced = diagnose(nominal, as_found, o);
    std::printf("  seed %u: release found %+.2f s off; free lift %.4f +- %.4f, %.1f m (as found: %.4f, %.1f m)\n", seed,
                r.launch_offset_s - release_s, lift.params[0].value, lift.params[0].sigma, lift.rmse_after_m,
                unplaced.effects.front().params[0].value, unplaced.effects.front().rmse_after_m);
    EXPECT_EQ(lift.id, "free_lift") << lift.reason;
    EXPECT_TRUE(lift.explains_residual) << lift.reason;
    EXPECT_LT(lift.rmse_after_m, 11.5) << "seed " << seed;
    EXPECT_NEAR(lift.params[0].value, 0.4, 4.0 * lift.params[0].sigma) << "seed " << seed;
    if (unplaced.effects.front().rmse_after_m > 15.0) ++seen_off;
  }
  EXPECT_GE(seen_off, 1) << "no seed's release was found far enough off for this test to mean anything";
}

// The default flight sampled every 60 s with noise correlated over five
// minutes (AR(1), 10 m) and 3 m of white noise, as a GPS altitude's error is.
MeasuredFlight with_correlated_noise(const Scenario& truth, std::uint32_t seed) {
  MeasuredFlight m = test::synthesize(truth, 0.0, seed, 181, 10800.0);
  test::Noise noise(seed);
  const double phi = std::exp(-60.0 / 300.0);
  double e = noise.gaussian(10.0);
  for (double& z : m.altitude_m) {
    e = phi * e + std::sqrt(1.0 - phi * phi) * noise.gaussian(10.0);
    z += e + noise.gaussian(3.0);
  }
  return m;
}

// QA: on the default with nothing hidden, noise correlated over five minutes
// was "explained" by a vertical wind of 0.04 m/s (10.3 m -> 9.2 m, BIC -26),
// as the scatter about neighbours (5.6 m) reads such noise low and every
// point counts as independent. What explains the residual must leave noise:
// a fit that leaves it correlated is judged over the independent points
// left. A true effect under the same noise is still found.
TEST(HiddenEffect, CorrelatedNoiseIsNotExplainedByAnEffect) {
  EXPECT_NEAR(lag_one_correlation({1.0, 2.0, 3.0, 4.0, 5.0, 6.0}), 0.5, 1e-12);
  EXPECT_NEAR(lag_one_correlation({1.0, -1.0, 1.0, -1.0, 1.0, -1.0}), -5.0 / 6.0, 1e-12);
  EXPECT_EQ(lag_one_correlation({1.0, 2.0}), 0.0);

  const Scenario nominal = default_scenario();
  DiagnosisOptions o;
  o.only = {"vertical_air_motion", "drag.reynolds", "film_ir", "drag.froude"};
  o.try_pairs = false;
  const MeasuredFlight quiet_record = with_correlated_noise(nominal, 5);
  const Diagnosis quiet = diagnose(nominal, quiet_record, o);
  EXPECT_FALSE(quiet.explained_by) << quiet.why;
  // Counting every point as independent, as before, claims one.
  DiagnosisOptions independent = o;
  independent.correlated_residual = 1.0;
  EXPECT_TRUE(diagnose(nominal, quiet_record, independent).explained_by);
  const EffectDiagnosis& top = quiet.effects.front();
  std::printf("  nothing hidden: %s\n", top.reason.c_str());
  EXPECT_TRUE(top.explains_residual) << "the rmse alone would call it an explanation";
  EXPECT_LT(top.bic_delta, -o.significance_bic) << "and so would the BIC over all the points";
  EXPECT_FALSE(top.significant);
  EXPECT_GT(top.residual_correlation, 0.5);
  ASSERT_TRUE(top.effective_points);
  EXPECT_LT(*top.effective_points, 0.4 * 181.0);
  EXPECT_NE(top.reason.find("What it leaves is correlated from point to point"), std::string::npos) << top.reason;
  const nlohmann::json j = diagnosis_to_json(quiet);
  EXPECT_TRUE(j["effects"][0]["effective_points"].is_number());
  EXPECT_TRUE(j["effects"][0]["residual_correlation"].is_number());

  const Diagnosis found =
      diagnose(nominal, with_correlated_noise(test::with_effect(nominal, "drag.froude", {{"froude_exponent", 0.3}}), 5), o);
  EXPECT_EQ(found.explained_by.value_or(""), "drag.froude") << found.why;
  const EffectDiagnosis& froude = found.effects.front();
  std::printf("  drag.froude 0.3 hidden: %s (%.0f independent points)\n", froude.reason.c_str(), froude.effective_points.value_or(0.0));
  EXPECT_NEAR(froude.params[0].value, 0.3, 0.01);
  // Its error bar over the independent points, sqrt(n / n_eff) wider than
  // over all the points as if independent (0.0038 against 0.0013 here).
  ASSERT_TRUE(froude.effective_points);
  const Diagnosis as_independent =
      diagnose(nominal, with_correlated_noise(test::with_effect(nominal, "drag.froude", {{"froude_exponent", 0.3}}), 5), independent);
  const double raw_sigma = as_independent.effects.front().params[0].sigma;
  EXPECT_NEAR(froude.params[0].sigma, raw_sigma * std::sqrt(181.0 / *froude.effective_points), 1e-9 * raw_sigma);
  EXPECT_NEAR(froude.params[0].value, 0.3, 3.0 * froude.params[0].sigma);
}

TEST(HiddenEffect, HowFarBeyondItsBoundTheRecordWouldPutAValue) {
  FitProblem p;
  p.start = {0.5};
  p.lower = {0.0};
  p.step = {0.01};
  p.residuals = [](const std::vector<double>& x, std::vector<double>& r) {
    r.clear();
    for (int i = 0; i < 20; ++i) r.push_back(x[0] - 1.0 + 0.1 * ((i % 3) - 1));
    return true;
  };
  for (const auto& [upper, low, high] : {std::tuple{1.0, 0.1, 0.5}, std::tuple{0.5, 4.0, 4.6}}) {
    p.upper = {upper};
    const FitResult f = levenberg_marquardt(p, 15);
    ASSERT_EQ(f.beyond_bound_sigmas.size(), 1u);
    EXPECT_DOUBLE_EQ(f.parameters[0], upper);
    EXPECT_GT(f.beyond_bound_sigmas[0], low) << upper;
    EXPECT_LT(f.beyond_bound_sigmas[0], high) << upper;
  }
  p.lower = {0.0};
  p.upper = {2.0};
  p.start = {1.5};
  const FitResult inside = levenberg_marquardt(p, 15);
  EXPECT_NEAR(inside.parameters[0], 1.005, 1e-6);
  EXPECT_EQ(inside.beyond_bound_sigmas[0], 0.0);
}

// Found by QA: --apply of a pair with one member at its nominal values wrote
// that member into model.effects ({"id":"gas_leak","leak_fraction_per_hour":0}).
TEST(HiddenEffect, APairMemberThatChangesNothingIsNotApplied) {
  EffectDiagnosis pair;
  pair.applied = {{"solar_absorption", {{"solar_factor", 2.0}}}, {"gas_leak", {{"leak_fraction_per_hour", 0.0}}}};
  const Scenario s = apply_diagnosed_effect(default_scenario(), pair);
  ASSERT_EQ(s.model.effects.size(), 1u);
  EXPECT_EQ(s.model.effects[0].id, "solar_absorption");
}

// Found by QA: a leak fitted to a record of a balloon already on the ground
// (3 to 4 h, at the launch elevation) lands the model before the record
// starts, and any larger leak does the same: its error was "+- 5e8 1/h".
// An error bar wider than the prior's range is undetermined.
TEST(HiddenEffect, AValueTheRecordDoesNotPinDownHasNoErrorBar) {
  Scenario nominal = default_scenario();
  nominal.integration.stop_time_s = 21600.0;
  std::vector<double> t, z;
  for (int i = 0; i <= 60; ++i) {
    t.push_back(10800.0 + 60.0 * i);
    z.push_back(nominal.launch.elevation_m);
  }
  DiagnosisOptions o;
  o.only = {"gas_leak"};
  o.try_pairs = false;
  const Diagnosis d = diagnose(nominal, test::measured_from(t, z, 5.0, 1), o);
  ASSERT_EQ(d.effects.size(), 1u);
  const FittedParameter& p = d.effects[0].params[0];
  EXPECT_GT(p.value, 0.1);
  EXPECT_TRUE(p.at_bound.empty());
  EXPECT_TRUE(std::isnan(p.sigma)) << p.sigma;
  EXPECT_NE(d.effects[0].reason.find("error undetermined"), std::string::npos) << d.effects[0].reason;
}

// Found by QA: a pair with a vertical wind left at zero amplitude had no
// error bars at all, its gas leak's included: the wind's period and phase
// move nothing, and J^T J was singular. Only those are undetermined.
TEST(HiddenEffect, AParameterTheResidualsDoNotSeeLeavesTheOthersErrorsDetermined) {
  FitProblem p;
  p.start = {0.0, 5.0};
  p.lower = {-10.0, 0.0};
  p.upper = {10.0, 10.0};
  p.step = {0.1, 0.1};
  p.residuals = [](const std::vector<double>& x, std::vector<double>& r) {
    r.clear();
    for (int i = 0; i < 20; ++i) r.push_back(x[0] - 1.0 + 0.1 * ((i % 3) - 1));  // x[1] moves nothing
    return true;
  };
  const FitResult f = levenberg_marquardt(p, 15);
  EXPECT_NEAR(f.parameters[0], 1.005, 1e-6);  // the mean of the residuals' offsets is -0.005
  ASSERT_EQ(f.standard_errors.size(), 2u);
  EXPECT_TRUE(std::isfinite(f.standard_errors[0]));
  EXPECT_GT(f.standard_errors[0], 0.0);
  EXPECT_TRUE(std::isnan(f.standard_errors[1]));
}

// Found by QA: a residual not far above the noise is taken up by many
// effects, and the diagnosis named one of them as the explanation (twelve of
// fourteen "explained" 21 m against 12 m of noise, the truth tenth). Here a
// film-mass fraction of 0.1 under 20 m of noise every 2 min: the others that
// do as well are named with the best, the truth among them, and the why says
// the record cannot tell them apart.
TEST(HiddenEffect, EffectsThatExplainASmallResidualAlikeAreNamedTogether) {
  Scenario nominal = default_scenario();
  nominal.integration.stop_time_s = 10800.0;
  const Scenario truth = test::with_effect(nominal, "film_mass", {{"envelope_fraction", 0.1}});
  const Diagnosis d = diagnose(nominal, test::synthesize(truth, 20.0, 4, 91));
  print_ranking("film mass 0.1, 20 m noise", d);
  ASSERT_TRUE(d.explained_by.has_value());
  EXPECT_GE(d.also_explained_by.size(), 2u);
  EXPECT_NE(d.why.find("cannot tell them apart"), std::string::npos) << d.why;
  bool truth_named = *d.explained_by == "film_mass";
  for (const std::string& id : d.also_explained_by) {
    EXPECT_NE(id, *d.explained_by);
    EXPECT_NE(d.why.find(id), std::string::npos) << id;
    truth_named = truth_named || id == "film_mass";
  }
  EXPECT_TRUE(truth_named) << d.why;
  EXPECT_NE(d.effects.front().reason.find("about as well"), std::string::npos) << d.effects.front().reason;
}

// balloon_mass changes the envelope's weight, not its design: the default
// derives its mass (and from it sigma and the gore length) from the film
// gauge, and a heavier film of the same balloon keeps the gores it was cut to.
TEST(HiddenEffect, TheBalloonMassEffectChangesTheWeightButNotTheDesign) {
  Scenario nominal = default_scenario();
  const BalloonSpec entered = FlightModel(nominal).scenario().balloon;
  const BalloonSpec heavier =
      FlightModel(test::with_effect(nominal, "balloon_mass", {{"balloon_mass_change_kg", 30.0}})).scenario().balloon;
  EXPECT_DOUBLE_EQ(heavier.balloon_mass_kg, entered.balloon_mass_kg + 30.0);
  EXPECT_EQ(heavier.gore_length_m, entered.gore_length_m);
  EXPECT_EQ(heavier.design_sigma, entered.design_sigma);
  EXPECT_EQ(heavier.cap_length_m, entered.cap_length_m);
  // At its nominal value it changes nothing.
  nominal.integration.stop_time_s = 10800.0;
  const MeasuredFlight reference = test::synthesize(nominal, 0.0, 1);
  const MeasuredFlight at_nominal =
      test::synthesize(test::with_effect(nominal, "balloon_mass", {{"balloon_mass_change_kg", 0.0}}), 0.0, 1);
  ASSERT_EQ(at_nominal.altitude_m.size(), reference.altitude_m.size());
  for (std::size_t i = 0; i < reference.altitude_m.size(); ++i)
    ASSERT_EQ(at_nominal.altitude_m[i], reference.altitude_m[i]) << i;
}

// An effect whose nominal value is the scenario's own (the albedo, the two
// readings) reads it with the scenario's effects applied: a model that holds
// an albedo of 0.3 already offers 0.3, not the latitude model's 0.12, as the
// albedo that changes nothing, in the catalog and in the diagnosis, so that
// adding it again at its nominal value (the page's "Add effect") or a fit
// that leaves it there does not undo the first.
TEST(HiddenEffect, AnEffectAddedAgainReadsItsNominalFromTheModelsOwn) {
  Scenario model = test::with_effect(default_scenario(), "albedo", {{"albedo", 0.3}});
  model.integration.stop_time_s = 10800.0;
  const std::vector<EffectParameter> p = find_effect("albedo", "").parameters(with_effects_applied(model));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p[0].nominal, 0.3, 1e-12);
  const nlohmann::ordered_json catalog = effect_catalog_to_json(model);
  for (const auto& e : catalog)
    if (e["id"] == "albedo") EXPECT_NEAR(e["params"][0]["nominal"].get<double>(), 0.3, 1e-12);
  const MeasuredFlight reference = test::synthesize(model, 0.0, 1);
  const MeasuredFlight again = test::synthesize(test::with_effect(model, "albedo", {{"albedo", p[0].nominal}}), 0.0, 1);
  ASSERT_EQ(again.altitude_m.size(), reference.altitude_m.size());
  for (std::size_t i = 0; i < reference.altitude_m.size(); ++i)
    ASSERT_NEAR(again.altitude_m[i], reference.altitude_m[i], 1e-6) << i;
  // The two readings' effects alike: a factor already set in the model is the nominal of one more.
  const Scenario set = test::with_effect(test::with_effect(model, "venting_energy", {{"flow_work_factor", 0.5}}),
                                         "reflected_solar_at_night", {{"night_reflected_factor", 0.25}});
  const Scenario set_applied = with_effects_applied(set);
  EXPECT_EQ(find_effect("venting_energy", "").parameters(set_applied).at(0).nominal, 0.5);
  EXPECT_EQ(find_effect("reflected_solar_at_night", "").parameters(set_applied).at(0).nominal, 0.25);
  // The model's own record: nothing to explain, and the albedo's fit stays at 0.3.
  const Diagnosis d = diagnose(model, test::synthesize(model, sigma_m, 20261213));
  EXPECT_FALSE(d.explained_by.has_value());
  for (const EffectDiagnosis& e : d.effects)
    if (e.id == "albedo") {
      EXPECT_NEAR(e.params.at(0).nominal, 0.3, 1e-12);
      EXPECT_NEAR(e.params.at(0).value, 0.3, 0.02);
    }
}

TEST(HiddenEffect, AddedMassMovesAltitudeLessThanTheNoiseAndIsNotClaimed) {
  // Eq. (1)'s added mass only changes how fast the balloon responds, not its
  // terminal rate: CM 0.5 -> 0.7, a change within the range argued about in
  // Section 1.3.4, moves a 3-hour record by less than its 10 m noise.
  Scenario nominal = default_scenario();
  nominal.integration.stop_time_s = 10800.0;
  const Scenario truth = test::with_effect(nominal, "added_mass", {{"added_mass_change", 0.2}});
  const MeasuredFlight exact = test::synthesize(truth, 0.0, 1);
  const MeasuredFlight reference = test::synthesize(nominal, 0.0, 1);
  double sum = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < exact.altitude_m.size(); ++i) {
    const double dz = exact.altitude_m[i] - reference.altitude_m[i];
    sum += dz * dz;
    worst = std::max(worst, std::abs(dz));
  }
  const double rms = std::sqrt(sum / static_cast<double>(exact.altitude_m.size()));
  std::printf("  added mass +0.2: altitude changes by %.2f m rms, %.2f m at most (noise %.0f m)\n", rms, worst, sigma_m);
  EXPECT_LT(rms, sigma_m);
  const Diagnosis d = diagnose(nominal, test::synthesize(truth, sigma_m, 3));
  print_ranking("added mass", d);
  EXPECT_FALSE(d.explained_by.has_value());
  for (const EffectDiagnosis& e : d.effects) EXPECT_FALSE(e.significant) << e.id;
}

}  // namespace
}  // namespace ascent
