// Whole flights: convergence of the integrator, conservation of gas, the
// heat bookkeeping of Eqs. (4) and (6), the controls and the stop events.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "ascent/compare.hpp"
#include "ascent/deck_io.hpp"
#include "ascent/error.hpp"
#include "ascent/result_json.hpp"
#include "ascent/scenario_json.hpp"
#include "ascent/sun.hpp"
#include "ascent/simulation.hpp"
#include "ascent/units.hpp"
#include "core/oracle_units.hpp"
#include "test_support.hpp"

namespace ascent {
namespace {

Scenario oracle_case_a() {
  Scenario s = read_fly_file(test::fixture_path("oracle/night.fly"));
  apply_rfv_file(s, test::fixture_path("oracle/cd_const.rfv"));
  return s;
}

// A ballast drop (or, with mass_kg 0, a 60 s valve opening) at the balloon's sunset or sunrise.
Control at_the_sun(Control::Sun sun, double delay_s, double mass_kg) {
  Control c;
  c.kind = mass_kg > 0.0 ? Control::Kind::ballast : Control::Kind::valve;
  c.at_sun = sun;
  c.delay_s = delay_s;
  c.mass_kg = mass_kg;
  c.duration_s = mass_kg > 0.0 ? 0.0 : 60.0;
  return c;
}

// The same at every such crossing (Control::every).
Control at_every(Control::Sun sun, double mass_kg) {
  Control c = at_the_sun(sun, 0.0, mass_kg);
  c.every = true;
  return c;
}

// A flight to stop_time_s without rows: its summary and integration statistics.
SimulationResult fly(const Scenario& s, double stop_time_s) {
  SimulationOptions o;
  o.stop_time_s = stop_time_s;
  o.record = false;
  return simulate(FlightModel(s), o);
}

// The times of a flight's events of these kinds.
std::vector<double> times_of(const SimulationResult& r, std::initializer_list<FlightEvent::Kind> kinds) {
  std::vector<double> times;
  for (const FlightEvent& e : r.events)
    if (std::find(kinds.begin(), kinds.end(), e.kind) != kinds.end()) times.push_back(e.time_s);
  return times;
}

double max_altitude_difference(const Scenario& a_scenario, const Scenario& b_scenario) {
  SimulationOptions o;
  o.sample_interval_s = 10.0;
  o.stop_time_s = 10800.0;
  o.diagnostics = false;
  const SimulationResult a = simulate(FlightModel(a_scenario), o);
  const SimulationResult b = simulate(FlightModel(b_scenario), o);
  const auto& za = a.trajectory.column(Channel::altitude_m);
  const auto& zb = b.trajectory.column(Channel::altitude_m);
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(za.size(), zb.size()); ++i) worst = std::max(worst, std::abs(za[i] - zb[i]));
  return worst;
}

double max_altitude_difference(Scenario s, double tolerance_a, double tolerance_b) {
  Scenario b = s;
  s.integration.relative_tolerance = tolerance_a;
  b.integration.relative_tolerance = tolerance_b;
  return max_altitude_difference(s, b);
}

TEST(Integration, TighteningTheToleranceHundredfoldMovesAltitudeLessThanOneMetre) {
  // Issue 2, item 8: over a 3-hour flight, at the default tolerance.
  const double rtol = IntegrationSpec{}.relative_tolerance;
  const double oracle = max_altitude_difference(oracle_case_a(), rtol, rtol / 100.0);
  const double modern = max_altitude_difference(default_scenario(), rtol, rtol / 100.0);
  std::printf("  max |dz| for rtol %g vs %g: oracle case a %.3f m, default scenario %.3f m\n", rtol, rtol / 100.0,
              oracle, modern);
  EXPECT_LT(oracle, 1.0);
  EXPECT_LT(modern, 1.0);
}

TEST(Integration, TheAscentsLooserToleranceMovesTheFlightLittle) {
  // The ascent is flown at ten times the tolerance (IntegrationSpec): its
  // errors are forgotten at float. Against the same flights with the ascent
  // held to the tolerance itself, over 3 h: 0.13 m (default) and 0.04 m
  // (oracle case a) measured, against 0.20 m and 0.15 m that the tolerance
  // itself leaves (the convergence test above). Held to 0.3 m.
  for (Scenario s : {default_scenario(), oracle_case_a()}) {
    ASSERT_EQ(s.integration.ascent_tolerance_factor, 10.0);
    Scenario tight = s;
    tight.integration.ascent_tolerance_factor = 1.0;
    EXPECT_LT(max_altitude_difference(s, tight), 0.3) << s.title;
  }
}

TEST(Integration, TheConvectionSwitchFindsBothEdgesOfTheFreeBandAtFloat) {
  // At float the velocity crosses zero every minute or two, often within one
  // step, and the film-air convection is free only while |v - w| < VL. Oracle
  // case a floats slack all night: a crossing missed (both edges inside one
  // step) leaves the film on forced convection; with Dormand-Prince's longer
  // steps that moved its altitude by 15 m at the default tolerance before the
  // switch watched the signed velocity; now 0.15 m (measured). Held to
  // 0.5 m over 3 h, well clear of both.
  const double rtol = IntegrationSpec{}.relative_tolerance;
  EXPECT_LT(max_altitude_difference(oracle_case_a(), rtol, 1e-9), 0.5);
}

TEST(Integration, ASwitchAndItsReverseDoNotTradePlacesAtOneInstant) {
  // An updraft of 0.29 m/s amplitude: at some phases the balloon leaves
  // forced convection at v - w = -VL, and on this machine the restart lands
  // exactly on the band edge. The flight once toggled free and forced at that
  // instant until the 2,000,000-step guard stopped it; it must fly on, in
  // about the 1,000 steps the default flight takes (5,000 allows for the
  // updraft). Which phases do it depends on the step sequence (with the guard
  // removed: 3.11 once; 0.05, 0.06 and 3.13 as the integrator changed), so
  // the test flies the neighbourhoods of all of them.
  for (double phase_rad = 0.02; phase_rad < 0.095; phase_rad += 0.01) {
    for (double offset_rad : {0.0, 3.08}) {
      Scenario s = default_scenario();
      s.model.effects.push_back({"vertical_air_motion",
                                 {{"amplitude_mps", 0.294662}, {"period_s", 3895.32}, {"phase_rad", phase_rad + offset_rad}}});
      const SimulationResult r = fly(s, 10800.0);
      EXPECT_EQ(r.summary.termination, "stop_time") << "phase " << phase_rad + offset_rad;
      EXPECT_LT(r.stats.accepted, 5000) << "phase " << phase_rad + offset_rad;
    }
  }
}

TEST(Integration, WithNoFreeBandTheFloatStillCrossesZeroVelocity) {
  // VL = 0 (allowed): the forced law holds down to v = w, and the step that
  // approaches it is sent a tenth beyond the crossing instead of into a band.
  // The 8-hour default flight lands after sunset in about 1,700 steps
  // (measured 1,687; 1,666 with the seed's VL).
  Scenario s = default_scenario();
  s.model.heat.effective_zero_velocity_mps = 0.0;
  const SimulationResult r = fly(s, 8.0 * 3600.0);
  EXPECT_EQ(r.summary.termination, "landed");
  EXPECT_LT(r.stats.accepted, 3000);
}

// Found by QA: a strong vertical wave (4.5 m/s over 30 min) carried the
// balloon, its gas supercooled by the climb, at the air's speed at 19 km, and
// the summary called the ground speed's pause float ("7776 m after 1272 s").
// Float is where the envelope fills; a slack balloon's ceiling is still found.
TEST(Integration, AStrongVerticalWindIsNoCeilingButASlackBalloonsTopIs) {
  Scenario s = default_scenario();
  s.model.effects.push_back({"vertical_air_motion", {{"amplitude_mps", 4.5}, {"period_s", 1800.0}, {"phase_rad", 0.0}}});
  SimulationOptions o;
  o.stop_time_s = 10800.0;
  const SimulationResult r = simulate(FlightModel(s), o);
  const auto full = std::find_if(r.events.begin(), r.events.end(),
                                 [](const FlightEvent& e) { return e.kind == FlightEvent::Kind::full; });
  ASSERT_NE(full, r.events.end());
  ASSERT_TRUE(r.summary.time_to_float_s.has_value());
  EXPECT_DOUBLE_EQ(*r.summary.time_to_float_s, full->time_s);
  EXPECT_GT(*r.summary.float_altitude_m, 30000.0);

  // The oracle's case (c') at night never fills, and floats where it tops out.
  Scenario slack = read_fly_file(test::fixture_path("oracle/night.fly"));
  apply_rfv_file(slack, test::fixture_path("oracle/cd_frv.rfv"));
  slack.model.heat.gas_absorption = true;
  const SimulationResult top = fly(slack, 10800.0);
  EXPECT_FALSE(top.summary.envelope_full);
  ASSERT_TRUE(top.summary.time_to_float_s.has_value());
  EXPECT_NEAR(*top.summary.float_altitude_m, top.summary.max_altitude_m, 0.01 * top.summary.max_altitude_m);
  // The same slack balloon with less lift in a 3 m/s wave stalls at 13.7 km,
  // heavy and carried by an updraft, then climbs 8.5 km more (QA): it floats
  // at its top, not at the stall.
  slack.load.free_lift_fraction = 0.1;
  slack.model.effects.push_back({"vertical_air_motion", {{"amplitude_mps", 3.0}, {"period_s", 1200.0}, {"phase_rad", 0.0}}});
  const SimulationResult stall = fly(slack, 14400.0);
  EXPECT_FALSE(stall.summary.envelope_full);
  ASSERT_TRUE(stall.summary.time_to_float_s.has_value());
  EXPECT_GT(stall.summary.max_altitude_m, 20000.0);
  EXPECT_EQ(*stall.summary.float_altitude_m, stall.summary.max_altitude_m);
  EXPECT_EQ(*stall.summary.time_to_float_s, stall.summary.max_altitude_time_s);
}

// A release at 02:58 local solar time: the balloon stalls near the
// tropopause at night (17.4 km after 1.41 h), sinks, and climbs at sunrise to
// fill at 32 km after 4.39 h. Its float is the fill, and its rates run to it
// (the summary once read "float: 17369 m after 5061 s, envelope full").
TEST(Integration, ABalloonThatStallsAtNightAndFillsAfterSunriseFloatsWhereItFills) {
  Scenario s = default_scenario();
  s.launch.time_utc = "2026-09-15T09:50:00Z";
  const SimulationResult r = fly(s, 21600.0);
  const auto full = std::find_if(r.events.begin(), r.events.end(),
                                 [](const FlightEvent& e) { return e.kind == FlightEvent::Kind::full; });
  ASSERT_NE(full, r.events.end());
  ASSERT_TRUE(r.summary.time_to_float_s.has_value());
  EXPECT_EQ(*r.summary.time_to_float_s, full->time_s);
  EXPECT_GT(full->time_s, r.summary.sunsets_and_sunrises.at(0).time_s);  // after its sunrise
  EXPECT_GT(*r.summary.float_altitude_m, 30000.0);
  EXPECT_LT(r.summary.min_ascent_rate_mps, -0.5);  // it sank after the stall
  // Stopped before it fills, the stall is still its float (a slack ceiling).
  const SimulationResult stalled = fly(s, 7200.0);
  ASSERT_TRUE(stalled.summary.time_to_float_s.has_value());
  EXPECT_FALSE(stalled.summary.envelope_full);
  EXPECT_NEAR(*stalled.summary.float_altitude_m, 17369.0, 100.0);
  EXPECT_NEAR(*stalled.summary.time_to_float_s, 5061.0, 60.0);
  EXPECT_NEAR(stalled.summary.min_ascent_rate_mps, 0.0, 0.5);
}

// Released at 23:08 local solar time, the balloon stalls at night and climbs
// after its sunrise; stopped at 8 h while still climbing, it has not floated
// (QA: "float: 30000 m after 28800 s", the stop time, at 4.2 m/s).
TEST(Integration, ABalloonStillClimbingAtTheStopTimeHasNotFloated) {
  Scenario s = default_scenario();
  s.launch.time_utc = "2026-09-15T06:00:00Z";
  SimulationOptions o;
  o.stop_time_s = 28800.0;
  o.diagnostics = false;
  const SimulationResult r = simulate(FlightModel(s), o);
  ASSERT_EQ(r.summary.termination, "stop_time");
  EXPECT_FALSE(r.summary.envelope_full);
  const std::vector<double>& velocity = r.trajectory.column(Channel::velocity_mps);
  ASSERT_FALSE(velocity.empty());
  const double final_velocity_mps = velocity.back();
  ASSERT_GT(final_velocity_mps, 2.0) << "the test needs a balloon still climbing at its stop";
  EXPECT_EQ(r.summary.max_altitude_time_s, r.summary.final_time_s);
  EXPECT_FALSE(r.summary.reached_float);
  EXPECT_FALSE(r.summary.time_to_float_s.has_value());
  EXPECT_FALSE(r.summary.float_altitude_m.has_value());
  // No float: the ascent-rate range runs over the whole flight, its sinking
  // after the stall and its climb at the end included.
  EXPECT_GE(r.summary.max_ascent_rate_mps, final_velocity_mps);
  EXPECT_LT(r.summary.min_ascent_rate_mps, -0.5);
  // Stopped at 4 h, before its sunrise, the stall is its float (a slack ceiling).
  const SimulationResult stalled = fly(s, 14400.0);
  ASSERT_TRUE(stalled.summary.time_to_float_s.has_value());
  EXPECT_LT(*stalled.summary.float_altitude_m, 20000.0);
}

TEST(Integration, ADragTooSteepToFollowEndsTheFlightInsteadOfHanging) {
  // Found by fuzzing the .RFV import (exponents up to 5 are allowed): drags
  // that pin the balloon at a fraction of a millimetre per second, relaxing
  // in picoseconds. The first once made a step of no length (the free band a
  // rounding error away) that the integrator retried for ever. The next two
  // crawled on to the 2,000,000-step guard (5 to 8 s): Dormand-Prince's
  // stages overflowed beyond its stability limit without the stiffness test
  // ever handing over, and then the speed chattered across the band's edge.
  // Under the last (CD = RN**1.8) the switch itself holds the speed at VL:
  // 7 million evaluations for 900 s, some 500 switches a second. Each flight
  // must now end at once in a ModelError that names the drag: measured, all
  // four end in the event-storm error, 0.14, 1.6, 75 and 0.27 s after release.
  const std::vector<std::vector<DragTerm>> steep = {
      {{0.3, 0.0, 0.0, 1e-4}, {0.6, 0.0, 0.25, -0.1}, {0.05, 5.0, 0.0, 0.0}},
      {{0.35, 0.0, 3.0, 0.0}, {0.05, 5.0, 0.0, 0.05}},
      {{1.0, 2.5, -1.0, 0.05}},
      {{1.0, 1.8, 0.0011, 0.0}},
  };
  for (std::size_t i = 0; i < steep.size(); ++i) {
    Scenario s = default_scenario();
    s.model.drag = DragModel::power_sum(steep[i], "steep");
    try {
      const SimulationResult r = fly(s, 900.0);
      ADD_FAILURE() << "drag " << i << " flew on to " << r.summary.termination << " in " << r.stats.evaluations
                    << " evaluations";
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find("model.drag"), std::string::npos) << "drag " << i << ": " << e.what();
    }
  }
}

