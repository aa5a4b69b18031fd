#include "ascent/heat_transfer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ascent/error.hpp"

namespace ascent {

namespace {
constexpr double no_limit = std::numeric_limits<double>::infinity();

struct Preset {
  const char* name;
  std::vector<NusseltPiece> pieces;
};

// Table 1: free convection between the gas and the film, Nu = a*(b + c*(Pr*Gr)**d).
const std::vector<Preset>& gas_film_presets() {
  static const std::vector<Preset> p = {
      // FROUDE as printed: Carlson's b, c, d with a = 1 (the seed puts a in GN1).
      {"dwyer_1985", {{1.5e8, 1.0, 2.0, 0.60, 0.25}, {no_limit, 1.0, 0.0, 0.13, 1.0 / 3.0}}},
      {"carlson_horn_1981", {{1.5e8, 2.5, 2.0, 0.60, 0.25}, {no_limit, 2.5, 0.0, 0.13, 1.0 / 3.0}}},
      {"germeles_1966", {{no_limit, 1.0, 0.0, 0.13, 0.33}}},
      {"fujii_1973", {{no_limit, 1.0, 0.0, 0.65, 0.25}}},
      {"kreith_kreider_1974", {{1e9, 3.0, 0.0, 0.58, 0.25}, {no_limit, 3.0, 0.0, 0.13, 0.33}}},
      {"balis_crema_1978", {{no_limit, 1.0, 0.0, 0.12, 0.33}}},
  };
  return p;
}

// Table 2: free convection between the film and the air.
const std::vector<Preset>& film_air_free_presets() {
  static const std::vector<Preset> p = {
      {"dwyer_1985", {{no_limit, 1.0, 2.0, 0.60, 0.25}}},
      {"carlson_horn_1981", {{no_limit, 1.0, 2.0, 0.60, 0.25}}},
      {"hall_1952", {{no_limit, 1.0, 0.0, 0.50, 0.25}}},
      {"germeles_1966", {{no_limit, 1.0, 0.0, 0.13, 0.33}}},
      {"fujii_1973", {{no_limit, 1.0, 0.0, 0.65, 0.25}}},
      {"kreith_kreider_1974", {{no_limit, 1.0, 2.0, 0.60, 0.25}}},
      {"balis_crema_1978", {{no_limit, 1.0, 0.0, 0.56, 0.25}}},
  };
  return p;
}

// Table 3: forced convection between the film and the air, Nu = b + c*Re**d.
const std::vector<Preset>& film_air_forced_presets() {
  static const std::vector<Preset> p = {
      {"dwyer_1985", {{no_limit, 1.0, 0.0, 0.37, 0.60}}},
      {"carlson_horn_1981", {{no_limit, 1.0, 0.0, 0.37, 0.60}}},
      // Carlson and Horn's constant for balloons above 19E6 ft^3, which Dwyer drops.
      {"carlson_horn_1981_large", {{no_limit, 1.0, 0.0, 0.74, 0.60}}},
      {"germeles_1966", {{no_limit, 1.0, 0.0, 0.37, 0.60}}},
      {"fujii_1973", {{no_limit, 1.0, 0.0, 0.52, 0.50}}},
      {"kreith_kreider_1974",
       {{4e4, 1.0, 2.0, 0.30, 0.57}, {1.4e5, 1.0, 2.0, 0.41, 0.55}, {no_limit, 1.0, 0.0, 0.03, 0.80}}},
  };
  return p;
}

const std::vector<Preset>& presets(ConvectionKind kind) {
  switch (kind) {
    case ConvectionKind::gas_film_free: return gas_film_presets();
    case ConvectionKind::film_air_free: return film_air_free_presets();
    case ConvectionKind::film_air_forced: return film_air_forced_presets();
  }
  return gas_film_presets();
}
}  // namespace

double GasProperties::viscosity_Pa_s(double t) const { return viscosity_coefficient * std::pow(t, viscosity_exponent); }

double GasProperties::conductivity_WpmK(double t) const { return conductivity_factor_JpkgK * viscosity_Pa_s(t); }

namespace {
// x^d with the exponents of Tables 1-3 taken the cheap way.
double power(double x, double d) {
  if (d == 0.25) return std::sqrt(std::sqrt(x));
  if (d == 1.0 / 3.0) return std::cbrt(x);
  return std::pow(x, d);
}

double fourth(double x) {
  const double x2 = x * x;
  return x2 * x2;
}
}  // namespace

double NusseltCorrelation::evaluate(double x) const {
  for (const NusseltPiece& p : pieces) {
    if (x <= p.upper_limit) return p.a * (p.b + p.c * power(x, p.d));
  }
  const NusseltPiece& last = pieces.back();
  return last.a * (last.b + last.c * power(last.d == 0 ? 1.0 : x, last.d));
}

NusseltCorrelation nusselt_preset(ConvectionKind kind, const std::string& name, const std::string& field) {
  for (const Preset& p : presets(kind))
    if (name == p.name) return {p.name, p.pieces};
  std::string allowed;
  for (const Preset& p : presets(kind)) allowed += (allowed.empty() ? "" : ", ") + std::string(p.name);
  throw InputError(field, "unknown correlation " + quoted(name) + " (allowed: " + allowed + ")");
}

std::vector<std::string> nusselt_preset_names(ConvectionKind kind) {
  std::vector<std::string> names;
  for (const Preset& p : presets(kind)) names.emplace_back(p.name);
  return names;
}

// PRGR: X0 = G*PR*L*((L*SW/VS)**2)*ABS(T - TREF)/TREF.
double prandtl_grashof(double prandtl, double length_m, double density, double viscosity, double t, double t_ref) {
  const double r = length_m * density / viscosity;
  return units::standard_gravity_mps2 * prandtl * length_m * r * r * std::abs(t - t_ref) / t_ref;
}

HeatRates heat_rates(const HeatInputs& in, const GasProperties& gas, const FilmProperties& film,
                     const HeatTransferOptions& o) {
  HeatRates r;
  auto& q = r.q;
  const auto& cq = o.correction;
  const double tg = in.gas_temperature_K;
  const double tf = in.film_temperature_K;
  const double sigma = stefan_boltzmann_Wpm2K4;

  // Effective optical properties (Carlson's model, FROUDE "SEE REF. 19, EQ. 24").
  const double ayrg = o.gas_absorption ? std::min(1.0, o.gas_absorption_factor * film.gas_solar_absorptivity) : 0.0;
  const double ayrg1 = 1.0 - ayrg;
  const double av = film.solar_absorptivity * (1.0 + film.solar_transmissivity * ayrg1 /
                                                         (1.0 - film.solar_reflectivity * ayrg1));
  const double ag = ayrg * film.solar_transmissivity / (1.0 - film.solar_reflectivity * ayrg1);
  const double eyrg = o.gas_absorption ? std::min(1.0, o.gas_absorption_factor * 3.42e-6 * std::pow(tg, 0.8152)) : 0.0;
  const double eyrg1 = 1.0 - eyrg;
  const double er = film.ir_emissivity * (1.0 + film.ir_transmissivity * eyrg1 /
                                                    (1.0 - film.ir_reflectivity * eyrg1));
  const double ar = er;
  const double ei = eyrg * film.ir_emissivity / (1.0 - film.ir_reflectivity * eyrg1);
  const double eg = eyrg * film.ir_transmissivity /
                    (o.seed_gas_emissivity ? 1.0 + film.ir_reflectivity * eyrg1 : 1.0 - film.ir_reflectivity * eyrg1);

  // Q1, Section 2.2.1: free convection between the gas and the balloon wall.
  const double gas_viscosity = gas.viscosity_Pa_s(tg);
  const double gas_pg = prandtl_grashof(gas.prandtl_number, in.diameter_m, in.gas_density_kgpm3, gas_viscosity, tf, tg);
  q[0] = cq[0] * o.gas_film_nusselt_factor * o.gas_film.evaluate(gas_pg) * in.surface_area_m2 * (tg - tf) *
         gas.conductivity_factor_JpkgK * gas_viscosity / in.diameter_m;
  // Q2, Section 2.2.2: direct solar energy absorbed by the wall.
  q[1] = cq[1] * av * in.direct_solar_Wpm2 * in.cross_section_m2;
  // Q3, Section 2.2.3: IR absorbed by the wall on the receptor area SR.
  const double ti4 = fourth(in.ir_temperature_K);
  q[2] = cq[2] * ar * sigma * in.ir_area_m2 * ti4;
  // Q4, Section 2.2.4: free (|v| < VL) or forced convection between the wall and the air.
  double nusselt_air;
  if (in.film_air_free_convection) {
    const double air_pg = prandtl_grashof(o.air_prandtl_number, in.diameter_m, in.air_density_kgpm3,
                                          in.air_viscosity_Pa_s, tf, in.air_temperature_K);
    nusselt_air = o.film_air_free_nusselt_factor * o.film_air_free.evaluate(air_pg);
  } else {
    const double reynolds =
        in.diameter_m * in.air_density_kgpm3 * std::abs(in.convection_speed_mps) / in.air_viscosity_Pa_s;
    nusselt_air = o.film_air_forced_nusselt_factor * o.film_air_forced.evaluate(reynolds);
  }
  q[3] = cq[3] * in.surface_area_m2 * (in.air_temperature_K - tf) * in.air_conductivity_WpmK * nusselt_air /
         in.diameter_m;
  // Q5, Section 2.2.5: IR emitted by the wall.
  q[4] = cq[4] * er * sigma * in.surface_area_m2 * fourth(tf);
  // Q6, Section 2.2.6: reflected solar energy absorbed by the wall (area 2*HC).
  q[5] = cq[5] * av * 2.0 * in.cross_section_m2 * in.reflected_solar_Wpm2;
  if (ei != 0.0) {
    // Q7, Section 2.2.7: radiative exchange between the gas and the wall.
    q[6] = cq[6] * ei * sigma * (fourth(tg) - fourth(tf)) * in.surface_area_m2;
    // Q8, Section 2.2.8: direct solar energy absorbed by the gas.
    q[7] = cq[7] * ag * in.direct_solar_Wpm2 * in.cross_section_m2;
    // Q9, Section 2.2.9: reflected solar energy absorbed by the gas.
    q[8] = cq[8] * ag * 2.0 * in.cross_section_m2 * in.reflected_solar_Wpm2;
    // Q10, Section 2.2.10: IR emitted by the gas.
    q[9] = cq[9] * eg * sigma * in.surface_area_m2 * fourth(tg);
    // Q11, Section 2.2.11: IR absorbed by the gas on the receptor area SR.
    q[10] = cq[10] * eg * sigma * in.ir_area_m2 * ti4;
  }
  return r;
}

}  // namespace ascent
