// Least squares: Levenberg-Marquardt with finite-difference sensitivities and
// box constraints (Eigen for the linear algebra), and the statistics that go
// with a fit (parameter standard errors, BIC).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace ascent {

struct FitProblem {
  std::vector<double> start;
  std::vector<double> lower, upper;
  std::vector<double> step;  // finite-difference step per parameter
  // When set, the standard errors come from differences over these steps at
  // the fit, formed anew: a search with steps shorter than the residuals'
  // own roughness (an adaptive integration's) finds the optimum, but over
  // them its slopes are that roughness and its errors far too small.
  std::vector<double> error_step;
  // Fills the residuals for parameters x; returns false when x cannot be evaluated.
  std::function<bool(const std::vector<double>& x, std::vector<double>& residuals)> residuals;
};

struct FitResult {
  std::vector<double> parameters;
  std::vector<double> standard_errors;  // from sigma^2 (J^T J)^-1, sigma^2 = RSS/(n - k)
  double rss = 0.0;
  double start_rss = 0.0;
  std::size_t residual_count = 0;
  int iterations = 0;
  int evaluations = 0;
  bool converged = false;
  Eigen::MatrixXd covariance;
  // Of a parameter the fit left at a bound of its range: how far beyond it
  // the record would put the value, in standard errors (the Gauss-Newton
  // step from the fit, over the error the parameter would have if it were
  // free). 0 elsewhere, and where the record pulls back inside the range.
  std::vector<double> beyond_bound_sigmas;
};

FitResult levenberg_marquardt(const FitProblem& problem, int max_iterations = 30);

// Bayesian information criterion of a least-squares fit with k free
// parameters: n*ln(RSS/n) + k*ln(n).
double bayesian_information_criterion(double rss, std::size_t n, std::size_t k);

// The residual sum of squares.
double sum_of_squares(const std::vector<double>& residuals);
// The lag-1 autocorrelation of residuals in their order, about their mean
// (0 for fewer than three): near 0 for independent noise.
double lag_one_correlation(const std::vector<double>& residuals);

}  // namespace ascent