TEST(Integration, AFlightTheModelFailsOnKeepsItsRowsUpToTheFailure) {
  // The CLI once wrote no trajectory when the model failed, and the page
  // showed none: the flight up to the failure was lost with the message. The
  // third steep drag above ends in the event storm 75 s after release; the
  // failure carries the rows until then, a row at the last sound state, and
  // a summary that ends there. The rows are those of the same flight stopped
  // at 60 s, to the tolerance: its last step is cut at 60 s. (Not the speed:
  // from 50 s the drag holds it at VL, where the two flights' speeds differ
  // by 2 mm/s and their drag coefficients by 1e5 times.)
  Scenario s = default_scenario();
  s.model.drag = DragModel::power_sum({{1.0, 2.5, -1.0, 0.05}}, "steep");
  SimulationOptions o;
  o.sample_interval_s = 10.0;
  o.stop_time_s = 900.0;
  const FlightModel model(s);
  try {
    simulate(model, o);
    FAIL() << "the steep drag flew to its stop time";
  } catch (const FlightFailure& failure) {
    const SimulationResult& r = failure.partial();
    EXPECT_NE(std::string(failure.what()).find("model.drag"), std::string::npos) << failure.what();
    EXPECT_EQ(r.summary.termination, "model_error");
    const std::vector<double>& t = r.trajectory.column(Channel::time_s);
    ASSERT_GE(t.size(), 2u);
    EXPECT_EQ(t.front(), -s.launch.stabilization_s);
    EXPECT_EQ(t.back(), r.summary.final_time_s);
    EXPECT_GT(r.summary.final_time_s, 60.0);
    EXPECT_LT(r.summary.final_time_s, 80.0);
    EXPECT_EQ(r.trajectory.column(Channel::altitude_m).back(), r.summary.final_altitude_m);
    EXPECT_TRUE(std::is_sorted(t.begin(), t.end()));
    ASSERT_FALSE(r.events.empty());
    EXPECT_EQ(r.events.front().kind, FlightEvent::Kind::release);

    SimulationOptions shorter = o;
    shorter.stop_time_s = 60.0;
    const SimulationResult upto = simulate(model, shorter);
    ASSERT_LT(upto.trajectory.size(), r.trajectory.size());
    for (std::size_t i = 0; i < upto.trajectory.size(); ++i) {
      ASSERT_EQ(t[i], upto.trajectory.column(Channel::time_s)[i]) << "row " << i;
      for (const Channel c : {Channel::altitude_m, Channel::gas_temperature_K, Channel::film_temperature_K,
                              Channel::gas_mass_kg}) {
        const double expected = upto.trajectory.column(c)[i];
        EXPECT_NEAR(r.trajectory.column(c)[i], expected, 1e-5 * std::max(1.0, std::abs(expected)))
            << "row " << i << ", " << trajectory_channels()[static_cast<int>(c)].id;
      }
    }
  }
}

TEST(Integration, ADragThatRunsAwayWithinAStepIsHandedToRodas4) {
  // Found by fuzzing the .RFV import: a term in RN^-1*FR^5 (drag growing as
  // v^11) pins the balloon at about a millimetre per second. Dormand-Prince
  // cycled through accepted steps inside its stability limit and a grown
  // step whose error came out 1e100 times its tolerance, yet finite, so the
  // stiffness test never handed over: 983,288 steps and 7,866,314
  // evaluations for 900 s, ending 9 cm above the converged altitude.
  // Measured now: 57 steps and 524 evaluations, one hand-over, and the
  // flight at 3e-8 agrees to a tenth of a millimetre.
  const auto flight = [](double tolerance) {
    Scenario s = default_scenario();
    s.model.drag =
        DragModel::power_sum({{3.0, 0.0, 0.0, 5.0}, {2.0, 2.5, -1.0, 5.0}, {5.0, -1.0, 5.0, -1.0}}, "runaway");
    s.integration.relative_tolerance = tolerance;
    return fly(s, 900.0);
  };
  const SimulationResult r = flight(3e-6);
  EXPECT_EQ(r.summary.termination, "stop_time");
  EXPECT_GE(r.stats.stiffness_switches, 1);
  EXPECT_LT(r.stats.evaluations, 5000);
  EXPECT_NEAR(r.summary.final_altitude_m, flight(3e-8).summary.final_altitude_m, 0.01);
}

TEST(Integration, DragTermsThatSumBelowZeroAreAnInputError) {
  // Found on the page: 0.6 - 0.7 (or a lone -1e-6) crawled to "the
  // integrator's step fell below 1e-07 s", or flew as if without drag.
  for (const double second : {-0.7, -1e-6}) {
    Scenario s = default_scenario();
    s.model.drag = DragModel::power_sum({{second == -0.7 ? 0.6 : 0.0, 0, 0, 0}, {second, 0, 0, 0}});
    const InputError e = test::input_error([&] { fly(s, 3600.0); });
    EXPECT_EQ(e.where(), "model.drag.terms") << second;
    EXPECT_NE(std::string(e.what()).find("negative drag coefficient"), std::string::npos) << e.what();
  }
}

