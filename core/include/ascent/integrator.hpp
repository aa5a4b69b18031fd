// Adaptive, error-controlled integration of the flight equations, with a
// cubic Hermite dense output for sampling and event location. Three methods:
// - Dormand-Prince 5(4) (explicit, FSAL; Hairer, Norsett and Wanner 1993,
//   Section II.5), for a flight that is not stiff: six evaluations a step and
//   no Jacobian. Its stiffness test (Hairer's DOPRI5: h*|lambda| estimated
//   from the last two stages, and steps that overflow or run away) hands a
//   stiff spell to Rodas4;
// - Rodas4 (Hairer and Wanner 1996, Section IV.7; 6 stages, order 4, embedded
//   order 3, stiffly accurate), with the Jacobian and df/dt formed every step.
//   It hands back to Dormand-Prince when its own step times the Jacobian's
//   spectral radius says the explicit method would be cheaper;
// - ROS34PW2 (Rang and Angermann 2005; 4 stages, order 3, embedded order 2,
//   L-stable), a W-method that keeps its order with a lagged Jacobian: where
//   the Jacobian changes faster than a step (a duct law near zero flow) it
//   costs a third of Rodas4's evaluations per step.
// The two linearly implicit methods form the Jacobian only in its stiff columns.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "ascent/error.hpp"

namespace ascent {

// N state components, of which the F in jacobian_columns have their Jacobian
// columns formed. The others are taken as zero, which a W-method allows;
// Rodas4 then keeps its order only while those components do not change.
template <int N, int F = N>
struct IntegratorOptions {
  using Vec = Eigen::Matrix<double, N, 1>;
  double relative_tolerance = 1e-6;
  Vec absolute_tolerance = Vec::Constant(1e-6);
  // Weight of |y| in each component's error scale (0: absolute error only).
  Vec relative_weight = Vec::Ones();
  double initial_step_s = 0.5;
  double max_step_s = 300.0;
  double min_step_s = 1e-7;
  std::array<int, F> jacobian_columns{};  // distinct state components whose Jacobian columns are formed
  int jacobian_reuse_steps = 16;      // a W-method tolerates a lagged Jacobian
};

enum class StepMethod { dopri5, rodas4, ros34pw2 };

struct IntegratorStats {
  long accepted = 0;
  long rejected = 0;
  long evaluations = 0;
  long stiffness_switches = 0;  // Dormand-Prince to Rodas4 and back
};

// ROS34PW2 coefficients, Rang and Angermann (2005), BIT 45:761-787, Table 2.
struct Ros34pw2 {
  static constexpr double gamma = 4.3586652150845900e-01;
  static constexpr double a21 = 8.7173304301691801e-01;
  static constexpr double a31 = 8.4457060015369423e-01, a32 = -1.1299064236484185e-01;
  static constexpr double a41 = 0.0, a42 = 0.0, a43 = 1.0;
  static constexpr double g21 = -8.7173304301691801e-01;
  static constexpr double g31 = -9.0338057013044082e-01, g32 = 5.4180672388095326e-02;
  static constexpr double g41 = 2.4212380706095346e-01, g42 = -1.2232505839045147e+00,
                          g43 = 5.4526025533510214e-01;
  static constexpr double c2 = a21, c3 = a31 + a32, c4 = a41 + a42 + a43;
  static constexpr std::array<double, 4> b = {2.4212380706095346e-01, -1.2232505839045147e+00,
                                              1.5452602553351020e+00, 4.3586652150845900e-01};
  static constexpr std::array<double, 4> b_hat = {3.7810903145819369e-01, -9.6042292212423178e-02,
                                                  5.0000000000000000e-01, 2.1793326075422950e-01};
};

// Rodas4 coefficients, Hairer and Wanner (1996), in the form of their RODAS
// code: W = I/(h*gamma) - J, stages k_i = W^-1 (f(y + sum a_ij k_j) +
// sum c_ij k_j / h + d_i h df/dt), y1 = y + k1..k6 summed through the last two
// stages (stiffly accurate), error estimate k6.
struct Rodas4Tableau {
  static constexpr double gamma = 0.25;
  static constexpr double a21 = 1.544000000000000, a31 = 0.9466785280815826, a32 = 0.2557011698983284,
                          a41 = 3.314825187068521, a42 = 2.896124015972201, a43 = 0.9986419139977817,
                          a51 = 1.221224509226641, a52 = 6.019134481288629, a53 = 12.53708332932087,
                          a54 = -0.6878860361058950;
  static constexpr double c21 = -5.668800000000000, c31 = -2.430093356833875, c32 = -0.2063599157091915,
                          c41 = -0.1073529058151375, c42 = -9.594562251023355, c43 = -20.47028614809616,
                          c51 = 7.496443313967647, c52 = -10.24680431464352, c53 = -33.99990352819905,
                          c54 = 11.70890893206160, c61 = 8.083246795921522, c62 = -7.981132988064893,
                          c63 = -31.52159432874371, c64 = 16.31930543123136, c65 = -6.058818238834054;
  static constexpr double t2 = 0.386, t3 = 0.21, t4 = 0.63;  // stage times (the c_i of the tableau)
  static constexpr double d1 = 0.25, d2 = -0.1043, d3 = 0.1035, d4 = -0.0362;
};

// Dormand and Prince (1980) 5(4), FSAL: Hairer, Norsett and Wanner (1993), Table II.5.2.
struct Dopri5Tableau {
  static constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  static constexpr double a21 = 1.0 / 5;
  static constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  static constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  static constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
  static constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                          a65 = -5103.0 / 18656;
  static constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
  static constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                          e6 = 22.0 / 525, e7 = -1.0 / 40;
};

// Rounds a step size down to 32 values per octave, so that the step sequence
// does not change with the last bits of the arithmetic (native and WASM agree).
inline double quantize_step(double h) {
  int exponent = 0;
  const double mantissa = std::frexp(h, &exponent);
  return std::ldexp(std::floor(mantissa * 32.0) / 32.0, exponent);
}

// The iteration matrix M = I - c*J for a Jacobian J that is nonzero only in
// the F columns `formed`, factorised for solving. In the order (formed, rest)
// M = [A, 0; -c*J_rf, I] with A = I - c*J_ff, so only A is factorised (LU
// with partial pivoting), and M x = b is x_f = A^-1 b_f, x_r = b_r + c*J_rf*x_f.
// Sizes are fixed at compile time, so the loops unroll; Eigen's general
// kernels cost more at this size.
template <int N, int F>
class IterationMatrix {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;

