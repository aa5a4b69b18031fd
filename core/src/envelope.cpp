#include "ascent/envelope.hpp"

#include <algorithm>
#include <cmath>

#include "ascent/error.hpp"
#include "ascent/natural_shape.hpp"

namespace ascent {

Envelope::Envelope(const BalloonSpec& spec, double film_density_kgpm3)
    : spec_(spec), film_density_kgpm3_(film_density_kgpm3) {
  // FROUDE "APPROXIMATE CAP WEIGHT ROUTINE": WC = UO*ABL*WOW*TCP*GL*GL.
  area_m2_ = natural_shape_area_ratio(spec.design_sigma) * spec.gore_length_m * spec.gore_length_m;
  cap_fraction_ = cap_area_fraction(spec.cap_length_m / spec.gore_length_m, spec.design_sigma);
  cap_mass_kg_ = cap_fraction_ * area_m2_ * film_density_kgpm3_ * spec.cap_thickness_m;
}

double Envelope::max_volume_m3(double suspended_mass_kg) const {
  // VT = V/GL**3(SIGMA in flight)*GL**3, at most VTM.
  const double sigma = flight_sigma(spec_.balloon_mass_kg, std::max(suspended_mass_kg, 1e-6));
  const double vt = natural_shape_volume_ratio(sigma) * std::pow(spec_.gore_length_m, 3);
  return std::min(vt, spec_.max_volume_m3);
}

EnvelopeState Envelope::state(double volume_m3, double max_volume_m3) const {
  EnvelopeState s{};
  s.fractional_volume = volume_m3 / max_volume_m3;
  s.bubble = bubble_geometry(s.fractional_volume, spec_.gore_length_m);
  // The cap encloses the bubble only in part while the generator gore is shorter than the cap.
  const double cap_fraction = s.bubble.generator_gore_m < spec_.cap_length_m
                                  ? cap_area_fraction(s.bubble.generator_gore_ratio, spec_.design_sigma)
                                  : cap_fraction_;
  // WE = SB*(WB-WC) + WOW*U*ABL*TCP*GL*GL, the film around the bubble (point (a) of the seed).
  s.film_mass_kg = s.bubble.surface_fraction * (spec_.balloon_mass_kg - cap_mass_kg_) +
                   film_density_kgpm3_ * cap_fraction * area_m2_ * spec_.cap_thickness_m;
  // SA = SB*ABL*GL*GL.
  s.surface_area_m2 = s.bubble.surface_fraction * area_m2_;
  return s;
}

BalloonSpec resolve_balloon(const BalloonSpec& in, const LoadSpec& load, double film_density) {
  BalloonSpec b = in;
  // Every field refused is named at once (InputErrors), before any is used.
  InputErrors problems;
  const auto check_range = [&](const char* field, double value, double lo, double hi, const char* unit) {
    problems.check([&] { require_range(field, value, lo, hi, unit); });
  };
  check_range("balloon.max_volume_m3", b.max_volume_m3, 10.0, 5e6, "m3");
  check_range("balloon.duct_area_m2", b.duct_area_m2, 0.0, 1000.0, "m2");
  check_range("balloon.cap_thickness_m", b.cap_thickness_m, 0.0, 1e-3, "m");
  check_range("balloon.film_thickness_m", b.film_thickness_m, 0.0, 1e-3, "m");
  // 0 asks for a value derived from the others; a negative one is a typing error.
  const auto zero_or_more = [&](const char* field, double value, const char* unit) {
    if (value < 0.0)
      problems.check([&] {
        throw InputError(field, std::string("must be 0 (derived from the other balloon values) or more (got ") +
                                    format_number(value) + (*unit ? std::string(" ") + unit : "") + ")");
      });
  };
  zero_or_more("balloon.balloon_mass_kg", b.balloon_mass_kg, "kg");
  zero_or_more("balloon.design_sigma", b.design_sigma, "");
  zero_or_more("balloon.gore_length_m", b.gore_length_m, "m");
  zero_or_more("balloon.cap_length_m", b.cap_length_m, "m");
  const double suspended = load.payload_mass_kg + load.ballast_mass_kg;
  problems.check([&] { require_above("load.payload_mass_kg", load.payload_mass_kg, 0.0, "kg"); });
  problems.throw_if_any();
  if (b.balloon_mass_kg <= 0.0) {
    if (b.film_thickness_m <= 0.0)
      throw InputError("balloon.balloon_mass_kg",
                       "give the balloon mass, or a film thickness to derive it from (both are missing)");
    const double cap_fraction = b.gore_length_m > 0.0 ? b.cap_length_m / b.gore_length_m : 0.35;
    const NaturalShapeDesign d = design_natural_shape(b.max_volume_m3, b.film_thickness_m, b.cap_thickness_m,
                                                      cap_fraction, suspended, film_density, 0.10);
    b.balloon_mass_kg = d.balloon_mass_kg;
    if (b.design_sigma <= 0.0) b.design_sigma = d.sigma;
    if (b.gore_length_m <= 0.0) b.gore_length_m = d.gore_length_m;
    if (b.cap_length_m <= 0.0 && b.cap_thickness_m > 0.0) b.cap_length_m = cap_fraction * b.gore_length_m;
  }
  require_range("balloon.balloon_mass_kg", b.balloon_mass_kg, 0.01, 20000.0, "kg");
  if (b.design_sigma <= 0.0) b.design_sigma = flight_sigma(b.balloon_mass_kg, suspended);
  require_range("balloon.design_sigma", b.design_sigma, 0.0, 1.25);
  if (b.gore_length_m <= 0.0) b.gore_length_m = std::cbrt(b.max_volume_m3 / natural_shape_volume_ratio(b.design_sigma));
  require_range("balloon.gore_length_m", b.gore_length_m, 1.0, 1000.0, "m");
  const double max_for_gore = natural_shape_volume_ratio(1.0) * std::pow(b.gore_length_m, 3);
  if (b.max_volume_m3 > 1.2 * max_for_gore)
    throw InputError("balloon.max_volume_m3", "is larger than any natural shape of gore length " +
                                                  format_number(b.gore_length_m) + " m can hold (" +
                                                  format_number(max_for_gore) + " m3)");
  require_range("balloon.cap_length_m", b.cap_length_m, 0.0, 0.7 * b.gore_length_m, "m");
  return b;
}

}  // namespace ascent