TEST(Integration, DragTermsThatFallBelowZeroPartwayKeepTheFlightUpToThere) {
  // 0.5 - Fr^0.5 is positive on the pad (Fr = 0) and goes below zero once
  // the climb passes Fr = 0.25, 12 s after release: the input error comes
  // with the flight up to the last sound state before it, as a model
  // failure does, its termination "input_error". A sum below zero from the
  // start (the cases above) has no flight to carry.
  Scenario s = default_scenario();
  s.model.drag = DragModel::power_sum({{0.5, 0, 0, 0}, {-1.0, 0, 0.5, 0}});
  SimulationOptions o;
  o.sample_interval_s = 20.0;
  o.stop_time_s = 900.0;
  try {
    simulate(FlightModel(s), o);
    FAIL() << "the drag's sum below zero flew";
  } catch (const FlightInputError& e) {
    EXPECT_EQ(e.where(), "model.drag.terms");
    EXPECT_NE(std::string(e.what()).find("negative drag coefficient"), std::string::npos) << e.what();
    const SimulationResult& r = e.partial();
    EXPECT_EQ(r.summary.termination, "input_error");
    EXPECT_GT(r.summary.final_time_s, 5.0);
    EXPECT_LT(r.summary.final_time_s, 20.0);
    EXPECT_GT(r.summary.final_altitude_m, s.launch.elevation_m + 10.0);
    const std::vector<double>& t = r.trajectory.column(Channel::time_s);
    ASSERT_GE(t.size(), 3u);
    EXPECT_EQ(t.front(), -s.launch.stabilization_s);
    EXPECT_EQ(t.back(), r.summary.final_time_s);
    EXPECT_EQ(r.trajectory.column(Channel::altitude_m).back(), r.summary.final_altitude_m);
  }
  s.model.drag = DragModel::power_sum({{0.6, 0, 0, 0}, {-0.7, 0, 0, 0}});
  try {
    simulate(FlightModel(s), o);
    FAIL() << "the drag's sum below zero flew";
  } catch (const InputError& e) {
    EXPECT_EQ(dynamic_cast<const FlightInputError*>(&e), nullptr) << "a partial flight from the start";
    EXPECT_EQ(e.where(), "model.drag.terms");
  }
}

TEST(Integration, ASoundingFromFarBelowSeaLevelFliesALaunchBelowIt) {
  // Found on the page: the ICAO table starts at -2,500 m (135 kPa after the
  // page drops its -5 km level); a launch at -100 m was refused for a
  // first-level pressure above 110 kPa, a field the user cannot set.
  Scenario s = default_scenario();
  s.launch.elevation_m = -100.0;
  s.launch.pressure_Pa.reset();
  s.atmosphere.kind = AtmosphereSpec::Kind::sounding;
  s.atmosphere.levels = {{-2500.0, 304.4}, {0.0, 288.15}, {11000.0, 216.65}, {20000.0, 216.65}, {32000.0, 228.65}};
  s.atmosphere.first_level_pressure_Pa = 135205.0;
  const SimulationResult r = fly(s, 3600.0);
  EXPECT_EQ(r.summary.termination, "stop_time");
  EXPECT_GT(r.summary.final_altitude_m, 10000.0);
}

// QA: a first-level pressure a zero short (9770 Pa for 97700) flew a balloon
// that "landed" at 0 s without a word, and one in hPa (977) was blamed on
// the free lift. The site's pressure it gives must be a launch site's. And
// the launch's lower bound under a sounding was stated as the first level's
// geopotential altitude, though 2 km below it (geometric) is taken.
TEST(Integration, ASoundingsPressureAndReachAreCheckedAtTheLaunchSite) {
  Scenario s = default_scenario();
  s.launch.pressure_Pa.reset();
  s.atmosphere.kind = AtmosphereSpec::Kind::sounding;
  s.atmosphere.levels = {{1250.0, 295.0}, {11000.0, 216.65}, {20000.0, 216.65}, {32000.0, 228.65}};
  for (double wrong : {9770.0, 977.0, 150000.0}) {
    s.atmosphere.first_level_pressure_Pa = wrong;
    try {
      FlightModel model(s);
      FAIL() << wrong << " Pa was taken";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), "atmosphere.first_level_pressure_Pa");
      EXPECT_NE(e.message().find(" Pa at the launch site (1260 m), outside the 30000 to 120000 Pa of any launch site"),
                std::string::npos)
          << e.what();
    }
  }
  s.atmosphere.first_level_pressure_Pa = 97700.0;
  EXPECT_NO_THROW(FlightModel{s});
  // Geopotential 3262 m is geometric 3263.67 m, and 2000 m under it, 1263.67 m,
  // lies above the 1260 m site.
  s.atmosphere.levels.front().geopotential_altitude_m = 3262.0;
  try {
    FlightModel model(s);
    FAIL() << "a launch more than 2 km under the sounding was taken";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "launch.elevation_m");
    EXPECT_NE(e.message().find("must lie within the sounding, from 2000 m below its first level (3263.67 m) up to its "
                               "top: 1263.67 to "),
              std::string::npos)
        << e.what();
  }
}

TEST(Integration, ADenseNoisySoundingFliesThroughSunset) {
  // Found on the page: 50,000 levels 0.8 m apart, each up to 0.37 K off the
  // standard lapse. Its first layer warms by 0.31 K, which VIRON carried down
  // to the sunset ray's air-mass altitude under the launch: the pressure there
  // was NaN, and the flight stopped at t = 16,776 s with "the integrator's
  // step fell below 1e-07 s".
  Scenario s = default_scenario();
  s.atmosphere.kind = AtmosphereSpec::Kind::sounding;
  s.atmosphere.levels.clear();
  for (int i = 0; i < 50000; ++i) {
    const double h = 1260.0 + 0.8 * i;
    s.atmosphere.levels.push_back({h, 288.15 - 0.0065 * std::min(h - 1260.0, 11000.0) + 0.37 * std::sin(i)});
  }
  s.atmosphere.first_level_pressure_Pa = 87000.0;
  const SimulationResult r = fly(s, 20000.0);
  EXPECT_EQ(r.summary.termination, "stop_time");
  EXPECT_TRUE(r.summary.reached_float);
  ASSERT_TRUE(r.summary.float_altitude_m.has_value());
  EXPECT_LT(r.summary.final_altitude_m, *r.summary.float_altitude_m - 5000.0) << "it sinks after sunset";
}

