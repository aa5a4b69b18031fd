#include "ascent/compare.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "ascent/error.hpp"
#include "ascent/flight_data.hpp"
#include "ascent/sun.hpp"

namespace ascent {

namespace {

double rms(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double s = 0.0;
  for (double x : v) s += x * x;
  return std::sqrt(s / static_cast<double>(v.size()));
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

SimulationResult simulate_at(const FlightModel& model, const std::vector<double>& times, bool diagnostics) {
  // The model is flown to the record's end, with a row at each of its times
  // (QA: a million points in WASM took 35 s and 1.1 GB, two million its 2 GB).
  if (static_cast<double>(times.size()) > max_trajectory_rows)
    throw InputError("measured", "has " + format_number(static_cast<double>(times.size())) + " points; at most " +
                                     format_number(max_trajectory_rows) + " are compared: thin the record (one point every " +
                                     format_number(std::ceil((times.back() - times.front()) / max_trajectory_rows)) +
                                     " s would do)");
  if (!times.empty() && times.back() > max_stop_time_s)
    throw InputError("measured", "runs to " + format_number(times.back()) + " s after release; at most " +
                                     format_number(max_stop_time_s) + " s (30 days) of flight are simulated: cut the record");
  SimulationOptions o;
  o.sample_times_s = times;
  o.diagnostics = diagnostics;
  o.stop_time_s = std::max(times.back(), 1.0);
  return simulate(model, o);
}

// The simulated column at each requested time; times past the end of the
// simulated flight (it landed) keep its last value.
std::vector<double> padded(const std::vector<double>& column, std::size_t n) {
  std::vector<double> out = column;
  if (out.empty()) out.push_back(0.0);
  out.resize(n, out.back());
  return out;
}

// The model's altitude at measurement times after its flight ended: where it
// ended, on the ground once landed, not at its last sample before (QA: a
// default flight every 60 s for 8 h stayed 53 m above its landing, and
// "film mass" explained the 21 m that this left against its own record).
// A flight whose gas ran out is falling, its envelope nearly empty (at
// 40 m/s in QA's 4,800 m3 balloon with its valve left open): from its end it
// is on the ground, not held in the air where the gas ran out as if it
// floated there.
std::vector<double> padded_altitude(const SimulationResult& r, double ground_m, std::size_t n) {
  std::vector<double> out = r.trajectory.column(Channel::altitude_m);
  const bool fallen = r.summary.termination == event_name(FlightEvent::Kind::gas_exhausted);
  out.resize(n, fallen ? ground_m : r.summary.final_altitude_m);
  return out;
}

}  // namespace

ReleaseFit place_release(const std::vector<double>& t, const std::vector<double>& z, const std::vector<double>& v,
                         const std::vector<double>& measured, const ReleaseRange& range, double ground_m,
                         std::vector<double>& shifted) {
  // Least squares in the shift d of sum (z_i - v_i d - m_i)^2.
  const std::size_t n = t.size();
  double svr = 0.0, svv = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    svr += v[i] * (z[i] - measured[i]);
    svv += v[i] * v[i];
  }
  ReleaseFit fit;
  fit.earliest_s = range.earliest_s;
  fit.latest_s = range.latest_s;
  const double unbounded = svv > 0.0 ? svr / svv : 0.0;
  fit.time_s = std::clamp(unbounded, range.earliest_s, range.latest_s);
  fit.at_bound = fit.time_s != unbounded;
  shifted.resize(n);
  double rss = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    shifted[i] = t[i] - fit.time_s <= 0.0 ? ground_m : z[i] - v[i] * fit.time_s;
    rss += (shifted[i] - measured[i]) * (shifted[i] - measured[i]);
  }
  fit.standard_error_s = svv > 0.0 && n > 1 ? std::sqrt(rss / static_cast<double>(n - 1) / svv) : 0.0;
  return fit;
}

std::vector<std::size_t> flight_points(const MeasuredFlight& m) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < m.time_s.size(); ++i)
    if (m.time_s[i] >= 0.0 && std::isfinite(m.altitude_m[i])) idx.push_back(i);
  return idx;
}

