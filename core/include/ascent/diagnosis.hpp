// Which physical effect is the model missing? Each effect of the catalog is
// fitted to the measured altitudes (Levenberg-Marquardt), scored by how much
// it reduces the error and by the Bayesian information criterion, ranked,
// and, when no single effect explains the residual, fitted in pairs. The
// correlations of the ascent-rate error with Fr, Re, VB, the sun and time say
// why, in words and numbers.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ascent/compare.hpp"
#include "ascent/effects.hpp"
#include "ascent/scenario.hpp"

namespace ascent {

// How far a diagnosis has come, for a page that waits on it: the fits of
// one stage, those finished and those queued so far (pairs are queued in
// rounds, each after the last one's results).
struct DiagnosisProgress {
  std::string stage;      // "single effects" or "pairs"
  std::size_t done = 0;   // fits finished in this stage
  std::size_t total = 0;  // fits queued in this stage so far
};

struct DiagnosisOptions {
  ComparisonOptions comparison;
  double significance_bic = 10.0;       // an effect must lower BIC by more than this ("very strong")
  double unexplained_noise_factor = 1.2;// nothing to explain when the baseline rmse is within this * tolerance
  double explained_noise_factor = 2.0;  // an effect explains the residual when rmse_after <= this * tolerance
  double min_reduction = 0.05;          // a significant effect lowers the rmse by more than this fraction
  // The model's own accuracy: what it leaves of a flight it describes
  // exactly, added to the noise in quadrature to give the tolerance. Unset,
  // 2 m per hour of the record, 5 m at least: the model reproduces the
  // seed's FROUDE to 5.6 m rms over oracle case a's 3 h and 10.5 m over 5 h
  // (10.1 m by day), as the float's oscillation drifts in phase. Below that
  // a few percent of solar heating "explained" a night flight with nothing
  // hidden (QA: 7.5 m against 5 m of noise every 10 s), and over 5 h a leak
  // of 0.008 %/h another (QA: 14.6 m against 10 m of noise).
  std::optional<double> model_accuracy_m;
  double ambiguity_bic = 10.0;          // others that explain it with a BIC within this of the best's are as good
  bool try_pairs = true;
  std::size_t pair_anchors = 2;         // each of the best this many single effects with every other one
  std::size_t pair_candidates = 4;      // pairs of the best this many single effects
  std::size_t pair_swap_rounds = 2;     // while the best pair does not explain: its members with every other effect
  std::size_t pair_more_anchors = 2;    // and then: the next this many singles, one at a time, with every other effect
  std::vector<std::string> only;        // restrict to these ids (empty: the whole catalog)
  // Levenberg-Marquardt iterations per fit. A pair whose parameters start
  // far apart needs more than 15 (QA: drag.froude 0.3 with a 2 %/h leak was
  // stopped at 0.2935 and 0.019967, 5 to 10 standard errors off on every
  // seed, the truth fitting better; with 40, 0.2985 and 0.019990, 10.16 m
  // left where the truth leaves 10.21 m). Converged fits stop sooner.
  int max_iterations = 40;
  // A fit at a bound of its range is stopped there when the record would put
  // the value at least this many standard errors beyond it, and the rmse
  // would fall there by more than min_reduction. Otherwise the bound holds
  // it back by little (QA: all of a load's 150 kg dropped at sunset was fitted
  // at 150 kg, the drop's upper bound, and beyond it 150.04 kg would gain 1 %).
  double bound_stop_sigmas = 2.0;
  // A fit that explains the residual but leaves it correlated from point to
  // point by more than this (lag-1) is judged over the independent points
  // that leaves, n (1 - r)/(1 + r): correlated noise is not explained by an
  // effect (QA: GPS-like noise correlated over 5 minutes, 10 m, on the
  // default with nothing hidden, was "explained" by a vertical wind of
  // 0.04 m/s, 10.3 m -> 9.2 m, BIC -26; r = 0.8 left, 19 points' worth).
  double correlated_residual = 0.3;
  // The fits search at this integration tolerance (or the scenario's, if
  // looser) and report rmse at the scenario's own: 1e-5 moves a 3-hour
  // altitude by about a metre, well inside a flight record's noise.
  double search_relative_tolerance = 1e-5;
  // A fit goes on at the scenario's own tolerance from where the search
  // stopped when the rss there differs by more than this many of the fit's
  // sigma^2 = rss/(n - k).
  double refine_rss_sigmas = 4.0;
  // Threads for the single effects' fits, which are independent of one
  // another (the results do not depend on it): 0 for one per core, 1 for the
  // calling thread alone. A build without threads (WebAssembly) uses one.
  unsigned threads = 0;
  // Told after each fit of the single effects and of the pairs, one call at a
  // time (from whichever thread finished it); it must not throw.
  std::function<void(const DiagnosisProgress&)> progress;
};

struct FittedParameter {
  std::string name;
  std::string unit;
  double value;
  double sigma;         // NaN when undetermined, and at a bound of the prior
  double nominal;
  std::string at_bound;  // "lower" or "upper" when the fit stopped there (and it is not nominal), else ""
  // At a bound: whether the record asks for a value beyond it
  // (DiagnosisOptions::bound_stop_sigmas), or is met there but for a little.
  bool bound_stops_fit = false;
};

struct EffectDiagnosis {
  std::string id;                       // an effect id, or "a+b" for a pair
  std::vector<std::string> members;     // the effect ids
  std::string title;
  std::string physics;
  bool significant = false;
  bool explains_residual = false;
  double rmse_before_m = 0.0;
  double rmse_after_m = 0.0;
  double reduction = 0.0;               // 1 - rmse_after/rmse_before
  double bic_delta = 0.0;               // BIC(with the effect) - BIC(without); negative is better
  // The lag-1 autocorrelation of what the fit leaves (the residual from one
  // point to the next): near 0 for measurement noise, high where the
  // residual is smooth (correlated noise, or something still missing).
  double residual_correlation = 0.0;
  // For a fit that explains the residual but leaves it correlated (above
  // DiagnosisOptions::correlated_residual): the independent points the
  // record is worth, n (1 - r)/(1 + r), and the BIC change counted over
  // those, which decides whether it is significant (its parameters' sigma
  // are over those points too, sqrt(n / n_eff) wider). Unset otherwise.
  std::optional<double> effective_points;
  std::optional<double> effective_bic_delta;
  std::vector<FittedParameter> params;
  std::vector<AppliedEffect> applied;   // what adding it puts into model.effects
  int simulations = 0;
  std::string reason;
  // A ballast drop (the effect alone, not a pair with it) fitted at the
  // balloon's sunset or sunrise in the nominal flight: the control at the
  // sun that describes it, which may go into the
  // scenario's controls instead of the effect (the same drop, and one that
  // moves with the sun when the launch does).
  std::optional<Control> sun_control;
};

struct ResidualCorrelation {
  std::string variable;  // "froude_number", "reynolds_number", "fractional_volume", "solar_elevation_deg", "time_s"
  double r;              // Pearson correlation with the ascent-rate error (model minus measured)
  std::string words;
};

struct Diagnosis {
  Comparison baseline;
  double noise_m = 0.0;
  double model_accuracy_m = 5.0;         // DiagnosisOptions::model_accuracy_m, as used
  double tolerance_m = 0.0;              // hypot(noise_m, model_accuracy_m): what the model may leave
  std::vector<EffectDiagnosis> effects;  // ranked, best (lowest bic_delta) first
  std::vector<ResidualCorrelation> correlations;
  std::string why;                       // the strongest correlations, in words
  std::optional<std::string> explained_by;
  // Other effects (or pairs without explained_by's effect) that explain the
  // residual as well, their BIC within ambiguity_bic of its: the record
  // cannot tell them apart.
  std::vector<std::string> also_explained_by;
  int simulations = 0;
};

Diagnosis diagnose(const Scenario& nominal, const MeasuredFlight& measured, const DiagnosisOptions& options = {});

// The scenario with a diagnosed effect (or pair) added to model.effects; effects stack.
Scenario apply_diagnosed_effect(const Scenario& scenario, const EffectDiagnosis& effect);

}  // namespace ascent
