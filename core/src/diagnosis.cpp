#include "ascent/diagnosis.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <cstdio>
#if ASCENT_THREADS
#include <system_error>
#include <thread>
#endif
#include <limits>

#include <nlohmann/json.hpp>

#include "ascent/error.hpp"
#include "ascent/fitting.hpp"
#include "ascent/flight_data.hpp"
#include "ascent/scenario_json.hpp"

namespace ascent {

namespace {

// LM runs from this many of an effect's best starting points.
constexpr std::size_t fits_from_starts = 3;

// Points over a parameter's prior range, its nominal value first: a factor
// (nominal 1) at 1.2^-7 to 1.2^7 (0.28 to 3.6), a change from nominal in
// steps of 1 to 64 times its typical step either way.
std::vector<std::vector<double>> range_starts(const EffectParameter& q) {
  std::vector<std::vector<double>> starts{{q.nominal}};
  const auto add = [&](double v) {
    if (v >= q.lower && v <= q.upper) starts.push_back({v});
  };
  if (q.nominal == 1.0 && q.lower >= 0.0) {
    for (double f = 1.2; f <= 4.0 + 1e-9; f *= 1.2) {
      add(f);
      add(1.0 / f);
    }
  } else {
    for (double k = 1.0; k <= 64.0; k *= 2.0) {
      add(q.nominal + k * q.step);
      add(q.nominal - k * q.step);
    }
  }
  return starts;
}

// "a, b and c", or "a, b, c, d and 3 more".
std::string listed(const std::vector<std::string>& ids) {
  const std::size_t shown = ids.size() > 5 ? 4 : ids.size();
  std::string out;
  for (std::size_t i = 0; i < shown; ++i)
    out += (i == 0 ? "" : i + 1 == shown && shown == ids.size() ? " and " : ", ") + ids[i];
  if (shown < ids.size()) out += " and " + std::to_string(ids.size() - shown) + " more";
  return out;
}

std::string fixed(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = a.size();
  if (n < 3) return 0.0;
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    ma += a[i] / static_cast<double>(n);
    mb += b[i] / static_cast<double>(n);
  }
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

// The effects of a candidate (one, or a pair) and where their parameters sit in x.
struct Candidate {
  std::vector<const Effect*> effects;
  std::vector<EffectParameter> params;
  std::vector<std::size_t> offsets;
};

Candidate candidate_of(const std::vector<const Effect*>& effects, const Scenario& s) {
  Candidate c;
  c.effects = effects;
  for (const Effect* e : effects) {
    c.offsets.push_back(c.params.size());
    for (const EffectParameter& p : e->parameters(s)) c.params.push_back(p);
  }
  return c;
}

std::vector<AppliedEffect> applied_of(const Candidate& c, const std::vector<double>& x) {
  std::vector<AppliedEffect> out;
  for (std::size_t e = 0; e < c.effects.size(); ++e) {
    AppliedEffect a;
    a.id = c.effects[e]->id();
    const std::size_t end = e + 1 < c.effects.size() ? c.offsets[e + 1] : c.params.size();
    for (std::size_t j = c.offsets[e]; j < end; ++j) a.params[c.params[j].name] = x[j];
    out.push_back(a);
  }
  return out;
}

// Whether an applied effect changes the model: a member of a pair left at
// its nominal values does not.
bool changes_model(const AppliedEffect& a, const Scenario& scenario) {
  const std::vector<EffectParameter> params = find_effect(a.id, "effects").parameters(scenario);
  return std::any_of(params.begin(), params.end(), [&](const EffectParameter& p) {
    const auto it = a.params.find(p.name);
    return it != a.params.end() && it->second != p.nominal;
  });
}

class Diagnoser {
 public:
  Diagnoser(const Scenario& nominal, const MeasuredFlight& measured, const DiagnosisOptions& o)
      : nominal_(nominal), applied_(with_effects_applied(nominal)), measured_(measured), o_(o) {}

  // The altitude errors with the effects of c at x. The search runs at a
  // looser integration tolerance (o_.search_relative_tolerance) than the
  // scenario's; the reported errors are recomputed at the scenario's own.
  bool residuals(const Candidate& c, const std::vector<double>& x, std::vector<double>& r, bool search = true) {
    ++simulations_;
    Scenario s = nominal_;
    if (search)
      s.integration.relative_tolerance =
          std::max(s.integration.relative_tolerance, o_.search_relative_tolerance);
    for (const AppliedEffect& a : applied_of(c, x)) s.model.effects.push_back(a);
    try {
      const FlightModel model(s);
      r = altitude_errors(model, measured_);
    } catch (const std::exception&) {
      return false;
    }
    for (double v : r)
      if (!std::isfinite(v)) return false;
    return true;
  }