std::optional<FloatPoint> find_float(const std::vector<double>& t, const std::vector<double>& z) {
  if (t.size() < 3) return std::nullopt;
  const double z0 = z.front();
  const double top = *std::max_element(z.begin(), z.end());
  const double climb = top - z0;
  if (climb < 1000.0) return std::nullopt;
  const double band_floor = top - 0.02 * climb;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (z[i] < band_floor) continue;
    // Float holds the band for float_hold_s: a record that ends while still
    // climbing, or a latex balloon's burst, has no float (their top was once
    // taken for one, with a float error against the model's).
    if (t.back() < t[i] + float_hold_s) return std::nullopt;
    // Through the first sample at or after the hold's end, and by three
    // samples at least: on a sparse record none may fall inside the hold (QA:
    // a latex burst sampled every 700 s "floated" at its top, two samples in
    // the band, 7 km above the model's float).
    bool held = true;
    std::size_t in_band = 0;
    for (std::size_t j = i; j < t.size() && held; ++j) {
      held = z[j] >= band_floor;
      in_band += held ? 1 : 0;
      if (t[j] >= t[i] + float_hold_s && in_band >= 3) break;
    }
    if (!held) continue;
    std::vector<double> after;
    for (std::size_t j = i; j < t.size() && t[j] <= t[i] + 1800.0; ++j) after.push_back(z[j]);
    return FloatPoint{t[i], median_of(after)};
  }
  return std::nullopt;
}

std::vector<double> altitude_errors(const FlightModel& model, const MeasuredFlight& m) {
  const std::vector<std::size_t> idx = flight_points(m);
  if (idx.empty()) return {};
  std::vector<double> times;
  for (std::size_t i : idx) times.push_back(m.time_s[i]);
  const SimulationResult r = simulate_at(model, times, false);
  const double ground_m = model.scenario().launch.elevation_m;
  std::vector<double> z = padded_altitude(r, ground_m, times.size());
  std::vector<double> measured(times.size());
  for (std::size_t k = 0; k < times.size(); ++k) measured[k] = m.altitude_m[idx[k]];
  if (m.release_range) {
    std::vector<double> v = r.trajectory.column(Channel::velocity_mps);
    v.resize(times.size(), 0.0);  // at rest where it landed
    std::vector<double> shifted;
    place_release(times, z, v, measured, *m.release_range, ground_m, shifted);
    z = std::move(shifted);
  }
  std::vector<double> e(times.size());
  for (std::size_t k = 0; k < times.size(); ++k) e[k] = z[k] - measured[k];
  return e;
}