TEST(Integration, RandomSoundingsFlyEightHoursWithoutAModelError) {
  // Soundings of 2 to 50,000 levels from -500 to 3,000 m, a troposphere of
  // 4 to 9.8 K/km to a tropopause at 8 to 18 km, a stratosphere warming by
  // up to 3 K/km, in half of them up to 3 K of noise per level, in a third a
  // surface inversion of up to 15 K over up to 500 m, under the default
  // balloon anywhere on Earth (so by day and by night), for 8 hours. With
  // VIRON's first layer carried down unbounded, 7 of these 400 stopped with
  // "the integrator's step fell below 1e-07 s" (86 of 4,000 in a longer run),
  // among them number 280: 25,134 levels without noise whose first 40 m warm
  // by 11.7 K, a launch at 1,315 m.
  std::mt19937_64 bits(20261213);
  const auto uniform = [&] { return static_cast<double>(bits() >> 11) * 0x1.0p-53; };
  int flown = 0;
  for (int k = 0; k < 400; ++k) {
    Scenario s = default_scenario();
    const int n = static_cast<int>(std::exp(std::log(2.0) + uniform() * std::log(25000.0)));
    const double h0 = -500.0 + uniform() * 3500.0, top = 20000.0 + uniform() * 40000.0;
    const double lapse = 4e-3 + uniform() * 5.8e-3, tropopause = 8000.0 + uniform() * 10000.0;
    const double warming = uniform() * 3e-3, surface_K = 250.0 + uniform() * 60.0;
    const double noise = uniform() < 0.5 ? 0.0 : uniform() * 3.0;
    const double inversion_m = uniform() < 0.3 ? uniform() * 500.0 : 0.0, inversion_K = uniform() * 15.0;
    s.atmosphere.kind = AtmosphereSpec::Kind::sounding;
    s.atmosphere.levels.clear();
    for (int i = 0; i < n; ++i) {
      const double h = h0 + (top - h0) * i / (n - 1.0);
      double t = surface_K - lapse * std::min(h - h0, tropopause - h0) + warming * std::max(0.0, h - tropopause);
      if (h - h0 < inversion_m) t -= inversion_K * (1.0 - (h - h0) / inversion_m);
      s.atmosphere.levels.push_back({h, std::clamp(t + noise * (2.0 * uniform() - 1.0), 150.0, 350.0)});
    }
    s.atmosphere.first_level_pressure_Pa = 101325.0 * std::exp(-h0 / 8000.0) * (0.95 + 0.1 * uniform());
    s.launch.pressure_Pa.reset();
    s.launch.elevation_m = std::max(geometric_from_geopotential(h0), -500.0);
    s.launch.longitude_deg = -180.0 + 360.0 * uniform();
    s.launch.latitude_deg = -70.0 + 140.0 * uniform();
    SCOPED_TRACE("sounding " + std::to_string(k) + ": " + std::to_string(n) + " levels from " + format_number(h0) +
                 " m, noise " + format_number(noise) + " K, " +
                 (inversion_m > 0.0 ? "inversion " + format_number(inversion_K) + " K over " + format_number(inversion_m) + " m"
                                    : "no inversion"));
    try {
      const SimulationResult r = fly(s, 28800.0);
      EXPECT_TRUE(r.summary.termination == "stop_time" || r.summary.termination == "landed") << r.summary.termination;
      ++flown;
    } catch (const InputError&) {
      // A first-level pressure that, with its sounding, puts the launch out of range.
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_GT(flown, 380);
}

// Found by a random stress run (presets, drags, readings, winds, controls
// and effects at once): a drag 31 times the nominal at release (the
// fractional-volume exponent at -0.78) under a vertical wave of 3 m/s. The
// balloon rides the updraft from release, slower than the air. Two storms of
// events ended it, each on its own (checked by undoing either fix):
// - the ceiling's condition was the speed through the air alone, already
//   below zero when the balloon got under way, and it fired at every step
//   while the air outran the balloon, 2 s in and again at 17 km ("the
//   flight's events fired more than 100 times within 10 s");
// - entering the free-convection band at v - w = -VL 2 s in, the next
//   step's interpolant put the speed back outside the band by 2e-16 m/s
//   4e-16 s later, and the switch and its reverse traded places a hundred
//   times, time creeping by ulps ("the film-air convection switched ...
//   more than 100 times").
TEST(Integration, ABalloonThatTheAirOutrunsFliesOnThroughTheBandAndPastItsCeiling) {
  const Scenario s = read_scenario_file(test::fixture_path("flights/updraft_drag_storm.json"));
  const SimulationResult r = fly(s, 28800.0);
  EXPECT_EQ(r.summary.termination, "stop_time");
  ASSERT_TRUE(r.summary.time_to_float_s.has_value());
  EXPECT_FALSE(r.summary.envelope_full);
  EXPECT_GT(*r.summary.float_altitude_m, 17000.0);  // it tops out at 17,871 m after 2.85 h, never full
}

TEST(Integration, AnOutputGridTooFineForTheMemoryIsAnInputError) {
  // 8 h at 1 ms would be 29 million rows of 48 columns (11 GB); it was a
  // std::bad_alloc after minutes. The message says what interval would do.
  const Scenario s = default_scenario();
  SimulationOptions o;
  o.sample_interval_s = 1e-3;
  const InputError e = test::input_error([&] { simulate(FlightModel(s), o); });
  EXPECT_EQ(e.where(), "integration.output_interval_s");
  EXPECT_NE(std::string(e.what()).find("at most 500000"), std::string::npos) << e.what();
  // Without rows (fits, inversions) the grid does not matter.
  o.record = false;
  o.stop_time_s = 600.0;
  EXPECT_NO_THROW(simulate(FlightModel(s), o));
}

// A flight stopped before the rate window opens (120 s after release) keeps
// the rates since release: it once reported 0 to 0 m/s, 380 m up after 100 s.
TEST(Output, ALongTrajectorysCsvIsEveryRowAtFifteenDigitsInOrder) {
  // Natively the second half of a long trajectory is formatted on another
  // thread and written as it is (the CLI's case a came down from 22.7 to
  // 15.2 ms with the static link). Both texts must be the rows in order, each
  // number as %.15g prints it: 3 h at 1 s are 10,801 rows, past the threshold.
  Scenario s = default_scenario();
  SimulationOptions o;
  o.sample_interval_s = 1.0;
  o.stop_time_s = 10800.0;
  o.include_prelaunch = false;
  const Trajectory t = simulate(FlightModel(s), o).trajectory;
  ASSERT_GT(t.size() * t.available().size(), 20000u);
  std::string expected;
  char buffer[32];
  const std::vector<Channel> channels = t.available();
  for (std::size_t i = 0; i < channels.size(); ++i)
    expected += std::string(i ? "," : "") + std::string(trajectory_channels()[static_cast<int>(channels[i])].id);
  expected += '\n';
  for (std::size_t row = 0; row < t.size(); ++row) {
    for (std::size_t i = 0; i < channels.size(); ++i) {
      const double v = t.column(channels[i])[row];
      const bool flag = trajectory_channels()[static_cast<int>(channels[i])].unit == "flag";
      if (flag) std::snprintf(buffer, sizeof buffer, "%d", static_cast<int>(v));
      else std::snprintf(buffer, sizeof buffer, "%.15g", v);
      expected += std::string(i ? "," : "") + buffer;
    }
    expected += '\n';
  }
  const std::string text = t.csv();
  EXPECT_EQ(text.size(), expected.size());
  EXPECT_TRUE(text == expected) << "the CSV differs from %.15g rows";
  std::ostringstream written;
  t.write_csv(written);
  EXPECT_TRUE(written.str() == expected) << "write_csv differs from %.15g rows";
}

TEST(Launch, AFlightStoppedWithinTwoMinutesReportsItsRatesSinceRelease) {
  const SimulationResult r = fly(default_scenario(), 100.0);
  EXPECT_GT(r.summary.final_altitude_m, default_scenario().launch.elevation_m + 300.0);
  EXPECT_GT(r.summary.max_ascent_rate_mps, 3.0);  // 3.98 m/s measured
  EXPECT_EQ(r.summary.min_ascent_rate_mps, 0.0);  // at rest at release
  const SimulationResult whole = fly(default_scenario(), 10800.0);
  EXPECT_GT(whole.summary.min_ascent_rate_mps, 3.0);  // 3.65 m/s: the window still starts at 120 s
}

// The page fills the hour-angle fields from these when the user switches from the release time.
TEST(Launch, TheSummaryGivesTheSunAtReleaseFromTheTimeOrAsGiven) {
  Scenario s = default_scenario();
  ASSERT_TRUE(s.launch.time_utc.has_value());
  const SunAngles expected = sun_angles_at(unix_seconds_from_iso8601(*s.launch.time_utc, "t"));
  const SunAngles by_time = fly(s, 60.0).summary.sun_at_release;
  EXPECT_EQ(by_time.greenwich_hour_angle_deg, expected.greenwich_hour_angle_deg);
  EXPECT_EQ(by_time.declination_deg, expected.declination_deg);

  s.launch.time_utc.reset();
  s.launch.greenwich_hour_angle_deg = 123.25;
  s.launch.declination_deg = -7.5;
  const SimulationResult by_angles = fly(s, 60.0);
  EXPECT_EQ(by_angles.summary.sun_at_release.greenwich_hour_angle_deg, 123.25);
  EXPECT_EQ(by_angles.summary.sun_at_release.declination_deg, -7.5);
  const auto json = summary_to_json(by_angles);
  EXPECT_EQ(json.at("sun_at_release").at("greenwich_hour_angle_deg").get<double>(), 123.25);
  EXPECT_EQ(json.at("sun_at_release").at("declination_deg").get<double>(), -7.5);
}

// The balloon's sunset and sunrise are where its direct sunlight (Q2's
// flux) ends and returns: QA crosses QB, the horizon's dip at its altitude,
// which is why it sees the sun set later than the launch site does.
TEST(Launch, TheSummaryGivesTheBalloonsSunsetAndSunriseWhereItsDirectSunlightEndsAndReturns) {
  struct Case {
    const char* time_utc;
    double stop_time_s;
    std::vector<bool> sunrises;
    double local_solar_time_h;  // the UTC time, + longitude / 15 h, + the equation of time (4.6 min)
  };
  // The afternoon default, and a release at 02:58 local solar time, 3 h before sunrise.
  for (const Case& c : {Case{"2026-09-15T20:40:00Z", 43200.0, {false}, 20.0 + 40.0 / 60.0 - 104.24 / 15.0 + 4.6 / 60.0},
                        Case{"2026-09-15T09:50:00Z", 21600.0, {true}, 9.0 + 50.0 / 60.0 - 104.24 / 15.0 + 4.6 / 60.0}}) {
    Scenario s = default_scenario();
    s.launch.time_utc = c.time_utc;
    SimulationOptions o;
    o.stop_time_s = c.stop_time_s;
    o.sample_interval_s = 10.0;
    o.include_prelaunch = false;
    const SimulationResult r = simulate(FlightModel(s), o);
    const FlightModel model(s);
    const auto& t = r.trajectory.column(Channel::time_s);
    const auto& z = r.trajectory.column(Channel::altitude_m);
    const auto& direct = r.trajectory.column(Channel::direct_solar_Wpm2);
    EXPECT_NEAR(r.summary.sun_elevation_at_release_deg, r.trajectory.column(Channel::solar_elevation_deg).front(), 1e-12)
        << c.time_utc;
    EXPECT_EQ(r.summary.sun_elevation_at_release_deg > 0.0, !c.sunrises.front()) << c.time_utc;
    EXPECT_NEAR(r.summary.local_solar_time_at_release_h, c.local_solar_time_h, 0.01) << c.time_utc;
    ASSERT_EQ(r.summary.sunsets_and_sunrises.size(), c.sunrises.size()) << c.time_utc;
    for (std::size_t k = 0; k < c.sunrises.size(); ++k) {
      const FlightSummary::SunCrossing& x = r.summary.sunsets_and_sunrises[k];
      EXPECT_EQ(x.sunrise, c.sunrises[k]) << c.time_utc;
      // On the horizon seen from its altitude at that time, to 1 ms of the sun's motion.
      EXPECT_NEAR(model.solar_clock().cos_zenith(x.time_s), horizon_cos_zenith(x.altitude_m), 1e-7) << c.time_utc;
      // The rows' direct sunlight: none on the dark side, some on the lit side.
      const std::size_t after = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), x.time_s) - t.begin());
      ASSERT_TRUE(after > 0 && after < t.size()) << c.time_utc;
      EXPECT_NEAR(z[after], x.altitude_m, 50.0) << c.time_utc;
      EXPECT_EQ(direct[after] > 0.0, x.sunrise) << c.time_utc;
      EXPECT_EQ(direct[after - 1] > 0.0, !x.sunrise) << c.time_utc;
      // The launch site's own sunset or sunrise (QA = 0) comes before or after it.
      const double ground = locate_root([&](double tt) { return model.solar_clock().cos_zenith(tt); }, x.time_s - 3600.0,
                                        x.time_s + 3600.0, model.solar_clock().cos_zenith(x.time_s - 3600.0),
                                        model.solar_clock().cos_zenith(x.time_s + 3600.0), 1e-3);
      if (x.altitude_m > 10000.0) EXPECT_GT(x.sunrise ? ground - x.time_s : x.time_s - ground, 600.0) << c.time_utc;
    }
    const auto json = summary_to_json(r);
    EXPECT_EQ(json.at("sun_at_release").at("elevation_deg").get<double>(), r.summary.sun_elevation_at_release_deg);
    EXPECT_EQ(json.at("sun_at_release").at("local_solar_time_h").get<double>(), r.summary.local_solar_time_at_release_h);
    ASSERT_EQ(json.at("sunsets_and_sunrises").size(), c.sunrises.size());
    EXPECT_EQ(json.at("sunsets_and_sunrises")[0].at("kind"), c.sunrises.front() ? "sunrise" : "sunset");
  }
}