  EffectDiagnosis fit(const Candidate& c, const std::vector<double>& start, double rss_before, std::size_t n) {
    const int before = simulations_;
    FitProblem p;
    for (const EffectParameter& q : c.params) {
      p.lower.push_back(q.lower);
      p.upper.push_back(q.upper);
      p.step.push_back(q.step);
    }
    p.start = start;
    p.residuals = [&](const std::vector<double>& x, std::vector<double>& r) { return residuals(c, x, r); };
    // The fit's degrees of freedom, n - k: its sigma^2 is rss/dof. A release
    // placed by the comparison (MeasuredFlight::release_range) is one more
    // parameter fitted.
    const std::size_t k = c.params.size() + (measured_.release_range ? 1 : 0);
    const double dof = static_cast<double>(n > k ? n - k : 1);
    FitResult f = levenberg_marquardt(p, o_.max_iterations);
    double correlation = 0.0;
    if (std::isfinite(f.rss)) {
      std::vector<double> r;
      const double searched = f.rss;
      f.rss = residuals(c, f.parameters, r, false) ? sum_of_squares(r) : std::numeric_limits<double>::infinity();
      // How correlated what it leaves is (from the search's end: a refined
      // fit below moves by a few standard errors, which changes it little).
      if (std::isfinite(f.rss)) correlation = lag_one_correlation(r);
      // Where the search's looser tolerance is not good enough (a 6.7 h
      // flight with twice the solar heating: 144 m rms at the truth against
      // 9.7 m at the scenario's own tolerance), the fit goes on at the
      // scenario's own from where the search stopped. Not good enough is a
      // change of the rss by more than o_.refine_rss_sigmas times the fit's
      // sigma^2 = rss/(n - k), which only a fit near the noise sees (QA: the
      // oracle's night flight with the film's emission x0.8 and 20 kg more
      // payload, fitted at the search's tolerance as 0.79919 and 20.98 kg,
      // 11.3 m left where the truth leaves 10.1 m; once 1.2 times the rss).
      if (std::isfinite(f.rss) && std::abs(f.rss - searched) > o_.refine_rss_sigmas * searched / dof) {
        FitProblem own = p;
        own.start = f.parameters;
        // Near the optimum, differences over a few of the search's standard
        // errors: over the typical steps a curved, narrow valley's slopes
        // lead across it (the payload's 7.5 kg against its error of 0.14 kg).
        // Its standard errors are still those over the typical steps: over
        // a few errors the slopes are the integration's roughness (QA: the
        // payload's error read 0.007 kg where seeds scatter by 0.11 kg).
        own.error_step = p.step;
        for (std::size_t j = 0; j < own.step.size() && j < f.standard_errors.size(); ++j)
          if (std::isfinite(f.standard_errors[j]) && f.standard_errors[j] > 0.0)
            own.step[j] = std::clamp(3.0 * f.standard_errors[j], 1e-3 * p.step[j], p.step[j]);
        own.residuals = [&](const std::vector<double>& x, std::vector<double>& rr) { return residuals(c, x, rr, false); };
        const FitResult g = levenberg_marquardt(own, o_.max_iterations);
        if (std::isfinite(g.rss) && g.rss < f.rss) f = g;
      }
    }
    EffectDiagnosis d;
    for (const Effect* e : c.effects) d.members.push_back(e->id());
    // Named in the catalog's order, whichever member the search started
    // from: the same pair is always the same id (QA: film_ir_absorption +
    // drag.froude on one record, drag.froude + film_ir_absorption expected).
    // The members (and the parameters) keep the fit's order.
    const auto catalog_index = [](const Effect* e) {
      const auto& catalog = effect_catalog();
      std::size_t i = 0;
      while (i < catalog.size() && catalog[i]->id() != e->id()) ++i;
      return i;
    };
    std::vector<const Effect*> named = c.effects;
    std::stable_sort(named.begin(), named.end(),
                     [&](const Effect* a, const Effect* b) { return catalog_index(a) < catalog_index(b); });
    for (const Effect* e : named) {
      d.id += (d.id.empty() ? "" : "+") + e->id();
      d.title += (d.title.empty() ? "" : " + ") + e->title();
      d.physics += (d.physics.empty() ? "" : " ") + e->physics();
    }
    // A fit that does not beat the nominal model reports the nominal model:
    // no change, and no error bars (it once reported its starting point with
    // the nominal rmse, and Add applied that start: 10.0 m became 17.6 m).
    const bool improved = std::isfinite(f.rss) && f.rss < rss_before;
    const double rss_after = improved ? f.rss : rss_before;
    std::vector<double> x;
    for (const EffectParameter& q : c.params) x.push_back(q.nominal);
    if (improved) x = f.parameters;
    d.rmse_before_m = std::sqrt(rss_before / static_cast<double>(n));
    d.rmse_after_m = std::sqrt(rss_after / static_cast<double>(n));
    d.reduction = d.rmse_before_m > 0 ? 1.0 - d.rmse_after_m / d.rmse_before_m : 0.0;
    d.bic_delta = bayesian_information_criterion(rss_after, n, c.params.size()) -
                  bayesian_information_criterion(rss_before, n, 0);
    d.residual_correlation = improved ? correlation : 0.0;
    for (std::size_t j = 0; j < c.params.size(); ++j) {
      // A value the prior's range stopped has no error bar of its own, and
      // says so (QA: a latex record's free-lift change "0.5 +- 0.0029", at its bound).
      const EffectParameter& q = c.params[j];
      // An error bar wider than the prior's whole range (or none) says that
      // the record does not pin the value down at all (QA: a 30 %/h leak
      // fitted to a record after the model had landed, "+- 8e8"). Such a
      // value is not one the bound stopped either: where every leak from
      // 10 %/h up lands the balloon before the record starts, the fit may
      // drift to the range's end, and "the record asks for more than this
      // effect plausibly gives" would be wrong.
      const bool pinned = j < f.standard_errors.size() && f.standard_errors[j] <= q.upper - q.lower;
      std::string at_bound;
      if (improved && pinned && x[j] != q.nominal) {
        const double slack = 1e-9 * (q.upper - q.lower);
        if (x[j] <= q.lower + slack) at_bound = "lower";
        if (x[j] >= q.upper - slack) at_bound = "upper";
      }
      const bool determined = improved && at_bound.empty() && pinned;
      // The Gauss-Newton step beyond the bound, z standard errors long,
      // lowers the residual sum of squares by z^2 sigma^2, z^2/(n - k) of it.
      const double z = j < f.beyond_bound_sigmas.size() ? f.beyond_bound_sigmas[j] : 0.0;
      const double rmse_fall = 1.0 - std::sqrt(std::max(0.0, 1.0 - z * z / dof));
      const bool stops = !at_bound.empty() && z >= o_.bound_stop_sigmas && rmse_fall > o_.min_reduction;
      d.params.push_back(
          {q.name, q.unit, x[j], determined ? f.standard_errors[j] : std::nan(""), q.nominal, at_bound, stops});
    }
    d.applied = applied_of(c, x);
    d.simulations = simulations_ - before;
    return d;
  }

