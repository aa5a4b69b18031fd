#include "ascent/fitting.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace ascent {

namespace {

std::vector<double> clamp_to(const std::vector<double>& x, const FitProblem& p) {
  std::vector<double> y = x;
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = std::clamp(y[i], p.lower[i], p.upper[i]);
  return y;
}

// Whether a bound stops the fit, or merely lies where the record puts the
// value (QA: all of a load's 150 kg dropped at sunset was fitted as exactly
// 150 kg, at the top of the drop's range, and was said to be "asking for
// more than this effect plausibly gives"). The Gauss-Newton step from the
// fit, delta = -(J^T J)^-1 J^T r, says where the value would go unbounded;
// measured in the free parameter's standard error, a step of 2 or more
// outwards is the record asking for more (the diagnosis asks as well that
// it take more than min_reduction off the rmse). With J^T J singular, the step and
// the error are those of the parameter alone.
std::vector<double> beyond_bound_sigmas(const FitProblem& p, const std::vector<double>& x, const Eigen::MatrixXd& jac,
                                        const std::vector<double>& r, const Eigen::MatrixXd& covariance,
                                        double sigma2) {
  const std::size_t k = x.size();
  std::vector<double> out(k, 0.0);
  if (jac.rows() != static_cast<long>(r.size()) || !(sigma2 > 0.0)) return out;
  const Eigen::Map<const Eigen::VectorXd> rv(r.data(), static_cast<long>(r.size()));
  const Eigen::VectorXd gradient = jac.transpose() * rv;
  const bool full = covariance.allFinite();
  const Eigen::VectorXd step = full ? Eigen::VectorXd(-(covariance / sigma2) * gradient) : Eigen::VectorXd();
  for (std::size_t j = 0; j < k; ++j) {
    const long jj = static_cast<long>(j);
    const double slack = 1e-9 * (p.upper[j] - p.lower[j]);
    const int side = x[j] >= p.upper[j] - slack ? 1 : x[j] <= p.lower[j] + slack ? -1 : 0;
    const double curvature = jac.col(jj).squaredNorm();
    if (side == 0 || !(curvature > 0.0)) continue;
    const double delta = full ? step[jj] : -gradient[jj] / curvature;
    const double sigma = full ? std::sqrt(covariance(jj, jj)) : std::sqrt(sigma2 / curvature);
    if (side * delta > 0.0 && sigma > 0.0) out[j] = std::abs(delta) / sigma;
  }
  return out;
}

// Forward differences at x (residuals r there), stepping inwards at the bounds.
void forward_jacobian(const FitProblem& p, const std::vector<double>& step, double scale, const std::vector<double>& x,
                      const std::vector<double>& r, Eigen::MatrixXd& jac, int& evaluations) {
  const std::size_t n = r.size();
  for (std::size_t j = 0; j < x.size(); ++j) {
    std::vector<double> xp = x;
    double h = step[j] * scale;
    if (xp[j] + h > p.upper[j]) h = -h;
    xp[j] += h;
    std::vector<double> rp;
    ++evaluations;
    if (!p.residuals(xp, rp) || rp.size() != n) {
      jac.col(static_cast<long>(j)).setZero();
      continue;
    }
    for (std::size_t i = 0; i < n; ++i) jac(static_cast<long>(i), static_cast<long>(j)) = (rp[i] - r[i]) / h;
  }
}

// What the linear model promises at x, as a share of the rss: the reduction
// it predicts for its own best step, Gauss-Newton's (held inside the
// bounds). Near a minimum the slopes J^T r vanish and it promises nothing;
// a stall that was promised much is differences that are no slopes on the
// steps' scale, not a minimum. QA: a ballast drop's time, whose residuals
// change within a 60 s sample interval, differenced over 144 s gave its
// slope the wrong sign (Gauss-Newton's step 18 s later, where over 14.4 s it
// is 46 s earlier), and the fit crawled to a stop 60 s and 5 kg off, 25 m
// left where the truth leaves 9.8 m, promised 13 % off the rss there.
double promised_gain(const FitProblem& p, const std::vector<double>& x, const Eigen::MatrixXd& jac,
                     const Eigen::Map<const Eigen::VectorXd>& r, const Eigen::MatrixXd& jtj, const Eigen::VectorXd& jtr,
                     double rss) {
  const std::size_t k = x.size();
  Eigen::MatrixXd a = jtj;
  for (std::size_t j = 0; j < k; ++j)
    a(static_cast<long>(j), static_cast<long>(j)) += 1e-9 * std::max(jtj(static_cast<long>(j), static_cast<long>(j)), 1e-12);
  const Eigen::VectorXd delta = a.ldlt().solve(-jtr);
  std::vector<double> xn(k);
  for (std::size_t j = 0; j < k; ++j) xn[j] = x[j] + delta[static_cast<long>(j)];
  xn = clamp_to(xn, p);
  Eigen::VectorXd taken(static_cast<long>(k));
  for (std::size_t j = 0; j < k; ++j) taken[static_cast<long>(j)] = xn[j] - x[j];
  const double predicted = rss - (r + jac * taken).squaredNorm();
  return std::isfinite(predicted) ? predicted / std::max(rss, 1e-300) : 0.0;
}

}  // namespace