  IterationMatrix() = default;
  IterationMatrix(const Mat& jac, double c, const std::array<int, F>& formed, const std::array<int, N - F>& rest)
      : formed_(formed), rest_(rest) {
    for (int i = 0; i < F; ++i)
      for (int j = 0; j < F; ++j) lu_[i][j] = (i == j ? 1.0 : 0.0) - c * jac(formed[i], formed[j]);
    for (int r = 0; r < N - F; ++r)
      for (int j = 0; j < F; ++j) coupling_[r][j] = c * jac(rest[r], formed[j]);
    for (int k = 0; k < F; ++k) {
      int p = k;
      for (int i = k + 1; i < F; ++i)
        if (std::abs(lu_[i][k]) > std::abs(lu_[p][k])) p = i;
      perm_[k] = p;
      if (p != k)
        for (int j = 0; j < F; ++j) std::swap(lu_[k][j], lu_[p][j]);
      const double pivot = lu_[k][k];
      for (int i = k + 1; i < F; ++i) {
        const double f = pivot != 0.0 ? lu_[i][k] / pivot : 0.0;
        lu_[i][k] = f;
        for (int j = k + 1; j < F; ++j) lu_[i][j] -= f * lu_[k][j];
      }
      inverse_pivot_[k] = pivot != 0.0 ? 1.0 / pivot : 0.0;
    }
  }

