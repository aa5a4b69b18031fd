#include "ascent/scenario.hpp"

#include <cmath>

#include "ascent/error.hpp"
#include "ascent/units.hpp"

namespace ascent {

// FROUDE's DATA statement, gas constants: ALF/1.83E-07/, BET/.682/,
// GAM/1443./, CV/586.73/ and RG/386.076/, converted to SI.
GasProperties seed_gas_properties() {
  GasProperties g{};
  g.viscosity_exponent = 0.682;
  // ALF in lbm/(ft s R^BET): mu = ALF*(1.8*T_K)^BET.
  g.viscosity_coefficient = 1.83e-7 * units::Pa_s_per_lbm_ft_s * std::pow(1.8, g.viscosity_exponent);
  g.conductivity_factor_JpkgK = 1443.0 * units::Jpkg_K_per_ft_R;
  g.cv_JpkgK = 586.73 * units::Jpkg_K_per_ft_R;
  g.gas_constant_JpkgK = 386.076 * units::Jpkg_K_per_ft_R;
  g.prandtl_number = 0.67;
  return g;
}

// FROUDE's DATA statement, film constants: CF/428./, WOW/.0048/ and
// AYV .001, RYV .114, TYV .885, AYR .031, EYR .031, RYR .127, TYR .842, AYRG .0028.
FilmProperties seed_film_properties() {
  FilmProperties f{};
  f.specific_heat_JpkgK = 428.0 * units::Jpkg_K_per_ft_R;
  f.density_kgpm3 = 0.0048 * units::kg_per_lb / units::m2_per_ft2 / units::m_per_mil;
  f.solar_absorptivity = 0.001;
  f.solar_reflectivity = 0.114;
  f.solar_transmissivity = 0.885;
  f.ir_absorptivity = 0.031;
  f.ir_emissivity = 0.031;
  f.ir_reflectivity = 0.127;
  f.ir_transmissivity = 0.842;
  f.gas_solar_absorptivity = 0.0028;
  return f;
}

ModelSpec seed_1985_model() {
  ModelSpec m;
  m.preset = "seed_1985";
  m.gas = seed_gas_properties();
  m.film = seed_film_properties();
  m.heat = HeatTransferOptions{};
  m.heat.gas_film = nusselt_preset(ConvectionKind::gas_film_free, "dwyer_1985", "");
  m.heat.film_air_free = nusselt_preset(ConvectionKind::film_air_free, "dwyer_1985", "");
  m.heat.film_air_forced = nusselt_preset(ConvectionKind::film_air_forced, "dwyer_1985", "");
  m.drag = DragModel::constant(0.8);
  m.added_mass_coefficient = 0.5;
  m.solar_radiation_factor = 1.0;
  return m;
}

// The preset that new scenarios start from: the seed's model with the
// coefficients the seed leaves to "experience" taken from the literature it
// cites, and the physically consistent reading of every uncertain line
// (README, "The calibrated preset", gives the sources and the reasoning).
ModelSpec calibrated_model() {
  ModelSpec m = seed_1985_model();
  m.preset = "calibrated_carlson_horn";
  // Carlson and Horn's gas-film constant a = 2.5 (Table 1), which FROUDE folds into GN1 = 1.
  m.heat.gas_film = nusselt_preset(ConvectionKind::gas_film_free, "carlson_horn_1981", "");
  // Optical properties of 0.8 mil polyethylene: solar absorptivity 0.02 and IR
  // emissivity 0.06 (Carlson and Horn; Kreith and Kreider), against FROUDE's 0.001 and 0.031.
  // FROUDE's reflectivities stay, and the transmissivities give up what the film
  // now absorbs, so that a + r + t = 1 as in the seed's own values.
  m.film.solar_absorptivity = 0.02;
  m.film.solar_transmissivity = 1.0 - m.film.solar_absorptivity - m.film.solar_reflectivity;  // 0.866
  m.film.ir_absorptivity = 0.06;
  m.film.ir_emissivity = 0.06;
  m.film.ir_transmissivity = 1.0 - m.film.ir_absorptivity - m.film.ir_reflectivity;  // 0.813
  m.readings.reflected_solar_at_night = false;
  m.readings.venting_heats_gas = false;
  m.readings.air_mass_from_launch_site = false;
  m.readings.seed_hydrostatics = false;
  m.heat.seed_gas_emissivity = false;
  // Large natural-shape balloons ascend with CD near 0.6 at Re ~ 1E7 (Section 3 leaves the model open).
  m.drag = DragModel::constant(0.6);
  return m;
}

std::vector<std::string> model_preset_names() { return {"seed_1985", "calibrated_carlson_horn"}; }

ModelSpec model_preset(const std::string& name, const std::string& field) {
  if (name == "seed_1985") return seed_1985_model();
  if (name == "calibrated_carlson_horn") return calibrated_model();
  throw InputError(field, "unknown model preset " + quoted(name) + " (allowed: seed_1985, calibrated_carlson_horn)");
}

Scenario default_scenario() {
  Scenario s;
  s.title = "4.0 million ft3 fully tailored balloon, Fort Sumner NM, September afternoon launch";
  s.balloon.max_volume_m3 = 4.0e6 * units::m3_per_ft3;
  s.balloon.film_thickness_m = 0.8 * units::m_per_mil;
  s.balloon.cap_thickness_m = 0.8 * units::m_per_mil;
  s.balloon.duct_area_m2 = 2.0;
  s.load.payload_mass_kg = 800.0;
  s.load.ballast_mass_kg = 150.0;
  s.load.free_lift_fraction = 0.12;
  s.load.ballast_rate_kgps = 0.5;
  s.launch.site = "Fort Sumner, NM (CSBF)";
  s.launch.elevation_m = 1260.0;
  s.launch.latitude_deg = 34.47;
  s.launch.longitude_deg = -104.24;
  s.launch.time_utc = "2026-09-15T20:40:00Z";  // 13:43 local solar time; sunset about 4.3 h later
  s.launch.ground_wind_mps = 1.5;
  s.launch.stabilization_s = 600.0;
  s.atmosphere.kind = AtmosphereSpec::Kind::us_standard_1962;
  s.model = calibrated_model();
  s.integration.stop_time_s = 28800.0;  // ascent, float by day, the night descent
  s.integration.output_interval_s = 20.0;
  return s;
}

}  // namespace ascent
