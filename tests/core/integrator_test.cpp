// The three methods on problems with known solutions: their orders of
// convergence, stability on a stiff equation, error control, the hand-over
// between Dormand-Prince and Rodas4 as stiffness comes and goes, the step
// control at a kink, the Jacobian kept across a restart, the tolerance
// factor, the reduced iteration matrix, the dense output, the root finder and
// a step of no length.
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
double fixed_step_error(StepMethod method, double h) {
  IntegratorOptions<2, 2> o = options(1e6);  // accept every step
  o.initial_step_s = h;
  o.max_step_s = h;
  AdaptiveIntegrator<2, 2, Forced> integrator(Forced{}, o);
  integrator.set_method(method);
  integrator.reset(0.0, Vec2(1.0, 0.0));
  while (integrator.t() < 4.0) integrator.step(4.0);
  return (integrator.y() - Forced::exact(4.0)).norm();
}

TEST(Integrator, DormandPrinceConvergesAtFifthOrder) {
  // Halving the step divides the error by 2^5 = 32.
  const double ratio = fixed_step_error(StepMethod::dopri5, 0.25) / fixed_step_error(StepMethod::dopri5, 0.125);
  EXPECT_GT(ratio, 26.0);
  EXPECT_LT(ratio, 40.0);
}

TEST(Integrator, Rodas4ConvergesAtFourthOrder) {
  // Halving the step divides the error by 2^4 = 16.
  const double ratio = fixed_step_error(StepMethod::rodas4, 0.25) / fixed_step_error(StepMethod::rodas4, 0.125);
  EXPECT_GT(ratio, 13.0);
  EXPECT_LT(ratio, 20.0);
}

TEST(Integrator, Ros34pw2ConvergesAtThirdOrder) {
  // Halving the step divides the error by 2^3 = 8.
  const double ratio =
      fixed_step_error(StepMethod::ros34pw2, 0.25) / fixed_step_error(StepMethod::ros34pw2, 0.125);
  EXPECT_GT(ratio, 6.5);
  EXPECT_LT(ratio, 10.0);
}