  // From the nominal start, or from the best few of the effect's own starting
  // points: LM from each, and the best fit. One start was not enough for a
  // vertical wind of 1 m/s and 30 min, whose best grid point (at 0.3 m/s)
  // lay in the valley of a 62 min wave: 157 m left where the truth gives 9.8 m.
  EffectDiagnosis fit_single(const Effect& e, double rss_before, std::size_t n) {
    const Candidate c = candidate_of({&e}, applied_);
    std::vector<double> nominal;
    for (const EffectParameter& q : c.params) nominal.push_back(q.nominal);
    std::vector<std::vector<double>> starts =
        e.starting_points(applied_, RecordResidual{baseline_->time_s, baseline_->altitude_error_m,
                                                   baseline_->measured_float
                                                       ? std::optional<double>(baseline_->measured_float->time_s)
                                                       : std::nullopt});
    // A one-parameter effect without starts of its own is first looked at
    // over its range, and fitted from the best point (QA: over 3 h of float
    // the misfit has narrow valleys, and from its nominal value the fit went
    // the wrong way: the oracle's CQ3 = 0.7 at night was fitted as 1.09,
    // 298 m left where 0.7 leaves 10 m; GN2 = GN3 = 0.5 as 2.99).
    std::size_t tries = fits_from_starts;
    if (starts.empty() && c.params.size() == 1) {
      starts = range_starts(c.params[0]);
      tries = 1;
    }
    if (starts.empty()) return fit(c, nominal, rss_before, n);
    std::vector<std::pair<double, std::size_t>> ranked;
    std::vector<double> r;
    for (std::size_t i = 0; i < starts.size(); ++i)
      if (residuals(c, starts[i], r)) ranked.push_back({sum_of_squares(r), i});
    if (ranked.empty()) return fit(c, nominal, rss_before, n);
    tries = std::min<std::size_t>(tries, ranked.size());
    std::partial_sort(ranked.begin(), ranked.begin() + static_cast<long>(tries), ranked.end());
    const int before = simulations_;
    EffectDiagnosis best = fit(c, starts[ranked[0].second], rss_before, n);
    for (std::size_t k = 1; k < tries; ++k) {
      EffectDiagnosis d = fit(c, starts[ranked[k].second], rss_before, n);
      if (d.rmse_after_m < best.rmse_after_m) best = std::move(d);
    }
    best.simulations = simulations_ - before;
    return best;
  }

  // task(own, i) for i = 0 .. count-1, each with `own` a diagnoser of its
  // thread: a copy of this one with its own count of simulations, added to
  // this one's after. The tasks must not depend on one another; their results
  // are then the same on any number of threads (DiagnosisOptions::threads).
  template <class Task>
  void on_threads(std::size_t count, Task&& task) {
    std::size_t workers = 1;
#if ASCENT_THREADS
    workers = o_.threads > 0 ? o_.threads : std::max(1u, std::thread::hardware_concurrency());
#endif
    workers = std::min(workers, count);
    if (workers <= 1) {
      for (std::size_t i = 0; i < count; ++i) task(*this, i);
      return;
    }
#if ASCENT_THREADS
    std::atomic<std::size_t> next{0};
    std::vector<int> simulations(workers, 0);
    std::vector<std::exception_ptr> errors(workers);
    const auto work = [&](std::size_t w) {
      Diagnoser own = *this;
      own.simulations_ = 0;
      try {
        for (std::size_t i = next++; i < count; i = next++) task(own, i);
      } catch (...) {
        errors[w] = std::current_exception();
      }
      simulations[w] = own.simulations_;
    };
    std::vector<std::thread> threads;
    for (std::size_t w = 1; w < workers; ++w) {
      try {
        threads.emplace_back(work, w);
      } catch (const std::system_error&) {
        break;  // no more threads to be had: the ones running take the rest
      }
    }
    work(0);
    for (std::thread& t : threads) t.join();
    for (std::size_t w = 0; w < workers; ++w) {
      simulations_ += simulations[w];
      if (errors[w]) std::rethrow_exception(errors[w]);
    }
#endif
  }

  // A pair fitted from the first member's values and the second's nominal
  // ones (its single fit absorbed the first one's error). Each member must
  // earn its place: a pair whose one member alone, at the pair's values, does
  // as well (BIC within significance_bic) is that member's single fit at a
  // better point, not a pair (QA: on a sparse record, 600 s, twice the solar
  // heating stalled at 2.05, 351 m left, and "solar + a fractional-volume
  // exponent of 0.0001" explained it; a member left at nominal repeated the
  // other's single fit). Such a member is returned in `alone`, with its rss
  // and values there, and the pair is not.
  struct MemberAlone {
    std::string id;
    double rss;
    std::vector<double> values;
  };
  struct PairTry {
    std::optional<EffectDiagnosis> pair;
    std::vector<MemberAlone> alone;
  };
  PairTry try_pair(const Effect& ea, const std::vector<double>& start_a, const Effect& eb, double rss_before,
                   std::size_t n) {
    const Candidate c = candidate_of({&ea, &eb}, applied_);
    std::vector<double> start = start_a;
    for (const EffectParameter& p : eb.parameters(applied_)) start.push_back(p.nominal);
    EffectDiagnosis d = fit(c, start, rss_before, n);
    const double rss_pair = d.rmse_after_m * d.rmse_after_m * static_cast<double>(n);
    const double bic_pair = bayesian_information_criterion(rss_pair, n, c.params.size());
    PairTry out;
    for (std::size_t k = 0; k < 2; ++k) {
      const Effect& member = k == 0 ? ea : eb;
      const Candidate alone = candidate_of({&member}, applied_);
      std::vector<double> x;
      for (const EffectParameter& q : alone.params) x.push_back(d.applied[k].params.at(q.name));
      double rss_alone = rss_pair;
      std::vector<double> r;
      if (changes_model(d.applied[1 - k], applied_))
        rss_alone = residuals(alone, x, r, false) ? sum_of_squares(r) : std::numeric_limits<double>::infinity();
      if (bayesian_information_criterion(rss_alone, n, alone.params.size()) > bic_pair + o_.significance_bic)
        continue;
      out.alone.push_back({member.id(), rss_alone, x});
    }
    if (out.alone.empty()) out.pair = std::move(d);
    return out;
  }

  // Progress (DiagnosisOptions::progress): `count` more fits queued in a
  // stage, and one of them finished.
  void queued(const char* stage, std::size_t count) {
    const std::lock_guard<std::mutex> lock(progress_->mutex);
    if (progress_->now.stage != stage) progress_->now = DiagnosisProgress{stage, 0, 0};
    progress_->now.total += count;
  }
  void finished_one() {
    const std::lock_guard<std::mutex> lock(progress_->mutex);
    ++progress_->now.done;
    if (o_.progress) o_.progress(progress_->now);
  }