TEST(Controls, ACommandAtTheBalloonsSunsetStartsWhereTheSummarysSunsetIs) {
  // The drop that holds a float through the night: at the balloon's own
  // sunset (QA = QB at its altitude, 24 minutes after the ground's for the
  // default), or a set time after it.
  const auto first = [](const SimulationResult& r, FlightEvent::Kind kind) {
    const auto e = std::find_if(r.events.begin(), r.events.end(), [&](const FlightEvent& x) { return x.kind == kind; });
    return e == r.events.end() ? nullptr : &*e;
  };
  Scenario none = default_scenario();
  const SimulationResult plain = fly(none, 8.0 * 3600.0);
  ASSERT_EQ(plain.summary.sunsets_and_sunrises.size(), 1u);
  const double sunset_s = plain.summary.sunsets_and_sunrises[0].time_s;
  for (const double delay_s : {0.0, 1800.0}) {
    Scenario s = default_scenario();
    s.controls.push_back(at_the_sun(Control::Sun::sunset, delay_s, 60.0));
    const SimulationResult r = fly(s, 8.0 * 3600.0);
    const FlightEvent* start = first(r, FlightEvent::Kind::ballast_start);
    ASSERT_NE(start, nullptr) << delay_s;
    // The flight is the same up to the sunset: the command is located in its
    // dense output (to a few ulps), the summary's crossing to 1 ms.
    ASSERT_EQ(r.summary.sunsets_and_sunrises.size(), 1u);
    EXPECT_NEAR(r.summary.sunsets_and_sunrises[0].time_s, sunset_s, 2e-3);
    EXPECT_NEAR(start->time_s, sunset_s + delay_s, 2e-3) << delay_s;
    EXPECT_NE(start->description.find(delay_s > 0.0 ? "(1800 s after the balloon's sunset)" : "(at the balloon's sunset)"),
              std::string::npos)
        << start->description;
    EXPECT_TRUE(r.summary.controls_not_done.empty());
    EXPECT_NEAR(r.summary.ballast_used_kg, 60.0, 1e-6);
    // Lighter by 60 kg for the night, it stays higher than without the drop.
    EXPECT_GT(r.summary.final_altitude_m, plain.summary.final_altitude_m + 300.0) << delay_s;
  }
  // A delay that runs past the flight's end: not done, and why.
  Scenario late = default_scenario();
  late.controls.push_back(at_the_sun(Control::Sun::sunset, 86400.0, 0.0));
  const SimulationResult r = fly(late, 8.0 * 3600.0);
  EXPECT_EQ(first(r, FlightEvent::Kind::valve_open), nullptr);
  ASSERT_EQ(r.summary.controls_not_done.size(), 1u);
  EXPECT_EQ(r.summary.controls_not_done[0].reason,
            "the flight landed at " + format_number(std::round(plain.summary.final_time_s)) + " s, before " +
                format_number(std::round(sunset_s + 86400.0)) +
                " s (86400 s after the balloon's sunset at " + format_number(std::round(sunset_s)) + " s)");
}

TEST(Controls, ANightReleaseWaitsForTheNextSunsetAndDropsAtItsSunrise) {
  // Released at 02:58 local solar time: the sun is down at release, so a
  // command at the sunset waits for the next one (none within 6 h), and one
  // at the sunrise fires at the balloon's sunrise, near 15.6 km.
  Scenario s = default_scenario();
  s.launch.time_utc = "2026-09-15T09:50:00Z";
  for (const Control::Sun sun : {Control::Sun::sunset, Control::Sun::sunrise}) s.controls.push_back(at_the_sun(sun, 0.0, 30.0));
  const SimulationResult r = fly(s, 6.0 * 3600.0);
  ASSERT_EQ(r.summary.sunsets_and_sunrises.size(), 1u);
  const FlightSummary::SunCrossing& sunrise = r.summary.sunsets_and_sunrises[0];
  EXPECT_TRUE(sunrise.sunrise);
  const auto start = std::find_if(r.events.begin(), r.events.end(),
                                  [](const FlightEvent& e) { return e.kind == FlightEvent::Kind::ballast_start; });
  ASSERT_NE(start, r.events.end());
  EXPECT_NEAR(start->time_s, sunrise.time_s, 2e-3);
  EXPECT_NEAR(start->altitude_m, sunrise.altitude_m, 1.0);
  EXPECT_EQ(std::count_if(r.events.begin(), r.events.end(),
                          [](const FlightEvent& e) { return e.kind == FlightEvent::Kind::ballast_start; }),
            1);
  ASSERT_EQ(r.summary.controls_not_done.size(), 1u);
  EXPECT_EQ(r.summary.controls_not_done[0].index, 0u);
  EXPECT_EQ(r.summary.controls_not_done[0].reason,
            "the balloon saw no sunset before the flight reached its stop time at 21600 s");
}

TEST(Controls, EveryCommandAtOneSunsetComesThere) {
  // Found writing the commands at every sunset: of two commands at the same
  // sunset only the first came, as the sun had passed the horizon for the
  // second ("the balloon saw no sunset" in the summary). Here a drop at the
  // sunset, a valve at it, and a drop 600 s later, given in that order and in
  // the reverse one.
  const auto valve = at_the_sun(Control::Sun::sunset, 0.0, 0.0);
  const auto drop = at_the_sun(Control::Sun::sunset, 0.0, 30.0);
  const auto later = at_the_sun(Control::Sun::sunset, 600.0, 40.0);
  for (const std::vector<Control>& controls : {std::vector<Control>{drop, valve, later}, std::vector<Control>{later, valve, drop}}) {
    Scenario s = default_scenario();
    s.controls = controls;
    const SimulationResult r = fly(s, 20000.0);
    ASSERT_EQ(r.summary.sunsets_and_sunrises.size(), 1u);
    const double sunset_s = r.summary.sunsets_and_sunrises[0].time_s;
    const std::vector<double> starts_s = times_of(r, {FlightEvent::Kind::ballast_start, FlightEvent::Kind::valve_open});
    ASSERT_EQ(starts_s.size(), 3u);
    EXPECT_NEAR(starts_s[0], sunset_s, 2e-3);
    EXPECT_NEAR(starts_s[1], sunset_s, 2e-3);
    EXPECT_NEAR(starts_s[2], sunset_s + 600.0, 2e-3);
    EXPECT_TRUE(r.summary.controls_not_done.empty());
    EXPECT_NEAR(r.summary.ballast_used_kg, 70.0, 1e-6);
  }
}

TEST(Controls, ACommandAtEverySunsetDropsAtEachOfTheBalloonsSunsets) {
  // A two-day flight: 75 kg at each of the balloon's sunsets holds the
  // default through its first night (its sunrise near 1.6 km; without a drop
  // it lands after 6.71 h), and the second drop is the rest of its 150 kg,
  // at the next sunset (near 10.8 km: the second day it rose only to 14 km).
  Scenario s = default_scenario();
  s.controls.push_back(at_every(Control::Sun::sunset, 75.0));
  const SimulationResult r = fly(s, 34.0 * 3600.0);
  std::vector<double> sunsets_s;
  for (const FlightSummary::SunCrossing& c : r.summary.sunsets_and_sunrises)
    if (!c.sunrise) sunsets_s.push_back(c.time_s);
  ASSERT_EQ(sunsets_s.size(), 2u);
  const std::vector<double> drops_s = times_of(r, {FlightEvent::Kind::ballast_start});
  ASSERT_EQ(drops_s.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) EXPECT_NEAR(drops_s[k], sunsets_s[k], 2e-3) << k;
  std::vector<std::string> said;
  for (const FlightEvent& e : r.events)
    if (e.kind == FlightEvent::Kind::ballast_start) said.push_back(e.description);
  EXPECT_EQ(said, (std::vector<std::string>{"drop 75 kg at 0.5 kg/s (at the balloon's 1st sunset)",
                                            "drop 75 kg at 0.5 kg/s (at the balloon's 2nd sunset)"}));
  EXPECT_NEAR(r.summary.ballast_used_kg, 150.0, 1e-6);
  EXPECT_TRUE(r.summary.controls_not_done.empty());
  EXPECT_EQ(r.summary.termination, "stop_time");
  // The same command once (every = false) drops at the first sunset alone.
  s.controls[0].every = false;
  EXPECT_EQ(times_of(fly(s, 34.0 * 3600.0), {FlightEvent::Kind::ballast_start}).size(), 1u);
  // Half a day after each sunset at most, so each one's command comes before the next sunset.
  s.controls[0].every = true;
  s.controls[0].delay_s = 50000.0;
  const InputError e = test::input_error([&] { fly(s, 3600.0); });
  EXPECT_EQ(e.where(), "controls[0].delay_s");
  EXPECT_NE(e.message().find("43200"), std::string::npos) << e.what();
  // Every time, or every altitude, means nothing.
  s.controls[0] = at_every(Control::Sun::sunset, 75.0);
  s.controls[0].at_sun = Control::Sun::none;
  s.controls[0].at_time_s = 3600.0;
  EXPECT_EQ(test::input_error([&] { fly(s, 3600.0); }).where(), "controls[0].every");
}

TEST(Controls, ACommandAtEverySunriseThatSeesNoneIsNotDoneAndSaysWhy) {
  Scenario s = default_scenario();
  s.controls.push_back(at_every(Control::Sun::sunrise, 0.0));
  const SimulationResult r = fly(s, 8.0 * 3600.0);
  ASSERT_EQ(r.summary.controls_not_done.size(), 1u);
  EXPECT_EQ(r.summary.controls_not_done[0].reason,
            "the balloon saw no sunrise before the flight landed at " + format_number(std::round(r.summary.final_time_s)) + " s");
}

TEST(Controls, ABalloonTooHeavyToRiseLandsAtRelease) {
  // Negative free lift is allowed (a fit may pass through it); the balloon
  // does not leave the ground, rather than sinking through the sounding
  // (it once reached -23 km in 8 hours). Landing is armed at release (t = 0),
  // so the flight ends in its first step; 60 s and 1 m leave room for that step.
  Scenario s = default_scenario();
  s.load.free_lift_fraction = -0.05;
  const SimulationResult r = fly(s, 8.0 * 3600.0);
  EXPECT_EQ(r.summary.termination, "landed");
  EXPECT_LT(r.summary.final_time_s, 60.0);
  EXPECT_NEAR(r.summary.final_altitude_m, s.launch.elevation_m, 1.0);
}

TEST(Integration, ARestoredFlightDependsOnTheSnapshotAlone) {
  // FINDCD's inversion restores one snapshot for every trial drag
  // coefficient: a trial must not inherit the method or the Jacobian of the
  // one flown before it. Once in the ascent: Rodas4 flies at 300 s and
  // 3000 s, Dormand-Prince at 5200 s, and a restore after the detour once
  // went on with Dormand-Prince. Once at float: ROS34PW2 keeps its Jacobian
  // across restarts, and a restore once kept the detour's.
  for (const auto& [snap_s, until_s, detour_s] : {std::tuple{300.0, 3000.0, 5200.0}, std::tuple{8000.0, 8300.0, 8650.0}}) {
    const FlightModel model(default_scenario());
    SimulationOptions o;
    o.stop_time_s = 10800.0;
    o.record = false;
    FlightRun run(model, o);
    run.advance_to(snap_s);
    const auto snapshot = run.snapshot();
    run.advance_to(detour_s);
    run.restore(*snapshot);
    run.advance_to(until_s);
    const StateVector after_detour = run.state();
    run.restore(*snapshot);
    run.advance_to(until_s);
    EXPECT_EQ(run.state(), after_detour) << "restored at " << snap_s << " s";
  }
}