  // x = M^-1 b.
  Vec solve(const Vec& b) const {
    double x[F];
    for (int i = 0; i < F; ++i) x[i] = b[formed_[i]];
    for (int k = 0; k < F; ++k)
      if (perm_[k] != k) std::swap(x[k], x[perm_[k]]);
    for (int i = 1; i < F; ++i)
      for (int j = 0; j < i; ++j) x[i] -= lu_[i][j] * x[j];
    for (int i = F - 1; i >= 0; --i) {
      for (int j = i + 1; j < F; ++j) x[i] -= lu_[i][j] * x[j];
      x[i] *= inverse_pivot_[i];
    }
    Vec out;
    for (int i = 0; i < F; ++i) out[formed_[i]] = x[i];
    for (int r = 0; r < N - F; ++r) {
      double sum = b[rest_[r]];
      for (int j = 0; j < F; ++j) sum += coupling_[r][j] * x[j];
      out[rest_[r]] = sum;
    }
    return out;
  }

 private:
  std::array<int, F> formed_{};
  std::array<int, N - F> rest_{};
  double lu_[F][F] = {};
  double inverse_pivot_[F] = {};
  int perm_[F] = {};
  double coupling_[N - F > 0 ? N - F : 1][F] = {};  // c*J_rf
};

// System: callable as sys(t, y, dy) with Eigen vectors of size N.
template <int N, int F, class System>
class AdaptiveIntegrator {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;

  AdaptiveIntegrator(System system, const IntegratorOptions<N, F>& options)
      : sys_(std::move(system)), o_(options), base_relative_tolerance_(options.relative_tolerance),
        base_absolute_tolerance_(options.absolute_tolerance) {
    h_ = o_.initial_step_s;
    std::array<bool, N> is_formed{};
    for (int j : o_.jacobian_columns) {
      if (j < 0 || j >= N || is_formed[j])
        throw std::invalid_argument("jacobian_columns must be distinct state components");
      is_formed[j] = true;
    }
    int rest = 0;
    for (int j = 0; j < N; ++j)
      if (!is_formed[j]) rest_[rest++] = j;
  }

  // Starts (or restarts after a discontinuity) at (t, y). ROS34PW2 may keep
  // its Jacobian across a restart (`keep_jacobian`): a W-method keeps its
  // order with any Jacobian, and a refresh falls due after a rejected step.
  void reset(double t, const Vec& y, bool keep_jacobian = false) {
    ++restarts_;
    t_ = t;
    y_ = y;
    evaluate(t_, y_, f_);
    if (!(keep_jacobian && method_ == StepMethod::ros34pw2)) jacobian_valid_ = false;
    t_prev_ = t_;
    y_prev_ = y_;
    f_prev_ = f_;
  }

  // The method of the following steps; a restart (reset) should follow a
  // change. With switching, Dormand-Prince and Rodas4 hand the flight to each
  // other as it becomes stiff and ceases to be.
  void set_method(StepMethod method, bool switching = false) {
    method_ = method;
    switching_ = switching && method != StepMethod::ros34pw2;
    stiff_count_ = nonstiff_count_ = 0;
  }
  // Formed columns known to be zero until further notice (a component nothing
  // depends on, or one that cannot change): they are not evaluated.
  void set_zero_columns(const std::array<bool, N>& zero) { zero_columns_ = zero; }
  StepMethod method() const { return method_; }
  // Scales both tolerances of the following steps by k (>= 1 loosens them).
  void set_tolerance_factor(double k) {
    o_.relative_tolerance = k * base_relative_tolerance_;
    o_.absolute_tolerance = k * base_absolute_tolerance_;
  }