TEST(Integrator, ErrorControlKeepsTheGlobalErrorNearTheTolerance) {
  // The control holds each step's error estimate (of the lower-order embedded
  // solution) to the tolerance, and the decaying e^-t damps what was made
  // earlier; over 10 s the error of the higher-order solution the method
  // carries may still add up to a few tolerances, so 20 is the bound held.
  for (StepMethod method : {StepMethod::dopri5, StepMethod::rodas4, StepMethod::ros34pw2}) {
    for (double tolerance : {1e-4, 1e-6, 1e-8}) {
      AdaptiveIntegrator<2, 2, Forced> integrator(Forced{}, options(tolerance));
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
  for (StepMethod method : {StepMethod::rodas4, StepMethod::ros34pw2}) {
    IntegratorOptions<1, 1> o;
    o.relative_tolerance = 1e-6;
    o.absolute_tolerance = Eigen::Matrix<double, 1, 1>::Constant(1e-6);
    o.jacobian_columns = {0};
    AdaptiveIntegrator<1, 1, Stiff> integrator(Stiff{}, o);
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

TEST(Integrator, DormandPrinceHandsAStiffSpellToRodas4) {
  IntegratorOptions<1, 1> o;
  o.relative_tolerance = 1e-6;
  o.absolute_tolerance = Eigen::Matrix<double, 1, 1>::Constant(1e-6);
  o.jacobian_columns = {0};
  const double k = 1000.0;
  const double slow = (k * k * std::cos(10.0) + k * std::sin(10.0)) / (1.0 + k * k);
  // Alone, Dormand-Prince is held to its stability limit, h*k < 3.3: at
  // least 10 s * 1000/s / 3.3 = 3,030 steps (measured 3,303).
  AdaptiveIntegrator<1, 1, Stiff> alone(Stiff{}, o);
  alone.set_method(StepMethod::dopri5);
  alone.reset(0.0, Eigen::Matrix<double, 1, 1>::Constant(0.0));
  while (alone.t() < 10.0) alone.step(10.0);
  EXPECT_GT(alone.stats().accepted, 3000);
  EXPECT_EQ(alone.stats().stiffness_switches, 0);
  // With switching it detects the stiffness after 15 steps at the limit and
  // hands over; Rodas4 then keeps the flight, in no more steps than Rodas4
  // alone takes (under 400, the test above; measured 372 against 375).
  AdaptiveIntegrator<1, 1, Stiff> switching(Stiff{}, o);
  switching.set_method(StepMethod::dopri5, /*switching=*/true);
  switching.reset(0.0, Eigen::Matrix<double, 1, 1>::Constant(0.0));
  while (switching.t() < 10.0) switching.step(10.0);
  EXPECT_EQ(switching.method(), StepMethod::rodas4);
  EXPECT_EQ(switching.stats().stiffness_switches, 1);
  EXPECT_LT(switching.stats().accepted, 400);
  EXPECT_NEAR(switching.y()[0], slow, 1e-5);
}

// y' = -k(t) (y - cos t) with k falling from 1000 to 0.01 per second over
// 20 s: stiff at first, then not at all.
struct Relaxing {
  static double rate(double t) { return 1000.0 * std::pow(1e-5, std::min(t / 20.0, 1.0)); }
  void operator()(double t, const Eigen::Matrix<double, 1, 1>& y, Eigen::Matrix<double, 1, 1>& dy) const {
    dy[0] = -rate(t) * (y[0] - std::cos(t));
  }
};

TEST(Integrator, Rodas4HandsBackToDormandPrinceWhenTheStiffnessEnds) {
  IntegratorOptions<1, 1> o;
  o.relative_tolerance = 1e-6;
  o.absolute_tolerance = Eigen::Matrix<double, 1, 1>::Constant(1e-6);
  o.jacobian_columns = {0};
  AdaptiveIntegrator<1, 1, Relaxing> integrator(Relaxing{}, o);
  integrator.set_method(StepMethod::dopri5, /*switching=*/true);
  integrator.reset(0.0, Eigen::Matrix<double, 1, 1>::Constant(1.0));
  bool was_stiff = false;
  while (integrator.t() < 40.0) {
    integrator.step(40.0);
    was_stiff = was_stiff || integrator.method() == StepMethod::rodas4;
  }
  EXPECT_TRUE(was_stiff);
  EXPECT_EQ(integrator.method(), StepMethod::dopri5);
  EXPECT_GE(integrator.stats().stiffness_switches, 2);
}

TEST(Integrator, RootFinderStaysInsideItsBracketAtAGrazingRoot) {
  // g is a hair below zero at ta, so the secant point rounds to ta: the root
  // returned must not precede the step (an event before its step's start
  // would send the flight back and forth across it).
  // (A plain secant (ta*gb - tb*ga)/(gb - ga) rounds to 1e-12 s before ta here.)
  const double ta = 8100.786467310352, tb = ta + 4.0;
  const double ga = -8.474352625998634e-18, gb = 0.1343651097481571;
  // Before ta the tangent parabola is above zero again.
  const auto g = [&](double t) { return t < ta ? 1e-15 : ga + (gb - ga) * (t - ta) / (tb - ta); };
  const double root = locate_root(g, ta, tb, ga, gb, 1e-13 * tb);
  EXPECT_GE(root, ta);
  EXPECT_LE(root, tb);
  EXPECT_GE(g(root), 0.0);
}

// y' = cos t: y = sin t turns at pi/2 and 3pi/2.
struct Turning {
  void operator()(double t, const Eigen::Matrix<double, 1, 1>&, Eigen::Matrix<double, 1, 1>& dy) const {
    dy[0] = std::cos(t);
  }
};

TEST(Integrator, TurningPointsOfTheDenseOutputAreFoundInsideTheStep) {
  // One step of 3 s from t = 0 holds the turn of sin t at pi/2: the condition
  // y > 0.5 is off at both ends (sin 3 = 0.14) and on at the turn.
  IntegratorOptions<1, 1> o;
  o.relative_tolerance = 1e6;  // accept the long step
  o.absolute_tolerance = Eigen::Matrix<double, 1, 1>::Constant(1e6);
  o.initial_step_s = 3.0;
  o.max_step_s = 3.0;
  o.jacobian_columns = {0};
  AdaptiveIntegrator<1, 1, Turning> integrator(Turning{}, o);
  integrator.set_method(StepMethod::dopri5);
  integrator.reset(0.0, Eigen::Matrix<double, 1, 1>::Constant(0.0));
  integrator.step(3.0);
  ASSERT_LT(integrator.y()[0], 0.5);
  std::array<double, 2> turns{};
  ASSERT_EQ(integrator.turning_points(0, turns), 1);
  // The cubic Hermite interpolant through (0, 0, slope 1) and (3, sin 3,
  // slope cos 3) turns at s = 0.5341 of the step, 1.6023 s (sin t at pi/2).
  EXPECT_NEAR(turns[0], 1.6023, 1e-3);
  EXPECT_GT(integrator.dense(turns[0])[0], 0.5);
  // A monotone step has none.
  integrator.reset(0.0, Eigen::Matrix<double, 1, 1>::Constant(0.0));
  integrator.set_step_size(1.0);
  integrator.step(1.0);
  EXPECT_EQ(integrator.turning_points(0, turns), 0);
}

TEST(Integrator, DenseOutputMatchesTheStepEnds) {
  AdaptiveIntegrator<2, 2, Forced> integrator(Forced{}, options(1e-8));
  integrator.set_method(StepMethod::rodas4);
  integrator.reset(0.0, Vec2(1.0, 0.0));
  integrator.step(10.0);
  const Vec2 first = integrator.y();
  integrator.step(10.0);
  EXPECT_EQ(integrator.dense(integrator.t_prev()), first) << "dense output at the step's start";
  EXPECT_EQ(integrator.dense(integrator.t()), integrator.y()) << "dense output at the step's end";
  const double mid = 0.5 * (integrator.t_prev() + integrator.t());
  EXPECT_NEAR((integrator.dense(mid) - Forced::exact(mid)).norm(), 0.0, 1e-6);
}

TEST(Integrator, IterationMatrixSolvesTheReducedSystem) {
  // J nonzero only in columns 0, 2 and 3 of 5.
  Eigen::Matrix<double, 5, 5> jac = Eigen::Matrix<double, 5, 5>::Random();
  jac.col(1).setZero();
  jac.col(4).setZero();
  const std::array<int, 3> formed = {3, 0, 2};
  const std::array<int, 2> rest = {1, 4};
  const double c = 0.7;
  const IterationMatrix<5, 3> matrix(jac, c, formed, rest);
  const Eigen::Matrix<double, 5, 5> m = Eigen::Matrix<double, 5, 5>::Identity() - c * jac;
  const Eigen::Matrix<double, 5, 1> b = Eigen::Matrix<double, 5, 1>::Random();
  EXPECT_LT((m * matrix.solve(b) - b).norm(), 1e-12 * b.norm());
}

// y' = 0 until t = 5, then y' = 1: a kink like a layer boundary of the sounding.
struct Kink {
  void operator()(double t, const Vec2& y, Vec2& dy) const {
    dy[0] = t < 5.0 ? 0.0 : 1.0;
    dy[1] = -y[1];
  }
};

TEST(Integrator, AStepThatNeededARejectionDoesNotGrowTheNextOne) {
  // Without the rule the step after the rejection grows fivefold, past the
  // kink again, and fails once more.
  for (StepMethod method : {StepMethod::dopri5, StepMethod::rodas4, StepMethod::ros34pw2}) {
    IntegratorOptions<2, 2> o = options(1e-6);
    o.initial_step_s = 1.0;
    AdaptiveIntegrator<2, 2, Kink> integrator(Kink{}, o);
    integrator.set_method(method);
    integrator.reset(0.0, Vec2(0.0, 1.0));
    int checked = 0;
    while (integrator.t() < 10.0) {
      const long rejected = integrator.stats().rejected;
      integrator.step(10.0);
      if (integrator.stats().rejected > rejected) {
        ++checked;
        EXPECT_LE(integrator.step_size(), integrator.t() - integrator.t_prev())
            << "method " << static_cast<int>(method) << " at t = " << integrator.t();
      }
    }
    EXPECT_GT(checked, 0) << "the kink should cost at least one rejection";
  }
}

TEST(Integrator, Ros34pw2KeepsItsJacobianAcrossARestartWhenAsked) {
  // A restart costs one evaluation (f at the new state); ROS34PW2's next step
  // then takes three stages and f at its end. Forming the Jacobian would add
  // one evaluation per column.
  for (bool keep : {true, false}) {
    AdaptiveIntegrator<2, 2, Forced> integrator(Forced{}, options(1e-6));
    integrator.set_method(StepMethod::ros34pw2);
    integrator.reset(0.0, Vec2(1.0, 0.0));
    integrator.step(10.0);
    const long before = integrator.stats().evaluations;
    integrator.reset(integrator.t(), integrator.y(), keep);
    integrator.set_step_size(1e-3);  // surely accepted
    integrator.step(10.0);
    EXPECT_EQ(integrator.stats().evaluations - before, keep ? 5 : 7) << "keep_jacobian " << keep;
  }
}

TEST(Integrator, ToleranceFactorScalesTheErrorControl) {
  // A hundred times looser tolerances: Dormand-Prince's steps, set by an
  // error of order h^5, grow about 100^(1/5) = 2.5-fold, and the error
  // grows about as the tolerance. Held to at least 2-fold and 10-fold.
  long steps[2];
  double error[2];
  for (int i = 0; i < 2; ++i) {
    AdaptiveIntegrator<2, 2, Forced> integrator(Forced{}, options(1e-8));
    integrator.set_method(StepMethod::dopri5);
    integrator.set_tolerance_factor(i == 0 ? 1.0 : 100.0);
    integrator.reset(0.0, Vec2(1.0, 0.0));
    while (integrator.t() < 10.0) integrator.step(10.0);
    steps[i] = integrator.stats().accepted;
    error[i] = (integrator.y() - Forced::exact(10.0)).norm();
  }
  EXPECT_LT(steps[1], steps[0] / 2);
  EXPECT_GT(error[1], 10.0 * error[0]);
}

TEST(Integrator, AStepOfNoLengthIsAnErrorNotALoop) {
  // A time limit at the present time clips the step to zero. The linearly
  // implicit methods then divide by h and fail; the failed step used to be
  // retried at a quarter of zero for ever (found by fuzzing the .RFV import:
  // a drag steep enough to put the free band a rounding error away).
  for (StepMethod method : {StepMethod::dopri5, StepMethod::rodas4, StepMethod::ros34pw2}) {
    AdaptiveIntegrator<2, 2, Forced> integrator(Forced{}, options(1e-8));
    integrator.set_method(method);
    integrator.reset(1.0, Forced::exact(1.0));
    EXPECT_THROW(integrator.step(1.0), ModelError) << static_cast<int>(method);
    EXPECT_EQ(integrator.t(), 1.0);
  }
}

TEST(Integrator, RepeatedJacobianColumnsAreRefused) {
  IntegratorOptions<2, 2> o = options(1e-6);
  o.jacobian_columns = {1, 1};
  EXPECT_THROW((AdaptiveIntegrator<2, 2, Forced>(Forced{}, o)), std::invalid_argument);
}

}  // namespace
}  // namespace ascent