TEST(Integration, ARestoredFlightKeepsTheSunAndTheStallOfItsSnapshot) {
  // What the summary gathers as it flies comes back with the snapshot: the
  // sun's last height, for the balloon's sunsets and sunrises and the
  // commands at them, and a ceiling that may yet be a stall. A restore after
  // a detour past the crossing once lost the sunset (the sun's height was
  // the detour's).
  Scenario day = default_scenario();
  day.controls.push_back(at_the_sun(Control::Sun::sunset, 600.0, 40.0));
  // And how often a command at every sunset has been carried out.
  day.controls.push_back(at_every(Control::Sun::sunset, 30.0));
  Scenario night = default_scenario();
  night.launch.time_utc = "2026-09-15T09:50:00Z";
  struct Case {
    const Scenario* scenario;
    double snap_s, detour_s, stop_s;
  };
  // The day's sunset at 17001 s; the night's stall near 5061 s, its sunrise at
  // 9277 s and its fill at 15803 s.
  for (const Case& c : {Case{&day, 15000.0, 18500.0, 20000.0}, Case{&night, 7000.0, 16500.0, 18000.0}}) {
    const FlightModel model(*c.scenario);
    SimulationOptions o;
    o.stop_time_s = c.stop_s;
    o.record = false;
    const SimulationResult straight = simulate(model, o);
    FlightRun run(model, o);
    run.advance_to(c.snap_s);
    const auto snapshot = run.snapshot();
    run.advance_to(c.detour_s);
    run.restore(*snapshot);
    const SimulationResult restored = run.finish();
    ASSERT_EQ(restored.summary.sunsets_and_sunrises.size(), straight.summary.sunsets_and_sunrises.size()) << c.snap_s;
    for (std::size_t k = 0; k < straight.summary.sunsets_and_sunrises.size(); ++k)
      EXPECT_NEAR(restored.summary.sunsets_and_sunrises[k].time_s, straight.summary.sunsets_and_sunrises[k].time_s, 2e-3);
    ASSERT_TRUE(restored.summary.float_altitude_m && straight.summary.float_altitude_m);
    EXPECT_NEAR(*restored.summary.float_altitude_m, *straight.summary.float_altitude_m, 1.0) << c.snap_s;
    EXPECT_NEAR(restored.summary.min_ascent_rate_mps, straight.summary.min_ascent_rate_mps, 1e-3) << c.snap_s;
    EXPECT_NEAR(restored.summary.ballast_used_kg, straight.summary.ballast_used_kg, 1e-9) << c.snap_s;
    ASSERT_EQ(restored.events.size(), straight.events.size()) << c.snap_s;
    for (std::size_t k = 0; k < straight.events.size(); ++k)
      EXPECT_EQ(restored.events[k].description, straight.events[k].description) << c.snap_s;
  }
}

TEST(Integration, VentedPlusRemainingGasEqualsTheInitialGas) {
  // Gas leaves through the ducts at float and through the apex valve.
  Scenario s = oracle_case_a();
  Control valve;
  valve.kind = Control::Kind::valve;
  valve.at_time_s = 8000.0;
  valve.duration_s = 300.0;
  s.controls.push_back(valve);
  const FlightModel model(s);
  SimulationOptions o;
  o.sample_interval_s = 30.0;
  const SimulationResult r = simulate(model, o);
  const double initial = model.initial_gas_mass_kg();
  const auto& gas = r.trajectory.column(Channel::gas_mass_kg);
  const auto& vented = r.trajectory.column(Channel::vented_gas_kg);
  for (std::size_t i = 0; i < gas.size(); ++i) EXPECT_NEAR((gas[i] + vented[i]) / initial, 1.0, 1e-9);
  EXPECT_GT(vented.back(), 1.0);  // kg: the ducts and the valve really vented
}

TEST(Integration, HeatTermsCloseTheFilmAndGasEnergyEquations) {
  // Eq. (4): CF*WE*D[Tf] = Q1+Q2+Q3+Q4-Q5+Q6+Q7 and Eq. (6): Wg*(CV+RG)*D[Tg] =
  // -Q1-Q7+Q8+Q9-Q10+Q11 - SW*V*v, checked at states along a daytime flight
  // with gas absorption (all eleven terms non-zero).
  Scenario s = read_fly_file(test::fixture_path("oracle/day.fly"));
  apply_rfv_file(s, test::fixture_path("oracle/cd_frv.rfv"));
  s.model.heat.gas_absorption = true;
  s.model.readings.seed_hydrostatics = true;
  const FlightModel model(s);
  SimulationOptions o;
  o.sample_interval_s = 500.0;
  o.stop_time_s = 5500.0;  // still slack
  const SimulationResult r = simulate(model, o);
  const Trajectory& tr = r.trajectory;
  const ModelSpec& m = model.scenario().model;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    if (tr.column(Channel::time_s)[i] < 60.0) continue;  // moving: forced convection, every Q non-zero
    StateVector y;
    y[kVelocity] = tr.column(Channel::velocity_mps)[i];
    y[kSuspendedMass] = model.payload_mass_kg() + tr.column(Channel::ballast_kg)[i];
    y[kAltitude] = tr.column(Channel::altitude_m)[i];
    y[kFilmTemperature] = tr.column(Channel::film_temperature_K)[i];
    y[kGasMass] = tr.column(Channel::gas_mass_kg)[i];
    y[kGasTemperature] = tr.column(Channel::gas_temperature_K)[i];
    y[kVolume] = tr.column(Channel::volume_m3)[i];
    y[kOverpressure] = tr.column(Channel::overpressure_Pa)[i];
    y[kVentedGas] = tr.column(Channel::vented_gas_kg)[i];
    FlightMode mode;
    mode.launched = true;
    Diagnostics d{};
    StateVector dy;
    model.derivatives(tr.column(Channel::time_s)[i], y, mode, dy, &d);
    const auto& q = d.heat.q;
    double magnitude = 0.0;
    for (double qi : q) {
      EXPECT_NE(qi, 0.0);
      magnitude += std::abs(qi);
    }
    const double film = q[0] + q[1] + q[2] + q[3] - q[4] + q[5] + q[6];
    EXPECT_NEAR(m.film.specific_heat_JpkgK * d.envelope.film_mass_kg * dy[kFilmTemperature], film, 1e-12 * magnitude);
    const double gas = -q[0] - q[6] + q[7] + q[8] - q[9] + q[10] -
                       d.air.density_kgpm3 * units::standard_gravity_mps2 * y[kVolume] * y[kVelocity];
    EXPECT_NEAR(y[kGasMass] * (m.gas.cv_JpkgK + m.gas.gas_constant_JpkgK) * dy[kGasTemperature], gas,
                1e-12 * (magnitude + std::abs(gas)));
  }
}

TEST(Controls, BallastDropPoursTheGivenMassAtTheGivenRate) {
  Scenario s = oracle_case_a();
  Control drop;
  drop.kind = Control::Kind::ballast;
  drop.at_altitude_m = 20000.0;
  drop.mass_kg = 30.0;
  drop.rate_kgps = 0.5;
  s.controls.push_back(drop);
  const SimulationResult r = simulate(FlightModel(s), {});
  const auto start = std::find_if(r.events.begin(), r.events.end(),
                                  [](const FlightEvent& e) { return e.kind == FlightEvent::Kind::ballast_start; });
  const auto end = std::find_if(r.events.begin(), r.events.end(),
                                [](const FlightEvent& e) { return e.kind == FlightEvent::Kind::ballast_end; });
  ASSERT_NE(start, r.events.end());
  ASSERT_NE(end, r.events.end());
  EXPECT_NEAR(start->altitude_m, 20000.0, 0.01);
  EXPECT_NEAR(end->time_s - start->time_s, 60.0, 1e-6);  // 30 kg at 0.5 kg/s
  EXPECT_NEAR(r.summary.ballast_used_kg, 30.0, 1e-6);
  // Dropping ballast makes the flight faster than case (a): compare the fill time.
  const SimulationResult plain = simulate(FlightModel(oracle_case_a()), {});
  EXPECT_LT(*r.summary.time_to_float_s, *plain.summary.time_to_float_s - 30.0);
}

// A command on the way down through 25 km waits for the descent after sunset;
// it once fired on the pad, where the balloon is below 25 km too.
TEST(Controls, ACommandOnTheWayDownWaitsUntilTheBalloonComesDownThroughItsAltitude) {
  Scenario s = default_scenario();
  Control drop;
  drop.kind = Control::Kind::ballast;
  drop.at_altitude_m = 25000.0;
  drop.when_descending = true;
  drop.mass_kg = 100.0;
  drop.rate_kgps = 0.5;
  s.controls.push_back(drop);
  Control valve;
  valve.kind = Control::Kind::valve;
  valve.at_altitude_m = 31000.0;
  valve.when_descending = true;
  valve.duration_s = 60.0;
  s.controls.push_back(valve);
  SimulationOptions o;
  o.stop_time_s = 30000.0;
  o.record = false;
  const SimulationResult r = simulate(FlightModel(s), o);
  const auto first = [&](FlightEvent::Kind kind) {
    return std::find_if(r.events.begin(), r.events.end(), [&](const FlightEvent& e) { return e.kind == kind; });
  };
  const auto ballast = first(FlightEvent::Kind::ballast_start);
  const auto valve_open = first(FlightEvent::Kind::valve_open);
  ASSERT_NE(ballast, r.events.end());
  ASSERT_NE(valve_open, r.events.end());
  ASSERT_TRUE(r.summary.time_to_float_s.has_value());
  // Measured: the valve at 14,536 s as the float sinks through 31 km after
  // sunset, the ballast at 16,717 s further down.
  EXPECT_GT(valve_open->time_s, *r.summary.time_to_float_s);
  EXPECT_GT(ballast->time_s, valve_open->time_s);
  EXPECT_NEAR(valve_open->altitude_m, 31000.0, 0.01);
  EXPECT_NEAR(ballast->altitude_m, 25000.0, 0.01);
  EXPECT_NEAR(r.summary.ballast_used_kg, 100.0, 1e-6);
  EXPECT_EQ(valve_open->open_s, 60.0);
  EXPECT_FALSE(valve_open->drop_kg);
  EXPECT_EQ(ballast->drop_kg, 100.0);
}