  // One accepted step, not beyond t_limit. Dense output then covers [t_prev(), t()].
  void step(double t_limit) {
    const bool explicit_method = method_ == StepMethod::dopri5;
    const bool rodas = method_ == StepMethod::rodas4;
    // Rodas4 needs the Jacobian at the step's start; ROS34PW2 may lag it.
    if (!explicit_method && (!jacobian_valid_ || jacobian_age_ >= (rodas ? 1 : o_.jacobian_reuse_steps)))
      form_jacobian();
    for (int attempt = 0;; ++attempt) {
      // A lagged Jacobian that failed once is refreshed at the current state.
      if (!explicit_method && attempt == 1 && jacobian_age_ > 0) form_jacobian();
      double h = std::min(h_, o_.max_step_s);
      bool clipped = false;
      if (t_ + h >= t_limit) {
        h = t_limit - t_;
        clipped = true;
      }
      // A step clipped to a limit just ahead may be shorter than the minimum;
      // one of no length would repeat for ever.
      if (!(h > 0.0) || (!(h > o_.min_step_s) && !clipped)) throw step_too_small();
      Vec y1, e, f1;
      double h_lambda = 0.0;  // Dormand-Prince's estimate of h*|lambda|
      if (explicit_method) h_lambda = dopri5_stages(h, y1, e, f1);
      else if (rodas) rodas4_stages(h, y1, e);
      else ros34pw2_stages(h, y1, e);
      double sum = 0.0;
      for (int i = 0; i < N; ++i) {
        const double scale = o_.absolute_tolerance[i] +
                             o_.relative_tolerance * o_.relative_weight[i] * std::max(std::abs(y_[i]), std::abs(y1[i]));
        const double r = e[i] / scale;
        sum += r * r;
      }
      const double err = std::sqrt(sum / N);
      if (!std::isfinite(err)) {
        reject(h, 0.25);
        if (explicit_method && blew_up()) return step(t_limit);
        continue;
      }
      if (explicit_method && err > runaway_error) {
        reject(h, 0.2);
        if (blew_up()) return step(t_limit);
        continue;
      }
      // The local error of the embedded solution grows as h^(q+1), q = 4, 3 or 2.
      const double order = explicit_method ? 5.0 : rodas ? 4.0 : 3.0;
      const double factor = err > 0.0 ? 0.9 * std::pow(err, -1.0 / order) : 5.0;
      if (err <= 1.0) {
        if (!explicit_method) evaluate(t_ + h, y1, f1);
        if (!f1.allFinite()) {
          reject(h, 0.25);
          if (explicit_method && blew_up()) return step(t_limit);
          continue;
        }
        ++stats_.accepted;
        t_prev_ = t_;
        y_prev_ = y_;
        f_prev_ = f_;
        t_ = clipped ? t_limit : t_ + h;
        y_ = y1;
        f_ = f1;
        ++jacobian_age_;
        // A step clipped to a time limit says little about the next one. Right
        // after a rejection the step does not grow (Hairer, Norsett and Wanner,
        // Section II.4): at a kink of the model (a layer of the sounding) it
        // would otherwise grow back past the kink and fail again.
        if (!clipped || h >= h_) h_ = quantize_step(h * std::clamp(factor, 0.2, attempt > 0 ? 1.0 : 5.0));
        if (switching_) consider_switch(h_, h_lambda, attempt > 0);
        return;
      }
      reject(h, std::clamp(factor, 0.2, 0.9));
    }
  }

  double t() const { return t_; }
  double t_prev() const { return t_prev_; }
  const Vec& y() const { return y_; }
  const Vec& f() const { return f_; }
  double step_size() const { return h_; }
  void set_step_size(double h) { h_ = quantize_step(h); }
  const IntegratorStats& stats() const { return stats_; }
  long restarts() const { return restarts_; }  // counts reset(): the state may have jumped
  System& system() { return sys_; }

  // Cubic Hermite interpolant on the last step.
  Vec dense(double t) const {
    const double h = t_ - t_prev_;
    if (h <= 0.0) return y_;
    const double s = (t - t_prev_) / h;
    const double h00 = (1 + 2 * s) * (1 - s) * (1 - s);
    const double h10 = s * (1 - s) * (1 - s);
    const double h01 = s * s * (3 - 2 * s);
    const double h11 = s * s * (s - 1);
    return h00 * y_prev_ + (h10 * h) * f_prev_ + h01 * y_ + (h11 * h) * f_;
  }

