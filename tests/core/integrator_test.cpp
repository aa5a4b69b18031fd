// The two Rosenbrock methods on problems with known solutions: their orders
// of convergence, stability on a stiff equation, error control, the reduced
// iteration matrix, and the dense output.
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "ascent/integrator.hpp"

namespace ascent {
namespace {

using Vec2 = Eigen::Matrix<double, 2, 1>;

// y1' = -y1 + sin t (time-dependent, so Rodas4's df/dt term matters),
// y2' = y1: y1 = (sin t - cos t)/2 + 1.5 e^-t, y2 = -(cos t + sin t)/2 + 2 - 1.5 e^-t from (1, 0).
struct Forced {
  void operator()(double t, const Vec2& y, Vec2& dy) const {
    dy[0] = -y[0] + std::sin(t);
    dy[1] = y[0];
  }
  static Vec2 exact(double t) {
    return {0.5 * (std::sin(t) - std::cos(t)) + 1.5 * std::exp(-t),
            -0.5 * (std::cos(t) + std::sin(t)) + 2.0 - 1.5 * std::exp(-t)};
  }
};

IntegratorOptions<2, 2> options(double tolerance) {
  IntegratorOptions<2, 2> o;
  o.relative_tolerance = tolerance;
  o.absolute_tolerance = Vec2::Constant(tolerance);
  o.jacobian_columns = {0, 1};
  return o;
}

// Integrates Forced to t = 4 with every step of size h accepted.
double fixed_step_error(RosenbrockMethod method, double h) {
  IntegratorOptions<2, 2> o = options(1e6);  // accept every step
  o.initial_step_s = h;
  o.max_step_s = h;
  Rosenbrock<2, 2, Forced> integrator(Forced{}, o);
  integrator.set_method(method);
  integrator.reset(0.0, Vec2(1.0, 0.0));
  while (integrator.t() < 4.0) integrator.step(4.0);
  return (integrator.y() - Forced::exact(4.0)).norm();
}

TEST(Integrator, Rodas4ConvergesAtFourthOrder) {
  // Halving the step divides the error by 2^4 = 16.
  const double ratio = fixed_step_error(RosenbrockMethod::rodas4, 0.25) / fixed_step_error(RosenbrockMethod::rodas4, 0.125);
  EXPECT_GT(ratio, 13.0);
  EXPECT_LT(ratio, 20.0);
}

TEST(Integrator, Ros34pw2ConvergesAtThirdOrder) {
  // Halving the step divides the error by 2^3 = 8.
  const double ratio =
      fixed_step_error(RosenbrockMethod::ros34pw2, 0.25) / fixed_step_error(RosenbrockMethod::ros34pw2, 0.125);
  EXPECT_GT(ratio, 6.5);
  EXPECT_LT(ratio, 10.0);
}

TEST(Integrator, ErrorControlKeepsTheGlobalErrorNearTheTolerance) {
  // The control holds each step's error estimate (of the lower-order embedded
  // solution) to the tolerance, and the decaying e^-t damps what was made
  // earlier; over 10 s the error of the higher-order solution the method
  // carries may still add up to a few tolerances, so 20 is the bound held.
  for (RosenbrockMethod method : {RosenbrockMethod::rodas4, RosenbrockMethod::ros34pw2}) {
    for (double tolerance : {1e-4, 1e-6, 1e-8}) {
      Rosenbrock<2, 2, Forced> integrator(Forced{}, options(tolerance));
      integrator.set_method(method);
      integrator.reset(0.0, Vec2(1.0, 0.0));
      while (integrator.t() < 10.0) integrator.step(10.0);
      const double error = (integrator.y() - Forced::exact(10.0)).cwiseAbs().maxCoeff();
      EXPECT_LT(error, 20.0 * tolerance) << "method " << static_cast<int>(method) << ", tolerance " << tolerance;
    }
  }
}

// y' = -1000 (y - cos t): the solution follows cos t after a fast transient.
struct Stiff {
  void operator()(double t, const Eigen::Matrix<double, 1, 1>& y, Eigen::Matrix<double, 1, 1>& dy) const {
    dy[0] = -1000.0 * (y[0] - std::cos(t));
  }
};

TEST(Integrator, BothMethodsStepFarBeyondTheStiffTimeConstant) {
  for (RosenbrockMethod method : {RosenbrockMethod::rodas4, RosenbrockMethod::ros34pw2}) {
    IntegratorOptions<1, 1> o;
    o.relative_tolerance = 1e-6;
    o.absolute_tolerance = Eigen::Matrix<double, 1, 1>::Constant(1e-6);
    o.jacobian_columns = {0};
    Rosenbrock<1, 1, Stiff> integrator(Stiff{}, o);
    integrator.set_method(method);
    integrator.reset(0.0, Eigen::Matrix<double, 1, 1>::Constant(0.0));
    while (integrator.t() < 10.0) integrator.step(10.0);
    // The slow solution (k^2 cos t + k sin t)/(1 + k^2), k = 1000, to ten times
    // the per-step tolerance, in far fewer steps than the 10,000 that an
    // explicit method, stable only for h < 2/k, would need over 10 s.
    const double k = 1000.0;
    EXPECT_NEAR(integrator.y()[0], (k * k * std::cos(10.0) + k * std::sin(10.0)) / (1.0 + k * k), 1e-5);
    EXPECT_LT(integrator.stats().accepted, 400);
  }
}

TEST(Integrator, DenseOutputMatchesTheStepEnds) {
  Rosenbrock<2, 2, Forced> integrator(Forced{}, options(1e-8));
  integrator.set_method(RosenbrockMethod::rodas4);
  integrator.reset(0.0, Vec2(1.0, 0.0));
  integrator.step(10.0);
  const Vec2 first = integrator.y();
  integrator.step(10.0);
  EXPECT_EQ(integrator.dense(integrator.t_prev()), first) << "dense output at the step's start";
  EXPECT_EQ(integrator.dense(integrator.t()), integrator.y()) << "dense output at the step's end";
  const double mid = 0.5 * (integrator.t_prev() + integrator.t());
  EXPECT_NEAR((integrator.dense(mid) - Forced::exact(mid)).norm(), 0.0, 1e-6);
}

TEST(Integrator, IterationInverseInvertsTheReducedMatrix) {
  // J nonzero only in columns 0, 2 and 3 of 5.
  Eigen::Matrix<double, 5, 5> jac = Eigen::Matrix<double, 5, 5>::Random();
  jac.col(1).setZero();
  jac.col(4).setZero();
  const std::array<int, 3> formed = {3, 0, 2};
  const std::array<int, 2> rest = {1, 4};
  const double c = 0.7;
  const IterationInverse<5, 3> inverse(jac, c, formed, rest);
  const Eigen::Matrix<double, 5, 5> m = Eigen::Matrix<double, 5, 5>::Identity() - c * jac;
  const Eigen::Matrix<double, 5, 1> b = Eigen::Matrix<double, 5, 1>::Random();
  EXPECT_LT((m * inverse.solve(b) - b).norm(), 1e-12 * b.norm());
}

TEST(Integrator, RepeatedJacobianColumnsAreRefused) {
  IntegratorOptions<2, 2> o = options(1e-6);
  o.jacobian_columns = {1, 1};
  EXPECT_THROW((Rosenbrock<2, 2, Forced>(Forced{}, o)), std::invalid_argument);
}

}  // namespace
}  // namespace ascent