  // The single effects' fits, in the catalog's order, shared out among threads.
  std::vector<EffectDiagnosis> fit_singles(const std::vector<const Effect*>& effects, double rss_before,
                                           std::size_t n) {
    std::vector<EffectDiagnosis> fits(effects.size());
    queued("single effects", effects.size());
    on_threads(effects.size(), [&](Diagnoser& own, std::size_t i) {
      fits[i] = own.fit_single(*effects[i], rss_before, n);
      own.finished_one();
    });
    return fits;
  }

  Diagnosis run() {
    Diagnosis out;
    const FlightModel base(nominal_);
    try {
      out.baseline = compare_flight(base, measured_, o_.comparison);
    } catch (const ComparisonFailure& failure) {
      // The effects are fitted to the whole record: a nominal flight cut short has nothing to fit them against.
      throw ModelError("the nominal model fails " + format_number(std::round(failure.partial().model_failure->time_s)) +
                       " s after release, before the record's end, so no effect can be fitted to the whole record "
                       "(compare shows the flight and its residuals up to there): " + failure.what());
    } catch (const ComparisonInputError& refused) {
      // Likewise, and still an input error that names its field.
      throw InputError(refused.where(),
                       "the nominal flight stops on this input error " +
                           format_number(std::round(refused.partial().model_failure->time_s)) +
                           " s after release, before the record's end, so no effect can be fitted to the whole record "
                           "(compare shows the flight and its residuals up to there): " +
                           refused.message());
    }
    baseline_ = &out.baseline;
    ++simulations_;
    out.noise_m = out.baseline.noise_m;
    const std::size_t n = out.baseline.altitude_error_m.size();
    const double rss_before = sum_of_squares(out.baseline.altitude_error_m);
    std::vector<const Effect*> candidates;
    for (const auto& e : effect_catalog())
      if (o_.only.empty() || std::find(o_.only.begin(), o_.only.end(), e->id()) != o_.only.end())
        candidates.push_back(e.get());
    out.effects = fit_singles(candidates, rss_before, n);
    rank(out.effects);
    // The noise again, from the best single fit's residual when that is
    // less: on a sparse record the nominal model's misfit is curved on the
    // scale of the sampling and passes for scatter too (twice the solar
    // heating every 600 s read as 124 m of noise, and a fit that stopped
    // 100 m off was called an explanation).
    if (!o_.comparison.noise_m && !out.effects.empty() && out.effects.front().rmse_after_m < out.effects.front().rmse_before_m) {
      Scenario s = nominal_;
      for (const AppliedEffect& a : out.effects.front().applied) s.model.effects.push_back(a);
      try {
        ++simulations_;
        const std::vector<double> r = altitude_errors(FlightModel(s), measured_);
        if (r.size() == out.baseline.time_s.size())
          out.noise_m = std::min(out.noise_m, estimate_noise(out.baseline.time_s, r));
      } catch (const std::exception&) {
        // The best fit flew once already; if not now, the first estimate stands.
      }
    }
    const double record_hours = (out.baseline.time_s.back() - out.baseline.time_s.front()) / 3600.0;
    accuracy_m_ = o_.model_accuracy_m.value_or(std::max(5.0, 2.0 * record_hours));
    out.model_accuracy_m = accuracy_m_;
    out.tolerance_m = std::hypot(out.noise_m, accuracy_m_);
    const bool anything_to_explain =
        out.baseline.metrics.rmse_altitude_m > o_.unexplained_noise_factor * std::max(out.tolerance_m, 1e-9);
    const double explained_at = o_.explained_noise_factor * out.tolerance_m;
    const bool single_explains = !out.effects.empty() && out.effects.front().rmse_after_m <= explained_at;
    if (o_.try_pairs && anything_to_explain && !single_explains && out.effects.size() >= 2) {
      // Pairs: each of the best two single effects with every other one
      // (forward selection, which finds a second effect that on its own ranks
      // low), and the pairs among the next best singles. Two anchors, as a
      // third effect can mimic one of the true pair alone: a drag.froude 0.3
      // with a 2 %/h leak over 3 h, where the film's emission alone (113 m)
      // ranked above the leak alone (178 m) and drag.froude alone was 29th.
      std::vector<std::pair<std::size_t, std::size_t>> combos;
      const std::size_t anchors = std::min(o_.pair_anchors, out.effects.size());
      for (std::size_t a = 0; a < anchors; ++a)
        for (std::size_t b = a + 1; b < out.effects.size(); ++b) combos.push_back({a, b});
      const std::size_t m = std::min(o_.pair_candidates, out.effects.size());
      for (std::size_t a = anchors; a < m; ++a)
        for (std::size_t b = a + 1; b < m; ++b) combos.push_back({a, b});
      // And each effect with its partners (Effect::partners), the better
      // ranked first: QA's CD = 0.8 (Re/1E7)^0.1, made by the oracle, is
      // drag.reynolds with drag.scale at 0.887, and drag.reynolds alone
      // ranked 20th (814 m left of 832 m).
      for (std::size_t i = 0; i < out.effects.size(); ++i)
        for (const std::string& partner : find_effect(out.effects[i].id, "").partners())
          for (std::size_t j = 0; j < out.effects.size(); ++j) {
            if (out.effects[j].id != partner) continue;
            const std::pair<std::size_t, std::size_t> combo{std::min(i, j), std::max(i, j)};
            if (std::find(combos.begin(), combos.end(), combo) == combos.end()) combos.push_back(combo);
          }
      std::vector<EffectDiagnosis> pairs;
      // The rss and values a pair found for one member alone, better than its single fit.
      std::map<std::string, std::pair<double, std::vector<double>>> better_singles;
      const auto single_of = [&](const std::string& id) {
        return std::find_if(out.effects.begin(), out.effects.end(), [&](const EffectDiagnosis& e) { return e.id == id; });
      };
      // The better points that pairs found for a member alone, noted in the
      // order of the pairs tried, as one thread would.
      const auto note_alone = [&](const std::vector<MemberAlone>& alone) {
        for (const MemberAlone& member : alone) {
          const auto single = single_of(member.id);
          const double rss_single = single->rmse_after_m * single->rmse_after_m * static_cast<double>(n);
          const auto known = better_singles.find(member.id);
          if (member.rss < rss_single && (known == better_singles.end() || member.rss < known->second.first))
            better_singles[member.id] = {member.rss, member.values};
        }
      };
      // The pairs (keep, its start, other), tried on the threads.
      struct PairTask {
        const Effect* keep;
        std::vector<double> start;
        const Effect* other;
      };
      const auto try_pairs = [&](const std::vector<PairTask>& tasks) {
        std::vector<PairTry> tries(tasks.size());
        queued("pairs", tasks.size());
        on_threads(tasks.size(), [&](Diagnoser& own, std::size_t i) {
          tries[i] = own.try_pair(*tasks[i].keep, tasks[i].start, *tasks[i].other, rss_before, n);
          own.finished_one();
        });
        for (const PairTry& t : tries) note_alone(t.alone);
        return tries;
      };
      std::set<std::pair<std::string, std::string>> tried;
      const auto note_tried = [&](const std::string& a, const std::string& b) {
        return tried.insert({std::min(a, b), std::max(a, b)}).second;
      };
      std::vector<PairTask> first;
      for (const auto& [a, b] : combos) {
        note_tried(out.effects[a].id, out.effects[b].id);
        std::vector<double> start;
        for (const auto& p : out.effects[a].params) start.push_back(p.value);
        first.push_back({&find_effect(out.effects[a].id, ""), start, &find_effect(out.effects[b].id, "")});
      }
      for (PairTry& t : try_pairs(first))
        if (t.pair) pairs.push_back(std::move(*t.pair));
      // The single fits again from the better points the pairs found.
      for (const auto& better : better_singles) {
        const Effect& e = find_effect(better.first, "");
        EffectDiagnosis refit = fit(candidate_of({&e}, applied_), better.second.second, rss_before, n);
        const auto single = single_of(better.first);
        if (refit.rmse_after_m < single->rmse_after_m) {
          refit.simulations += single->simulations;
          *single = std::move(refit);
        }
      }
      // And a pair must beat each member's own best single fit by as much.
      const auto beats_singles = [&](const EffectDiagnosis& p) {
        return std::all_of(p.members.begin(), p.members.end(), [&](const std::string& id) {
          return p.bic_delta < single_of(id)->bic_delta - o_.significance_bic;
        });
      };
      for (auto& p : pairs)
        if (beats_singles(p)) out.effects.push_back(std::move(p));
      // Swaps (floating selection): while the best pair leaves more than
      // explains the record (twice its tolerance), each of its members is kept
      // at its value in the pair and paired with every effect not yet tried
      // with it, for at most pair_swap_rounds rounds. Two hidden effects need not
      // be among the best singles: QA's free lift +0.03 with the film's
      // emission x1.5 was fitted as solar absorption with the free lift
      // (44.6 m left), the film's emission never tried with the free lift.
      const std::size_t singles = out.effects.size() - [&] {
        std::size_t k = 0;
        for (const EffectDiagnosis& e : out.effects) k += e.members.size() == 2 ? 1 : 0;
        return k;
      }();
      const auto best_pair = [&]() -> const EffectDiagnosis* {
        const EffectDiagnosis* best = nullptr;
        for (const EffectDiagnosis& e : out.effects)
          if (e.members.size() == 2 && (!best || e.bic_delta < best->bic_delta)) best = &e;
        return best;
      };
      const auto explained = [&] {
        const EffectDiagnosis* best = best_pair();
        return best && best->rmse_after_m <= explained_at;
      };
      const auto swap_rounds = [&] {
        for (std::size_t round = 0; round < o_.pair_swap_rounds; ++round) {
          if (!best_pair() || explained()) break;
          const EffectDiagnosis anchor = *best_pair();
          std::vector<PairTask> swaps;
          for (std::size_t k = 0; k < 2; ++k) {
            const Effect& keep = find_effect(anchor.members[k], "");
            std::vector<double> start;
            for (const EffectParameter& q : candidate_of({&keep}, applied_).params)
              start.push_back(anchor.applied[k].params.at(q.name));
            for (std::size_t j = 0; j < singles; ++j) {
              const std::string& other = out.effects[j].id;
              if (out.effects[j].members.size() == 2 || other == keep.id() || !note_tried(keep.id(), other)) continue;
              swaps.push_back({&keep, start, &find_effect(other, "")});
            }
          }
          std::vector<EffectDiagnosis> found;
          for (PairTry& t : try_pairs(swaps))
            if (t.pair && beats_singles(*t.pair)) found.push_back(std::move(*t.pair));
          bool better = false;
          for (EffectDiagnosis& d : found) {
            better = better || d.bic_delta < anchor.bic_delta - o_.significance_bic;
            out.effects.push_back(std::move(d));
          }
          if (!better) break;
        }
      };
      swap_rounds();
      // Wider anchors: while no pair explains the record, the next best
      // singles after the first two, one at a time, each with every effect
      // not yet tried with it, and swaps from a better pair they find. QA's
      // 3 %/h leak with the film-air convection x2 over 3 h had left 93.8 m
      // as solar absorption with a payload error, the leak the fourth single
      // (546 m) and the film-air factor alone fitted the wrong way (0.42, the
      // seventh): the leak's pairs find the truth, 9.1 m.
      for (std::size_t a = anchors; a < std::min(anchors + o_.pair_more_anchors, singles); ++a) {
        if (explained()) break;
        const EffectDiagnosis* before = best_pair();
        const double bic_before = before ? before->bic_delta : 0.0;
        const Effect& keep = find_effect(out.effects[a].id, "");
        std::vector<double> start;
        for (const auto& p : out.effects[a].params) start.push_back(p.value);
        std::vector<PairTask> wider;
        for (std::size_t j = 0; j < singles; ++j) {
          const std::string& other = out.effects[j].id;
          if (other == keep.id() || !note_tried(keep.id(), other)) continue;
          wider.push_back({&keep, start, &find_effect(other, "")});
        }
        bool better = false;
        for (PairTry& t : try_pairs(wider))
          if (t.pair && beats_singles(*t.pair)) {
            better = better || t.pair->bic_delta < bic_before - o_.significance_bic;
            out.effects.push_back(std::move(*t.pair));
          }
        if (better) swap_rounds();
      }
      // Two effects that share a partner they both lack (two drag laws,
      // neither with drag.scale) with it as a third: QA's oracle CD = 0.8
      // (Fr/0.2)^0.3 (VB/0.5)^-0.3 is drag.froude 0.3 and
      // drag.fractional_volume -0.3 with drag.scale 0.869 (9.5 m), and was
      // blamed on the fractional volume and film IR (15.3 m). The triple must
      // beat its pair, and each pair of its members listed, by a BIC of 10.
      const std::size_t listed = out.effects.size();
      for (std::size_t i = 0; i < listed; ++i) {
        if (out.effects[i].members.size() != 2) continue;
        const Effect& ea = find_effect(out.effects[i].members[0], "");
        const Effect& eb = find_effect(out.effects[i].members[1], "");
        for (const std::string& partner : ea.partners()) {
          const std::vector<std::string> theirs = eb.partners();
          if (std::find(theirs.begin(), theirs.end(), partner) == theirs.end() || partner == ea.id() || partner == eb.id())
            continue;
          const Effect& ep = find_effect(partner, "");
          const Candidate c = candidate_of({&ea, &eb, &ep}, applied_);
          std::vector<double> start;
          for (const auto& p : out.effects[i].params) start.push_back(p.value);
          for (const EffectParameter& p : ep.parameters(applied_)) start.push_back(p.nominal);
          EffectDiagnosis d = fit(c, start, rss_before, n);
          const std::vector<std::string> members = d.members;
          const bool earns = std::all_of(out.effects.begin(), out.effects.begin() + static_cast<long>(listed),
                                         [&](const EffectDiagnosis& e) {
                                           const bool within = std::all_of(e.members.begin(), e.members.end(), [&](const std::string& id) {
                                             return std::find(members.begin(), members.end(), id) != members.end();
                                           });
                                           return !within || d.bic_delta < e.bic_delta - o_.significance_bic;
                                         });
          if (earns && std::all_of(d.applied.begin(), d.applied.end(), [&](const AppliedEffect& a) { return changes_model(a, applied_); }))
            out.effects.push_back(std::move(d));
        }
      }
      rank(out.effects);
    }
    for (EffectDiagnosis& d : out.effects) {
      d.explains_residual = d.rmse_after_m <= explained_at;
      // What explains the residual must leave noise: one that leaves it
      // correlated is judged over the independent points that are left.
      double bic = d.bic_delta;
      const double rho = d.residual_correlation;
      if (d.explains_residual && rho > o_.correlated_residual) {
        const double k = static_cast<double>(d.params.size());
        const double points = static_cast<double>(n);
        const double effective = std::clamp(points * (1.0 - rho) / (1.0 + rho), std::min(points, k + 2.0), points);
        bic = effective / points * (d.bic_delta - k * std::log(points)) + k * std::log(effective);
        d.effective_points = effective;
        d.effective_bic_delta = bic;
        // And its standard errors over those points: sqrt(n / n_eff) wider.
        for (FittedParameter& q : d.params)
          if (std::isfinite(q.sigma)) q.sigma *= std::sqrt(points / effective);
      }
      d.significant = anything_to_explain && bic < -o_.significance_bic && d.reduction > o_.min_reduction;
    }
    const EffectDiagnosis* best = nullptr;
    for (const EffectDiagnosis& d : out.effects)
      if (d.significant && d.explains_residual) {
        best = &d;
        out.explained_by = d.id;
        break;
      }
    // A small residual that many effects can take up (QA: twelve of fourteen
    // "explained" 21 m against 12 m of noise, the truth tenth) is no answer:
    // name the others that do as well.
    if (best)
      for (const EffectDiagnosis& d : out.effects) {
        // Not the best with more (a pair that contains it) or less; another
        // combination that shares members with it is an alternative (QA: a
        // VB law with a Reynolds or a Froude law and drag.scale, 4 apart).
        const auto within = [](const EffectDiagnosis& small, const EffectDiagnosis& large) {
          return std::all_of(small.members.begin(), small.members.end(), [&](const std::string& m) {
            return std::find(large.members.begin(), large.members.end(), m) != large.members.end();
          });
        };
        const bool nested = within(*best, d) || within(d, *best);
        if (&d != best && !nested && d.significant && d.explains_residual &&
            d.bic_delta - best->bic_delta < o_.ambiguity_bic)
          out.also_explained_by.push_back(d.id);
      }
    correlate(out);
    for (EffectDiagnosis& d : out.effects) {
      d.reason = reason_for(d, out);
      if (const std::optional<SunDrop> sun = sun_drop(d, out)) {
        if (d.members.size() == 1) d.sun_control = sun->control;
        d.reason += sun_words(*sun);
      }
    }
    out.simulations = simulations_;
    return out;
  }