double bayesian_information_criterion(double rss, std::size_t n, std::size_t k) {
  const double nn = static_cast<double>(n);
  return nn * std::log(std::max(rss, 1e-300) / nn) + static_cast<double>(k) * std::log(nn);
}

FitResult levenberg_marquardt(const FitProblem& p, int max_iterations) {
  const std::size_t k = p.start.size();
  FitResult out;
  std::vector<double> x = clamp_to(p.start, p);
  std::vector<double> r;
  ++out.evaluations;
  if (!p.residuals(x, r)) {
    out.parameters = x;
    out.rss = out.start_rss = std::numeric_limits<double>::infinity();
    return out;
  }
  const std::size_t n = r.size();
  out.residual_count = n;
  double rss = sum_of_squares(r);
  out.start_rss = rss;
  double lambda = 1e-3;
  // The finite-difference steps' scale: in a narrow valley (a long record's
  // sharp dependence on the solar factor) the typical steps give a Jacobian
  // that leads nowhere, and the fit stopped at 2.004 for a truth of 2 with
  // 23 m left of 10 m of noise. A stall first retries with steps ten times
  // shorter, once, when the last step still took off more than 0.1 %, or
  // when the slopes promised more than 0.1 % (promised_gain) and no step
  // gained more than 1e-6 of it.
  double step_scale = 1.0;
  double last_gain = 1.0;  // of the last step taken: a fit still gaining when it stalls
  Eigen::MatrixXd jac(n, k);
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    out.iterations = iteration + 1;
    forward_jacobian(p, p.step, step_scale, x, r, jac, out.evaluations);
    const Eigen::Map<const Eigen::VectorXd> rv(r.data(), static_cast<long>(n));
    const Eigen::MatrixXd jtj = jac.transpose() * jac;
    const Eigen::VectorXd jtr = jac.transpose() * rv;
    const double promised = promised_gain(p, x, jac, rv, jtj, jtr, rss);
    bool improved = false;
    double gain = 0.0;
    for (int attempt = 0; attempt < 8; ++attempt) {
      Eigen::MatrixXd a = jtj;
      for (std::size_t j = 0; j < k; ++j)
        a(static_cast<long>(j), static_cast<long>(j)) += lambda * std::max(jtj(static_cast<long>(j), static_cast<long>(j)), 1e-12);
      const Eigen::VectorXd delta = a.ldlt().solve(-jtr);
      std::vector<double> xn(k);
      for (std::size_t j = 0; j < k; ++j) xn[j] = x[j] + delta[static_cast<long>(j)];
      xn = clamp_to(xn, p);
      std::vector<double> rn;
      ++out.evaluations;
      if (p.residuals(xn, rn) && rn.size() == n) {
        const double rss_new = sum_of_squares(rn);
        if (rss_new < rss) {
          gain = (rss - rss_new) / std::max(rss, 1e-300);
          x = xn;
          r = rn;
          rss = rss_new;
          lambda = std::max(lambda / 5.0, 1e-9);
          improved = true;
          if (gain < 1e-6) out.converged = true;
          break;
        }
      }
      lambda *= 8.0;
    }
    // A stall, or a step that crawled (gained under 1e-6) where the slopes
    // had promised more than 0.1 %, retries with the shorter steps too.
    const bool still_gaining = !improved && last_gain > 1e-3;
    if (improved) last_gain = gain;
    if ((!improved || out.converged) && step_scale > 0.2 && (still_gaining || promised > 1e-3)) {
      step_scale /= 10.0;
      lambda = 1e-3;
      out.converged = false;
      continue;
    }
    if (!improved || out.converged) {
      out.converged = true;
      break;
    }
  }
  out.parameters = x;
  out.rss = rss;
  if (!p.error_step.empty()) forward_jacobian(p, p.error_step, 1.0, x, r, jac, out.evaluations);
  const Eigen::MatrixXd jtj = jac.transpose() * jac;
  const double sigma2 = n > k ? rss / static_cast<double>(n - k) : rss;
  // A parameter the residuals do not see (a vertical wind's period at zero
  // amplitude) has an undetermined error: NaN, not the zero that read as
  // perfect certainty. The others' errors come from the rest of J^T J (QA: a
  // zero wind once left its pair's gas leak without error bars too); if that
  // is singular as well (two parameters that move the residuals alike), all
  // are undetermined.
  Eigen::MatrixXd cov = Eigen::MatrixXd::Constant(static_cast<long>(k), static_cast<long>(k), std::nan(""));
  std::vector<long> seen;
  const double largest = k > 0 ? jtj.diagonal().maxCoeff() : 0.0;
  for (std::size_t j = 0; j < k; ++j)
    if (jtj(static_cast<long>(j), static_cast<long>(j)) > 1e-20 * largest) seen.push_back(static_cast<long>(j));
  if (!seen.empty()) {
    const long m = static_cast<long>(seen.size());
    Eigen::MatrixXd reduced(m, m);
    for (long a = 0; a < m; ++a)
      for (long b = 0; b < m; ++b) reduced(a, b) = jtj(seen[static_cast<std::size_t>(a)], seen[static_cast<std::size_t>(b)]);
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(reduced);
    if (lu.isInvertible()) {
      const Eigen::MatrixXd inverse = sigma2 * lu.inverse();
      for (long a = 0; a < m; ++a)
        for (long b = 0; b < m; ++b) cov(seen[static_cast<std::size_t>(a)], seen[static_cast<std::size_t>(b)]) = inverse(a, b);
    }
  }
  out.covariance = cov;
  for (std::size_t j = 0; j < k; ++j) {
    const double variance = cov(static_cast<long>(j), static_cast<long>(j));
    out.standard_errors.push_back(std::isnan(variance) ? variance : std::sqrt(std::max(variance, 0.0)));
  }
  out.beyond_bound_sigmas = beyond_bound_sigmas(p, x, jac, r, cov, sigma2);
  return out;
}

double sum_of_squares(const std::vector<double>& residuals) {
  double s = 0.0;
  for (double x : residuals) s += x * x;
  return s;
}

double lag_one_correlation(const std::vector<double>& r) {
  if (r.size() < 3) return 0.0;
  double mean = 0.0;
  for (double x : r) mean += x / static_cast<double>(r.size());
  double lagged = 0.0, squares = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    squares += (r[i] - mean) * (r[i] - mean);
    if (i > 0) lagged += (r[i] - mean) * (r[i - 1] - mean);
  }
  return squares > 0.0 ? lagged / squares : 0.0;
}

}  // namespace ascent
