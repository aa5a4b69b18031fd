// Section 3.3: a drag coefficient model in Reynolds number, Froude number and
// fractional volume fitted to the inverted drag coefficients by regression,
// segregated below and above the tropopause as Section 3.2 recommends.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "ascent/drag.hpp"
#include "ascent/drag_inversion.hpp"

namespace ascent {

struct FittedValue {
  double value;
  double standard_error;
};

struct DragFit {
  std::string method;   // "log_linear": ln CD = ln A + a ln Re + b ln Fr + c ln VB
                        // "nonlinear":  CD = C0 + A G^e, G the dominant group
  std::string segment;  // "all", "below_tropopause", "above_tropopause"
  std::size_t points = 0;
  FittedValue offset{0.0, 0.0};       // C0 (nonlinear only)
  FittedValue coefficient{0.0, 0.0};  // A
  FittedValue reynolds_exponent{0.0, 0.0};
  FittedValue froude_exponent{0.0, 0.0};
  FittedValue fractional_volume_exponent{0.0, 0.0};
  double r_squared = 0.0;             // of CD (log_linear: of ln CD)
  double rms_residual = 0.0;          // of CD
  // R^2 of ln CD against each group alone, and the part of R^2 only that
  // group explains (the drop when it is left out). During one ascent Re, Fr
  // and VB all change together, so the unique parts are small and the
  // exponents of a joint fit carry large standard errors.
  std::map<std::string, double> variance_explained;
  std::map<std::string, double> unique_variance;
  std::string dominant_group;         // the group that alone explains most: "reynolds_number", ...
  DragModel model;                    // the fit as a drag model the scenario can use
  // Why the fit is no drag law to use, in words, however high its R^2: a
  // term whose drag grows slower than the speed (the model refuses it), or
  // exponents beyond the .RFV format's +-5. Empty for a usable fit.
  std::vector<std::string> warnings;
};

// Fits over the converged intervals; segments with fewer than 6 are left out.
std::vector<DragFit> fit_drag_models(const std::vector<DragInterval>& intervals);

}  // namespace ascent