  // The times inside the last step where the dense output of component i
  // turns (its derivative, a quadratic in the step's fraction, vanishes):
  // where a condition on that component may touch zero and turn back within
  // one step. Returns how many (0 to 2) it wrote to `times`, in order.
  int turning_points(int i, std::array<double, 2>& times) const {
    const double h = t_ - t_prev_;
    if (!(h > 0.0)) return 0;
    const double dy = y_prev_[i] - y_[i], g0 = h * f_prev_[i], g1 = h * f_[i];
    // d/ds of the interpolant: a s^2 + b s + c.
    const double a = 6.0 * dy + 3.0 * (g0 + g1), b = -6.0 * dy - 4.0 * g0 - 2.0 * g1, c = g0;
    double roots[2];
    int n = 0;
    if (std::abs(a) <= 1e-14 * (std::abs(b) + std::abs(c))) {
      if (b != 0.0) roots[n++] = -c / b;
    } else {
      const double disc = b * b - 4.0 * a * c;
      if (disc >= 0.0) {
        // The numerically stable pair of roots.
        const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
        roots[n++] = q / a;
        if (q != 0.0) roots[n++] = c / q;
      }
    }
    int count = 0;
    if (n == 2 && roots[1] < roots[0]) std::swap(roots[0], roots[1]);
    for (int k = 0; k < n; ++k)
      if (roots[k] > 0.0 && roots[k] < 1.0) times[count++] = t_prev_ + roots[k] * h;
    return count;
  }

 private:
  // Dormand-Prince hands a stiff flight to Rodas4 once h*|lambda| has stayed
  // above 2.5 for 15 accepted steps: the step control then holds it near its
  // stability limit (3.3 on the negative real axis), so stability, not
  // accuracy, sets its steps. Hairer's DOPRI5 counts the same way, at 3.25;
  // six steps below in between start the count afresh. Rodas4 hands it
  // back when Dormand-Prince, stable up to h*rho = 3.25, would cover its next
  // step h for fewer evaluations (6 a step against Rodas4's 7 + formed
  // columns), judged on five successive steps so the two do not alternate.
  // A step that needed a rejection (a kink of the model) does not count: the
  // short steps that pass the kink say nothing of the flight beyond it.
  void consider_switch(double h, double h_lambda, bool after_rejection) {
    if (method_ == StepMethod::dopri5) {
      if (h_lambda > 2.5) {
        nonstiff_count_ = 0;
        if (++stiff_count_ >= 15) switch_to(StepMethod::rodas4);
      } else if (++nonstiff_count_ >= 6) {
        stiff_count_ = 0;
      }
      return;
    }
    const double explicit_step = 3.25 / std::max(spectral_radius(), 1e-300);
    const double rodas_cost = 7.0 + static_cast<double>(F);
    if (!after_rejection && 6.0 / std::min(explicit_step, h) < rodas_cost / h) {
      if (++nonstiff_count_ >= 5) switch_to(StepMethod::dopri5);
    } else {
      nonstiff_count_ = 0;
    }
  }

  // A rejected explicit step this far beyond its tolerance ran away (found by
  // fuzzing: a drag term in RN^-1*FR^5 grew 1e100-fold in a step, and the
  // flight crawled at millisecond steps without ever handing over). An
  // ordinary rejection, at a kink of the model, is at most a few hundred:
  // 307 in the default flight.
  static constexpr double runaway_error = 1e6;

  ModelError step_too_small() const {
    return ModelError("the integrator's step fell below " + format_number(o_.min_step_s) + " s at t = " +
                      format_number(t_) + " s (the model has no smooth solution here)");
  }

  // A failed attempt of length h: the next is shorter by `factor`. One that
  // failed at the minimum step (a short step clipped to a limit may start
  // below it) has nothing shorter left to try.
  void reject(double h, double factor) {
    ++stats_.rejected;
    if (!(h > o_.min_step_s)) throw step_too_small();
    h_ = quantize_step(h * factor);
  }

  // Dormand-Prince's stages overflowed, or its error estimate came out
  // above runaway_error: past its stability limit a stiff law (a steep drag)
  // runs away within one step. Such a step counts as stiff, as one with
  // h*|lambda| above the limit does; the accepted steps between stay below
  // it, so the test on them alone would never hand over.
  // True when the flight has been handed to Rodas4.
  bool blew_up() {
    if (!switching_) return false;
    nonstiff_count_ = 0;
    if (++stiff_count_ < 15) return false;
    switch_to(StepMethod::rodas4);
    return true;
  }