 private:
  static void rank(std::vector<EffectDiagnosis>& v) {
    std::stable_sort(v.begin(), v.end(),
                     [](const EffectDiagnosis& a, const EffectDiagnosis& b) { return a.bic_delta < b.bic_delta; });
  }

  void correlate(Diagnosis& d) const {
    const Comparison& c = d.baseline;
    struct Variable {
      const char* id;
      const std::vector<double>* values;
      const char* phrase;
      const char* hint;
    };
    std::vector<double> log_re, log_fr;
    for (double v : c.reynolds_number) log_re.push_back(std::log(std::max(v, 1.0)));
    for (double v : c.froude_number) log_fr.push_back(std::log(std::max(v, 1e-6)));
    const Variable variables[] = {
        {"froude_number", &log_fr, "the Froude number", "drag that depends on Fr (drag.froude)"},
        {"reynolds_number", &log_re, "the Reynolds number", "drag that depends on Re (drag.reynolds)"},
        {"fractional_volume", &c.fractional_volume, "the fractional volume",
         "drag or film mass that change with the bubble's shape (drag.fractional_volume, film_mass)"},
        {"solar_elevation_deg", &c.solar_elevation_deg, "the sun",
         "heating by the sun (solar_absorption, albedo, gas_ir)"},
        {"time_s", &c.time_s, "time", "something that accumulates, such as lost gas (gas_leak)"},
    };
    // The ascent only: at float the ascent rate is noise about zero.
    const double end = c.measured_float ? c.measured_float->time_s : c.time_s.back();
    std::vector<std::size_t> use;
    for (std::size_t k = 0; k < c.time_s.size(); ++k)
      if (c.time_s[k] <= end && std::isfinite(c.rate_error_mps[k])) use.push_back(k);
    std::vector<double> err;
    for (std::size_t k : use) err.push_back(c.rate_error_mps[k]);
    for (const Variable& v : variables) {
      std::vector<double> x;
      for (std::size_t k : use) x.push_back((*v.values)[k]);
      ResidualCorrelation rc{v.id, pearson(err, x), ""};
      const bool too_fast_when_high = rc.r > 0;
      rc.words = std::string("the model climbs ") + (too_fast_when_high ? "too fast" : "too slowly") + " where " +
                 v.phrase + " is high (r = " + fixed(rc.r, 2) + "), pointing to " + v.hint;
      d.correlations.push_back(rc);
    }
    std::vector<ResidualCorrelation> sorted = d.correlations;
    std::sort(sorted.begin(), sorted.end(),
              [](const ResidualCorrelation& a, const ResidualCorrelation& b) { return std::abs(a.r) > std::abs(b.r); });
    const Comparison& base = d.baseline;
    std::string why = "Before any effect the model misses the measured altitudes by " +
                      fixed(base.metrics.rmse_altitude_m, 1) + " m rms (noise " + fixed(d.noise_m, 1) +
                      " m" + (d.model_accuracy_m > 0.0 ? ", the model's own accuracy " + fixed(d.model_accuracy_m, 1) + " m" : "") +
                      "); its ascent rate is off by " + fixed(base.metrics.rmse_ascent_rate_mps, 2) + " m/s rms. ";
    for (const std::string& note : base.notes) why += "Note: " + note + ". ";
    if (base.metrics.rmse_altitude_m <= o_.unexplained_noise_factor * d.tolerance_m) {
      why += "That is within " + tolerance_words() + ": nothing needs explaining.";
    } else if (!sorted.empty() && std::abs(sorted.front().r) >= 0.3) {
      why += "During the ascent " + sorted.front().words + ".";
      if (sorted.size() > 1 && std::abs(sorted[1].r) >= 0.3) why += " Also, " + sorted[1].words + ".";
    } else {
      why += "The ascent-rate error correlates with none of Fr, Re, VB, the sun or time (|r| < 0.3).";
    }
    // The correlations are hints, confounded along one ascent (time, sun and
    // bubble size all grow together); the fits decide between them.
    if (base.metrics.rmse_altitude_m > o_.unexplained_noise_factor * d.tolerance_m && !d.effects.empty()) {
      const EffectDiagnosis& best = d.effects.front();
      if (d.explained_by && !d.also_explained_by.empty())
        why += " Fitting every effect: " + best.title + " (" + best.id + ") explains the residual, " +
               fixed(best.rmse_before_m, 1) + " m -> " + fixed(best.rmse_after_m, 1) + " m rms, but so " +
               (d.also_explained_by.size() == 1 ? "does " : "do ") + listed(d.also_explained_by) +
               " about as well (BIC within " + fixed(o_.ambiguity_bic, 0) +
               " of it): this record cannot tell them apart. A longer record, one across sunset, or the gas "
               "temperature may.";
      else if (d.explained_by)
        why += " Fitting every effect decides between such hints: " + best.title + " (" + best.id +
               ") explains the residual, " + fixed(best.rmse_before_m, 1) + " m -> " + fixed(best.rmse_after_m, 1) +
               " m rms.";
      else if (best.significant)
        why += " Fitting every effect: " + best.title + " (" + best.id + ") helps most, " +
               fixed(best.rmse_before_m, 1) + " m -> " + fixed(best.rmse_after_m, 1) +
               " m rms, but no effect or pair in the catalog explains the residual.";
      else
        why += " No effect in the catalog improves the fit enough to earn its parameters.";
    }
    d.why = why;
  }

