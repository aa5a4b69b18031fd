// Aerodynamic drag coefficient models (Section 3): a constant, Dwyer's sum of
// power terms in Reynolds number, Froude number and fractional volume (the
// FROUDE program's .RFV model), and a Reynolds-number-only sphere curve.
#pragma once

#include <string>
#include <vector>

namespace ascent {

// One term A*Re^a*Fr^b*VB^c of FROUDE's drag model.
struct DragTerm {
  double coefficient;
  double reynolds_exponent;
  double froude_exponent;
  double fractional_volume_exponent;
};

struct DragModel {
  enum class Kind { constant, power_sum, sphere };
  Kind kind = Kind::constant;
  double constant_coefficient = 0.8;  // Kind::constant
  std::vector<DragTerm> terms;        // Kind::power_sum, 1 to 20 terms
  std::string title;                  // the .RFV title line, kept for export
  // Where the terms were given, for a message about them found in flight: an
  // .RFV's name, or "scenario.json: model.drag.terms"; empty, model.drag.terms.
  std::string source;

  static DragModel constant(double cd);
  static DragModel power_sum(std::vector<DragTerm> terms, std::string title = {});
  static DragModel sphere();

  double coefficient(double reynolds, double froude, double fractional_volume) const;
};

// A term's drag, 0.5*RO*CD*HC*v^2 with CD ~ Re^a*Fr^b, goes as v^(2 + a + 2b)
// (Re ~ v, Fr ~ v^2): the power of the speed it grows with.
double drag_speed_exponent(const DragTerm& term);

// Re = DM*rho*|v|/mu and Fr = v^2/(g*DM), with the bubble diameter DM as length.
double reynolds_number(double diameter_m, double air_density_kgpm3, double speed_mps, double air_viscosity_Pa_s);
double froude_number(double speed_mps, double diameter_m);

// Drag of a smooth sphere: Morrison's (2013) correlation, fitted for
// Re <= 1E6 and continued beyond it by its last term.
double sphere_drag_coefficient(double reynolds);

}  // namespace ascent