  void switch_to(StepMethod method) {
    method_ = method;
    stiff_count_ = nonstiff_count_ = 0;
    jacobian_valid_ = false;
    ++stats_.stiffness_switches;
  }

  // The spectral radius of the formed Jacobian block, by power iteration
  // (an estimate: enough to compare a step with a stability limit).
  double spectral_radius() const {
    double x[F], w[F];
    for (int i = 0; i < F; ++i) x[i] = 1.0 / std::sqrt(static_cast<double>(F)) * (1.0 + 0.1 * i);
    double rho = 0.0;
    for (int k = 0; k < 12; ++k) {
      double norm = 0.0;
      for (int i = 0; i < F; ++i) {
        double sum = 0.0;
        for (int j = 0; j < F; ++j) sum += jac_(o_.jacobian_columns[i], o_.jacobian_columns[j]) * x[j];
        w[i] = sum;
        norm += sum * sum;
      }
      norm = std::sqrt(norm);
      if (!(norm > 0.0)) return 0.0;
      rho = norm;
      for (int i = 0; i < F; ++i) x[i] = w[i] / norm;
    }
    return rho;
  }

  // I - c*J for the current Jacobian, factorised, kept while neither changes: the
  // quantised steps often repeat, and ROS34PW2 keeps a Jacobian for several.
  const IterationMatrix<N, F>& iteration_matrix(double c) {
    if (!(iteration_valid_ && iteration_c_ == c && iteration_jacobian_ == jacobian_serial_)) {
      iteration_ = IterationMatrix<N, F>(jac_, c, o_.jacobian_columns, rest_);
      iteration_valid_ = true;
      iteration_c_ = c;
      iteration_jacobian_ = jacobian_serial_;
    }
    return iteration_;
  }

  // ROS34PW2 from (t_, y_) over h: the solution y1 and its error estimate e.
  void ros34pw2_stages(double h, Vec& y1, Vec& e) {
    using C = Ros34pw2;
    const IterationMatrix<N, F>& lu = iteration_matrix(h * C::gamma);
    Vec k1, k2, k3, k4, fs;
    k1 = lu.solve(h * f_);
    evaluate(t_ + C::c2 * h, y_ + C::a21 * k1, fs);
    k2 = lu.solve(h * fs + h * jacobian_times(C::g21 * k1));
    evaluate(t_ + C::c3 * h, y_ + C::a31 * k1 + C::a32 * k2, fs);
    k3 = lu.solve(h * fs + h * jacobian_times(C::g31 * k1 + C::g32 * k2));
    evaluate(t_ + C::c4 * h, y_ + C::a41 * k1 + C::a42 * k2 + C::a43 * k3, fs);
    k4 = lu.solve(h * fs + h * jacobian_times(C::g41 * k1 + C::g42 * k2 + C::g43 * k3));
    y1 = y_ + C::b[0] * k1 + C::b[1] * k2 + C::b[2] * k3 + C::b[3] * k4;
    // The embedded estimate, filtered through (I - h*gamma*J)^-1 so that the
    // stiff, well-damped velocity mode does not masquerade as error (Shampine).
    e = lu.solve(Vec((C::b[0] - C::b_hat[0]) * k1 + (C::b[1] - C::b_hat[1]) * k2 + (C::b[2] - C::b_hat[2]) * k3 +
                     (C::b[3] - C::b_hat[3]) * k4));
  }