  // A drop the fit starts near the balloon's sunset or sunrise in the nominal
  // flight is likely the crew's drop there, which a command at the sun
  // (controls[].at_sun) describes as it was made. A pair with the drop says
  // so too, but only the drop alone is offered as the control: a pair is
  // more than a drop.
  struct SunDrop {
    Control control;
    double crossing_s;
    double after_s;  // the fitted drop's start after the crossing (negative: before)
  };
  std::optional<SunDrop> sun_drop(const EffectDiagnosis& e, const Diagnosis& d) const {
    constexpr double window_s = 600.0;
    if (std::find(e.members.begin(), e.members.end(), "ballast_drop") == e.members.end()) return std::nullopt;
    const auto value_of = [&](const char* name) {
      for (const FittedParameter& p : e.params)
        if (p.name == name) return p.value;
      return std::numeric_limits<double>::quiet_NaN();
    };
    const double fitted_kg = value_of("drop_mass_kg"), time_s = value_of("drop_time_s");
    const double mass_kg = std::min(std::round(fitted_kg * 10.0) / 10.0, nominal_.load.ballast_mass_kg);
    if (!(mass_kg > 0.0) || !std::isfinite(time_s)) return std::nullopt;
    for (const FlightSummary::SunCrossing& c : d.baseline.simulation.summary.sunsets_and_sunrises) {
      const double after_s = time_s - c.time_s;
      if (!(std::abs(after_s) <= window_s)) continue;
      SunDrop drop{Control{}, c.time_s, after_s};
      drop.control.kind = Control::Kind::ballast;
      drop.control.at_sun = c.sunrise ? Control::Sun::sunrise : Control::Sun::sunset;
      drop.control.delay_s = std::round(std::max(after_s, 0.0));
      drop.control.mass_kg = mass_kg;
      // As the effect pours it: within a minute, or at the load's rate if faster.
      drop.control.rate_kgps =
          std::round(std::max(nominal_.load.ballast_rate_kgps, fitted_kg / 60.0) * 100.0) / 100.0;
      return drop;
    }
    return std::nullopt;
  }

