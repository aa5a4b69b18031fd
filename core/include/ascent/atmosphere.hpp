// The atmosphere the balloon flies through (the seed's subroutine VIRON):
// temperature piecewise linear in geopotential altitude, pressure hydrostatic
// from one reference pressure, air properties from the 1962 U.S. Standard
// Atmosphere formulas, and the seed's infrared radiation temperature model.
#pragma once

#include <string>
#include <vector>

namespace ascent {

// Radius of the Earth used for geopotential altitude (1962 U.S. Standard Atmosphere r0).
inline constexpr double earth_radius_m = 6356766.0;
// Specific gas constant of dry air, J/(kg K).
inline constexpr double air_gas_constant_JpkgK = 287.05287;
// g0/R of air in K per geopotential metre: VIRON's CC = 34.163195 K/km.
inline constexpr double hydrostatic_constant_K_per_m = 34.163195e-3;

// VIRON: X = R*Z/(R+Z), geometric to geopotential altitude.
double geopotential_from_geometric(double geometric_altitude_m);
double geometric_from_geopotential(double geopotential_altitude_m);

struct SoundingLevel {
  double geopotential_altitude_m;
  double temperature_K;
};

// How the tropopause is found; it sets the height at which the seed's IR
// radiation temperature stops falling.
enum class TropopauseRule {
  first_warming,  // the seed: the first level above which temperature does not fall
  wmo,            // WMO 1957: lowest level above 500 hPa where the lapse rate drops to 2 K/km
                  // and stays at or below 2 K/km on average over the next 2 km
};

struct AirState {
  double geopotential_altitude_m;
  double temperature_K;
  double pressure_Pa;
  double density_kgpm3;
  double pressure_gradient_Pa_per_m;  // dP/dZ in geometric altitude, the slope of VIRON's pressure
  double viscosity_Pa_s;
  double conductivity_WpmK;
  double ir_temperature_K;  // VIRON's TI: equilibrium radiation temperature
};

class Atmosphere {
 public:
  // levels: strictly increasing altitude, at least two. The pressure is fixed
  // by reference_pressure_Pa at reference_geopotential_m (VIRON uses the first
  // level and the launch-site pressure PO).
  Atmosphere(std::vector<SoundingLevel> levels, double reference_geopotential_m, double reference_pressure_Pa,
             TropopauseRule rule = TropopauseRule::first_warming);

  // 1962 U.S. Standard Atmosphere to 88.743 km', 101325 Pa at sea level.
  static Atmosphere us_standard_1962();
  static std::vector<SoundingLevel> us_standard_1962_levels();

  AirState at(double geometric_altitude_m) const;
  double pressure_at_geopotential(double geopotential_altitude_m) const;
  double temperature_at_geopotential(double geopotential_altitude_m) const;
  double pressure_Pa(double geometric_altitude_m) const;

  // The same temperature profile with the pressure pinned elsewhere (a
  // measured launch-site pressure).
  Atmosphere with_reference_pressure(double geopotential_altitude_m, double pressure_Pa) const;

  // The same air, warmer or colder than the sounding: the temperature plus an
  // offset that is 0 at and below from_geopotential_m (the launch site, where
  // the temperature is measured), rises to troposphere_K over the next 500 m,
  // holds to the tropopause and goes to stratosphere_K over the 1,000 m above
  // it. Piecewise linear, as the sounding; the pressure at from_geopotential_m
  // is kept, and above it follows hydrostatically. The tropopause and the IR
  // temperature model stay the sounding's.
  Atmosphere with_temperature_offsets(double from_geopotential_m, double troposphere_K, double stratosphere_K) const;

  // The same sounding with its tropopause (its cold point,
  // cold_point_geopotential_m) shift_m higher (+) or lower. Higher: the troposphere's lapse rate (its
  // mean over the 2 km below the cold point, at most 9.8 K/km, or 6.5 K/km if
  // that air does not cool) goes on to the new tropopause, which is colder,
  // wherever the sounding is not colder already. Lower: the new tropopause
  // keeps the sounding's temperature there and the air above it is isothermal
  // up to |shift_m| above the old one, wherever the sounding is not warmer.
  // The difference from the sounding there then falls linearly to 0 over
  // tropopause_rejoin_layer_m. Piecewise linear, as the sounding; the
  // pressure at from_geopotential_m is kept (the new tropopause stays at
  // least 1,000 m above it), and the tropopause and the IR temperature model
  // are found afresh from the levels.
  static constexpr double tropopause_rejoin_layer_m = 2000.0;
  Atmosphere with_tropopause_shift(double from_geopotential_m, double shift_m) const;

  const std::vector<SoundingLevel>& levels() const { return levels_; }
  double tropopause_geopotential_m() const { return tropopause_m_; }
  // The coldest point from the tropopause to cold_point_window_m above it (a
  // WMO tropopause, where the lapse rate falls to 2 K/km, may lie below it).
  static constexpr double cold_point_window_m = 3000.0;
  double cold_point_geopotential_m() const;
  TropopauseRule tropopause_rule() const { return rule_; }
  // IR model constants (VIRON's TIRO, TIR1, DTI).
  double ir_temperature_ground_K() const { return ir_ground_K_; }
  double ir_temperature_above_tropopause_K() const { return ir_top_K_; }

 private:
  int layer_index(double geopotential_m) const;
  // dT/dX of layer i at X, and whether VIRON takes it as isothermal; below the
  // first level, the first layer's, bounded (below_first_K_per_m_).
  double layer_lapse_K_per_m(int i, double geopotential_m, bool& isothermal) const;
  // A geopotential altitude within layer i, with what the pressure, its slope
  // and the temperature there share (found once for all three).
  struct LayerPoint {
    std::size_t layer;
    double above_base_m;  // DX, from the layer's base level
    double lapse_K_per_m;
    bool isothermal;
    double temperature_K;
  };
  LayerPoint layer_point(int i, double geopotential_m) const;
  double log_pressure_at(const LayerPoint& p) const;
  double log_pressure_slope_at(const LayerPoint& p) const;
  double log_pressure_in_layer(int i, double geopotential_m) const { return log_pressure_at(layer_point(i, geopotential_m)); }

  std::vector<SoundingLevel> levels_;
  std::vector<double> log_pressure_;  // ln(Pa) at each level
  // dT/dX below the first level: the first layer's, from 0 (no inversion) to
  // the dry adiabat's -9.8 K/km, so the air below the sounding stays warmer
  // than 0 K however deep it goes.
  double below_first_K_per_m_ = 0.0;
  TropopauseRule rule_;
  double tropopause_m_ = 0.0;
  double ir_ground_K_ = 0.0;
  double ir_top_K_ = 0.0;
  double ir_gradient_K_per_m_ = 0.0;
};

// Air properties of the 1962 U.S. Standard Atmosphere.
double air_viscosity_Pa_s(double temperature_K);
double air_conductivity_WpmK(double temperature_K);

}  // namespace ascent