  // Dormand-Prince 5(4) from (t_, y_) over h: y1, its error estimate e and
  // f(t+h, y1). Returns h*|lambda| estimated from the last two stages, which
  // both sit at t+h (Hairer's DOPRI5 stiffness test).
  double dopri5_stages(double h, Vec& y1, Vec& e, Vec& f1) {
    using C = Dopri5Tableau;
    Vec k2, k3, k4, k5, k6;
    const Vec& k1 = f_;
    evaluate(t_ + C::c2 * h, y_ + (h * C::a21) * k1, k2);
    evaluate(t_ + C::c3 * h, y_ + h * (C::a31 * k1 + C::a32 * k2), k3);
    evaluate(t_ + C::c4 * h, y_ + h * (C::a41 * k1 + C::a42 * k2 + C::a43 * k3), k4);
    evaluate(t_ + C::c5 * h, y_ + h * (C::a51 * k1 + C::a52 * k2 + C::a53 * k3 + C::a54 * k4), k5);
    const Vec y6 = y_ + h * (C::a61 * k1 + C::a62 * k2 + C::a63 * k3 + C::a64 * k4 + C::a65 * k5);
    evaluate(t_ + h, y6, k6);
    y1 = y_ + h * (C::b1 * k1 + C::b3 * k3 + C::b4 * k4 + C::b5 * k5 + C::b6 * k6);
    evaluate(t_ + h, y1, f1);
    e = h * (C::e1 * k1 + C::e3 * k3 + C::e4 * k4 + C::e5 * k5 + C::e6 * k6 + C::e7 * f1);
    // In the error scales, so that no unit dominates the quotient.
    double df2 = 0.0, dy2 = 0.0;
    for (int i = 0; i < N; ++i) {
      const double scale = o_.absolute_tolerance[i] + o_.relative_tolerance * o_.relative_weight[i] * std::abs(y1[i]);
      df2 += ((f1[i] - k6[i]) / scale) * ((f1[i] - k6[i]) / scale);
      dy2 += ((y1[i] - y6[i]) / scale) * ((y1[i] - y6[i]) / scale);
    }
    return dy2 > 0.0 ? h * std::sqrt(df2 / dy2) : 0.0;
  }

  // Rodas4 from (t_, y_) over h: the solution y1 and its error estimate e.
  void rodas4_stages(double h, Vec& y1, Vec& e) {
    using C = Rodas4Tableau;
    const double hg = h * C::gamma;
    // W^-1 = h*gamma*(I - h*gamma*J)^-1.
    const IterationMatrix<N, F>& lu = iteration_matrix(hg);
    const auto w_solve = [&](const Vec& x) -> Vec { return hg * lu.solve(x); };
    const double inv_h = 1.0 / h;
    Vec k1, k2, k3, k4, k5, k6, u, fs;
    k1 = w_solve(f_ + (h * C::d1) * ft_);
    u = y_ + C::a21 * k1;
    evaluate(t_ + C::t2 * h, u, fs);
    k2 = w_solve(fs + (h * C::d2) * ft_ + (C::c21 * inv_h) * k1);
    u = y_ + C::a31 * k1 + C::a32 * k2;
    evaluate(t_ + C::t3 * h, u, fs);
    k3 = w_solve(fs + (h * C::d3) * ft_ + inv_h * (C::c31 * k1 + C::c32 * k2));
    u = y_ + C::a41 * k1 + C::a42 * k2 + C::a43 * k3;
    evaluate(t_ + C::t4 * h, u, fs);
    k4 = w_solve(fs + (h * C::d4) * ft_ + inv_h * (C::c41 * k1 + C::c42 * k2 + C::c43 * k3));
    u = y_ + C::a51 * k1 + C::a52 * k2 + C::a53 * k3 + C::a54 * k4;
    evaluate(t_ + h, u, fs);
    k5 = w_solve(fs + inv_h * (C::c51 * k1 + C::c52 * k2 + C::c53 * k3 + C::c54 * k4));
    u += k5;
    evaluate(t_ + h, u, fs);
    k6 = w_solve(fs + inv_h * (C::c61 * k1 + C::c62 * k2 + C::c63 * k3 + C::c64 * k4 + C::c65 * k5));
    y1 = u + k6;
    e = k6;
  }

  // J*x over the formed columns only.
  Vec jacobian_times(const Vec& x) const {
    Vec out = Vec::Zero();
    for (int j : o_.jacobian_columns) out += jac_.col(j) * x[j];
    return out;
  }