Comparison compare_flight(const FlightModel& model, const MeasuredFlight& m, const ComparisonOptions& o) {
  const std::vector<std::size_t> idx = flight_points(m);
  if (idx.size() < min_compared_points)
    throw InputError("measured", "needs at least " + std::to_string(min_compared_points) +
                                     " points after release to compare (got " + std::to_string(idx.size()) + ")");
  Comparison c;
  for (std::size_t i : idx) {
    c.time_s.push_back(m.time_s[i]);
    c.measured_altitude_m.push_back(m.altitude_m[i]);
  }
  std::size_t n = c.time_s.size();
  // Compared as far as the model flew: its rows at the measurement times
  // before the flight was cut short, without the extra row at its last sound
  // state (a model failure once left no comparison at all, only the record
  // beside the partial flight). False if fewer than min_compared_points
  // remain.
  const auto cut_short = [&](const SimulationResult& partial, const std::string& code, const std::string& message) {
    const std::vector<double>& row_time_s = partial.trajectory.column(Channel::time_s);
    std::size_t flown = 0;
    while (flown < std::min(row_time_s.size(), n) && row_time_s[flown] == c.time_s[flown]) ++flown;
    if (flown < min_compared_points) return false;
    c.simulation = partial;
    c.simulation.trajectory.truncate(flown);
    const FlightSummary& end = c.simulation.summary;
    c.model_failure = Comparison::ModelFailure{code, message, end.final_time_s, end.final_altitude_m, n - flown};
    c.notes.push_back((code == "model" ? "the model failed after " : "the flight stopped on the input error after ") +
                      format_number(std::round(end.final_time_s)) + " s, at " +
                      format_number(std::round(end.final_altitude_m)) + " m: compared over the " +
                      std::to_string(flown) + " points up to there; the record's " + std::to_string(n - flown) +
                      " points after it are not");
    c.time_s.resize(flown);
    c.measured_altitude_m.resize(flown);
    n = flown;
    return true;
  };
  std::optional<InputError> input_error;
  try {
    c.simulation = simulate_at(model, c.time_s, true);
  } catch (const FlightFailure& failure) {
    if (!cut_short(failure.partial(), "model", failure.what())) throw;
  } catch (const FlightInputError& refused) {
    if (!cut_short(refused.partial(), "input", refused.what())) throw;
    input_error = refused;
  }
  const Trajectory& tr = c.simulation.trajectory;
  c.model_altitude_m = padded_altitude(c.simulation, model.scenario().launch.elevation_m, n);
  c.froude_number = padded(tr.column(Channel::froude_number), n);
  c.reynolds_number = padded(tr.column(Channel::reynolds_number), n);
  c.fractional_volume = padded(tr.column(Channel::fractional_volume), n);
  c.solar_elevation_deg = padded(tr.column(Channel::solar_elevation_deg), n);
  c.venting = padded(tr.column(Channel::venting), n);
  if (m.release_range) {
    // The model's release where its climb meets the record's, and the
    // record's times on the model's clock.
    std::vector<double> v = tr.column(Channel::velocity_mps);
    v.resize(n, 0.0);
    std::vector<double> shifted;
    c.release = place_release(c.time_s, c.model_altitude_m, v, c.measured_altitude_m, *m.release_range,
                              model.scenario().launch.elevation_m, shifted);
    c.model_altitude_m = std::move(shifted);
    for (double& t : c.time_s) t -= c.release->time_s;
    const ReleaseFit& f = *c.release;
    const double moved_s = std::round(std::abs(f.time_s) * 10.0) / 10.0;
    if (f.at_bound)
      c.notes.push_back("the model's climb asks for the record's release beyond the " + format_number(moved_s) + " s " +
                        (f.time_s < 0.0 ? "before" : "after") +
                        " the release found that its pad rows allow: it is placed there, and what is left of the "
                        "climb's misfit is the model's (its free lift, its drag), not the release's");
    else if (moved_s >= 0.1)
      c.notes.push_back("the record's release, found from its pad rows, is placed " + format_number(moved_s) + " s " +
                        (f.time_s < 0.0 ? "earlier" : "later") + " (+- " +
                        format_number(std::round(f.standard_error_s * 10.0) / 10.0) +
                        " s), where the model's climb meets the record's; its times count from there");
  }
  for (std::size_t k = 0; k < n; ++k) c.altitude_error_m.push_back(c.model_altitude_m[k] - c.measured_altitude_m[k]);

  // Ascent rates: the same local regression on both altitude series, so the
  // rate error is the derivative of the altitude error. A rate measured
  // directly is an instant's, and meets the model's own vertical velocity
  // (the regression once smoothed the model's side only: 0.84 m/s rms
  // against the model's own exact rates).
  if (!m.ascent_rate_mps.empty()) {
    c.model_rate_mps = padded(tr.column(Channel::velocity_mps), n);
    // Where the altitude is held (landed or fallen, stopped at the stop altitude), so is the rate.
    if (c.simulation.summary.termination != event_name(FlightEvent::Kind::stop_time))
      std::fill(c.model_rate_mps.begin() + static_cast<long>(std::min(tr.size(), n)), c.model_rate_mps.end(), 0.0);
    for (std::size_t i : idx) c.measured_rate_mps.push_back(m.ascent_rate_mps[i]);
  } else {
    c.model_rate_mps = smoothed_derivative(c.time_s, c.model_altitude_m, o.rate_half_window_s);
    c.measured_rate_mps = smoothed_derivative(c.time_s, c.measured_altitude_m, o.rate_half_window_s);
  }
  std::vector<double> rate_errors;
  for (std::size_t k = 0; k < n; ++k) {
    c.rate_error_mps.push_back(c.model_rate_mps[k] - c.measured_rate_mps[k]);
    if (std::isfinite(c.rate_error_mps.back())) rate_errors.push_back(c.rate_error_mps.back());
  }

  // The noise from the scatter about neighbours, of the record itself or of
  // its residual against the model, whichever is less: on a sparse record
  // the flight's own curvature passes for scatter (10 m of noise every 600 s
  // read as 60 m, and hid a 44 m misfit), and the residual takes it out.
  c.noise_m = o.noise_m.value_or(
      std::min(estimate_noise(c.time_s, c.measured_altitude_m), estimate_noise(c.time_s, c.altitude_error_m)));
  ComparisonMetrics& mt = c.metrics;
  mt.points = n;
  mt.rmse_altitude_m = rms(c.altitude_error_m);
  for (double e : c.altitude_error_m) {
    mt.max_abs_altitude_error_m = std::max(mt.max_abs_altitude_error_m, std::abs(e));
    mt.mean_altitude_error_m += e / static_cast<double>(n);
  }
  mt.rmse_ascent_rate_mps = rms(rate_errors);
  c.measured_float = find_float(c.time_s, c.measured_altitude_m);
  {
    // From the flown rows only: a model held where it stopped (a stop
    // altitude mid-climb) or landed is no float (QA: a stop at 25 km was
    // scored as a float 7385 m below the record's).
    const std::size_t flown = std::min(tr.size(), n);
    c.model_float = find_float(std::vector<double>(c.time_s.begin(), c.time_s.begin() + static_cast<long>(flown)),
                               std::vector<double>(c.model_altitude_m.begin(), c.model_altitude_m.begin() + static_cast<long>(flown)));
  }
  if (c.measured_float && c.model_float) {
    mt.float_altitude_error_m = c.model_float->altitude_m - c.measured_float->altitude_m;
    mt.time_to_float_error_s = c.model_float->time_s - c.measured_float->time_s;
  }
  // A record that tops out and falls by a tenth of its climb without a float:
  // a latex balloon's burst or a cut-down, which a zero-pressure model does
  // not fly (QA: EOSS-322's parachute descent counted as "ascent").
  if (!c.measured_float && n >= 3) {
    const auto top = std::max_element(c.measured_altitude_m.begin(), c.measured_altitude_m.end());
    const std::size_t k_top = static_cast<std::size_t>(top - c.measured_altitude_m.begin());
    const double climb = *top - c.measured_altitude_m.front();
    const double lowest_after = *std::min_element(top, c.measured_altitude_m.end());
    if (climb >= 1000.0 && *top - lowest_after > 0.1 * climb) {
      c.measured_descent_from_s = c.time_s[k_top];
      c.notes.push_back("the record tops out at " + format_number(std::round(*top)) + " m after " +
                        format_number(std::round(c.time_s[k_top])) + " s and falls " +
                        format_number(std::round(*top - lowest_after)) +
                        " m without floating: a burst or a cut-down, which the model does not fly; its " +
                        std::to_string(n - 1 - k_top) + " points after the top are the phase \"descent\"");
    }
  }
  // A fall from the float, by a tenth of the climb: the points after the
  // record last holds its float band (2 % of the climb under its top, as
  // find_float's) are the phase "descent" (QA: the night's fall from 32 km
  // to the ground was the phase "float", its 5 km of rmse with it).
  if (c.measured_float && n >= 3) {
    const double top = *std::max_element(c.measured_altitude_m.begin(), c.measured_altitude_m.end());
    const double climb = top - c.measured_altitude_m.front();
    std::size_t k_last = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (c.measured_altitude_m[k] >= top - 0.02 * climb) k_last = k;
    const double lowest_after =
        k_last + 1 < n ? *std::min_element(c.measured_altitude_m.begin() + static_cast<long>(k_last) + 1, c.measured_altitude_m.end())
                       : top;
    if (top - lowest_after > 0.1 * climb) {
      c.measured_descent_from_s = c.time_s[k_last];
      c.notes.push_back("the record leaves its float after " + format_number(std::round(c.time_s[k_last])) +
                        " s and falls " + format_number(std::round(top - lowest_after)) + " m: its " +
                        std::to_string(n - 1 - k_last) + " points after are the phase \"descent\"");
    }
  }
  const auto temperature_rmse = [&](const std::vector<double>& measured, Channel channel) -> std::optional<double> {
    if (measured.empty()) return std::nullopt;
    const std::vector<double> model_t = padded(tr.column(channel), n);
    std::vector<double> e;
    for (std::size_t k = 0; k < n; ++k)
      if (std::isfinite(measured[idx[k]])) e.push_back(model_t[k] - measured[idx[k]]);
    if (e.empty()) return std::nullopt;
    return rms(e);
  };
  mt.rmse_gas_temperature_K = temperature_rmse(m.gas_temperature_K, Channel::gas_temperature_K);
  // Against the air where the record's balloon is, not where the model's is
  // (QA: "measured gas - model air" read +65 K with the record near 1 km
  // and the model near 12 km).
  if (!m.gas_temperature_K.empty())
    for (std::size_t k = 0; k < n; ++k) {
      const double gas_K = m.gas_temperature_K[idx[k]];
      c.measured_superheat_K.push_back(std::isfinite(gas_K) ? gas_K - model.atmosphere().at(c.measured_altitude_m[k]).temperature_K
                                                            : std::nan(""));
    }
  mt.rmse_film_temperature_K = temperature_rmse(m.film_temperature_K, Channel::film_temperature_K);

  // Where it fails: the residuals by segment of the flight.
  const double tropopause = geometric_from_geopotential(model.atmosphere().tropopause_geopotential_m());
  const double float_time = c.measured_float ? c.measured_float->time_s : c.time_s.back() + 1.0;
  const auto fraction_bin = [](double vb, bool full) -> std::string {
    if (full) return "full";
    if (vb < 0.1) return "below_0.1";
    if (vb < 0.3) return "0.1-0.3";
    if (vb < 0.6) return "0.3-0.6";
    return "0.6-1";
  };
  const std::vector<std::pair<std::string, std::function<std::string(std::size_t)>>> groupings = {
      {"phase",
       [&](std::size_t k) {
         if (c.measured_descent_from_s && c.time_s[k] > *c.measured_descent_from_s) return std::string("descent");
         return std::string(c.time_s[k] < float_time ? "ascent" : "float");
       }},
      {"tropopause",
       [&](std::size_t k) { return std::string(c.measured_altitude_m[k] < tropopause ? "below_tropopause" : "above_tropopause"); }},
      // Day while the model's balloon sees the sun: above the horizon of its
      // altitude (FROUDE's QB), which at float lies some 5 degrees below the
      // level, so that its day ends 20 to 30 minutes after the ground's.
      {"daylight",
       [&](std::size_t k) {
         const double horizon_deg = solar_elevation_deg(horizon_cos_zenith(c.model_altitude_m[k]));
         return std::string(c.solar_elevation_deg[k] > horizon_deg ? "day" : "night");
       }},
      {"envelope", [&](std::size_t k) { return std::string(c.venting[k] > 0.5 ? "full" : "slack"); }},
      {"fractional_volume", [&](std::size_t k) { return fraction_bin(c.fractional_volume[k], c.venting[k] > 0.5); }},
  };
  for (const auto& [kind, classify] : groupings) {
    std::vector<std::string> order;
    std::vector<SegmentStats> stats;
    std::vector<std::vector<double>> alt, rate;
    for (std::size_t k = 0; k < n; ++k) {
      const std::string name = classify(k);
      auto it = std::find(order.begin(), order.end(), name);
      std::size_t s;
      if (it == order.end()) {
        order.push_back(name);
        SegmentStats st;
        st.kind = kind;
        st.name = name;
        st.first_time_s = c.time_s[k];
        stats.push_back(st);
        alt.emplace_back();
        rate.emplace_back();
        s = stats.size() - 1;
      } else {
        s = static_cast<std::size_t>(it - order.begin());
      }
      stats[s].points++;
      stats[s].last_time_s = c.time_s[k];
      alt[s].push_back(c.altitude_error_m[k]);
      if (std::isfinite(c.rate_error_mps[k])) rate[s].push_back(c.rate_error_mps[k]);
    }
    for (std::size_t s = 0; s < stats.size(); ++s) {
      stats[s].rmse_altitude_m = rms(alt[s]);
      for (double e : alt[s]) stats[s].mean_altitude_error_m += e / static_cast<double>(alt[s].size());
      stats[s].rmse_ascent_rate_mps = rms(rate[s]);
      c.segments.push_back(stats[s]);
    }
  }

  // Where the error exceeds the noise: contiguous spans of at least two points.
  const double threshold = o.exceedance_sigmas * std::max(c.noise_m, 1e-6);
  for (std::size_t k = 0; k < n;) {
    if (std::abs(c.altitude_error_m[k]) <= threshold) {
      ++k;
      continue;
    }
    std::size_t end = k;
    while (end + 1 < n && (std::abs(c.altitude_error_m[end + 1]) > threshold ||
                           (end + 2 < n && std::abs(c.altitude_error_m[end + 2]) > threshold)))
      ++end;
    if (end > k) {
      ExceedanceSpan span{c.time_s[k], c.time_s[end], 0.0, 0.0};
      for (std::size_t j = k; j <= end; ++j) {
        span.max_abs_error_m = std::max(span.max_abs_error_m, std::abs(c.altitude_error_m[j]));
        span.mean_error_m += c.altitude_error_m[j] / static_cast<double>(end - k + 1);
      }
      c.exceedances.push_back(span);
    }
    k = end + 1;
  }
  if (c.model_failure) {
    const std::string message = c.model_failure->message;
    auto partial = std::make_shared<const Comparison>(std::move(c));
    if (input_error) throw ComparisonInputError(*input_error, std::move(partial));
    throw ComparisonFailure(ModelError(message), std::move(partial));
  }
  return c;
}

}  // namespace ascent
