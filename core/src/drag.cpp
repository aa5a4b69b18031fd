#include "ascent/drag.hpp"

#include <algorithm>
#include <cmath>

#include "ascent/units.hpp"

namespace ascent {

DragModel DragModel::constant(double cd) {
  DragModel m;
  m.kind = Kind::constant;
  m.constant_coefficient = cd;
  return m;
}

DragModel DragModel::power_sum(std::vector<DragTerm> terms, std::string title) {
  DragModel m;
  m.kind = Kind::power_sum;
  m.terms = std::move(terms);
  m.title = std::move(title);
  return m;
}

DragModel DragModel::sphere() {
  DragModel m;
  m.kind = Kind::sphere;
  return m;
}

namespace {
// x^e with x^0 = 1 (also at x = 0, as FROUDE's README requires) and a floor
// that keeps negative exponents finite when the balloon is at rest.
double power(double x, double e, double floor) {
  if (e == 0.0) return 1.0;
  return std::pow(e < 0.0 ? std::max(x, floor) : x, e);
}
}  // namespace

// FROUDE: CD = SUM(RFV(1,J)*(RN**RFV(2,J))*(FR**RFV(3,J))*(VB**RFV(4,J))), J=1,JSEG.
double DragModel::coefficient(double re, double fr, double vb) const {
  switch (kind) {
    case Kind::constant: return constant_coefficient;
    case Kind::sphere: return sphere_drag_coefficient(re);
    case Kind::power_sum: {
      double cd = 0.0;
      for (const DragTerm& t : terms)
        cd += t.coefficient * power(re, t.reynolds_exponent, 1.0) * power(fr, t.froude_exponent, 1e-8) *
              power(vb, t.fractional_volume_exponent, 1e-6);
      return cd;
    }
  }
  return constant_coefficient;
}

// FROUDE: RN=DM*SW*ABS(SPEED)/VS.
double reynolds_number(double diameter_m, double rho, double speed, double mu) {
  return diameter_m * rho * std::abs(speed) / mu;
}

// FINDCD: FRD=(SPEED**2)/(2.*XXRM*G), the Froude number on the bubble diameter.
double drag_speed_exponent(const DragTerm& term) { return 2.0 + term.reynolds_exponent + 2.0 * term.froude_exponent; }

double froude_number(double speed, double diameter_m) {
  return speed * speed / (units::standard_gravity_mps2 * diameter_m);
}

// Morrison, F. A. (2013) An Introduction to Fluid Mechanics, Eq. 8.83.
double sphere_drag_coefficient(double reynolds) {
  const double re = std::max(reynolds, 1e-6);
  const double a = re / 5.0;
  const double b = re / 2.63e5;
  const double c = re / 1e6;
  return 24.0 / re + 2.6 * a / (1.0 + std::pow(a, 1.52)) + 0.411 * std::pow(b, -7.94) / (1.0 + std::pow(b, -8.0)) +
         0.25 * c / (1.0 + c);
}

}  // namespace ascent