  void evaluate(double t, const Vec& y, Vec& dy) {
    ++stats_.evaluations;
    sys_(t, y, dy);
  }

  // The Jacobian's formed columns by forward differences at (t_, y_), and for
  // Rodas4 df/dt as well (a W-method may take it as zero). The differences are
  // 3e-6 of each component's scale (and 1e-6 of the time), not the square
  // root of the machine epsilon: a last-bit difference of f (glibc against
  // musl) then moves the Jacobian by a few 1e-11 of itself rather than 1e-8.
  // That matters because Rodas4 needs the exact Jacobian: its error enters a
  // step as h^2*dJ*f, and the ascent's steps reach 100 s. With 1e-6 native
  // and WASM flights drifted apart by 1.2e-9 (in the Froude number, early in
  // the ascent); now by about 4e-10. The truncation error of 3e-6 costs
  // Rodas4 a few per cent more evaluations.
  void form_jacobian() {
    jac_.setZero();
    Vec fp;
    for (int j : o_.jacobian_columns) {
      if (zero_columns_[j]) continue;
      const double scale = std::max(std::abs(y_[j]), o_.absolute_tolerance[j] / o_.relative_tolerance);
      const double delta = 3e-6 * scale;
      Vec yp = y_;
      yp[j] += delta;
      evaluate(t_, yp, fp);
      jac_.col(j) = (fp - f_) / delta;
    }
    if (!jac_.allFinite()) jac_.setZero();
    ft_.setZero();
    if (method_ == StepMethod::rodas4) {
      const double delta = 1e-6 * std::max(std::abs(t_), 1.0);
      evaluate(t_ + delta, y_, fp);
      ft_ = (fp - f_) / delta;
      if (!ft_.allFinite()) ft_.setZero();
    }
    jacobian_valid_ = true;
    jacobian_age_ = 0;
    ++jacobian_serial_;
  }

  System sys_;
  IntegratorOptions<N, F> o_;
  double base_relative_tolerance_;  // the tolerances as given, before set_tolerance_factor
  Vec base_absolute_tolerance_;
  std::array<int, N - F> rest_{};  // the components whose Jacobian columns are not formed
  double t_ = 0.0, t_prev_ = 0.0, h_ = 0.5;
  Vec y_ = Vec::Zero(), y_prev_ = Vec::Zero(), f_ = Vec::Zero(), f_prev_ = Vec::Zero();
  Mat jac_ = Mat::Zero();
  Vec ft_ = Vec::Zero();  // df/dt, for Rodas4
  StepMethod method_ = StepMethod::ros34pw2;
  bool switching_ = false;
  int stiff_count_ = 0, nonstiff_count_ = 0;
  std::array<bool, N> zero_columns_{};
  bool jacobian_valid_ = false;
  int jacobian_age_ = 0;
  long jacobian_serial_ = 0;  // counts formed Jacobians
  IterationMatrix<N, F> iteration_;
  bool iteration_valid_ = false;
  double iteration_c_ = 0.0;
  long iteration_jacobian_ = -1;
  long restarts_ = 0;
  IntegratorStats stats_;
};

// Finds t in [ta, tb] with g(t) = 0 given g(ta)*g(tb) <= 0 (Illinois variant of regula falsi).
template <class G>
double locate_root(G&& g, double ta, double tb, double ga, double gb, double tolerance_s) {
  int side = 0;
  for (int i = 0; i < 100 && tb - ta > tolerance_s; ++i) {
    // The secant point, written so that rounding keeps it inside [ta, tb]:
    // a grazing root (g near zero at ta) must not land before the step.
    const double t = std::clamp(ta + (tb - ta) * (ga / (ga - gb)), ta, tb);
    const double gt = g(t);
    if (gt == 0.0) return t;
    if ((gt > 0) == (gb > 0)) {
      tb = t;
      gb = gt;
      if (side == -1) ga *= 0.5;
      side = -1;
    } else {
      ta = t;
      ga = gt;
      if (side == 1) gb *= 0.5;
      side = 1;
    }
  }
  return tb;
}

}  // namespace ascent