  static std::string sun_words(const SunDrop& drop) {
    const std::string kind = drop.control.at_sun == Control::Sun::sunrise ? "sunrise" : "sunset";
    return " Its drop starts " + format_number(std::round(std::abs(drop.after_s))) + " s " +
           (drop.after_s >= 0.0 ? "after" : "before") + " the balloon's " + kind + " in the nominal flight (" +
           format_number(std::round(drop.crossing_s)) + " s): a drop at " + kind +
           ", which a control at the sun describes: " + control_to_json(drop.control).dump() + ".";
  }

  // What a residual is measured against: the noise, with the model's own accuracy.
  std::string tolerance_words() const {
    return accuracy_m_ > 0.0 ? "the noise and the model's accuracy" : "the noise";
  }

  std::string reason_for(const EffectDiagnosis& e, const Diagnosis& d) const {
    std::string params;
    for (const FittedParameter& p : e.params)
    {
      const std::string unit = p.unit.empty() ? "" : " " + p.unit;
      const bool has_error = p.at_bound.empty() && !std::isnan(p.sigma);
      const ValueWithError shown = has_error ? format_with_error(p.value, p.sigma) : ValueWithError{format_number(p.value), ""};
      params += (params.empty() ? "" : ", ") + p.name + " = " + shown.value +
                (!p.at_bound.empty()
                     ? unit + " (at the " + p.at_bound + " bound of its range" +
                           (p.bound_stops_fit ? "" : "; beyond it the rmse would fall by less than " +
                                                         fixed(100.0 * o_.min_reduction, 0) + " %") + ")"
                 : std::isnan(p.sigma) ? unit + " (error undetermined)"
                                       : " +- " + shown.error + unit);
    }
    std::vector<std::string> pinned;
    for (const FittedParameter& p : e.params)
      if (p.bound_stops_fit) pinned.push_back(p.name);
    std::string verdict;
    if (e.significant && e.explains_residual && d.explained_by == e.id && !d.also_explained_by.empty())
      verdict = "It explains the residual, within " + fixed(o_.explained_noise_factor, 0) + "x " + tolerance_words() + ", but " +
                std::to_string(d.also_explained_by.size()) + " other" +
                (d.also_explained_by.size() == 1 ? " explains" : "s explain") + " it about as well.";
    else if (e.significant && e.explains_residual)
      verdict = "It explains the residual: what remains is within " + fixed(o_.explained_noise_factor, 0) +
                "x " + tolerance_words() + ".";
    else if (e.significant)
      verdict = "It helps, but the residual stays above " + tolerance_words() + ": something else is missing too.";
    else if (e.effective_bic_delta && *e.effective_bic_delta >= -o_.significance_bic &&
             e.bic_delta < -o_.significance_bic)
      verdict = "What it leaves is correlated from point to point (r = " + fixed(e.residual_correlation, 2) +
                "), as correlated noise or something still missing leaves it: over the " +
                fixed(*e.effective_points, 0) + " independent points that makes of the " +
                std::to_string(d.baseline.altitude_error_m.size()) +
                ", the improvement does not earn its parameters (BIC change " + fixed(*e.effective_bic_delta, 1) +
                ", " + fixed(e.bic_delta, 1) + " over all the points).";
    else if (e.bic_delta >= -o_.significance_bic)
      verdict = "The improvement does not earn its parameters (BIC change " + fixed(e.bic_delta, 1) + ").";
    else if (d.baseline.metrics.rmse_altitude_m <= o_.unexplained_noise_factor * d.tolerance_m)
      verdict = "There was no error worth explaining: before it the model was within " +
                fixed(o_.unexplained_noise_factor, 1) + "x " + tolerance_words() + ".";
    else
      // QA: "no error worth explaining" of a model 4.3 km off, for an effect that took 5 % of it.
      verdict = "It lowers the misfit by only " + fixed(100.0 * e.reduction, 1) + " %, too little to count (more than " +
                fixed(100.0 * o_.min_reduction, 0) + " % is needed).";
    if (!pinned.empty())
      verdict += " The fit stopped at the edge of the range allowed for " + listed(pinned) +
                 ": the record asks for more than this effect plausibly gives, so it may not be the cause.";
    return e.title + ": rmse " + fixed(e.rmse_before_m, 1) + " m -> " + fixed(e.rmse_after_m, 1) + " m (" +
           fixed(100.0 * e.reduction, 0) + " % less) with " + params + ". " + verdict;
  }