TEST(Controls, ABallastRateOutsideZeroTo1000KgPerSecondIsAnInputError) {
  // A negative rate was taken as the load's without a word; 1e30 kg/s ended
  // in "the integrator's step fell below 1e-07 s", which named no field.
  for (const double rate : {-1.0, 1e30}) {
    Scenario s = default_scenario();
    Control drop;
    drop.kind = Control::Kind::ballast;
    drop.at_time_s = 3600.0;
    drop.mass_kg = 50.0;
    drop.rate_kgps = rate;
    s.controls.push_back(drop);
    const InputError e = test::input_error([&] { simulate(FlightModel(s), {}); });
    EXPECT_EQ(e.where(), "controls[0].rate_kgps") << rate;
  }
}

// Found by QA: a 1000 kg drop with 150 kg on board was flown as a 150 kg drop
// without a word. One drop may ask for no more than the ballast; two that
// together ask for more drop what is left, and the event says so.
TEST(Controls, ADropOfMoreThanTheBallastIsRefusedAndWhatIsLeftIsSaid) {
  Scenario s = default_scenario();
  Control drop;
  drop.kind = Control::Kind::ballast;
  drop.at_time_s = 3600.0;
  drop.mass_kg = s.load.ballast_mass_kg + 1.0;
  s.controls.push_back(drop);
  const InputError e = test::input_error([&] { simulate(FlightModel(s), {}); });
  EXPECT_EQ(e.where(), "controls[0].mass_kg");
  EXPECT_NE(std::string(e.what()).find("must be at most the ballast on board"), std::string::npos) << e.what();
  s.controls[0].mass_kg = 0.75 * s.load.ballast_mass_kg;
  drop.at_time_s = 7200.0;
  drop.mass_kg = 0.75 * s.load.ballast_mass_kg;
  s.controls.push_back(drop);
  SimulationOptions o;
  o.stop_time_s = 10800.0;
  o.record = false;
  SimulationResult r;
  // The events' amounts are what each drop lets go, for a reader that does not parse the words.
  std::vector<double> dropped_kg;
  const auto drops_of = [&](const Scenario& flown) {
    r = simulate(FlightModel(flown), o);
    std::vector<std::string> drops;
    dropped_kg.clear();
    for (const FlightEvent& ev : r.events)
      if (ev.kind == FlightEvent::Kind::ballast_start) {
        drops.push_back(ev.description);
        dropped_kg.push_back(ev.drop_kg.value_or(-1.0));
        EXPECT_EQ(ev.drop_rate_kgps, s.load.ballast_rate_kgps);
        EXPECT_FALSE(ev.open_s);
      }
    return drops;
  };
  const std::vector<std::string> drops = drops_of(s);
  ASSERT_EQ(drops.size(), 2u);
  ASSERT_EQ(dropped_kg.size(), 2u);
  EXPECT_EQ(dropped_kg[0], 0.75 * s.load.ballast_mass_kg);
  EXPECT_NEAR(dropped_kg[1], 0.25 * s.load.ballast_mass_kg, 1e-6);
  EXPECT_EQ(drops[0].find("left"), std::string::npos) << drops[0];
  EXPECT_NE(drops[1].find("(only " + format_number(0.25 * s.load.ballast_mass_kg) + " kg left: all of it)"),
            std::string::npos) << drops[1];
  EXPECT_NEAR(r.summary.ballast_used_kg, s.load.ballast_mass_kg, 1e-6);
  // A third drop finds none (QA: "only 9.99989e-10 kg left: all of it").
  drop.at_time_s = 9000.0;
  drop.mass_kg = 10.0;
  s.controls.push_back(drop);
  const std::vector<std::string> after = drops_of(s);
  ASSERT_EQ(after.size(), 3u);
  EXPECT_NE(after[2].find("(no ballast left)"), std::string::npos) << after[2];
  EXPECT_EQ(dropped_kg[2], 0.0);
}

// Found by QA: 100 kg at 0.5 kg/s from 1000 s and 100 kg more at 1100 s,
// of 150 kg on board, ended at 1303.85 s, not at 1300 s: the rate was cut
// at the payload inside the step that emptied the hopper. And two drops at
// once pour at the faster rate, which the second's event now says.
TEST(Controls, TheLastOfTheBallastRunsOutWhenItsRateSaysAndDropsUnderWayPourTogether) {
  Scenario s = default_scenario();
  ASSERT_EQ(s.load.ballast_mass_kg, 150.0);
  Control drop;
  drop.kind = Control::Kind::ballast;
  drop.rate_kgps = 0.5;
  drop.mass_kg = 100.0;
  drop.at_time_s = 1000.0;
  s.controls = {drop, drop};
  s.controls[1].at_time_s = 1100.0;
  SimulationOptions o;
  o.stop_time_s = 2000.0;
  o.sample_interval_s = 0.5;
  const auto events_of = [&](const Scenario& flown, FlightEvent::Kind kind) {
    const SimulationResult r = simulate(FlightModel(flown), o);
    std::vector<FlightEvent> found;
    for (const FlightEvent& e : r.events)
      if (e.kind == kind) found.push_back(e);
    return std::make_pair(found, r);
  };
  const auto [ends, r] = events_of(s, FlightEvent::Kind::ballast_end);
  ASSERT_EQ(ends.size(), 1u);
  EXPECT_NEAR(ends[0].time_s, 1300.0, 1e-6);  // 150 kg at 0.5 kg/s from 1000 s
  EXPECT_NEAR(r.summary.ballast_used_kg, 150.0, 1e-9);
  // At 1299.5 s, 0.25 kg is left: the rate held to the end.
  const std::vector<double>& t = r.trajectory.column(Channel::time_s);
  const auto row = std::find(t.begin(), t.end(), 1299.5) - t.begin();
  ASSERT_LT(static_cast<std::size_t>(row), t.size());
  EXPECT_NEAR(r.trajectory.column(Channel::ballast_kg)[static_cast<std::size_t>(row)], 0.25, 1e-6);
  // 30 kg at 0.5 kg/s and 20 kg at 1 kg/s, both at 1000 s: 50 kg at 1 kg/s.
  s.controls = {drop, drop};
  s.controls[0].mass_kg = 30.0;
  s.controls[1].mass_kg = 20.0;
  s.controls[1].rate_kgps = 1.0;
  s.controls[0].at_time_s = s.controls[1].at_time_s = 1000.0;
  const auto [starts, together] = events_of(s, FlightEvent::Kind::ballast_start);
  ASSERT_EQ(starts.size(), 2u);
  EXPECT_EQ(starts[0].description, "drop 30 kg at 0.5 kg/s");
  EXPECT_EQ(starts[1].description, "drop 20 kg at 1 kg/s (with the drop under way, 50 kg in all at 1 kg/s)");
  const auto end = std::find_if(together.events.begin(), together.events.end(),
                                [](const FlightEvent& e) { return e.kind == FlightEvent::Kind::ballast_end; });
  ASSERT_NE(end, together.events.end());
  EXPECT_NEAR(end->time_s, 1050.0, 1e-6);
}

// An altitude command at -1e9 m and a valve open for 1e300 s were accepted.
TEST(Controls, AltitudesAndDurationsOutsideAFlightAreInputErrors) {
  Scenario s = default_scenario();
  Control valve;
  valve.kind = Control::Kind::valve;
  valve.at_altitude_m = -1e9;
  valve.duration_s = 60.0;
  s.controls = {valve};
  EXPECT_EQ(test::input_error([&] { simulate(FlightModel(s), {}); }).where(), "controls[0].at_altitude_m");
  s.controls[0].at_altitude_m = 30000.0;
  s.controls[0].duration_s = 1e300;
  EXPECT_EQ(test::input_error([&] { simulate(FlightModel(s), {}); }).where(), "controls[0].duration_s");
}

TEST(Controls, ValveOpensForItsDurationAndVents) {
  Scenario s = oracle_case_a();
  Control valve;
  valve.kind = Control::Kind::valve;
  valve.at_time_s = 7000.0;
  valve.duration_s = 900.0;
  s.controls.push_back(valve);
  const SimulationResult with_valve = simulate(FlightModel(s), {});
  const SimulationResult without = simulate(FlightModel(oracle_case_a()), {});
  const auto close = std::find_if(with_valve.events.begin(), with_valve.events.end(),
                                  [](const FlightEvent& e) { return e.kind == FlightEvent::Kind::valve_close; });
  ASSERT_NE(close, with_valve.events.end());
  EXPECT_DOUBLE_EQ(close->time_s, 7900.0);
  EXPECT_GT(with_valve.summary.gas_vented_kg, without.summary.gas_vented_kg + 0.05);
}

// A steady leak (an effect the seed lacks, added through the perturbation hook).
class Leak : public Perturbation {
 public:
  double gas_loss_kgps(const PerturbationContext& c) const override { return c.launched ? 0.01 : 0.0; }
};

TEST(Controls, ALeakingBalloonComesDownAndTheFlightEndsOnLanding) {
  Scenario s = oracle_case_a();
  s.integration.stop_time_s = 40000.0;
  FlightModel model(s);
  model.add_perturbation(std::make_shared<Leak>());
  const SimulationResult r = simulate(model, {});
  EXPECT_EQ(r.summary.termination, "landed");
  EXPECT_NEAR(r.summary.final_altitude_m, s.launch.elevation_m, 0.01);
  EXPECT_GT(r.summary.max_altitude_m, 10000.0);
  // Its last row is the landing, and the gas it holds there is the summary's.
  const Trajectory& t = r.trajectory;
  EXPECT_EQ(t.column(Channel::time_s).back(), r.summary.final_time_s);
  EXPECT_NEAR(t.column(Channel::altitude_m).back(), s.launch.elevation_m, 0.01);
  EXPECT_EQ(t.column(Channel::vented_gas_kg).back(), r.summary.gas_vented_kg);
}

