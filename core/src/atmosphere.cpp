#include "ascent/atmosphere.hpp"

#include <algorithm>
#include <cmath>

#include "ascent/error.hpp"

namespace ascent {

// VIRON: geopotential altitude X = R*Z/(R+Z).
double geopotential_from_geometric(double z) { return earth_radius_m * z / (earth_radius_m + z); }

double geometric_from_geopotential(double h) { return earth_radius_m * h / (earth_radius_m - h); }

// VIRON: VS, Sutherland's law (1.458E-6 Pa s, S = 110.4 K).
double air_viscosity_Pa_s(double t) { return 1.458e-6 * t * std::sqrt(t) / (t + 110.4); }

// VIRON: CA, 1962 U.S. Standard Atmosphere thermal conductivity.
double air_conductivity_WpmK(double t) {
  // 10**(-12/T) = exp(-12*ln(10)/T)
  return 2.64638e-3 * t * std::sqrt(t) / (t + 245.4 * std::exp(-27.631021115928547 / t));
}

namespace {
// VIRON treats a layer as isothermal when its temperature change is below 0.01 K.
constexpr double isothermal_threshold_K = 0.01;
// The dry adiabatic lapse rate, g0/cp of dry air.
constexpr double dry_adiabatic_K_per_m = 9.8e-3;
}  // namespace

Atmosphere::Atmosphere(std::vector<SoundingLevel> levels, double reference_geopotential_m,
                       double reference_pressure_Pa, TropopauseRule rule)
    : levels_(std::move(levels)), rule_(rule) {
  if (levels_.size() < 2) throw InputError("atmosphere.levels", "needs at least two levels (got " +
                                                                     std::to_string(levels_.size()) + ")");
  for (std::size_t i = 0; i < levels_.size(); ++i) {
    const std::string where = "atmosphere.levels[" + std::to_string(i) + "]";
    require_range(where + ".temperature_K", levels_[i].temperature_K, 100.0, 400.0, "K");
    require_range(where + ".geopotential_altitude_m", levels_[i].geopotential_altitude_m, -5000.0, 120000.0,
                  "m");
    if (i > 0 && !(levels_[i].geopotential_altitude_m > levels_[i - 1].geopotential_altitude_m))
      throw InputError(where + ".geopotential_altitude_m",
                       "must be above the level before it (" +
                           format_number(levels_[i - 1].geopotential_altitude_m) + " m), got " +
                           format_number(levels_[i].geopotential_altitude_m) + " m");
  }
  require_above("atmosphere.reference_pressure_Pa", reference_pressure_Pa, 0.0, "Pa");
  // Not in the seed: VIRON carries the first layer's lapse rate down below
  // the first level (the air-mass altitude of a sunset ray, ZZ, lies under the
  // launch), and a steep first layer made the air there colder than 0 K: a
  // surface inversion of 11.7 K over 40 m, or a sounding 0.8 m apart with
  // 0.3 K of noise, gave NaN near sea level, and the flight stopped at sunset
  // (RandomSoundingsFlyEightHoursWithoutAModelError). An inversion is not
  // carried down, nor a lapse steeper than the dry adiabat.
  below_first_K_per_m_ =
      std::clamp((levels_[1].temperature_K - levels_[0].temperature_K) /
                     (levels_[1].geopotential_altitude_m - levels_[0].geopotential_altitude_m),
                 -dry_adiabatic_K_per_m, 0.0);

  log_pressure_.assign(levels_.size(), 0.0);
  for (std::size_t i = 1; i < levels_.size(); ++i)
    log_pressure_[i] = log_pressure_in_layer(static_cast<int>(i) - 1, levels_[i].geopotential_altitude_m);
  const double shift =
      std::log(reference_pressure_Pa) -
      log_pressure_in_layer(layer_index(reference_geopotential_m), reference_geopotential_m);
  for (double& lp : log_pressure_) lp += shift;

  // VIRON's IR model (FROUDE "IR MODEL [SIMILAR TO REF. 15, PAGE 57]").
  const auto& L = levels_;
  tropopause_m_ = L.back().geopotential_altitude_m;
  if (rule_ == TropopauseRule::first_warming) {
    for (std::size_t i = 1; i < L.size(); ++i) {
      if (L[i].temperature_K >= L[i - 1].temperature_K) {
        tropopause_m_ = L[i - 1].geopotential_altitude_m;
        break;
      }
    }
  } else {
    for (std::size_t i = 0; i + 1 < L.size(); ++i) {
      const double h = L[i].geopotential_altitude_m;
      if (pressure_at_geopotential(h) > 50000.0) continue;
      const double lapse = -(L[i + 1].temperature_K - L[i].temperature_K) /
                           (L[i + 1].geopotential_altitude_m - h);
      if (lapse > 0.002) continue;
      const double mean_lapse = (temperature_at_geopotential(h) - temperature_at_geopotential(h + 2000.0)) / 2000.0;
      if (mean_lapse <= 0.002) {
        tropopause_m_ = h;
        break;
      }
    }
  }
  // TIRO = 1.8*E(1,2) - 5.55 (Rankine), TIR1 = .74*TIRO, DTI = -.26*TIRO/(TROP-E(1,1)).
  ir_ground_K_ = L.front().temperature_K - 5.55 / 1.8;
  ir_top_K_ = 0.74 * ir_ground_K_;
  const double depth = tropopause_m_ - L.front().geopotential_altitude_m;
  ir_gradient_K_per_m_ = depth > 0.0 ? -0.26 * ir_ground_K_ / depth : 0.0;
}

std::vector<SoundingLevel> Atmosphere::us_standard_1962_levels() {
  // DATAFORM's table E: the 1962 U.S. Standard Atmosphere to 88.743 km'.
  return {{0.0, 288.15},     {11000.0, 216.65}, {20000.0, 216.65}, {32000.0, 228.65}, {47000.0, 270.65},
          {52000.0, 270.65}, {61000.0, 252.65}, {79000.0, 180.65}, {88743.0, 180.65}};
}

Atmosphere Atmosphere::us_standard_1962() {
  return Atmosphere(us_standard_1962_levels(), 0.0, 101325.0, TropopauseRule::first_warming);
}

Atmosphere Atmosphere::with_reference_pressure(double geopotential_altitude_m, double pressure_Pa) const {
  return Atmosphere(levels_, geopotential_altitude_m, pressure_Pa, rule_);
}

// Not in the seed: a sounding's temperature error (effect air_temperature).
Atmosphere Atmosphere::with_temperature_offsets(double from_m, double troposphere_K, double stratosphere_K) const {
  constexpr double surface_layer_m = 500.0;
  constexpr double tropopause_layer_m = 1000.0;
  const double top_of_surface_layer = std::min(from_m + surface_layer_m, std::max(tropopause_m_, from_m));
  const auto offset = [&](double h) {
    if (h <= from_m) return 0.0;
    if (h < top_of_surface_layer) return troposphere_K * (h - from_m) / (top_of_surface_layer - from_m);
    if (h <= tropopause_m_) return troposphere_K;
    if (h < tropopause_m_ + tropopause_layer_m)
      return troposphere_K + (stratosphere_K - troposphere_K) * (h - tropopause_m_) / tropopause_layer_m;
    return stratosphere_K;
  };
  // The offset's corners join the sounding's levels, so that the profile is
  // exactly the sounding's plus the offset.
  std::vector<double> heights;
  for (const SoundingLevel& l : levels_) heights.push_back(l.geopotential_altitude_m);
  const double bottom = heights.front();
  const double top = heights.back();
  for (double h : {from_m, top_of_surface_layer, tropopause_m_, tropopause_m_ + tropopause_layer_m})
    if (h > bottom && h < top) heights.push_back(h);
  std::sort(heights.begin(), heights.end());
  std::vector<SoundingLevel> levels;
  for (double h : heights) {
    if (!levels.empty() && h - levels.back().geopotential_altitude_m < 1.0) continue;
    levels.push_back({h, temperature_at_geopotential(h) + offset(h)});
  }
  Atmosphere air(std::move(levels), from_m, pressure_at_geopotential(from_m), rule_);
  // The offsets do not move the tropopause, nor the IR model's constants
  // (the first level, where they start, is the sounding's).
  air.tropopause_m_ = tropopause_m_;
  air.ir_ground_K_ = ir_ground_K_;
  air.ir_top_K_ = ir_top_K_;
  air.ir_gradient_K_per_m_ = ir_gradient_K_per_m_;
  return air;
}

// Not in the seed: the tropopause higher or lower than the sounding's (effect tropopause).
double Atmosphere::cold_point_geopotential_m() const {
  // The profile is piecewise linear: its coldest point is a level (or the tropopause itself).
  double coldest = tropopause_m_;
  double coldest_K = temperature_at_geopotential(tropopause_m_);
  for (const SoundingLevel& l : levels_)
    if (l.geopotential_altitude_m > tropopause_m_ && l.geopotential_altitude_m <= tropopause_m_ + cold_point_window_m &&
        l.temperature_K < coldest_K) {
      coldest = l.geopotential_altitude_m;
      coldest_K = l.temperature_K;
    }
  return coldest;
}

Atmosphere Atmosphere::with_tropopause_shift(double from_m, double shift_m) const {
  if (shift_m == 0.0) return *this;
  const double old_top = cold_point_geopotential_m();
  // Guard: the range of the effect keeps the new tropopause this far above the launch.
  const double lowest = std::max(from_m, levels_.front().geopotential_altitude_m) + 1000.0;
  const double shift = std::max(shift_m, std::min(0.0, lowest - old_top));
  const double new_top = old_top + shift;
  const double rejoin_from = old_top + std::abs(shift);
  const double rejoin_to = rejoin_from + tropopause_rejoin_layer_m;
  // The troposphere's lapse rate: its mean over the 2 km below the cold
  // point (a single thin layer of a radiosonde's is noise), at most the
  // dry adiabatic 9.8 K/km (a steeper one is the sounding's error, and would
  // cool the new tropopause without bound), 6.5 K/km if that air does not cool.
  const double below = std::max(old_top - 2000.0, levels_.front().geopotential_altitude_m);
  double lapse_K_per_m = 6.5e-3;
  if (old_top > below) {
    const double cooling = (temperature_at_geopotential(below) - temperature_at_geopotential(old_top)) / (old_top - below);
    if (cooling > 0.0) lapse_K_per_m = std::min(cooling, dry_adiabatic_K_per_m);
  }
  const double top_K =
      shift > 0.0 ? temperature_at_geopotential(old_top) - lapse_K_per_m * shift : temperature_at_geopotential(new_top);
  const double bottom = std::min(old_top, new_top);
  // The raised troposphere, where the sounding is not colder already, or the
  // isothermal air above the lowered tropopause, where it is not warmer: a
  // tropopause moved up cools the air and one moved down warms it, whatever
  // the sounding.
  const auto moved = [&](double h) {
    const double t = temperature_at_geopotential(h);
    return shift > 0.0 ? std::min(t, temperature_at_geopotential(old_top) - lapse_K_per_m * (h - old_top))
                       : std::max(t, top_K);
  };
  // Then that difference from the sounding at rejoin_from falls linearly to 0
  // over the rejoin layer, so that a small shift changes the sounding little,
  // whatever levels it has above its tropopause.
  const double rejoin_offset_K = moved(rejoin_from) - temperature_at_geopotential(rejoin_from);
  const auto shifted = [&](double h) {
    const double t = temperature_at_geopotential(h);
    if (h <= bottom || h >= rejoin_to) return t;
    if (h <= rejoin_from) return moved(h);
    return t + rejoin_offset_K * (rejoin_to - h) / tropopause_rejoin_layer_m;
  };
  // The sounding's levels and the corners of the change.
  std::vector<double> heights;
  for (const SoundingLevel& l : levels_) heights.push_back(l.geopotential_altitude_m);
  for (double h : {bottom, new_top, rejoin_from, rejoin_to}) heights.push_back(h);
  std::sort(heights.begin(), heights.end());
  std::vector<SoundingLevel> levels;
  for (double h : heights) {
    if (!levels.empty() && h - levels.back().geopotential_altitude_m < 1.0) continue;
    levels.push_back({h, shifted(h)});
  }
  return Atmosphere(std::move(levels), from_m, pressure_at_geopotential(from_m), rule_);
}

int Atmosphere::layer_index(double h) const {
  // Layer i spans levels i..i+1; below the first level layer 0 is extended
  // down, above the last level the air is isothermal (index n-1).
  const auto it = std::upper_bound(levels_.begin(), levels_.end(), h,
                                   [](double x, const SoundingLevel& l) { return x < l.geopotential_altitude_m; });
  const int i = static_cast<int>(it - levels_.begin()) - 1;
  return std::clamp(i, 0, static_cast<int>(levels_.size()) - 1);
}

double Atmosphere::layer_lapse_K_per_m(int i, double h, bool& isothermal) const {
  const SoundingLevel& base = levels_[static_cast<std::size_t>(i)];
  if (i == 0 && h < base.geopotential_altitude_m) {
    isothermal = below_first_K_per_m_ == 0.0 ||
                 std::abs(levels_[1].temperature_K - base.temperature_K) < isothermal_threshold_K;
    return below_first_K_per_m_;
  }
  isothermal = true;
  if (static_cast<std::size_t>(i) + 1 >= levels_.size()) return 0.0;
  const SoundingLevel& top = levels_[static_cast<std::size_t>(i) + 1];
  const double dT = top.temperature_K - base.temperature_K;
  // VIRON: RR = DY/DX, a layer of constant lapse rate unless |DY| < 0.01 K.
  isothermal = std::abs(dT) < isothermal_threshold_K;
  return dT / (top.geopotential_altitude_m - base.geopotential_altitude_m);
}

Atmosphere::LayerPoint Atmosphere::layer_point(int i, double h) const {
  LayerPoint p{};
  p.layer = static_cast<std::size_t>(i);
  const SoundingLevel& base = levels_[p.layer];
  p.above_base_m = h - base.geopotential_altitude_m;
  p.isothermal = true;
  p.lapse_K_per_m = layer_lapse_K_per_m(i, h, p.isothermal);
  // VIRON: the temperature linear in geopotential altitude within the layer.
  p.temperature_K = base.temperature_K + p.lapse_K_per_m * p.above_base_m;
  return p;
}

double Atmosphere::log_pressure_at(const LayerPoint& p) const {
  const double base_K = levels_[p.layer].temperature_K;
  // VIRON: P = PX*EXP(-CC*DX/E(JX,2)), an isothermal layer.
  if (p.isothermal) return log_pressure_[p.layer] - hydrostatic_constant_K_per_m * p.above_base_m / base_K;
  // VIRON: P = PX*(E(JX,2)/TK)**(CC/RR), a layer of constant lapse rate.
  return log_pressure_[p.layer] + (hydrostatic_constant_K_per_m / p.lapse_K_per_m) * std::log(base_K / p.temperature_K);
}

// VIRON's P(X) differentiated: d(ln P)/dX = -CC/T in either kind of layer.
double Atmosphere::log_pressure_slope_at(const LayerPoint& p) const {
  if (p.isothermal) return -hydrostatic_constant_K_per_m / levels_[p.layer].temperature_K;
  return -hydrostatic_constant_K_per_m / p.temperature_K;
}

double Atmosphere::temperature_at_geopotential(double h) const { return layer_point(layer_index(h), h).temperature_K; }

double Atmosphere::pressure_at_geopotential(double h) const {
  return std::exp(log_pressure_in_layer(layer_index(h), h));
}

double Atmosphere::pressure_Pa(double z) const { return pressure_at_geopotential(geopotential_from_geometric(z)); }

AirState Atmosphere::at(double z) const {
  AirState a{};
  a.geopotential_altitude_m = geopotential_from_geometric(z);
  const LayerPoint p = layer_point(layer_index(a.geopotential_altitude_m), a.geopotential_altitude_m);
  a.pressure_Pa = std::exp(log_pressure_at(p));
  a.temperature_K = p.temperature_K;
  a.density_kgpm3 = a.pressure_Pa / (air_gas_constant_JpkgK * a.temperature_K);
  // dP/dZ = P*d(ln P)/dX*dX/dZ with dX/dZ = (R/(R+Z))^2.
  const double r = earth_radius_m / (earth_radius_m + z);
  a.pressure_gradient_Pa_per_m = a.pressure_Pa * log_pressure_slope_at(p) * r * r;
  a.viscosity_Pa_s = air_viscosity_Pa_s(a.temperature_K);
  a.conductivity_WpmK = air_conductivity_WpmK(a.temperature_K);
  // VIRON: TI = TIR1, or TIRO + DTI*(X - E(1,1)) below the tropopause.
  a.ir_temperature_K = a.geopotential_altitude_m < tropopause_m_
                           ? ir_ground_K_ + ir_gradient_K_per_m_ *
                                                (a.geopotential_altitude_m - levels_.front().geopotential_altitude_m)
                           : ir_top_K_;
  return a;
}

}  // namespace ascent
