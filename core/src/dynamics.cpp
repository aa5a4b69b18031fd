#include "ascent/dynamics.hpp"

#include <cmath>

#include "ascent/effects.hpp"
#include "ascent/error.hpp"
#include "ascent/units.hpp"
#include "ascent/venting.hpp"

namespace ascent {

namespace {
constexpr double g0 = units::standard_gravity_mps2;
// FROUDE: SR switches to the cross-section at a specific lift BE of 0.00626 lb/ft^3 (about 60,000 ft).
constexpr double ir_area_specific_lift_kgpm3 = 0.00626 * units::kgpm3_per_lbpft3;
// FROUDE's RA = 53.35 ft/R, the gas constant of air in Eq. (7).
constexpr double seed_air_gas_constant_JpkgK = 53.35 * units::Jpkg_K_per_ft_R;

// Every field refused is named at once (InputErrors): the checks are independent.
Scenario validated(const Scenario& s) {
  Scenario out = s;
  InputErrors problems;
  const auto check_range = [&](const std::string& field, double value, double lo, double hi, const char* unit = "") {
    problems.check([&] { require_range(field, value, lo, hi, unit); });
  };
  const auto check_above = [&](const std::string& field, double value, double lo) {
    problems.check([&] { require_above(field, value, lo); });
  };
  const LoadSpec& load = s.load;
  check_range("load.payload_mass_kg", load.payload_mass_kg, 0.01, 50000.0, "kg");
  check_range("load.ballast_mass_kg", load.ballast_mass_kg, 0.0, 50000.0, "kg");
  check_range("load.free_lift_fraction", load.free_lift_fraction, -0.5, 3.0);
  check_range("load.ballast_rate_kgps", load.ballast_rate_kgps, 0.0, 1000.0, "kg/s");
  const LaunchSpec& l = s.launch;
  check_range("launch.elevation_m", l.elevation_m, -500.0, 6000.0, "m");
  check_range("launch.latitude_deg", l.latitude_deg, -90.0, 90.0, "deg");
  check_range("launch.longitude_deg", l.longitude_deg, -360.0, 360.0, "deg");
  check_range("launch.greenwich_hour_angle_deg", l.greenwich_hour_angle_deg, -720.0, 720.0, "deg");
  check_range("launch.declination_deg", l.declination_deg, -23.5, 23.5, "deg");
  check_range("launch.ground_wind_mps", l.ground_wind_mps, 0.0, 60.0, "m/s");
  check_range("launch.stabilization_s", l.stabilization_s, 0.0, 86400.0, "s");
  if (l.pressure_Pa) check_range("launch.pressure_Pa", *l.pressure_Pa, 30000.0, 110000.0, "Pa");
  const ModelSpec& m = s.model;
  check_range("model.added_mass_coefficient", m.added_mass_coefficient, 0.0, 5.0);
  check_range("model.solar_radiation_factor", m.solar_radiation_factor, 0.0, 10.0);
  check_range("model.gas.cv_JpkgK", m.gas.cv_JpkgK, 100.0, 20000.0, "J/(kg K)");
  check_range("model.gas.gas_constant_JpkgK", m.gas.gas_constant_JpkgK, 100.0, 10000.0, "J/(kg K)");
  check_above("model.gas.viscosity_coefficient", m.gas.viscosity_coefficient, 0.0);
  // Helium's viscosity goes as T^0.68, a gas's between T^0.5 and T^1; a
  // steeper law makes the gas-film exchange explode before release.
  check_range("model.gas.viscosity_exponent", m.gas.viscosity_exponent, 0.0, 1.5);
  check_range("model.gas.conductivity_factor_JpkgK", m.gas.conductivity_factor_JpkgK, 100.0, 100000.0, "J/(kg K)");
  check_range("model.gas.prandtl_number", m.gas.prandtl_number, 0.1, 10.0);
  check_range("model.film.specific_heat_JpkgK", m.film.specific_heat_JpkgK, 100.0, 10000.0, "J/(kg K)");
  check_range("model.film.density_kgpm3", m.film.density_kgpm3, 100.0, 5000.0, "kg/m3");
  check_range("model.heat_transfer.effective_zero_velocity_mps", m.heat.effective_zero_velocity_mps, 0.0, 10.0,
                "m/s");
  for (std::size_t i = 0; i < 11; ++i)
    check_range("model.heat_transfer.correction_factors.q" + std::to_string(i + 1), m.heat.correction[i], 0.0,
                  100.0);
  // GN1-GN3 scale Nusselt numbers as the CQ scale heat terms; a negative one
  // would run heat from cold to warm.
  check_range("model.heat_transfer.nusselt_factors.gas_film", m.heat.gas_film_nusselt_factor, 0.0, 100.0);
  check_range("model.heat_transfer.nusselt_factors.film_air_free", m.heat.film_air_free_nusselt_factor, 0.0, 100.0);
  check_range("model.heat_transfer.nusselt_factors.film_air_forced", m.heat.film_air_forced_nusselt_factor, 0.0,
                100.0);
  check_range("model.heat_transfer.air_prandtl_number", m.heat.air_prandtl_number, 0.1, 10.0);
  // FROUDE's film optics (AYV + RYV + TYV, AYR + RYR + TYR): the film absorbs,
  // reflects or lets through what falls on it, no more (0.5 + 0.5 + 0.5 once
  // flew). Within 0.03: the calibrated preset before 2026-12-12 raised the
  // absorptivities alone, to sums of 1.019 and 1.029, and shared links carry them.
  const auto all_the_light = [](const std::string& band, double a, double r, double t) {
    if (!(a + r + t <= 1.03))
      throw InputError("model.film." + band + "_absorptivity",
                       band + " absorptivity + reflectivity + transmissivity must be at most 1, within 0.03 (got " +
                           format_number(a) + " + " + format_number(r) + " + " + format_number(t) + " = " +
                           format_number(a + r + t) + ")");
  };
  problems.check([&] {
    all_the_light("solar", m.film.solar_absorptivity, m.film.solar_reflectivity, m.film.solar_transmissivity);
  });
  problems.check([&] { all_the_light("ir", m.film.ir_absorptivity, m.film.ir_reflectivity, m.film.ir_transmissivity); });
  if (m.drag.kind == DragModel::Kind::constant)
    check_range("model.drag.drag_coefficient", m.drag.constant_coefficient, 0.0, 10.0);
  if (m.drag.kind == DragModel::Kind::power_sum && (m.drag.terms.empty() || m.drag.terms.size() > 20))
    problems.check([&] {
      throw InputError("model.drag.terms", "needs 1 to 20 terms (got " + std::to_string(m.drag.terms.size()) + ")");
    });
  // A term's drag, 0.5*RO*CD*HC*v^2, goes as v^(2 + a + 2b) for RN^a*FR^b
  // (RN ~ v, FR ~ v^2). Below v^1 (Stokes drag, CD ~ 1/RN) it does not
  // vanish with the speed as a drag must: with FR^-1 it is a constant force
  // that pins the balloon at rest, in microsecond steps.
  for (std::size_t i = 0; i < m.drag.terms.size(); ++i) {
    const DragTerm& t = m.drag.terms[i];
    check_range("model.drag.terms[" + std::to_string(i) + "].coefficient", t.coefficient, -1e6, 1e6);
    const double speed_exponent = drag_speed_exponent(t);
    if (t.coefficient != 0.0 && !(speed_exponent >= 1.0))
      problems.check([&] {
        throw InputError("model.drag.terms[" + std::to_string(i) + "]",
                         "its drag must grow at least as fast as the speed, as Stokes drag (CD ~ 1/RN) does: "
                         "2 + reynolds_exponent + 2*froude_exponent must be at least 1 (got " +
                         format_number(speed_exponent) + ")");
      });
  }
  problems.check([&] { out.balloon = resolve_balloon(s.balloon, s.load, s.model.film.density_kgpm3); });
  problems.throw_if_any();
  return out;
}
}  // namespace

namespace {
Atmosphere sounding_atmosphere(const Scenario& s) {
  const AtmosphereSpec& a = s.atmosphere;
  const std::optional<double>& site_pressure = s.launch.pressure_Pa;
  const double site_geopotential = geopotential_from_geometric(s.launch.elevation_m);
  if (a.kind == AtmosphereSpec::Kind::us_standard_1962) {
    Atmosphere standard = Atmosphere::us_standard_1962();
    return site_pressure ? standard.with_reference_pressure(site_geopotential, *site_pressure) : standard;
  }
  if (a.levels.size() < 2)
    throw InputError("atmosphere.levels", "a sounding needs at least two levels (got " +
                                              std::to_string(a.levels.size()) + ")");
  if (site_pressure) return Atmosphere(a.levels, site_geopotential, *site_pressure, a.tropopause);
  if (!a.first_level_pressure_Pa)
    throw InputError("atmosphere.first_level_pressure_Pa",
                     "a sounding needs the pressure at its first level (or give launch.pressure_Pa)");
  // Up to 200 kPa: standard-atmosphere tables start as deep as 5 km below
  // sea level (178 kPa), under a launch that may itself be below sea level.
  require_range("atmosphere.first_level_pressure_Pa", *a.first_level_pressure_Pa, 100.0, 200000.0, "Pa");
  return Atmosphere(a.levels, a.levels.front().geopotential_altitude_m, *a.first_level_pressure_Pa, a.tropopause);
}
}  // namespace

Atmosphere build_atmosphere(const Scenario& s) {
  const AtmosphereSpec& a = s.atmosphere;
  const double site_geopotential = geopotential_from_geometric(s.launch.elevation_m);
  Atmosphere air = sounding_atmosphere(s).with_tropopause_shift(site_geopotential, a.tropopause_shift_m);
  if (a.troposphere_offset_K == 0.0 && a.stratosphere_offset_K == 0.0) return air;
  return air.with_temperature_offsets(site_geopotential, a.troposphere_offset_K, a.stratosphere_offset_K);
}

FlightModel::FlightModel(const Scenario& scenario)
    : scenario_(validated(with_effects_applied(scenario))),
      atmosphere_(build_atmosphere(scenario_)),
      envelope_(scenario_.balloon, scenario_.model.film.density_kgpm3) {
  const LaunchSpec& l = scenario_.launch;
  clock_.latitude_deg = l.latitude_deg;
  clock_.longitude_east_deg = l.longitude_deg;
  if (l.time_utc) {
    const double release_unix_s = unix_seconds_from_iso8601(*l.time_utc, "launch.time_utc");
    const SunAngles sun = sun_angles_at(release_unix_s);
    clock_.greenwich_hour_angle_deg = sun.greenwich_hour_angle_deg;
    clock_.declination_deg = sun.declination_deg;
    clock_.release_unix_s = release_unix_s;
  } else {
    clock_.greenwich_hour_angle_deg = l.greenwich_hour_angle_deg;
    clock_.declination_deg = l.declination_deg;
  }
  clock_.prepare();
  const SeedReadings& r = scenario_.model.readings;
  solar_options_ = {seed_solar_constant_Wpm2(), scenario_.model.solar_radiation_factor, !r.air_mass_from_launch_site,
                    scenario_.model.night_reflected_solar_factor.value_or(r.reflected_solar_at_night ? 1.0 : 0.0)};
  albedo_ = scenario_.model.albedo.value_or(albedo_for_latitude(l.latitude_deg));
  launch_pressure_Pa_ = atmosphere_.pressure_Pa(l.elevation_m);
  // VIRON carries the first layer down below the sounding's first level, by
  // 2 km at most; both ends as geometric altitudes, as the elevation is (QA:
  // the message gave the first level's geopotential altitude as the lower end,
  // which refused launches it named inside).
  const double first_m = geometric_from_geopotential(atmosphere_.levels().front().geopotential_altitude_m);
  const double top = geometric_from_geopotential(atmosphere_.levels().back().geopotential_altitude_m);
  if (l.elevation_m < first_m - 2000.0 || l.elevation_m > top)
    throw InputError("launch.elevation_m", "must lie within the sounding, from 2000 m below its first level (" +
                                               format_number(first_m) + " m) up to its top: " +
                                               format_number(first_m - 2000.0) + " to " + format_number(top) + " m");
  // The site's pressure from a sounding's first-level pressure, held to what
  // a launch site has (QA: 9770 Pa, a zero short, flew a balloon that "landed"
  // at 0 s without a word; 977, hPa for Pa, was blamed on the free lift). A
  // slip of units is a factor of 10 or 100; the ends leave room for a
  // sounding's pressure a little off at a site below sea level.
  if (!l.pressure_Pa && scenario_.atmosphere.kind == AtmosphereSpec::Kind::sounding &&
      !(launch_pressure_Pa_ >= 30000.0 && launch_pressure_Pa_ <= 120000.0))
    throw InputError("atmosphere.first_level_pressure_Pa",
                     format_number(*scenario_.atmosphere.first_level_pressure_Pa) + " Pa gives " +
                         format_number(std::round(launch_pressure_Pa_)) + " Pa at the launch site (" +
                         format_number(l.elevation_m) +
                         " m), outside the 30000 to 120000 Pa of any launch site: it is in Pa (1 hPa = 1 mb = 100 Pa)");
  // Effects that add physics the seed lacks. Their parameter values are read
  // against the scenario as given.
  for (std::size_t i = 0; i < scenario.model.effects.size(); ++i) {
    const std::string field = "model.effects[" + std::to_string(i) + "]";
    const Effect& effect = find_effect(scenario.model.effects[i].id, field + ".id");
    for (auto& p : effect.perturbations(effect_values(effect, scenario.model.effects[i], scenario, field)))
      perturbations_.push_back(std::move(p));
  }
  const StateVector y0 = initial_state();
  if (!(y0[kVolume] > 0.0) || !std::isfinite(y0[kVolume]))
    throw InputError("load.free_lift_fraction", "gives no lifting gas: the initial volume is not positive");
  if (const double max_m3 = envelope_.max_volume_m3(y0[kSuspendedMass]); y0[kVolume] >= max_m3) {
    // Either field may be the one to change: both are named (QA: the
    // volume just typed had no mark, the free lift beside it had).
    InputError e("load.free_lift_fraction", "fills the balloon on the ground: the launch volume " +
                                                format_number(y0[kVolume]) + " m3 exceeds the maximum " +
                                                format_number(max_m3) + " m3");
    e.add_other(InputError("balloon.max_volume_m3", "holds " + format_number(max_m3) +
                                                        " m3 at launch, less than the launch volume of " +
                                                        format_number(y0[kVolume]) + " m3 that the free lift asks for"));
    throw e;
  }
}

StateVector FlightModel::initial_state() const {
  // FROUDE "ROUTINE TO SET INITIAL VALUES OF R-K VARIABLES".
  const AirState air = atmosphere_.at(scenario_.launch.elevation_m);
  const GasProperties& gas = scenario_.model.gas;
  const double gross_kg = scenario_.balloon.balloon_mass_kg + scenario_.load.payload_mass_kg +
                          scenario_.load.ballast_mass_kg;
  // BE = (1 - RA/RG)*SW: the specific lift of gas at ambient temperature and pressure.
  const double specific_lift = air.density_kgpm3 * (1.0 - air_gas_constant_JpkgK / gas.gas_constant_JpkgK);
  // V0 = (1 + FL)*(WB + WP + WT)/BE.
  const double v0 = (1.0 + scenario_.load.free_lift_fraction) * gross_kg / specific_lift;
  StateVector y;
  y[kVelocity] = 0.0;
  y[kSuspendedMass] = scenario_.load.payload_mass_kg + scenario_.load.ballast_mass_kg;
  y[kAltitude] = scenario_.launch.elevation_m;
  y[kFilmTemperature] = air.temperature_K;
  y[kGasMass] = v0 * air.pressure_Pa / (gas.gas_constant_JpkgK * air.temperature_K);
  y[kGasTemperature] = air.temperature_K;
  y[kVolume] = v0;
  y[kOverpressure] = 0.0;  // Pg = Pa
  y[kVentedGas] = 0.0;
  return y;
}

double FlightModel::release_acceleration_mps2() const {
  // Eq. (1) with v = 0 at the launch state, the balloon just released.
  const StateVector y = initial_state();
  FlightMode mode;
  mode.launched = true;
  mode.free_convection = convection_switch(0.0, y, true) < 0.0;
  StateVector dy;
  derivatives(0.0, y, mode, dy);
  return dy[kVelocity];
}

double FlightModel::max_volume_m3(double suspended_mass_kg) const {
  // VT changes only when ballast is dropped: remember the last one.
  if (suspended_mass_kg != cached_suspended_kg_) {
    cached_suspended_kg_ = suspended_mass_kg;
    cached_max_volume_m3_ = envelope_.max_volume_m3(suspended_mass_kg);
  }
  return cached_max_volume_m3_;
}

double FlightModel::relative_air_velocity_mps(double t, const StateVector& y) const {
  double w = 0.0;
  if (!perturbations_.empty()) {
    PerturbationContext ctx{t, y[kAltitude], y[kVelocity], 0.0, y[kGasMass], y[kVolume], 0.0, 0.0, 0.0, 0.0, true,
                            false};
    for (const auto& p : perturbations_) w += p->vertical_air_velocity_mps(ctx);
  }
  return y[kVelocity] - w;
}

double FlightModel::convection_switch(double t, const StateVector& y, bool launched) const {
  if (!launched) return scenario_.launch.ground_wind_mps - scenario_.model.heat.effective_zero_velocity_mps;
  return std::abs(relative_air_velocity_mps(t, y)) - scenario_.model.heat.effective_zero_velocity_mps;
}

void FlightModel::derivatives(double t, const StateVector& y, const FlightMode& mode, StateVector& dy,
                              Diagnostics* out) const {
  const ModelSpec& model = scenario_.model;
  const GasProperties& gas = model.gas;
  const double v = y[kVelocity];
  const double z = y[kAltitude];
  const double tf = y[kFilmTemperature];
  const double wg = y[kGasMass];
  const double tg = y[kGasTemperature];
  const double volume = y[kVolume];

  if (!(air_cache_.altitude_m == z)) air_cache_ = {z, atmosphere_.at(z)};
  const AirState& air = air_cache_.air;
  const double vt = max_volume_m3(y[kSuspendedMass]);
  if (!(envelope_cache_.volume_m3 == volume && envelope_cache_.max_volume_m3 == vt))
    envelope_cache_ = {volume, vt, envelope_.state(volume, vt)};
  const EnvelopeState& env = envelope_cache_.state;
  const BubbleGeometry& bubble = env.bubble;
  const double gas_density = wg / volume;

  // BE = (1 - RA/RG*TR/Tg)*SW, the specific lift of the gas.
  const double specific_lift =
      air.density_kgpm3 * (1.0 - air_gas_constant_JpkgK / gas.gas_constant_JpkgK * air.temperature_K / tg);
  // Section 2.2.3: SR = HC + (HC - SA)*LOG10(.00626/BE), the IR receptor area, down to HC aloft.
  double ir_area = bubble.cross_section_m2;
  if (specific_lift >= ir_area_specific_lift_kgpm3)
    ir_area += (bubble.cross_section_m2 - env.surface_area_m2) * std::log10(ir_area_specific_lift_kgpm3 / specific_lift);
  // PG = DH*BE, the differential pressure at the apex.
  const double apex_differential = bubble.bubble_height_m * specific_lift * g0;

  if (!(sun_cache_.time_s == t && sun_cache_.altitude_m == z)) {
    const double cos_zenith = clock_.cos_zenith(t);
    sun_cache_ = {t, z, cos_zenith,
                  solar_environment(cos_zenith, z, air.pressure_Pa, launch_pressure_Pa_, albedo_, atmosphere_,
                                    solar_options_)};
  }
  const double qa = sun_cache_.cos_zenith;
  PerturbationContext ctx{t,  z,   v,     air.density_kgpm3, wg, volume, env.fractional_volume, 0.0, 0.0, qa,
                          mode.launched, mode.full};
  double air_w = 0.0;
  for (const auto& p : perturbations_) air_w += p->vertical_air_velocity_mps(ctx);
  // Before release the film sees the ground wind SPD instead of an ascent rate.
  const double relative = mode.launched ? v - air_w : 0.0;
  const double convection_speed = mode.launched ? relative : scenario_.launch.ground_wind_mps;
  const double reynolds = reynolds_number(bubble.diameter_m, air.density_kgpm3, relative, air.viscosity_Pa_s);
  const double froude = froude_number(relative, bubble.diameter_m);
  ctx.reynolds_number = reynolds;
  ctx.froude_number = froude;
  double cd = model.drag.coefficient(reynolds, froude, env.fractional_volume);
  for (const auto& p : perturbations_) cd *= p->drag_coefficient_factor(ctx);
  // A power sum whose terms cancel below zero pushes the balloon along its
  // motion; the integrator would crawl to a step of 1e-7 s and name nothing.
  // Only at a fractional volume above 0: a trial step that runs away can
  // pass through a negative volume, where VB^5 is negative for any terms.
  if (cd < 0.0 && env.fractional_volume > 0.0)
    throw InputError(model.drag.source.empty() ? "model.drag.terms" : model.drag.source,
                     "the drag terms sum to a negative drag coefficient (CD = " + format_number(cd) +
                                             " at Re = " + format_number(reynolds) + ", Fr = " + format_number(froude) +
                                             ", VB = " + format_number(env.fractional_volume) +
                                             "): the terms must give CD >= 0 wherever the flight goes");

  // Eq. (1): D[v] = (BUOY - DRAG - WS)/[(WS + CM*BUOY)/G], with DRAG = .5*RO*CD*HC*v*ABS(v).
  double system_mass = y[kSuspendedMass] + wg + scenario_.balloon.balloon_mass_kg;
  for (const auto& p : perturbations_) system_mass += p->carried_mass_kg(ctx);
  const double displaced_mass = air.density_kgpm3 * volume;
  const double drag = 0.5 * air.density_kgpm3 * cd * bubble.cross_section_m2 * relative * std::abs(relative);
  dy[kVelocity] = mode.launched ? (g0 * (displaced_mass - system_mass) - drag) /
                                      (system_mass + model.added_mass_coefficient * displaced_mass)
                                : 0.0;
  // Eq. (2): D[W] = -DB. The drop ends at the ballast_end event, at its
  // target and never below the payload, so the rate holds up to there: a cut
  // here at the payload put a kink inside the step that emptied the hopper,
  // and that event was found up to 4 s late (QA: 150 kg at 0.5 kg/s ended
  // at 1303.85 s, not 1300 s).
  dy[kSuspendedMass] = mode.launched ? -mode.ballast_rate_kgps : 0.0;
  // Eq. (3): D[Z] = v.
  dy[kAltitude] = mode.launched ? v : 0.0;

  const SolarEnvironment& sun = sun_cache_.sun;
  const HeatInputs heat_in{tg,
                           tf,
                           gas_density,
                           air.temperature_K,
                           air.density_kgpm3,
                           air.viscosity_Pa_s,
                           air.conductivity_WpmK,
                           air.ir_temperature_K,
                           convection_speed,
                           mode.free_convection,
                           bubble.diameter_m,
                           bubble.cross_section_m2,
                           env.surface_area_m2,
                           ir_area,
                           sun.direct_flux_Wpm2,
                           sun.reflected_flux_Wpm2};
  const HeatRates heat = heat_rates(heat_in, gas, model.film, model.heat);
  double film_heat = heat.film_W();
  double gas_heat = heat.gas_W();
  double gas_loss = 0.0;
  for (const auto& p : perturbations_) {
    film_heat += p->film_heat_W(ctx);
    gas_heat += p->gas_heat_W(ctx);
    gas_loss += p->gas_loss_kgps(ctx);
  }
  // Eq. (4): D[Tf] = (Q1 + Q2 + Q3 + Q4 - Q5 + Q6 + Q7)/(CF*WE).
  const double film_mass = env.film_mass_kg + model.whole_envelope_film_fraction *
                                                  (scenario_.balloon.balloon_mass_kg - env.film_mass_kg);
  dy[kFilmTemperature] = film_heat / (model.film.specific_heat_JpkgK * film_mass);

  const double valve_flow = mode.valve_open ? ev13_valve_flow_m3ps(apex_differential, air.density_kgpm3, gas_density) : 0.0;
  // Constant G and RA as printed, or the local gravity and gas constant that
  // VIRON's geopotential pressures imply.
  const double r = earth_radius_m / (earth_radius_m + z);
  const double g_hydro = model.readings.seed_hydrostatics ? g0 : g0 * r * r;
  const double r_air = model.readings.seed_hydrostatics ? seed_air_gas_constant_JpkgK : air_gas_constant_JpkgK;
  double duct_flow = 0.0;
  if (!mode.full) {
    // Eq. (5): D[Wg] = -VV*SWG.
    dy[kGasMass] = -valve_flow * gas_density - gas_loss;
    // Eq. (6): D[Tg] = (-Q1 - Q7 + Q8 + Q9 - Q10 + Q11 - SW*V*v)/[Wg*(CV + RG)].
    dy[kGasTemperature] = (gas_heat - air.density_kgpm3 * g_hydro * volume * dy[kAltitude]) /
                          (wg * (gas.cv_JpkgK + gas.gas_constant_JpkgK));
    // Eq. (7): D[V] = V*{D[Wg]/Wg + D[Tg]/Tg + v/(RA*Ta)}.
    dy[kVolume] = volume * (dy[kGasMass] / wg + dy[kGasTemperature] / tg +
                            g_hydro * dy[kAltitude] / (r_air * air.temperature_K));
    // Eq. (8): D[Pg] = -SW*v, less the air's D[Pa] = dPa/dZ*v.
    dy[kOverpressure] = -air.density_kgpm3 * g_hydro * dy[kAltitude] - air.pressure_gradient_Pa_per_m * dy[kAltitude];
  } else {
    const double pg = air.pressure_Pa + y[kOverpressure];
    duct_flow = duct_flow_m3ps(scenario_.balloon.duct_area_m2, y[kOverpressure], gas_density);
    // Eq. (5a): D[Wg] = -(VV + VD)*SWG.
    dy[kGasMass] = -(valve_flow + duct_flow) * gas_density - gas_loss;
    // Eq. (6a): D[Tg] = (-Q1 - Q7 + Q8 + Q9 - Q10 + Q11 - Pg*D[Wg]/SWG)/(Wg*CV); FROUDE uses PE for Pg.
    const double seed_work = -air.pressure_Pa * dy[kGasMass] / gas_density;
    const double open_work = pg * dy[kGasMass] / gas_density;
    double flow_work = model.readings.venting_heats_gas ? seed_work : open_work;
    if (model.venting_flow_work_factor) {
      // Between (and beyond) the two readings: -1 the seed's, +1 the open system's.
      const double k = *model.venting_flow_work_factor;
      flow_work = 0.5 * (1.0 + k) * open_work + 0.5 * (1.0 - k) * seed_work;
    }
    dy[kGasTemperature] = (gas_heat + flow_work) / (wg * gas.cv_JpkgK);
    // Eq. (7a): D[V] = 0.
    dy[kVolume] = 0.0;
    // Eq. (8a): D[Pg] = Pg*(D[Wg]/Wg + D[Tg]/Tg), less the air's D[Pa] = dPa/dZ*v.
    dy[kOverpressure] = pg * (dy[kGasMass] / wg + dy[kGasTemperature] / tg) -
                        air.pressure_gradient_Pa_per_m * dy[kAltitude];
  }
  dy[kVentedGas] = -dy[kGasMass];

  if (out) {
    out->air = air;
    out->max_volume_m3 = vt;
    out->envelope = env;
    out->envelope.film_mass_kg = film_mass;
    out->ir_area_m2 = ir_area;
    out->specific_lift_kgpm3 = specific_lift;
    out->apex_differential_Pa = apex_differential;
    out->relative_speed_mps = convection_speed;
    out->vertical_air_velocity_mps = air_w;
    out->reynolds_number = mode.launched ? reynolds
                                         : reynolds_number(bubble.diameter_m, air.density_kgpm3, convection_speed,
                                                           air.viscosity_Pa_s);
    out->froude_number = froude;
    out->drag_coefficient = cd;
    out->drag_N = drag;
    out->buoyancy_N = g0 * displaced_mass;
    out->weight_N = g0 * system_mass;
    out->gas_density_kgpm3 = gas_density;
    out->sun = sun;
    out->heat = heat;
    out->duct_flow_m3ps = duct_flow;
    out->valve_flow_m3ps = valve_flow;
    out->gas_loss_kgps = gas_loss;
  }
}

}  // namespace ascent
