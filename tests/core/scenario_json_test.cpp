// The scenario document: round trips of the built-in scenario and of a
// converted deck, strict reading (unknown keys, wrong types, missing fields,
// versions) with errors that name the field path, range checks made when a
// FlightModel is built, and the two model presets.
#include "ascent/scenario_json.hpp"

#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "ascent/deck_io.hpp"
#include "ascent/dynamics.hpp"
#include "ascent/error.hpp"
#include "ascent/simulation.hpp"
#include "ascent/text_file.hpp"
#include "core/oracle_units.hpp"

namespace ascent {
namespace {

using namespace ascent::test;
using nlohmann::json;

void expect_same_correlation(const NusseltCorrelation& a, const NusseltCorrelation& b, const char* what) {
  EXPECT_EQ(a.name, b.name) << what;
  ASSERT_EQ(a.pieces.size(), b.pieces.size()) << what;
  for (std::size_t i = 0; i < a.pieces.size(); ++i) {
    EXPECT_EQ(a.pieces[i].upper_limit, b.pieces[i].upper_limit) << what;
    EXPECT_EQ(a.pieces[i].a, b.pieces[i].a) << what;
    EXPECT_EQ(a.pieces[i].b, b.pieces[i].b) << what;
    EXPECT_EQ(a.pieces[i].c, b.pieces[i].c) << what;
    EXPECT_EQ(a.pieces[i].d, b.pieces[i].d) << what;
  }
}

void expect_same_model(const ModelSpec& a, const ModelSpec& b) {
  EXPECT_EQ(a.preset, b.preset);
  EXPECT_EQ(a.gas.viscosity_coefficient, b.gas.viscosity_coefficient);
  EXPECT_EQ(a.gas.viscosity_exponent, b.gas.viscosity_exponent);
  EXPECT_EQ(a.gas.conductivity_factor_JpkgK, b.gas.conductivity_factor_JpkgK);
  EXPECT_EQ(a.gas.cv_JpkgK, b.gas.cv_JpkgK);
  EXPECT_EQ(a.gas.gas_constant_JpkgK, b.gas.gas_constant_JpkgK);
  EXPECT_EQ(a.gas.prandtl_number, b.gas.prandtl_number);
  EXPECT_EQ(a.film.specific_heat_JpkgK, b.film.specific_heat_JpkgK);
  EXPECT_EQ(a.film.density_kgpm3, b.film.density_kgpm3);
  EXPECT_EQ(a.film.solar_absorptivity, b.film.solar_absorptivity);
  EXPECT_EQ(a.film.solar_reflectivity, b.film.solar_reflectivity);
  EXPECT_EQ(a.film.solar_transmissivity, b.film.solar_transmissivity);
  EXPECT_EQ(a.film.ir_absorptivity, b.film.ir_absorptivity);
  EXPECT_EQ(a.film.ir_emissivity, b.film.ir_emissivity);
  EXPECT_EQ(a.film.ir_reflectivity, b.film.ir_reflectivity);
  EXPECT_EQ(a.film.ir_transmissivity, b.film.ir_transmissivity);
  EXPECT_EQ(a.film.gas_solar_absorptivity, b.film.gas_solar_absorptivity);
  EXPECT_EQ(a.heat.correction, b.heat.correction);
  EXPECT_EQ(a.heat.gas_film_nusselt_factor, b.heat.gas_film_nusselt_factor);
  EXPECT_EQ(a.heat.film_air_free_nusselt_factor, b.heat.film_air_free_nusselt_factor);
  EXPECT_EQ(a.heat.film_air_forced_nusselt_factor, b.heat.film_air_forced_nusselt_factor);
  expect_same_correlation(a.heat.gas_film, b.heat.gas_film, "gas_film");
  expect_same_correlation(a.heat.film_air_free, b.heat.film_air_free, "film_air_free");
  expect_same_correlation(a.heat.film_air_forced, b.heat.film_air_forced, "film_air_forced");
  EXPECT_EQ(a.heat.air_prandtl_number, b.heat.air_prandtl_number);
  EXPECT_EQ(a.heat.effective_zero_velocity_mps, b.heat.effective_zero_velocity_mps);
  EXPECT_EQ(a.heat.gas_absorption, b.heat.gas_absorption);
  EXPECT_EQ(a.heat.seed_gas_emissivity, b.heat.seed_gas_emissivity);
  EXPECT_EQ(a.drag.kind, b.drag.kind);
  EXPECT_EQ(a.drag.constant_coefficient, b.drag.constant_coefficient);
  EXPECT_EQ(a.drag.title, b.drag.title);
  ASSERT_EQ(a.drag.terms.size(), b.drag.terms.size());
  for (std::size_t i = 0; i < a.drag.terms.size(); ++i) {
    EXPECT_EQ(a.drag.terms[i].coefficient, b.drag.terms[i].coefficient);
    EXPECT_EQ(a.drag.terms[i].reynolds_exponent, b.drag.terms[i].reynolds_exponent);
    EXPECT_EQ(a.drag.terms[i].froude_exponent, b.drag.terms[i].froude_exponent);
    EXPECT_EQ(a.drag.terms[i].fractional_volume_exponent, b.drag.terms[i].fractional_volume_exponent);
  }
  EXPECT_EQ(a.added_mass_coefficient, b.added_mass_coefficient);
  EXPECT_EQ(a.solar_radiation_factor, b.solar_radiation_factor);
  EXPECT_EQ(a.readings.venting_heats_gas, b.readings.venting_heats_gas);
  EXPECT_EQ(a.readings.reflected_solar_at_night, b.readings.reflected_solar_at_night);
  EXPECT_EQ(a.readings.air_mass_from_launch_site, b.readings.air_mass_from_launch_site);
  EXPECT_EQ(a.readings.seed_hydrostatics, b.readings.seed_hydrostatics);
  EXPECT_EQ(a.whole_envelope_film_fraction, b.whole_envelope_film_fraction);
  ASSERT_EQ(a.effects.size(), b.effects.size());
  for (std::size_t i = 0; i < a.effects.size(); ++i) {
    EXPECT_EQ(a.effects[i].id, b.effects[i].id);
    EXPECT_EQ(a.effects[i].params, b.effects[i].params);
  }
}

// Every field of a Scenario (tropopause optional: see the skipped test below).
void expect_same_scenario(const Scenario& a, const Scenario& b, bool compare_tropopause = true) {
  EXPECT_EQ(a.title, b.title);
  EXPECT_EQ(a.balloon.max_volume_m3, b.balloon.max_volume_m3);
  EXPECT_EQ(a.balloon.gore_length_m, b.balloon.gore_length_m);
  EXPECT_EQ(a.balloon.design_sigma, b.balloon.design_sigma);
  EXPECT_EQ(a.balloon.cap_length_m, b.balloon.cap_length_m);
  EXPECT_EQ(a.balloon.cap_thickness_m, b.balloon.cap_thickness_m);
  EXPECT_EQ(a.balloon.film_thickness_m, b.balloon.film_thickness_m);
  EXPECT_EQ(a.balloon.balloon_mass_kg, b.balloon.balloon_mass_kg);
  EXPECT_EQ(a.balloon.duct_area_m2, b.balloon.duct_area_m2);
  EXPECT_EQ(a.load.payload_mass_kg, b.load.payload_mass_kg);
  EXPECT_EQ(a.load.ballast_mass_kg, b.load.ballast_mass_kg);
  EXPECT_EQ(a.load.free_lift_fraction, b.load.free_lift_fraction);
  EXPECT_EQ(a.load.ballast_rate_kgps, b.load.ballast_rate_kgps);
  EXPECT_EQ(a.launch.site, b.launch.site);
  EXPECT_EQ(a.launch.elevation_m, b.launch.elevation_m);
  EXPECT_EQ(a.launch.pressure_Pa, b.launch.pressure_Pa);
  EXPECT_EQ(a.launch.latitude_deg, b.launch.latitude_deg);
  EXPECT_EQ(a.launch.longitude_deg, b.launch.longitude_deg);
  EXPECT_EQ(a.launch.time_utc, b.launch.time_utc);
  EXPECT_EQ(a.launch.greenwich_hour_angle_deg, b.launch.greenwich_hour_angle_deg);
  EXPECT_EQ(a.launch.declination_deg, b.launch.declination_deg);
  EXPECT_EQ(a.launch.ground_wind_mps, b.launch.ground_wind_mps);
  EXPECT_EQ(a.launch.stabilization_s, b.launch.stabilization_s);
  EXPECT_EQ(a.atmosphere.kind, b.atmosphere.kind);
  ASSERT_EQ(a.atmosphere.levels.size(), b.atmosphere.levels.size());
  for (std::size_t i = 0; i < a.atmosphere.levels.size(); ++i) {
    EXPECT_EQ(a.atmosphere.levels[i].geopotential_altitude_m, b.atmosphere.levels[i].geopotential_altitude_m);
    EXPECT_EQ(a.atmosphere.levels[i].temperature_K, b.atmosphere.levels[i].temperature_K);
  }
  EXPECT_EQ(a.atmosphere.first_level_pressure_Pa, b.atmosphere.first_level_pressure_Pa);
  if (compare_tropopause) EXPECT_EQ(a.atmosphere.tropopause, b.atmosphere.tropopause);
  EXPECT_EQ(a.atmosphere.source, b.atmosphere.source);
  expect_same_model(a.model, b.model);
  ASSERT_EQ(a.controls.size(), b.controls.size());
  for (std::size_t i = 0; i < a.controls.size(); ++i) {
    EXPECT_EQ(a.controls[i].kind, b.controls[i].kind);
    EXPECT_EQ(a.controls[i].at_time_s, b.controls[i].at_time_s);
    EXPECT_EQ(a.controls[i].at_altitude_m, b.controls[i].at_altitude_m);
    EXPECT_EQ(a.controls[i].when_descending, b.controls[i].when_descending);
    EXPECT_EQ(a.controls[i].mass_kg, b.controls[i].mass_kg);
    EXPECT_EQ(a.controls[i].rate_kgps, b.controls[i].rate_kgps);
    EXPECT_EQ(a.controls[i].duration_s, b.controls[i].duration_s);
  }
  EXPECT_EQ(a.integration.relative_tolerance, b.integration.relative_tolerance);
  EXPECT_EQ(a.integration.ascent_tolerance_factor, b.integration.ascent_tolerance_factor);
  EXPECT_EQ(a.integration.output_interval_s, b.integration.output_interval_s);
  EXPECT_EQ(a.integration.stop_time_s, b.integration.stop_time_s);
  EXPECT_EQ(a.integration.stop_altitude_m, b.integration.stop_altitude_m);
  ASSERT_EQ(a.measured.has_value(), b.measured.has_value());
  if (a.measured) {
    EXPECT_EQ(a.measured->source, b.measured->source);
    EXPECT_EQ(a.measured->time_s, b.measured->time_s);
    EXPECT_EQ(a.measured->altitude_m, b.measured->altitude_m);
    EXPECT_EQ(a.measured->gas_temperature_K, b.measured->gas_temperature_K);
    EXPECT_EQ(a.measured->film_temperature_K, b.measured->film_temperature_K);
    EXPECT_EQ(a.measured->pressure_Pa, b.measured->pressure_Pa);
    EXPECT_EQ(a.measured->ascent_rate_mps, b.measured->ascent_rate_mps);
  }
  EXPECT_EQ(a.inversion.initial_drag_coefficient, b.inversion.initial_drag_coefficient);
  EXPECT_EQ(a.inversion.closure_tolerance, b.inversion.closure_tolerance);
  EXPECT_EQ(a.inversion.initial_step, b.inversion.initial_step);
}

Scenario round_trip(const Scenario& s) { return scenario_from_json_text(scenario_to_json(s).dump(2)); }

json document_of(const Scenario& s) { return json::parse(scenario_to_json(s).dump()); }

// The InputError reading a document, or building a FlightModel, raises; fails the test if there is none.
InputError read_error(const json& document) {
  return input_error([&] { scenario_from_json(document); });
}
InputError model_error(const Scenario& s) {
  return input_error([&] { const FlightModel model(s); });
}

TEST(ScenarioJson, DefaultScenarioRoundTrips) {
  const Scenario s = default_scenario();
  const Scenario back = round_trip(s);
  expect_same_scenario(back, s, /*compare_tropopause=*/false);
  // And the document is a fixed point.
  EXPECT_EQ(scenario_to_json(back).dump(), scenario_to_json(s).dump());
}

TEST(ScenarioJson, DefaultScenarioTropopauseRuleRoundTrips) {
  EXPECT_EQ(round_trip(default_scenario()).atmosphere.tropopause, default_scenario().atmosphere.tropopause);
}

TEST(ScenarioJson, ConvertedDeckRoundTrips) {
  // tests/fixtures/oracle/night.fly, with a .RFV power-sum drag model, controls and a measured flight.
  Scenario s = read_fly_file(fixture_path("oracle/night.fly"));
  apply_rfv_file(s, fixture_path("oracle/cd_frv.rfv"));
  apply_cmv_file(s, fixture_path("oracle/carlson.cmv"));
  Control ballast;
  ballast.kind = Control::Kind::ballast;
  ballast.at_time_s = 3600.0;
  ballast.mass_kg = 20.0;
  ballast.rate_kgps = 0.25;
  Control valve;
  valve.kind = Control::Kind::valve;
  valve.at_altitude_m = 30000.0;
  valve.when_descending = true;
  valve.duration_s = 120.0;
  s.controls = {ballast, valve};
  s.integration.stop_altitude_m = 33000.0;
  s.launch.pressure_Pa = 87188.306243;
  MeasuredFlight m;
  m.source = "synthetic";
  m.time_s = {0.0, 90.0};
  m.altitude_m = {1249.68, 1780.0};
  m.gas_temperature_K = {280.0, 276.5};
  m.ascent_rate_mps = {0.0, 5.6};
  s.measured = m;
  const Scenario back = round_trip(s);
  expect_same_scenario(back, s);
  EXPECT_EQ(back.model.preset, "seed_1985");
  EXPECT_EQ(back.model.drag.kind, DragModel::Kind::power_sum);
  EXPECT_EQ(back.model.heat.gas_film_nusselt_factor, 2.5);
}

TEST(ScenarioJson, ModelEffectsRoundTrip) {
  // model.effects is read from a document (an id from the effect catalog and its parameters).
  json d = document_of(default_scenario());
  d["model"]["effects"] = json::array({{{"id", "film_mass"}, {"params", {{"envelope_fraction", 0.5}}}}});
  const Scenario s = scenario_from_json(d);
  ASSERT_EQ(s.model.effects.size(), 1u);
  EXPECT_EQ(s.model.effects[0].id, "film_mass");
  EXPECT_EQ(s.model.effects[0].params.at("envelope_fraction"), 0.5);
  d["model"]["effects"] = json::array({{{"id", "no_such_effect"}}});
  EXPECT_EQ(read_error(d).where(), "model.effects[0].id");
  expect_same_scenario(round_trip(s), s, /*compare_tropopause=*/false);
}

TEST(ScenarioJson, UnknownKeyIsReportedWithItsPath) {
  json d = document_of(default_scenario());
  d["balloon"]["max_volum_m3"] = 1.0;
  EXPECT_EQ(read_error(d).where(), "balloon.max_volum_m3");
  d = document_of(default_scenario());
  d["ballon"] = json::object();
  EXPECT_EQ(read_error(d).where(), "ballon");
  d = document_of(default_scenario());
  d["model"]["heat_transfer"]["correction_factors"]["q12"] = 1.0;
  EXPECT_EQ(read_error(d).where(), "model.heat_transfer.correction_factors.q12");
  d = document_of(default_scenario());
  d["model"]["readings"]["venting"] = "seed";
  const InputError e = read_error(d);
  EXPECT_EQ(e.where(), "model.readings.venting");
  EXPECT_NE(std::string(e.what()).find("venting_energy"), std::string::npos) << e.what();  // lists the known keys
}

TEST(ScenarioJson, WrongTypeIsReportedWithItsPath) {
  json d = document_of(default_scenario());
  d["balloon"]["max_volume_m3"] = "big";
  InputError e = read_error(d);
  EXPECT_EQ(e.where(), "balloon.max_volume_m3");
  EXPECT_NE(std::string(e.what()).find("number"), std::string::npos) << e.what();
  d = document_of(default_scenario());
  d["launch"]["time_utc"] = 20260915;
  EXPECT_EQ(read_error(d).where(), "launch.time_utc");
  d = document_of(default_scenario());
  d["model"]["heat_transfer"]["gas_absorption"] = "yes";
  EXPECT_EQ(read_error(d).where(), "model.heat_transfer.gas_absorption");
  d = document_of(default_scenario());
  d["load"] = 5;
  EXPECT_EQ(read_error(d).where(), "load");
  d = document_of(default_scenario());
  d["model"]["drag"]["kind"] = "parabolic";
  EXPECT_EQ(read_error(d).where(), "model.drag.kind");
  d = document_of(default_scenario());
  d["launch"]["time_utc"] = "noon";
  EXPECT_EQ(model_error(scenario_from_json(d)).where(), "launch.time_utc");  // parsed when the model is built
}

TEST(ScenarioJson, MissingRequiredFieldIsReportedWithItsPath) {
  json d = document_of(default_scenario());
  d["balloon"].erase("max_volume_m3");
  InputError e = read_error(d);
  EXPECT_EQ(e.where(), "balloon.max_volume_m3");
  EXPECT_NE(std::string(e.what()).find("required"), std::string::npos) << e.what();
  d = document_of(default_scenario());
  d.erase("load");
  EXPECT_EQ(read_error(d).where(), "load");
  d = document_of(default_scenario());
  d["load"].erase("payload_mass_kg");
  EXPECT_EQ(read_error(d).where(), "load.payload_mass_kg");
  d = document_of(default_scenario());
  d["model"]["drag"] = {{"kind", "constant"}};
  EXPECT_EQ(read_error(d).where(), "model.drag.drag_coefficient");
}

TEST(ScenarioJson, MinimalDocumentGetsTheDefaults) {
  const Scenario s = scenario_from_json_text(
      R"({"balloon": {"max_volume_m3": 100000, "film_thickness_m": 2.032e-5}, "load": {"payload_mass_kg": 500},
          "launch": {"elevation_m": 1000, "latitude_deg": 34, "longitude_deg": -104, "time_utc": "2026-06-01T12:00:00Z"}})");
  EXPECT_EQ(s.balloon.max_volume_m3, 100000.0);
  EXPECT_EQ(s.load.ballast_mass_kg, 0.0);
  EXPECT_EQ(s.atmosphere.kind, AtmosphereSpec::Kind::us_standard_1962);
  EXPECT_EQ(s.launch.ground_wind_mps, 0.0);
  EXPECT_EQ(s.launch.stabilization_s, 0.0);
  expect_same_model(s.model, calibrated_model());  // new scenarios start from the calibrated preset
}

// "when" at a time did nothing, silently.
TEST(ScenarioJson, WhenAppliesToAnAltitudeCommandOnly) {
  json d = document_of(default_scenario());
  d["controls"] = json::array({{{"kind", "valve"}, {"at_time_s", 3600}, {"when", "descending"}, {"duration_s", 60}}});
  const InputError e = read_error(d);
  EXPECT_EQ(e.where(), "controls[0].when");
  EXPECT_NE(std::string(e.what()).find("applies to at_altitude_m only"), std::string::npos) << e.what();
  d["controls"][0].erase("at_time_s");
  d["controls"][0]["at_altitude_m"] = 30000;
  EXPECT_TRUE(scenario_from_json(d).controls.at(0).when_descending);
}

// A command at the balloon's sunset or sunrise, with a delay after it.
TEST(ScenarioJson, ACommandAtTheSunReadsBackAndNamesWhatDoesNotBelong) {
  json d = document_of(default_scenario());
  d["controls"] = json::array({{{"kind", "ballast"}, {"at_sun", "sunset"}, {"delay_s", 900}, {"mass_kg", 50}},
                               {{"kind", "valve"}, {"at_sun", "sunrise"}, {"duration_s", 60}}});
  const Scenario s = scenario_from_json(d);
  ASSERT_EQ(s.controls.size(), 2u);
  EXPECT_EQ(s.controls[0].at_sun, Control::Sun::sunset);
  EXPECT_EQ(s.controls[0].delay_s, 900.0);
  EXPECT_FALSE(s.controls[0].at_time_s || s.controls[0].at_altitude_m);
  EXPECT_EQ(s.controls[1].at_sun, Control::Sun::sunrise);
  EXPECT_EQ(s.controls[1].delay_s, 0.0);
  const json back = scenario_to_json(s);
  EXPECT_EQ(back["controls"][0]["at_sun"], "sunset");
  EXPECT_EQ(back["controls"][0]["delay_s"], 900.0);
  EXPECT_EQ(back["controls"][1]["at_sun"], "sunrise");
  EXPECT_EQ(scenario_from_json(back).controls[1].at_sun, Control::Sun::sunrise);

  const auto message = [](const InputError& e) { return std::string(e.what()); };
  json bad = d;
  bad["controls"][0]["at_sun"] = "noon";
  InputError e = read_error(bad);
  EXPECT_EQ(e.where(), "controls[0].at_sun");
  EXPECT_NE(message(e).find("must be one of sunset, sunrise"), std::string::npos) << message(e);
  bad = d;
  bad["controls"][0]["at_time_s"] = 3600;
  e = read_error(bad);
  EXPECT_EQ(e.where(), "controls[0].at_time_s");
  EXPECT_NE(message(e).find("give exactly one of at_time_s, at_altitude_m and at_sun (got 2)"), std::string::npos)
      << message(e);
  bad = d;
  bad["controls"][0].erase("at_sun");
  e = read_error(bad);
  EXPECT_EQ(e.where(), "controls[0].at_time_s");
  EXPECT_NE(message(e).find("give exactly one of at_time_s, at_altitude_m and at_sun (got none)"), std::string::npos)
      << message(e);
  bad["controls"][0]["at_time_s"] = 3600;
  e = read_error(bad);
  EXPECT_EQ(e.where(), "controls[0].delay_s");
  EXPECT_NE(message(e).find("applies to at_sun only (this control is at_time_s)"), std::string::npos) << message(e);
  bad = d;
  bad["controls"][1]["when"] = "descending";
  e = read_error(bad);
  EXPECT_EQ(e.where(), "controls[1].when");
  EXPECT_NE(message(e).find("applies to at_altitude_m only (this control is at_sun)"), std::string::npos) << message(e);
  // The delay's range is checked with the run's other inputs.
  bad = d;
  bad["controls"][0]["delay_s"] = -5;
  Scenario neg = scenario_from_json(bad);
  e = input_error([&] { check_run(neg, SimulationOptions{}); });
  EXPECT_EQ(e.where(), "controls[0].delay_s");
  EXPECT_NE(message(e).find("86400"), std::string::npos) << message(e);
}

TEST(ScenarioJson, ACommandAtEverySunsetReadsBackAndBelongsToTheSunAlone) {
  json d = document_of(default_scenario());
  d["controls"] = json::array({{{"kind", "ballast"}, {"at_sun", "sunset"}, {"every", true}, {"mass_kg", 50}},
                               {{"kind", "ballast"}, {"at_sun", "sunset"}, {"mass_kg", 50}}});
  const Scenario s = scenario_from_json(d);
  EXPECT_TRUE(s.controls[0].every);
  EXPECT_FALSE(s.controls[1].every);
  const json back = scenario_to_json(s);
  EXPECT_EQ(back["controls"][0]["every"], true);
  // A command once is written as it was read, without "every".
  EXPECT_FALSE(back["controls"][1].contains("every"));
  EXPECT_TRUE(scenario_from_json(back).controls[0].every);
  json bad = d;
  bad["controls"][0]["every"] = "yes";
  EXPECT_EQ(read_error(bad).where(), "controls[0].every");
  bad = d;
  bad["controls"][1].erase("at_sun");
  bad["controls"][1]["at_altitude_m"] = 30000;
  bad["controls"][1]["every"] = true;
  const InputError e = read_error(bad);
  EXPECT_EQ(e.where(), "controls[1].every");
  EXPECT_NE(std::string(e.what()).find("applies to at_sun only (this control is at_altitude_m)"), std::string::npos)
      << e.what();
}

// nlohmann-json keeps the last of two equal keys: 800 kg, then 500 kg, flew with 500.
TEST(ScenarioJson, AKeyGivenTwiceIsAnInputErrorNamedByItsPath) {
  std::string text = scenario_to_json(default_scenario()).dump();
  const std::string payload = "\"payload_mass_kg\":800.0";
  ASSERT_NE(text.find(payload), std::string::npos) << text.substr(0, 400);
  text.replace(text.find(payload), payload.size(), payload + ",\"payload_mass_kg\":500");
  const InputError e = input_error([&] { scenario_from_json_text(text); });
  EXPECT_EQ(e.where(), "load.payload_mass_kg");
  EXPECT_NE(std::string(e.what()).find("is given twice"), std::string::npos) << e.what();
  // The same name in two objects, and in the objects of an array, is no matter.
  EXPECT_NO_THROW(scenario_from_json_text(scenario_to_json(default_scenario()).dump()));
  const InputError top = input_error([] { scenario_from_json_text(R"({"title": "a", "title": "b"})"); });
  EXPECT_EQ(top.where(), "title");
}

// The film absorbs, reflects or lets through the light that falls on it, no
// more: 0.5 + 0.5 + 0.5 once flew. Both presets sum to 1.
TEST(ScenarioJson, FilmOpticsThatMakeLightAreAnInputError) {
  for (const ModelSpec& m : {seed_1985_model(), calibrated_model()}) {
    EXPECT_NEAR(m.film.solar_absorptivity + m.film.solar_reflectivity + m.film.solar_transmissivity, 1.0, 1e-12) << m.preset;
    EXPECT_NEAR(m.film.ir_absorptivity + m.film.ir_reflectivity + m.film.ir_transmissivity, 1.0, 1e-12) << m.preset;
  }
  Scenario s = default_scenario();
  s.model.film.solar_absorptivity = s.model.film.solar_reflectivity = s.model.film.solar_transmissivity = 0.5;
  InputError e = model_error(s);
  EXPECT_EQ(e.where(), "model.film.solar_absorptivity");
  EXPECT_NE(std::string(e.what()).find("= 1.5)"), std::string::npos) << e.what();
  s = default_scenario();
  s.model.film.ir_transmissivity = 0.9;  // 0.06 + 0.127 + 0.9
  EXPECT_EQ(model_error(s).where(), "model.film.ir_absorptivity");
  // What the calibrated preset wrote before it was made to sum to 1 still flies (old links carry it).
  s = default_scenario();
  s.model.film.solar_transmissivity = 0.885;
  s.model.film.ir_transmissivity = 0.842;
  EXPECT_NO_THROW(FlightModel{s});
}

// Found by trying the CLI: without its launch block a scenario flew from 0 m
// at 0°N 0°E, at GHA 0, and said nothing.
TEST(ScenarioJson, TheLaunchSiteIsRequired) {
  json d = document_of(default_scenario());
  d.erase("launch");
  InputError e = read_error(d);
  EXPECT_EQ(e.where(), "launch");
  EXPECT_NE(std::string(e.what()).find("is required"), std::string::npos) << e.what();
  for (const char* key : {"elevation_m", "latitude_deg", "longitude_deg"}) {
    d = document_of(default_scenario());
    d["launch"].erase(key);
    e = read_error(d);
    EXPECT_EQ(e.where(), std::string("launch.") + key);
    EXPECT_NE(std::string(e.what()).find("is required (a number)"), std::string::npos) << e.what();
  }
}

TEST(ScenarioJson, VersionAndFormatMismatch) {
  json d = document_of(default_scenario());
  d["version"] = scenario_format_version + 1;
  InputError e = read_error(d);
  EXPECT_EQ(e.where(), "version");
  EXPECT_NE(std::string(e.what()).find(std::to_string(scenario_format_version)), std::string::npos) << e.what();
  d = document_of(default_scenario());
  d["format"] = "ascent-result";
  EXPECT_EQ(read_error(d).where(), "format");
  EXPECT_EQ(document_of(default_scenario())["version"], scenario_format_version);
  const InputError syntax = input_error([] { scenario_from_json_text("{\"balloon\": "); });
  EXPECT_EQ(syntax.where(), "document");
  // The library's position is kept, its internal tag is not.
  EXPECT_NE(std::string(syntax.what()).find("is not valid JSON: parse error at line 1, column 13"), std::string::npos)
      << syntax.what();
  EXPECT_EQ(std::string(syntax.what()).find("[json.exception"), std::string::npos) << syntax.what();
}

TEST(ScenarioJson, AByteOrderMarkBeforeTheDocumentIsSkipped) {
  // Told apart from a .FLY deck by its '{', after the mark Windows editors write.
  const std::string text = scenario_to_json(default_scenario()).dump(2);
  const Scenario s = read_scenario_text(std::string(utf8_bom) + "\n " + text, "bom.json");
  EXPECT_EQ(scenario_to_json(s).dump(), scenario_to_json(default_scenario()).dump());
  // A broken document after the mark is a JSON error, not a deck's first value.
  const InputError e = input_error([&] { read_scenario_text(std::string(utf8_bom) + "{\"format\": 3", "bom.json"); });
  EXPECT_EQ(e.where(), "bom.json: document");
  EXPECT_NE(std::string(e.what()).find("is not valid JSON"), std::string::npos) << e.what();
}

// Found by QA: the measured block's other readings were taken as given (a
// gas at -5 K, at 0 K, at 1e9 K). Each is refused by its index and range, as
// the other scenario fields are; null stays a missing reading.
TEST(ScenarioJson, MeasuredReadingsOutOfRangeAreNamedByFieldAndIndex) {
  json d = document_of(default_scenario());
  d["measured"] = {{"time_s", {0, 60, 120, 180}}, {"altitude_m", {1260, 1500, 1800, 2100}}};
  d["measured"]["gas_temperature_K"] = {290, nullptr, 288, 1};
  InputError e = read_error(d);
  EXPECT_EQ(e.where(), "measured.gas_temperature_K[3]");
  EXPECT_NE(std::string(e.what()).find("must be between 100 K and 400 K (got 1 K)"), std::string::npos) << e.what();
  d["measured"]["gas_temperature_K"] = {290, nullptr, 288, 287};
  EXPECT_NO_THROW(scenario_from_json(d));
  d["measured"]["film_temperature_K"] = {0, 290, 290, 290};
  EXPECT_EQ(read_error(d).where(), "measured.film_temperature_K[0]");
  d["measured"].erase("film_temperature_K");
  d["measured"]["ascent_rate_mps"] = {5, 5, -1e9, 5};
  e = read_error(d);
  EXPECT_EQ(e.where(), "measured.ascent_rate_mps[2]");
  EXPECT_NE(std::string(e.what()).find("between -100 m/s and 100 m/s"), std::string::npos) << e.what();
  d["measured"].erase("ascent_rate_mps");
  d["measured"]["pressure_Pa"] = {87000, 86000, 0, 84000};
  e = read_error(d);
  EXPECT_EQ(e.where(), "measured.pressure_Pa[2]");
  EXPECT_NE(std::string(e.what()).find("above 0 Pa and at most 110000 Pa"), std::string::npos) << e.what();
  // Through the file, named at it like every other field.
  const InputError named = input_error([&] { read_scenario_text(d.dump(), "m.json"); });
  EXPECT_EQ(named.where(), "m.json: measured.pressure_Pa[2]");
}

// Found by QA: a UTF-16 document was read as a deck ("file ends before value 1 SIG").
TEST(ScenarioJson, AUtf16DocumentIsRefusedAsNotUtf8) {
  std::string utf16 = "\xFF\xFE";
  for (char c : scenario_to_json(default_scenario()).dump()) utf16 += std::string(1, c) + '\0';
  const InputError e = input_error([&] { read_scenario_text(utf16, "wide.json"); });
  EXPECT_EQ(e.where(), "wide.json");
  EXPECT_NE(std::string(e.what()).find("must be UTF-8 or ASCII text"), std::string::npos) << e.what();
}

TEST(ScenarioJson, ALaunchWithoutTheSunsPositionNamesTheMissingField) {
  // Found on the page: clearing the release time flew at GHA 0 and declination 0.
  json d = document_of(default_scenario());
  d["launch"].erase("time_utc");
  InputError e = read_error(d);
  EXPECT_EQ(e.where(), "launch.time_utc");
  EXPECT_NE(std::string(e.what()).find("greenwich_hour_angle_deg with declination_deg"), std::string::npos) << e.what();
  d["launch"]["greenwich_hour_angle_deg"] = 45.0;
  EXPECT_EQ(read_error(d).where(), "launch.declination_deg");
  d["launch"].erase("greenwich_hour_angle_deg");
  d["launch"]["declination_deg"] = 3.0;
  EXPECT_EQ(read_error(d).where(), "launch.greenwich_hour_angle_deg");
  d["launch"]["greenwich_hour_angle_deg"] = 45.0;
  const Scenario s = scenario_from_json(d);
  EXPECT_EQ(s.launch.greenwich_hour_angle_deg, 45.0);
  EXPECT_EQ(s.launch.declination_deg, 3.0);
}

TEST(ScenarioJson, ANumberBeyondDoublesRangeIsAnInputError) {
  // Found by fuzzing: nlohmann-json reports 1E400 as out_of_range, not as a
  // parse error, and it escaped as an unexplained library exception.
  const InputError e = input_error([] { scenario_from_json_text("{\"load\": {\"payload_mass_kg\": 1E400}}"); });
  EXPECT_EQ(e.where(), "document");
  EXPECT_NE(std::string(e.what()).find("1E400"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("beyond the range of a double"), std::string::npos) << e.what();
  EXPECT_EQ(std::string(e.what()).find("[json.exception"), std::string::npos) << e.what();
}

TEST(ScenarioJson, OutOfRangeValuesAreReportedByFlightModelWithTheFieldPath) {
  // The default scenario builds; each change below is out of range and named by its path.
  EXPECT_NO_THROW({
    const FlightModel model(default_scenario());
    (void)model;
  });
  struct Case {
    const char* path;
    void (*change)(Scenario&);
  };
  const Case cases[] = {
      {"load.free_lift_fraction", [](Scenario& s) { s.load.free_lift_fraction = 5.0; }},
      {"load.payload_mass_kg", [](Scenario& s) { s.load.payload_mass_kg = -1.0; }},
      {"launch.latitude_deg", [](Scenario& s) { s.launch.latitude_deg = 95.0; }},
      {"launch.elevation_m", [](Scenario& s) { s.launch.elevation_m = 9000.0; }},
      {"launch.declination_deg", [](Scenario& s) {
         s.launch.time_utc.reset();
         s.launch.declination_deg = 30.0;
       }},
      {"balloon.max_volume_m3", [](Scenario& s) { s.balloon.max_volume_m3 = 1e9; }},
      {"balloon.duct_area_m2", [](Scenario& s) { s.balloon.duct_area_m2 = -1.0; }},
      {"model.added_mass_coefficient", [](Scenario& s) { s.model.added_mass_coefficient = 7.0; }},
      {"model.drag.drag_coefficient", [](Scenario& s) { s.model.drag = DragModel::constant(20.0); }},
      {"model.heat_transfer.correction_factors.q3", [](Scenario& s) { s.model.heat.correction[2] = -1.0; }},
      {"model.film.density_kgpm3", [](Scenario& s) { s.model.film.density_kgpm3 = 1.0; }},
      // Found by throwing mutated scenarios at the WASM API: accepted, they
      // ended in "the integrator's step fell below 1e-07 s" before release.
      {"model.gas.viscosity_exponent", [](Scenario& s) { s.model.gas.viscosity_exponent = 6.82; }},
      {"model.gas.prandtl_number", [](Scenario& s) { s.model.gas.prandtl_number = 0.0; }},
      {"model.gas.conductivity_factor_JpkgK", [](Scenario& s) { s.model.gas.conductivity_factor_JpkgK = -1.0; }},
      {"model.heat_transfer.nusselt_factors.gas_film", [](Scenario& s) { s.model.heat.gas_film_nusselt_factor = -1.0; }},
      {"model.heat_transfer.nusselt_factors.film_air_forced",
       [](Scenario& s) { s.model.heat.film_air_forced_nusselt_factor = 1e3; }},
      {"model.heat_transfer.air_prandtl_number", [](Scenario& s) { s.model.heat.air_prandtl_number = 100.0; }},
      // Found by fuzzing the .RFV import: 6*FR**-1 is a drag that does not
      // vanish with the speed (v^0); it pinned the balloon in 25 us steps
      // until the 2,000,000-step guard.
      {"model.drag.terms[1]", [](Scenario& s) { s.model.drag = DragModel::power_sum({{0.3, 0, 0, 0}, {6.0, 0, -1.0, -1.0}}); }},
      // 0 means derived; a negative value was taken as 0 without a word (found on the page).
      {"balloon.gore_length_m", [](Scenario& s) { s.balloon.gore_length_m = -1.0; }},
      {"balloon.design_sigma", [](Scenario& s) { s.balloon.design_sigma = -0.5; }},
      {"balloon.cap_length_m", [](Scenario& s) { s.balloon.cap_length_m = -5.0; }},
      {"balloon.balloon_mass_kg", [](Scenario& s) { s.balloon.balloon_mass_kg = -3.0; }},
      {"model.drag.terms[0].coefficient", [](Scenario& s) { s.model.drag = DragModel::power_sum({{1e300, 0, 0, 0}}); }},
  };
  for (const Case& c : cases) {
    Scenario s = default_scenario();
    c.change(s);
    // Through the document, as a user's file would come.
    const InputError e = model_error(round_trip(s));
    EXPECT_EQ(e.where(), c.path);
    EXPECT_NE(std::string(e.what()).find("must"), std::string::npos) << e.what();
  }
  // Found by fuzzing: at 1e-12 a flight ran 2,000,000 steps before release.
  json tight = document_of(default_scenario());
  tight["integration"]["relative_tolerance"] = 1e-12;
  EXPECT_EQ(read_error(tight).where(), "integration.relative_tolerance");
  tight["integration"]["relative_tolerance"] = 1e-10;
  EXPECT_NO_THROW(scenario_from_json(tight));
  // Optical coefficients are checked as the document is read.
  json d = document_of(default_scenario());
  d["model"]["film"]["ir_emissivity"] = 1.5;
  EXPECT_EQ(read_error(d).where(), "model.film.ir_emissivity");
  // So are the integration settings.
  d = document_of(default_scenario());
  d["integration"]["ascent_tolerance_factor"] = 0.5;
  const InputError e = read_error(d);
  EXPECT_EQ(e.where(), "integration.ascent_tolerance_factor");
  EXPECT_NE(std::string(e.what()).find("1000"), std::string::npos) << e.what();
}

TEST(ScenarioJson, ModelPresets) {
  EXPECT_EQ(model_preset_names(), (std::vector<std::string>{"seed_1985", "calibrated_carlson_horn"}));
  const ModelSpec seed = model_preset("seed_1985", "model.preset");
  const ModelSpec calibrated = model_preset("calibrated_carlson_horn", "model.preset");
  expect_same_model(seed, seed_1985_model());
  expect_same_model(calibrated, calibrated_model());
  // seed_1985 is FROUDE's DATA statement and the readings as printed.
  EXPECT_EQ(seed.preset, "seed_1985");
  EXPECT_EQ(seed.film.solar_absorptivity, 0.001);  // AYV
  EXPECT_EQ(seed.film.ir_emissivity, 0.031);       // EYR
  EXPECT_EQ(seed.heat.correction, (std::array<double, 11>{1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1}));  // CQ1..CQ11
  EXPECT_EQ(seed.heat.gas_film_nusselt_factor, 1.0);                                             // GN1
  EXPECT_EQ(seed.heat.gas_film.name, "dwyer_1985");
  EXPECT_EQ(seed.heat.film_air_forced.name, "dwyer_1985");
  EXPECT_EQ(seed.added_mass_coefficient, 0.5);                                                   // CM
  EXPECT_EQ(seed.solar_radiation_factor, 1.0);                                                   // CS
  EXPECT_REL(seed.heat.effective_zero_velocity_mps, ft(0.01), 1e-15);                            // VL
  EXPECT_EQ(seed.drag.kind, DragModel::Kind::constant);
  EXPECT_EQ(seed.drag.constant_coefficient, 0.8);
  EXPECT_TRUE(seed.readings.venting_heats_gas);
  EXPECT_TRUE(seed.readings.reflected_solar_at_night);
  EXPECT_TRUE(seed.readings.air_mass_from_launch_site);
  EXPECT_TRUE(seed.readings.seed_hydrostatics);
  EXPECT_TRUE(seed.heat.seed_gas_emissivity);
  EXPECT_FALSE(seed.heat.gas_absorption);
  // The calibrated preset takes Carlson and Horn's gas-film constant a = 2.5 (Table 1) and the
  // consistent reading of every uncertain line.
  EXPECT_EQ(calibrated.preset, "calibrated_carlson_horn");
  EXPECT_EQ(calibrated.heat.gas_film.name, "carlson_horn_1981");
  EXPECT_REL(calibrated.heat.gas_film.evaluate(1e7), 2.5 * (2.0 + 0.6 * std::pow(1e7, 0.25)), 1e-12);
  EXPECT_FALSE(calibrated.readings.venting_heats_gas);
  EXPECT_FALSE(calibrated.readings.reflected_solar_at_night);
  EXPECT_FALSE(calibrated.readings.seed_hydrostatics);
  // Selected in a document by name, the values of the preset; fields given override it.
  json d = document_of(default_scenario());
  d["model"] = {{"preset", "seed_1985"}};
  expect_same_model(scenario_from_json(d).model, seed_1985_model());
  d["model"]["film"] = {{"solar_absorptivity", 0.01}};
  const ModelSpec overridden = scenario_from_json(d).model;
  EXPECT_EQ(overridden.film.solar_absorptivity, 0.01);
  EXPECT_EQ(overridden.film.ir_emissivity, 0.031);
  d["model"] = {{"preset", "calibrated_carlson_horn"}};
  expect_same_model(scenario_from_json(d).model, calibrated_model());
  d["model"] = {{"preset", "seed_1984"}};
  const InputError e = read_error(d);
  EXPECT_EQ(e.where(), "model.preset");
  EXPECT_NE(std::string(e.what()).find("calibrated_carlson_horn"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace ascent