// QA (random controls): a 4,800 m3 balloon whose valve opens at 6 km for
// 41 min. It stops climbing, falls, and the valve empties the envelope
// before it reaches the ground: the flight ended with "the flight state
// became unphysical at t = 2960 s, altitude 2411 m" (the gas mass below
// zero) instead of saying that the gas ran out.
TEST(Controls, AValveLeftOpenUntilTheGasRunsOutEndsTheFlightThere) {
  Scenario s = default_scenario();
  s.balloon.max_volume_m3 = 4831.0;
  s.balloon.film_thickness_m = s.balloon.cap_thickness_m = 9.08e-6;
  s.balloon.duct_area_m2 = 3.9;
  s.load.payload_mass_kg = 32.65;
  s.load.ballast_mass_kg = 2.51;
  s.load.free_lift_fraction = 0.0342;
  s.launch.latitude_deg = -10.6;
  s.launch.longitude_deg = 65.2;
  Control valve;
  valve.kind = Control::Kind::valve;
  valve.at_altitude_m = 6055.0;
  valve.duration_s = 2458.0;
  s.controls.push_back(valve);
  SimulationOptions o;
  o.stop_time_s = 28800.0;
  o.sample_interval_s = 10.0;
  const SimulationResult r = simulate(FlightModel(s), o);
  EXPECT_EQ(r.summary.termination, "gas_exhausted");
  ASSERT_FALSE(r.events.empty());
  EXPECT_EQ(r.events.back().kind, FlightEvent::Kind::gas_exhausted);
  EXPECT_EQ(r.events.back().time_s, r.summary.final_time_s);
  // It ends with 1 % of its gas, falling, above the ground and before the valve shuts.
  const double initial_kg = r.summary.initial_gas_mass_kg;
  EXPECT_NEAR(r.summary.gas_vented_kg, 0.99 * initial_kg, 1e-6 * initial_kg);
  EXPECT_GT(r.summary.final_altitude_m, s.launch.elevation_m + 500.0);
  EXPECT_LT(r.summary.final_time_s, 2515.0 + 2458.0);
  const auto& velocity = r.trajectory.column(Channel::velocity_mps);
  ASSERT_FALSE(velocity.empty());
  EXPECT_LT(velocity.back(), -10.0);
  // A record that goes on meets it on the ground, fallen, not where its gas ran out.
  MeasuredFlight m;
  for (int i = 0; i <= 80; ++i) {
    m.time_s.push_back(60.0 * i);
    m.altitude_m.push_back(s.launch.elevation_m);
  }
  const Comparison c = compare_flight(FlightModel(s), m);
  EXPECT_EQ(c.model_altitude_m.back(), s.launch.elevation_m);
}

// Random commands on random balloons: ballast drops and valve openings at
// times or at altitudes passed going up or down, of any size, with flights
// of 8 h or 2 days anywhere on Earth. Before the flight ended where its gas
// ran out, 12 of 3,000 such flights failed (the gas mass below zero, or the
// step below 1e-7 s as the envelope emptied); all were valves left open on
// balloons of 3,000 to 18,000 m3.
TEST(Controls, RandomCommandsOnRandomBalloonsFlyWithoutAModelError) {
  std::mt19937_64 bits(20261214);
  const auto uniform = [&] { return static_cast<double>(bits() >> 11) * 0x1.0p-53; };
  const auto log_uniform = [&](double lo, double hi) { return std::exp(std::log(lo) + uniform() * std::log(hi / lo)); };
  int flown = 0, out_of_gas = 0;
  for (int k = 0; k < 600; ++k) {
    Scenario s = default_scenario();
    // Half of them small, where a valve opening empties the envelope soonest.
    s.balloon.max_volume_m3 = uniform() < 0.5 ? log_uniform(3000.0, 20000.0) : log_uniform(20000.0, 1.2e6);
    s.balloon.film_thickness_m = s.balloon.cap_thickness_m = (8.0 + uniform() * 30.0) * 1e-6;
    s.balloon.duct_area_m2 = uniform() * 5.0;
    s.load.payload_mass_kg = log_uniform(20.0, 4000.0);
    s.load.free_lift_fraction = 0.01 + uniform() * 0.6;
    s.load.ballast_mass_kg = uniform() * 0.4 * s.load.payload_mass_kg;
    if (uniform() < 0.5) s.load.ballast_rate_kgps = 0.01 + uniform() * 2.0;
    s.launch.longitude_deg = -180.0 + 360.0 * uniform();
    s.launch.latitude_deg = -70.0 + 140.0 * uniform();
    const int commands = static_cast<int>(uniform() * 8.0);
    for (int c = 0; c < commands; ++c) {
      Control command;
      command.kind = uniform() < 0.5 ? Control::Kind::ballast : Control::Kind::valve;
      if (uniform() < 0.5) {
        command.at_time_s = uniform() * 86400.0;
      } else {
        command.at_altitude_m = 1500.0 + uniform() * 39000.0;
        command.when_descending = uniform() < 0.5;
      }
      if (command.kind == Control::Kind::ballast) {
        command.mass_kg = uniform() * s.load.ballast_mass_kg;
        if (uniform() < 0.3) command.rate_kgps = 0.01 + uniform() * 5.0;
      } else {
        command.duration_s = 1.0 + uniform() * 3600.0;
      }
      s.controls.push_back(command);
    }
    SCOPED_TRACE("flight " + std::to_string(k) + ": " + format_number(s.balloon.max_volume_m3) + " m3, payload " +
                 format_number(s.load.payload_mass_kg) + " kg, " + std::to_string(commands) + " commands");
    try {
      const SimulationResult r = fly(s, uniform() < 0.5 ? 28800.0 : 172800.0);
      out_of_gas += r.summary.termination == "gas_exhausted";
      ++flown;
    } catch (const InputError&) {
      // A free lift that fills the balloon on the ground, a sigma beyond UPSON's fits.
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_GT(flown, 400);
  EXPECT_GT(out_of_gas, 0);  // 13 of 580
}

// QA: a drop at 40 km on a balloon that floats at 32 km, or one after the
// landing, ran as if it had happened, without a word.
TEST(Controls, ControlsTheFlightNeverReachesAreReported) {
  Scenario s = default_scenario();
  s.integration.stop_time_s = 86400.0;
  const auto drop = [](std::optional<double> t, std::optional<double> z, bool descending) {
    Control c;
    c.at_time_s = t, c.at_altitude_m = z, c.when_descending = descending, c.mass_kg = 10.0;
    return c;
  };
  s.controls = {drop(std::nullopt, 40000.0, false), drop(80000.0, std::nullopt, false),
                drop(std::nullopt, 20000.0, true), drop(std::nullopt, 35000.0, true)};
  const SimulationResult r = simulate(FlightModel(s), {});
  ASSERT_EQ(r.summary.termination, "landed");
  ASSERT_EQ(r.summary.controls_not_done.size(), 3u);
  EXPECT_EQ(r.summary.controls_not_done[0].index, 0u);
  EXPECT_NE(r.summary.controls_not_done[0].reason.find("never rose through 40000 m (highest 32"), std::string::npos)
      << r.summary.controls_not_done[0].reason;
  EXPECT_EQ(r.summary.controls_not_done[1].index, 1u);
  EXPECT_NE(r.summary.controls_not_done[1].reason.find("the flight landed at "), std::string::npos);
  EXPECT_NE(r.summary.controls_not_done[1].reason.find(", before 80000 s"), std::string::npos);
  EXPECT_EQ(r.summary.controls_not_done[2].index, 3u);  // the drop at 20 km on the way down happened
  EXPECT_NE(r.summary.controls_not_done[2].reason.find("never rose above 35000 m to come down through it"),
            std::string::npos);
}

// A drop the effect ballast_drop adds is not one of the scenario's controls:
// not done, it says which effect it came from (the page named it "Control 1"
// of a scenario with none); done, its event does.
TEST(Controls, AnEffectsControlNotDoneNamesTheEffect) {
  Scenario s = default_scenario();
  s.integration.stop_time_s = 3600.0;
  s.model.effects.push_back({"ballast_drop", {{"drop_mass_kg", 20.0}, {"drop_time_s", 3500.0}}});
  const SimulationResult done = simulate(FlightModel(s), {});
  EXPECT_TRUE(done.summary.controls_not_done.empty());
  // Its event says so too, for the flight's timeline.
  const auto drop = std::find_if(done.events.begin(), done.events.end(),
                                 [](const FlightEvent& e) { return e.kind == FlightEvent::Kind::ballast_start; });
  ASSERT_NE(drop, done.events.end());
  EXPECT_NE(drop->description.find("drop 20 kg at 0.5 kg/s (the ballast_drop effect)"), std::string::npos) << drop->description;
  s.integration.stop_time_s = 3000.0;
  const SimulationResult r = simulate(FlightModel(s), {});
  ASSERT_EQ(r.summary.controls_not_done.size(), 1u);
  EXPECT_EQ(r.summary.controls_not_done[0].effect, "ballast_drop");
  EXPECT_NE(r.summary.controls_not_done[0].reason.find(", before 3500 s"), std::string::npos);
}

TEST(Controls, StopAltitudeEndsTheFlightThere) {
  Scenario s = oracle_case_a();
  s.integration.stop_altitude_m = 15000.0;
  const SimulationResult r = simulate(FlightModel(s), {});
  EXPECT_EQ(r.summary.termination, "stop_altitude");
  EXPECT_NEAR(r.summary.final_altitude_m, 15000.0, 0.01);
  // The trajectory ends where the flight does, as at the stop time (QA: its
  // last row was the grid's before, 50 s and 190 m short of 20 km).
  {
    const Trajectory& t = r.trajectory;
    ASSERT_GT(t.size(), 0u);
    EXPECT_EQ(t.column(Channel::time_s).back(), r.summary.final_time_s);
    EXPECT_EQ(t.column(Channel::altitude_m).back(), r.summary.final_altitude_m);
  }
  // At or below the launch it would stop the flight at release: refused,
  // by its field (QA: 500 m for a launch at 1260 m ended at 0 s unsaid).
  s.integration.stop_altitude_m = s.launch.elevation_m - 100.0;
  const InputError e = test::input_error([&] { simulate(FlightModel(s), {}); });
  EXPECT_EQ(e.where(), "integration.stop_altitude_m");
  EXPECT_NE(std::string(e.what()).find("must be above the launch elevation"), std::string::npos) << e.what();
  // Beyond 100 km: the allowed range starts above the launch, not at it.
  s.integration.stop_altitude_m = 1e30;
  const InputError high = test::input_error([&] { simulate(FlightModel(s), {}); });
  EXPECT_EQ(std::string(high.what()), "integration.stop_altitude_m: must be above the launch elevation (" +
                                          format_number(s.launch.elevation_m) + " m) and at most 100000 m (got 1e+30 m)");
}

}  // namespace
}  // namespace ascent