  const Scenario& nominal_;
  // The nominal scenario with its own effects applied: the candidates' parameters
  // (nominal values, ranges, starting points) are read against it, as FlightModel
  // reads those of an effect added after the scenario's own.
  const Scenario applied_;
  const MeasuredFlight& measured_;
  const DiagnosisOptions& o_;
  // The stage's fits, shared by the threads' copies of the diagnoser.
  struct ProgressState {
    std::mutex mutex;
    DiagnosisProgress now;
  };
  std::shared_ptr<ProgressState> progress_ = std::make_shared<ProgressState>();
  int simulations_ = 0;
  double accuracy_m_ = 5.0;  // the model accuracy used (DiagnosisOptions::model_accuracy_m, or from the record)
  const Comparison* baseline_ = nullptr;  // the nominal model against the record
};

}  // namespace

Diagnosis diagnose(const Scenario& nominal, const MeasuredFlight& measured, const DiagnosisOptions& options) {
  for (const std::string& id : options.only) find_effect(id, "effects");
  return Diagnoser(nominal, measured, options).run();
}

Scenario apply_diagnosed_effect(const Scenario& scenario, const EffectDiagnosis& effect) {
  Scenario s = scenario;
  // A member of a pair left at its nominal values changes nothing: it is
  // not written (QA: a zero gas leak came into model.effects with a pair).
  for (const AppliedEffect& a : effect.applied)
    if (changes_model(a, scenario)) s.model.effects.push_back(a);
  return s;
}

}  // namespace ascent
