// Heat transfer between the lifting gas, the balloon film and the
// environment: the seed's Q1..Q11 (Section 2.2), the Nusselt-number
// correlations of Tables 1-3 as named presets, and the gas and film
// properties of the seed's .GAF file.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "ascent/units.hpp"

namespace ascent {

// The seed's Stefan-Boltzmann constant BZ = 3.6995E-10 ft*lbf/(s*ft^2*R^4) in
// W/(m^2 K^4); 0.05 % below CODATA's 5.670374E-8, kept so decks reproduce FROUDE.
inline constexpr double stefan_boltzmann_Wpm2K4 =
    3.6995e-10 * units::J_per_ftlbf / units::m2_per_ft2 * 1.8 * 1.8 * 1.8 * 1.8;

// Gas constants of the .GAF file, in SI.
struct GasProperties {
  double viscosity_coefficient;     // ALF: viscosity = coefficient * T^exponent, Pa s with T in K
  double viscosity_exponent;        // BET
  double conductivity_factor_JpkgK; // GAM: conductivity = factor * viscosity, W/(m K)
  double cv_JpkgK;                  // CV, specific heat at constant volume
  double gas_constant_JpkgK;        // RG
  double prandtl_number;            // 0.67 for helium (Section 2.2.1)

  double viscosity_Pa_s(double temperature_K) const;
  double conductivity_WpmK(double temperature_K) const;
};

// Film constants of the .GAF file: specific heat, areal density per unit
// thickness, and Carlson's optical coefficients (solar "V" and IR "R" bands).
struct FilmProperties {
  double specific_heat_JpkgK;          // CF
  double density_kgpm3;                // WOW, lb/ft^2/mil read as a density
  double solar_absorptivity;           // AYV
  double solar_reflectivity;           // RYV
  double solar_transmissivity;         // TYV
  double ir_absorptivity;              // AYR (read, FROUDE uses AR = ER)
  double ir_emissivity;                // EYR
  double ir_reflectivity;              // RYR
  double ir_transmissivity;            // TYR
  double gas_solar_absorptivity;       // AYRG
};

// One piece of a Nusselt correlation Nu = a*(b + c*X^d), valid for X up to upper_limit.
struct NusseltPiece {
  double upper_limit;
  double a, b, c, d;
};

// A named correlation from Tables 1-3; X is Pr*Gr (free convection) or Re (forced).
struct NusseltCorrelation {
  std::string name;
  std::vector<NusseltPiece> pieces;
  double evaluate(double x) const;
};

enum class ConvectionKind { gas_film_free, film_air_free, film_air_forced };
// Presets by name; throws InputError listing the names when unknown.
NusseltCorrelation nusselt_preset(ConvectionKind kind, const std::string& name, const std::string& field);
std::vector<std::string> nusselt_preset_names(ConvectionKind kind);

struct HeatTransferOptions {
  std::array<double, 11> correction{1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};  // CQ1..CQ11
  double gas_film_nusselt_factor = 1.0;       // GN1
  double film_air_free_nusselt_factor = 1.0;  // GN2
  double film_air_forced_nusselt_factor = 1.0;// GN3
  NusseltCorrelation gas_film;
  NusseltCorrelation film_air_free;
  NusseltCorrelation film_air_forced;
  double air_prandtl_number = 0.67;           // printed .67 in both copies; Section 2.2.4.1 says 0.72
  double effective_zero_velocity_mps = 0.01 * units::m_per_ft;  // VL
  bool gas_absorption = false;                // AGAS: Carlson's Q7-Q11
  // The gas_ir effect's factor on Carlson's gas absorptivity AYRG and
  // emissivity EYRG (each at most 1): at 0 the film's AV and ER are AGAS = 0's.
  double gas_absorption_factor = 1.0;
  bool seed_gas_emissivity = true;            // EG = EYRG*TYR/(1.+RYR*EYRG1) as printed, else 1.-
};

// What the heat terms need to know about the balloon and its surroundings.
struct HeatInputs {
  double gas_temperature_K;
  double film_temperature_K;
  double gas_density_kgpm3;
  double air_temperature_K;
  double air_density_kgpm3;
  double air_viscosity_Pa_s;
  double air_conductivity_WpmK;
  double ir_temperature_K;             // TI
  double convection_speed_mps;         // |v| relative to the air, or the ground wind before launch
  bool film_air_free_convection;       // |v| < VL: the integrator switches it at located events
  double diameter_m;                   // DM
  double cross_section_m2;             // HC
  double surface_area_m2;              // SA
  double ir_area_m2;                   // SR
  double direct_solar_Wpm2;            // FV
  double reflected_solar_Wpm2;         // GS*FF*RL*f(AL,RE)*QA
};

struct HeatRates {
  std::array<double, 11> q{};  // Q1..Q11 in W, signs as in Eqs. (4) and (6)
  double film_W() const { return q[0] + q[1] + q[2] + q[3] - q[4] + q[5] + q[6]; }
  double gas_W() const { return -q[0] - q[6] + q[7] + q[8] - q[9] + q[10]; }
};

// Q1..Q11 of Section 2.2 as FROUDE computes them.
HeatRates heat_rates(const HeatInputs& in, const GasProperties& gas, const FilmProperties& film,
                     const HeatTransferOptions& options);

// PRGR: Prandtl * Grashof number.
double prandtl_grashof(double prandtl, double length_m, double density_kgpm3, double viscosity_Pa_s,
                       double temperature_K, double reference_temperature_K);

}  // namespace ascent
