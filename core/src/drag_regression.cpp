#include "ascent/drag_regression.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "ascent/drag.hpp"
#include "ascent/error.hpp"
#include "ascent/fitting.hpp"

namespace ascent {

namespace {

const char* const group_names[3] = {"reynolds_number", "froude_number", "fractional_volume"};

struct Sample {
  double re, fr, vb, cd;
};

// Ordinary least squares of y on the given columns of [1, ln Re, ln Fr, ln VB].
struct Ols {
  Eigen::VectorXd beta;
  Eigen::VectorXd se;
  double rss = 0.0, r2 = 0.0;
};

Ols ols(const std::vector<Sample>& s, const std::vector<int>& groups) {
  const long n = static_cast<long>(s.size());
  const long k = static_cast<long>(groups.size()) + 1;
  Eigen::MatrixXd x(n, k);
  Eigen::VectorXd y(n);
  for (long i = 0; i < n; ++i) {
    const Sample& p = s[static_cast<std::size_t>(i)];
    const double logs[3] = {std::log(p.re), std::log(p.fr), std::log(p.vb)};
    x(i, 0) = 1.0;
    for (std::size_t g = 0; g < groups.size(); ++g) x(i, static_cast<long>(g) + 1) = logs[groups[g]];
    y(i) = std::log(p.cd);
  }
  Ols o;
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(x);
  o.beta = qr.solve(y);
  const Eigen::VectorXd res = y - x * o.beta;
  o.rss = res.squaredNorm();
  const double tss = (y.array() - y.mean()).matrix().squaredNorm();
  o.r2 = tss > 0.0 ? 1.0 - o.rss / tss : 0.0;
  const double sigma2 = n > k ? o.rss / static_cast<double>(n - k) : o.rss;
  const Eigen::MatrixXd xtx = x.transpose() * x;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(xtx);
  o.se = Eigen::VectorXd::Zero(k);
  if (lu.isInvertible()) {
    const Eigen::MatrixXd cov = sigma2 * lu.inverse();
    for (long j = 0; j < k; ++j) o.se(j) = std::sqrt(std::max(cov(j, j), 0.0));
  }
  return o;
}

double cd_rms(const std::vector<Sample>& s, const DragModel& m) {
  double sum = 0.0;
  for (const Sample& p : s) {
    const double e = m.coefficient(p.re, p.fr, p.vb) - p.cd;
    sum += e * e;
  }
  return std::sqrt(sum / static_cast<double>(s.size()));
}

double cd_r2(const std::vector<Sample>& s, const DragModel& m) {
  double mean = 0.0;
  for (const Sample& p : s) mean += p.cd / static_cast<double>(s.size());
  double rss = 0.0, tss = 0.0;
  for (const Sample& p : s) {
    rss += std::pow(m.coefficient(p.re, p.fr, p.vb) - p.cd, 2);
    tss += std::pow(p.cd - mean, 2);
  }
  return tss > 0.0 ? 1.0 - rss / tss : 0.0;
}

// What makes a fit no drag law, however well it follows the intervals (QA:
// "CD = 1.669e-16 Re^2.13 Fr^-2.21 VB^0.59, R^2 0.997", whose drag falls as
// the balloon climbs faster; and Re^16.6 Fr^-9.3): over one ascent Re, Fr and
// VB change together, and the regression trades their exponents freely.
std::vector<std::string> fit_warnings(const DragFit& f) {
  std::vector<std::string> out;
  for (const DragTerm& t : f.model.terms) {
    if (t.coefficient == 0.0) continue;
    // As the model's own check of its drag terms (dynamics.cpp).
    const double speed_exponent = drag_speed_exponent(t);
    if (!(speed_exponent >= 1.0))
      out.push_back("its drag goes as the speed to the power " + format_number(std::round(speed_exponent * 100.0) / 100.0) +
                    " (2 + Re's exponent + 2 x Fr's), slower than Stokes drag's 1: no drag law, and the model refuses it");
    const double largest = std::max({std::abs(t.reynolds_exponent), std::abs(t.froude_exponent),
                                     std::abs(t.fractional_volume_exponent)});
    if (largest > 5.0)
      out.push_back("its exponents reach " + format_number(std::round(largest * 100.0) / 100.0) +
                    ", beyond the +-5 a .RFV term takes");
  }
  if (!out.empty() && f.unique_variance.size() >= 2) {
    double unique = 0.0;
    for (const auto& [group, share] : f.unique_variance) unique += share;
    out.push_back("Re, Fr and VB change together over this flight (what each explains that the others do not adds "
                  "up to " + format_number(std::round(unique * 1000.0) / 10.0) +
                  " % of the variance), so their exponents are not determined apart");
  }
  return out;
}

void fit_segment(const std::vector<Sample>& s, const std::string& segment, std::vector<DragFit>& out) {
  // Groups that vary over the segment (a constant one cannot be fitted).
  std::vector<int> groups;
  for (int g = 0; g < 3; ++g) {
    double lo = 1e300, hi = -1e300;
    for (const Sample& p : s) {
      const double v = std::log(g == 0 ? p.re : g == 1 ? p.fr : p.vb);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    if (hi - lo > 1e-6) groups.push_back(g);
  }
  const Ols full = ols(s, groups);
  DragFit f;
  f.method = "log_linear";
  f.segment = segment;
  f.points = s.size();
  f.coefficient = {std::exp(full.beta(0)), std::exp(full.beta(0)) * full.se(0)};
  FittedValue* exponents[3] = {&f.reynolds_exponent, &f.froude_exponent, &f.fractional_volume_exponent};
  for (std::size_t g = 0; g < groups.size(); ++g)
    *exponents[groups[g]] = {full.beta(static_cast<long>(g) + 1), full.se(static_cast<long>(g) + 1)};
  f.r_squared = full.r2;
  double best = -1.0;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::vector<int> others;
    for (int h : groups)
      if (h != groups[g]) others.push_back(h);
    f.unique_variance[group_names[groups[g]]] = std::max(0.0, full.r2 - ols(s, others).r2);
    const double alone = ols(s, {groups[g]}).r2;
    f.variance_explained[group_names[groups[g]]] = alone;
    if (alone > best) {
      best = alone;
      f.dominant_group = group_names[groups[g]];
    }
  }
  f.model = DragModel::power_sum({{f.coefficient.value, f.reynolds_exponent.value, f.froude_exponent.value,
                                   f.fractional_volume_exponent.value}},
                                 "ascent " + segment + " log-linear fit");
  f.rms_residual = cd_rms(s, f.model);
  f.warnings = fit_warnings(f);
  out.push_back(f);

  // Nonlinear least squares CD = C0 + A G^e in the dominant group G alone: the
  // groups are too collinear over one ascent for a joint nonlinear fit to be
  // determined. It starts from the log-linear fit of that group alone.
  const int dominant = static_cast<int>(std::find_if(std::begin(group_names), std::end(group_names),
                                                     [&](const char* g) { return f.dominant_group == g; }) -
                                        std::begin(group_names));
  const Ols alone = ols(s, {dominant});
  FitProblem p;
  p.start = {0.0, alone.beta(0), 0.0, 0.0, 0.0};
  p.start[2 + dominant] = std::clamp(alone.beta(1), -2.0, 2.0);
  p.lower = {-2.0, -60.0, 0.0, 0.0, 0.0};
  p.upper = {5.0, 60.0, 0.0, 0.0, 0.0};
  p.lower[2 + dominant] = -2.0;
  p.upper[2 + dominant] = 2.0;
  p.step = {1e-4, 1e-4, 1e-5, 1e-5, 1e-5};
  p.residuals = [&s](const std::vector<double>& x, std::vector<double>& r) {
    r.clear();
    for (const Sample& q : s)
      r.push_back(x[0] + std::exp(x[1]) * std::pow(q.re, x[2]) * std::pow(q.fr, x[3]) * std::pow(q.vb, x[4]) - q.cd);
    return true;
  };
  const FitResult lm = levenberg_marquardt(p, 60);
  DragFit g = f;
  g.method = "nonlinear";
  g.offset = {lm.parameters[0], lm.standard_errors[0]};
  g.coefficient = {std::exp(lm.parameters[1]), std::exp(lm.parameters[1]) * lm.standard_errors[1]};
  g.reynolds_exponent = {lm.parameters[2], lm.standard_errors[2]};
  g.froude_exponent = {lm.parameters[3], lm.standard_errors[3]};
  g.fractional_volume_exponent = {lm.parameters[4], lm.standard_errors[4]};
  g.model = DragModel::power_sum({{g.offset.value, 0.0, 0.0, 0.0},
                                  {g.coefficient.value, g.reynolds_exponent.value, g.froude_exponent.value,
                                   g.fractional_volume_exponent.value}},
                                 "ascent " + segment + " nonlinear fit");
  g.r_squared = cd_r2(s, g.model);
  g.rms_residual = cd_rms(s, g.model);
  g.warnings = fit_warnings(g);
  out.push_back(g);
}

}  // namespace

std::vector<DragFit> fit_drag_models(const std::vector<DragInterval>& intervals) {
  std::vector<Sample> all, below, above;
  for (const DragInterval& iv : intervals) {
    if (!iv.converged || !(iv.drag_coefficient > 0.0) || !(iv.reynolds_number > 0.0) || !(iv.froude_number > 0.0) ||
        !(iv.fractional_volume > 0.0))
      continue;
    const Sample s{iv.reynolds_number, iv.froude_number, iv.fractional_volume, iv.drag_coefficient};
    all.push_back(s);
    (iv.above_tropopause ? above : below).push_back(s);
  }
  if (all.size() < 6)
    throw InputError("measured", "the drag inversion gave " + std::to_string(all.size()) +
                                     " usable intervals; a regression needs at least 6");
  std::vector<DragFit> out;
  fit_segment(all, "all", out);
  if (below.size() >= 6) fit_segment(below, "below_tropopause", out);
  if (above.size() >= 6) fit_segment(above, "above_tropopause", out);
  return out;
}

}  // namespace ascent
