#include "ascent/natural_shape.hpp"

#include <array>
#include <cmath>

#include "ascent/bubble_shape.hpp"
#include "ascent/error.hpp"

namespace ascent {

namespace {
constexpr double max_sigma = 1.25;  // UPSON's fits' range

// UPSON's DATA UP(8,3), seed lines 1874-1880 with the oracle README's
// readings 37-41 (UP(1,1)=1.235984785, UP(6,1)=+.196113802,
// UP(6,2)=2.25926217923E-04, UP(4,3), UP(5,3) from the first copy).
constexpr std::array<double, 7> area_fit = {1.235984785,  .3889874254, -.048794261, -.374649865,
                                            .1451693335, .196113802,  -.1170171769};
constexpr std::array<double, 7> sigma_fit = {0.0,
                                             .375469014941,
                                             -.0614844739632,
                                             .0179374540922,
                                             -1.83972293864e-03,
                                             2.25926217923e-04,
                                             -1.46417871814e-05};
constexpr std::array<double, 7> volume_fit = {.126055081,      .061374109851,   -8.63907397454e-03, -.090740353,
                                              .080087807233,   -6.0680228217e-03, -.0101107457963};

double polynomial(const std::array<double, 7>& c, double x) {
  double y = 0.0;
  for (auto it = c.rbegin(); it != c.rend(); ++it) y = y * x + *it;
  return y;
}
}  // namespace

// UPSON J=1: A/GL**2 = FCN(SIGMA), R**2 = .999999711.
double natural_shape_area_ratio(double sigma) { return polynomial(area_fit, sigma); }

// UPSON J=2: SIGMA = FCN(LOG(1+WB/(WT+WP))), R**2 = .999999998.
double natural_shape_sigma(double x) { return polynomial(sigma_fit, x); }

// UPSON J=3: V/GL**3 = FCN(SIGMA), R**2 = .999999324.
double natural_shape_volume_ratio(double sigma) { return polynomial(volume_fit, sigma); }

// FROUDE "ROUTINE TO ADJUST MAXIMUM BALLOON VOLUME DUE TO DEBALLASTING": X=LOG(1.+WB/(WT+WP)).
double flight_sigma(double balloon_mass_kg, double suspended_mass_kg) {
  return natural_shape_sigma(std::log(1.0 + balloon_mass_kg / suspended_mass_kg));
}

NaturalShapeDesign design_natural_shape(double max_volume_m3, double film_thickness_m, double cap_thickness_m,
                                        double cap_length_fraction, double suspended_mass_kg,
                                        double film_density_kgpm3, double fittings_fraction) {
  require_above("balloon.max_volume_m3", max_volume_m3, 0.0, "m3");
  require_above("balloon.film_thickness_m", film_thickness_m, 0.0, "m");
  require_above("load.payload_mass_kg + load.ballast_mass_kg", suspended_mass_kg, 0.0, "kg");
  // The balloon's mass for a load ratio sigma: film, caps and fittings of the natural shape that holds the volume.
  const auto design_for = [&](double sigma) {
    NaturalShapeDesign d{sigma, 0.0, 0.0, 0.0};
    d.gore_length_m = std::cbrt(max_volume_m3 / natural_shape_volume_ratio(sigma));
    d.envelope_area_m2 = natural_shape_area_ratio(sigma) * d.gore_length_m * d.gore_length_m;
    const double film_kg = d.envelope_area_m2 * film_density_kgpm3 * film_thickness_m;
    const double caps_kg =
        cap_area_fraction(cap_length_fraction, sigma) * d.envelope_area_m2 * film_density_kgpm3 * cap_thickness_m;
    d.balloon_mass_kg = film_kg * (1.0 + fittings_fraction) + caps_kg;
    return d;
  };
  NaturalShapeDesign d = design_for(0.1);
  bool in_range = true;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double next = flight_sigma(d.balloon_mass_kg, suspended_mass_kg);
    // Beyond 1.25 UPSON's fits do not hold, and a few steps on they give no shape at all (QA: a 1 kg load said "sigma -nan").
    if (!(next > 0.0 && next <= max_sigma)) {
      in_range = false;
      break;
    }
    const bool converged = std::abs(next - d.sigma) < 1e-12;
    d = design_for(next);
    if (converged) break;
  }
  if (!in_range || !(d.sigma > 0.0 && d.sigma <= max_sigma)) {
    // The lightest load: the one whose sigma, for the balloon of sigma 1.25, is 1.25.
    const NaturalShapeDesign at_limit = design_for(max_sigma);
    double lo = 0.0, hi = 6.0;  // SIGMA(X) rises through 1.25 between X = 3 and 4
    for (int i = 0; i < 60; ++i) (natural_shape_sigma(0.5 * (lo + hi)) < max_sigma ? lo : hi) = 0.5 * (lo + hi);
    const double lightest_kg = at_limit.balloon_mass_kg / std::expm1(hi);
    throw InputError("load.payload_mass_kg",
                     "with the ballast, " + format_number(suspended_mass_kg) +
                         " kg in all, is too light for a natural-shape balloon of " + format_number(max_volume_m3) +
                         " m3, whose envelope weighs some " + format_number(std::round(at_limit.balloon_mass_kg)) +
                         " kg at this film thickness: UPSON's fits hold for a load ratio sigma up to 1.25, which needs a "
                         "load of at least " + format_number(std::ceil(lightest_kg)) +
                         " kg (or give balloon.balloon_mass_kg)");
  }
  return d;
}

}  // namespace ascent
