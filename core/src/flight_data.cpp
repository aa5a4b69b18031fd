#include "ascent/flight_data.hpp"

#include <algorithm>
#include <array>
#include <utility>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>

#include <Eigen/Dense>

#include "ascent/atmosphere.hpp"
#include "ascent/dynamics.hpp"
#include "ascent/error.hpp"
#include "ascent/sun.hpp"
#include "ascent/text_file.hpp"
#include "ascent/units.hpp"

namespace ascent {

namespace {

constexpr double max_record_span_s = 30.0 * 86400.0;

// ISO timestamps this close to launch.time_utc count from it.
constexpr double release_window_s = 12.0 * 3600.0;

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(mid), v.end());
  return v[mid];
}

// The least-squares line through four rows' (time, altitude), as its
// altitude at time t0 and its slope: the glitch pass's line through a row's
// neighbours and the cut-row check's line through the rows before the last.
struct LineThrough {
  double at_m = 0.0;
  double slope_mps = 0.0;
  double z(double t_s, double t0_s) const { return at_m + slope_mps * (t_s - t0_s); }
};
LineThrough line_through(const std::array<std::pair<double, double>, 4>& rows, double t0_s) {
  double st = 0, sz = 0, stt = 0, stz = 0;
  for (const auto& [t, z] : rows) {
    const double dt = t - t0_s;
    st += dt, sz += z, stt += dt * dt, stz += dt * z;
  }
  const double d = 4.0 * stt - st * st;
  LineThrough line;
  line.slope_mps = d > 0.0 ? (4.0 * stz - st * sz) / d : 0.0;
  line.at_m = (sz - line.slope_mps * st) / 4.0;
  return line;
}

// Release in a record that sits on the ground before it (DATAFORM takes the
// launch time from the flight log): the start of the first sustained climb,
// where a line through its first airborne points meets the ground level.
// - The climb passes 100 m above the lowest of the first ten rows and stays
//   above 50 m for three rows: GPS wander on the pad (EOSS-323 jumps 33 m for
//   a few seconds, other logs spike higher for a row or two) is not one.
// - The ground rows before it lie within max(30 m, 4 sigma of the pad's
//   wander) of the pad's median, bar a few spikes (at most 5, or 10 %), and
//   have no trend (under 1 m/s, and not rising out of that band over the
//   stretch), unlike a record that starts in the climb.
//   The ground level is their median.
// - The early climb is fitted from the last row within half that band (10 m
//   at least) of the ground to the row 100 m up: on a slow climb or a 1 Hz
//   log the first tens of metres are climb, not ground.
// Times in seconds of the record's clock, sorted; nullopt when the record
// does not start on the ground.
constexpr double release_reach_sigmas = 8.0;
constexpr double min_release_reach_s = 5.0;
struct Release {
  double time_s;
  double ground_altitude_m;
  // The record times between which the release may lie: the fit's time
  // within release_reach_sigmas of its standard errors (min_release_reach_s
  // at least), and not after the first row off the pad's wander band.
  double earliest_s;
  double latest_s;
};
// A release time and its standard error (nullopt when the fit leaves no
// degrees of freedom to estimate one).
struct ReleaseEstimate {
  double time_s;
  std::optional<double> standard_error_s;
};
// The release time of rows (t_j, z_j - ground) on a climb from rest at
// acceleration a0 to a speed v against a quadratic drag, the speed drifting
// after by c s + q s^2/2: dz = (v^2/a0) ln cosh(a0 s/v) + c s^2/2 + q s^3/6
// with s = t - t_r, by Gauss-Newton in t_r, v, c (five rows or more) and q
// (eight or more) from a line's intercept less (v/a0) ln 2, its lag on the
// asymptote, with the standard error of t_r from the Gauss-Newton
// covariance. nullopt when it does not converge.
std::optional<ReleaseEstimate> release_on_climb_from_rest(const std::vector<double>& t, const std::vector<double>& dz,
                                                 double intercept_s, double slope_mps, double a0) {
  double tr = intercept_s - slope_mps / a0 * std::log(2.0);
  double v = slope_mps, c = 0.0, q = 0.0;
  const int n = t.size() >= 8 ? 4 : t.size() >= 5 ? 3 : 2;
  const auto ln_cosh = [](double u) { return u + std::log1p(std::exp(-2.0 * u)) - std::log(2.0); };
  for (int iteration = 0; iteration < 100; ++iteration) {
    Eigen::Matrix4d jtj = Eigen::Matrix4d::Zero();
    Eigen::Vector4d jtr = Eigen::Vector4d::Zero();
    double rss = 0.0;
    for (std::size_t j = 0; j < t.size(); ++j) {
      const double s = t[j] - tr;
      if (s <= 0.0) {
        rss += dz[j] * dz[j];
        continue;  // on the ground: no slope in any parameter
      }
      const double u = a0 * s / v;
      const double l = ln_cosh(u), th = std::tanh(u);
      // d dz / d (t_r, v, c, q)
      const Eigen::Vector4d g(-v * th - c * s - 0.5 * q * s * s, 2.0 * v / a0 * l - s * th, 0.5 * s * s, s * s * s / 6.0);
      const double r = dz[j] - v * v / a0 * l - 0.5 * c * s * s - q * s * s * s / 6.0;
      jtj += g * g.transpose();
      jtr += g * r;
      rss += r * r;
    }
    const Eigen::MatrixXd m = jtj.topLeftCorner(n, n);
    if (std::abs(m.determinant()) < 1e-12 * (1.0 + m.squaredNorm())) return std::nullopt;
    const Eigen::VectorXd step = m.ldlt().solve(jtr.head(n));
    // Damped: at most 2 s and a quarter of v a step.
    const double damp = std::min({1.0, 2.0 / std::max(std::abs(step[0]), 1e-300),
                                  0.25 * v / std::max(std::abs(step[1]), 1e-300)});
    tr += damp * step[0];
    v += damp * step[1];
    if (n >= 3) c += damp * step[2];
    if (n == 4) q += damp * step[3];
    if (!std::isfinite(tr) || !std::isfinite(v) || v <= 0.0) return std::nullopt;
    if (damp == 1.0 && std::abs(step[0]) < 1e-6 && std::abs(step[1]) < 1e-9 * v) {
      ReleaseEstimate e{tr, std::nullopt};
      if (t.size() > static_cast<std::size_t>(n))
        e.standard_error_s = std::sqrt(rss / static_cast<double>(t.size() - n) * m.inverse()(0, 0));
      return e;
    }
  }
  return std::nullopt;
}

std::optional<Release> release_time(const std::vector<double>& t, const std::vector<double>& z,
                                    std::optional<double> acceleration_mps2) {
  const std::size_t n = t.size();
  if (n < 4) return std::nullopt;
  const double base = *std::min_element(z.begin(), z.begin() + static_cast<long>(std::min<std::size_t>(10, n)));
  std::size_t climb = n;
  for (std::size_t k = 1; k < n && climb == n; ++k) {
    if (!(z[k] > base + 100.0)) continue;
    bool stays = true;
    for (std::size_t j = k + 1; j < std::min(n, k + 4); ++j) stays = stays && z[j] > base + 50.0;
    if (stays) climb = k;
  }
  if (climb == n) return std::nullopt;
  // Least-squares line z = a + b t through the given rows.
  const auto line = [&](const std::vector<std::size_t>& rows) {
    double st = 0, sz = 0, stt = 0, stz = 0;
    const double m = static_cast<double>(rows.size());
    for (std::size_t j : rows) st += t[j], sz += z[j], stt += t[j] * t[j], stz += t[j] * z[j];
    const double d = m * stt - st * st;
    const double b = d > 0.0 ? (m * stz - st * sz) / d : 0.0;
    return std::pair<double, double>{(sz - b * st) / m, b};
  };
  // The pad's level and wander, from the rows before the climb: their median,
  // and 1.4826 median absolute deviations about a line through them (so that
  // a slow climb is not taken for wide wander). Rows within max(30 m, 4 sigma)
  // of the level are on the ground.
  std::vector<std::size_t> before_rows;
  for (std::size_t j = 0; j < climb; ++j)
    if (z[j] <= base + 100.0) before_rows.push_back(j);
  if (before_rows.size() < 3) return std::nullopt;  // no pad of three rows (found by fuzzing: none at all)
  std::vector<double> before;
  for (std::size_t j : before_rows) before.push_back(z[j]);
  const double pad = median(before);
  const auto [a0, b0] = line(before_rows);
  std::vector<double> residuals;
  for (std::size_t j : before_rows) residuals.push_back(std::abs(z[j] - (a0 + b0 * t[j])));
  const double band = std::max(30.0, 4.0 * 1.4826 * median(residuals));
  std::size_t last_ground = climb;  // one past the last ground row before the climb
  while (last_ground > 0 && !(z[last_ground - 1] <= pad + band)) --last_ground;
  if (last_ground < 2) return std::nullopt;  // fewer than two ground rows
  --last_ground;
  std::vector<std::size_t> ground_rows;
  for (std::size_t j = 0; j <= last_ground; ++j)
    if (std::abs(z[j] - pad) <= band) ground_rows.push_back(j);
  const std::size_t spikes = last_ground + 1 - ground_rows.size();
  // The record starts on the pad, which holds three rows at least, bar a few spikes.
  if (ground_rows.size() < 3 || ground_rows.front() != 0) return std::nullopt;
  if (spikes > std::max<std::size_t>(5, (last_ground + 1) / 10)) return std::nullopt;  // not one stretch on the ground
  std::vector<double> ground;
  for (std::size_t j : ground_rows) ground.push_back(z[j]);
  const double ground_z = median(ground);
  std::size_t still = climb - 1;  // the last row within the pad's wander (10 m at least) before the climb
  while (still > 0 && !(z[still] <= ground_z + std::max(10.0, band / 2.0))) --still;
  // A climb, not the pad: faster than 1 m/s, or rising out of the band over
  // the stretch up to that row (SHAB7V's first four minutes after its gap
  // rise 95 m at 0.4 m/s).
  std::vector<std::size_t> sitting;
  for (std::size_t j : ground_rows)
    if (j <= still) sitting.push_back(j);
  if (sitting.size() < 3) return std::nullopt;
  const double trend = std::abs(line(sitting).second);
  const double stretch_s = t[sitting.back()] - t[0];
  if (stretch_s > 0.0 && (trend >= 1.0 || trend * stretch_s > std::max(30.0, band / 2.0))) return std::nullopt;
  std::vector<std::size_t> early;
  for (std::size_t j = still + 1; j <= std::max(climb, std::min(n - 1, still + 2)); ++j) early.push_back(j);
  const auto [a, b] = line(early);
  double release = b > 0.0 ? (ground_z - a) / b : t[still + 1];
  // The line's time at the ground, and its standard error by the delta
  // method: s/b sqrt(1/m + (t0 - mean t)^2 / sum (t - mean t)^2).
  std::optional<double> standard_error_s;
  if (b > 0.0 && early.size() > 2) {
    double mean_t = 0.0, rss = 0.0, stt = 0.0;
    for (std::size_t j : early) mean_t += t[j] / static_cast<double>(early.size());
    for (std::size_t j : early) {
      rss += (z[j] - a - b * t[j]) * (z[j] - a - b * t[j]);
      stt += (t[j] - mean_t) * (t[j] - mean_t);
    }
    const double m = static_cast<double>(early.size());
    if (stt > 0.0)
      standard_error_s = std::sqrt(rss / (m - 2.0)) / b *
                         std::sqrt(1.0 / m + (release - mean_t) * (release - mean_t) / stt);
  }
  if (b > 0.0 && acceleration_mps2 && *acceleration_mps2 > 0.0) {
    // The climb from rest: the line meets the ground late. Fitted through
    // the first 3000 m, with the climbing speed's drift, so that noisy rows
    // average out (10 m of noise on 60 s rows scattered it by 17.5 s rms
    // through 1000 m, 3.2 s through 3000 m); with fewer than five rows
    // there, through the first 600 m without it.
    std::vector<double> te, dz;
    for (const double top_m : {3000.0, 600.0}) {
      te.clear(), dz.clear();
      for (std::size_t j = early.front(); j < n && (j <= early.back() || z[j] < ground_z + top_m); ++j)
        te.push_back(t[j]), dz.push_back(z[j] - ground_z);
      if (te.size() >= 5) break;
    }
    const std::optional<ReleaseEstimate> fitted = release_on_climb_from_rest(te, dz, release, b, *acceleration_mps2);
    if (fitted) {
      release = fitted->time_s;
      standard_error_s = fitted->standard_error_s;
    } else {
      release -= b / *acceleration_mps2 * std::log(2.0);
    }
  }
  // No later than the first row off the pad's whole wander band (a noisy
  // pad row above half the band is not yet the climb: 10 m of noise once
  // put a 60 s record's release at its last pad row but one, 60 s early).
  std::size_t off = still + 1;
  while (off < climb && z[off] <= ground_z + band) ++off;
  release = std::clamp(release, t[0], t[off]);
  // Where else it may lie: within 8 standard errors of the fit (the
  // releases found on QA's fast climbs lay up to 3.6 of them off), 5 s at
  // least; without an error, half the time from the
  // last row near the ground to the first off the pad's band; never before
  // the first row nor after that one.
  const double reach_s = standard_error_s && std::isfinite(*standard_error_s)
                             ? std::max(release_reach_sigmas * *standard_error_s, min_release_reach_s)
                             : std::max(0.5 * (t[off] - t[still]), min_release_reach_s);
  return Release{release, ground_z, std::max(release - reach_s, t[0]), std::min(release + reach_s, t[off])};
}

// Hours as a reader takes them in: "3.5 h", or "1774.7 days" past two days.
std::string duration_text(double seconds) {
  const double a = std::abs(seconds);
  return a >= 2.0 * 86400.0 ? format_number(std::round(a / 8640.0) / 10.0) + " days"
                            : format_number(std::round(a / 360.0) / 10.0) + " h";
}

std::string trim(std::string s) {
  const auto not_space = [](unsigned char c) { return !std::isspace(c) && c != '"' && c != '\''; };
  s.erase(s.begin(), std::find_if(s.begin(), s.end(), not_space));
  s.erase(std::find_if(s.rbegin(), s.rend(), not_space).base(), s.end());
  return s;
}

std::vector<std::string> split(const std::string& line, char delimiter) {
  std::vector<std::string> cells;
  std::string cell;
  std::stringstream s(line);
  while (std::getline(s, cell, delimiter)) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == delimiter) cells.emplace_back();
  return cells;
}

// A clock time of day "hh:mm:ss[.s]" (no date), in seconds after midnight.
bool clock_seconds(const std::string& text, double& out) {
  int hour = 0, minute = 0, consumed = 0;
  double second = 0.0;
  if (std::sscanf(text.c_str(), "%2d:%2d:%lf%n", &hour, &minute, &second, &consumed) != 3) return false;
  if (static_cast<std::size_t>(consumed) != text.size() || text.find('-') != std::string::npos) return false;
  if (hour < 0 || hour > 23 || minute < 0 || minute > 59 || second < 0.0 || second >= 61.0) return false;
  out = hour * 3600.0 + minute * 60.0 + second;
  return true;
}

}  // namespace

double altitude_for_pressure_m(double pressure_Pa, const Atmosphere& atmosphere) {
  // Pressure falls monotonically with geopotential altitude: bisect on it.
  double lo = -2000.0, hi = 120000.0;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (atmosphere.pressure_at_geopotential(mid) > pressure_Pa) lo = mid;
    else hi = mid;
  }
  return geometric_from_geopotential(0.5 * (lo + hi));
}

// DATAFORM "CORRECTS ALTITUDE FOR LOCAL ATMOSPHERIC PRESSURE".
double corrected_pressure_altitude_m(double standard_altitude_m, const Atmosphere& local) {
  static const Atmosphere standard = Atmosphere::us_standard_1962();
  return altitude_for_pressure_m(standard.pressure_Pa(standard_altitude_m), local);
}

double estimate_noise(const std::vector<double>& t, const std::vector<double>& z) {
  std::vector<double> scaled;
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    const double span = t[i + 1] - t[i - 1];
    if (!(span > 0.0)) continue;
    const double a = (t[i + 1] - t[i]) / span;  // weight of the point before
    const double b = 1.0 - a;
    const double residual = z[i] - (a * z[i - 1] + b * z[i + 1]);
    scaled.push_back(std::abs(residual) / std::sqrt(1.0 + a * a + b * b));
  }
  return 1.4826 * median(scaled);
}

std::vector<double> smoothed_derivative(const std::vector<double>& t, const std::vector<double>& z, double half) {
  const std::size_t n = t.size();
  std::vector<double> d(n, 0.0);
  if (n < 2) return d;
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (lo < i && t[i] - t[lo] > half) ++lo;
    while (hi + 1 < n && t[hi + 1] - t[i] <= half) ++hi;
    std::size_t a = lo, b = hi;
    // At least two neighbours on each side where the record allows.
    if (i - a < 2) a = i >= 2 ? i - 2 : 0;
    if (b - i < 2) b = std::min(n - 1, i + 2);
    double st = 0, sz = 0, stt = 0, stz = 0;
    const double count = static_cast<double>(b - a + 1);
    for (std::size_t j = a; j <= b; ++j) {
      const double x = t[j] - t[i];
      st += x;
      sz += z[j];
      stt += x * x;
      stz += x * z[j];
    }
    const double denominator = count * stt - st * st;
    d[i] = denominator > 0.0 ? (count * stz - st * sz) / denominator : 0.0;
  }
  return d;
}

MeasuredReadOptions read_options_for(const Scenario& scenario, const Atmosphere& atmosphere) {
  MeasuredReadOptions o;
  o.atmosphere = &atmosphere;
  o.launch_elevation_m = scenario.launch.elevation_m;
  if (scenario.launch.time_utc)
    o.release_unix_s = unix_seconds_from_iso8601(*scenario.launch.time_utc, "launch.time_utc");
  try {
    o.release_acceleration_mps2 = FlightModel(scenario).release_acceleration_mps2();
  } catch (const InputError&) {
    // A value the model refuses (it says so when it runs): times from a line.
  } catch (const ModelError&) {
  }
  return o;
}

MeasuredReadReport read_measured_csv(const std::string& text, const std::string& name,
                                     const MeasuredReadOptions& options) {
  MeasuredReadReport report;
  check_text(text, name);
  // Old Mac line endings (CR alone) end lines too: the file was once one line.
  std::istringstream in(lf_line_endings(text));
  std::string line;
  int line_number = 0;
  std::vector<std::string> header;
  char delimiter = ',';
  while (std::getline(in, line)) {
    ++line_number;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    if (line.find(',') == std::string::npos) delimiter = line.find(';') != std::string::npos ? ';' : '\t';
    header = split(line, delimiter);
    break;
  }
  if (header.empty()) throw InputError(name, "has no header row (expected columns such as time_s,altitude_m)");
  // A UTF-8 byte-order mark (spreadsheet exports) is not part of the first name.
  if (header.front().rfind(utf8_bom, 0) == 0) header.front().erase(0, utf8_bom.size());
  for (std::string& h : header) h = trim(h);
  std::map<std::string, int> column;
  std::map<std::string, int> repeated;  // a name given twice: its first column
  for (std::size_t i = 0; i < header.size(); ++i) {
    std::string key = header[i];
    std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return std::tolower(c); });
    if (auto it = column.find(key); it != column.end()) repeated.emplace(key, it->second);
    else column[key] = static_cast<int>(i);
  }
  // A column read by name must be the only one of that name (the last of two
  // altitude_m columns was once read without a word).
  const auto find = [&](std::initializer_list<const char*> names) {
    for (const char* n : names) {
      std::string key = n;
      std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return std::tolower(c); });
      if (auto it = column.find(key); it != column.end()) {
        if (repeated.count(key))
          throw InputError(name, "has more than one column named " + quoted(header[static_cast<std::size_t>(it->second)]) +
                                     ": rename the one not to read");
        return it->second;
      }
    }
    return -1;
  };
  const int time_col = find({"time_s", "t_s", "elapsed_s", "flight_time_s"});
  const int utc_col = find({"time_utc", "timestamp", "datetime", "utc", "time"});
  int alt_m = find({"altitude_m", "alt_m", "z_m"});
  int alt_ft = find({"altitude_ft", "alt_ft"});
  const int palt_ft = find({"pressure_altitude_ft"});
  const int palt_m = find({"pressure_altitude_m"});
  // Temperatures in K, or in degrees C or F: the page's imperial trajectory
  // CSV writes gas_temperature_F (QA: such columns were dropped unsaid).
  struct TemperatureColumn {
    int col;
    char unit;  // 'K', 'C' or 'F'
  };
  const auto temperature_column = [&](const std::string& base) {
    for (const auto& [suffix, u] : {std::pair<const char*, char>{"_k", 'K'}, {"_c", 'C'}, {"_f", 'F'}})
      if (const int c = find({(base + suffix).c_str()}); c >= 0) return TemperatureColumn{c, u};
    return TemperatureColumn{-1, 'K'};
  };
  const TemperatureColumn gas_col = temperature_column("gas_temperature");
  const TemperatureColumn film_col = temperature_column("film_temperature");
  const int p_pa = find({"pressure_pa"});
  const int p_hpa = find({"pressure_hpa", "pressure_mb"});
  const int rate_col = find({"ascent_rate_mps"});
  // The header's names, for the messages: a few, each shortened (a header
  // row may be one 5 MB cell).
  const auto columns_found = [&] {
    std::string h;
    for (std::size_t i = 0; i < std::min<std::size_t>(header.size(), 20); ++i)
      h += (h.empty() ? "" : ", ") + shortened(header[i]);
    if (header.size() > 20) h += " and " + std::to_string(header.size() - 20) + " more";
    return h;
  };
  if (time_col < 0 && utc_col < 0)
    throw InputError(name, "needs a time column: time_s (seconds from release) or time_utc (ISO 8601); found " +
                               columns_found());
  // A unit-less altitude column, read only in the unit the caller names.
  const bool chosen = !options.altitude_column.empty();
  const int bare = chosen ? find({options.altitude_column.c_str()})
                          : find({"altitude", "alt", "gps_altitude", "gps altitude", "gps_alt", "height"});
  if (chosen && bare < 0)
    throw InputError(name, "has no column " + quoted(options.altitude_column) +
                               " (the altitude column asked for); its columns are " + columns_found());
  if (bare >= 0 && (chosen || (alt_m < 0 && alt_ft < 0))) {
    const std::string& label = header[static_cast<std::size_t>(bare)];
    report.altitude_unit_used = true;
    if (options.altitude_unit == "m") alt_m = bare, alt_ft = -1;
    else if (options.altitude_unit == "ft") alt_ft = bare, alt_m = -1;
    else if (options.altitude_unit.empty())
      throw InputError(name, "column " + quoted(label) + " gives altitudes without a unit: name it altitude_m or "
                             "altitude_ft, or give its unit, m or ft (CLI: --altitude-unit)");
    else
      throw InputError("altitude_unit", "must be \"m\" or \"ft\" (got " + quoted(options.altitude_unit) + ")");
  }
  const bool have_pressure = p_pa >= 0 || p_hpa >= 0;
  if (alt_m < 0 && alt_ft < 0 && palt_ft < 0 && palt_m < 0 && !have_pressure)
    throw InputError(name, "needs an altitude column: altitude_m, altitude_ft, pressure_altitude_ft, or a "
                           "pressure (pressure_Pa, pressure_hPa) with an atmosphere to convert it");
  if ((palt_ft >= 0 || palt_m >= 0 || (alt_m < 0 && alt_ft < 0)) && options.atmosphere == nullptr)
    throw InputError(name, "gives pressure altitudes or pressures; converting them needs the flight's atmosphere");
  report.altitude_source = alt_m >= 0 ? "altitude_m" : alt_ft >= 0 ? "altitude_ft"
                           : palt_ft >= 0 ? "pressure_altitude_ft (corrected to the local atmosphere)"
                           : palt_m >= 0 ? "pressure_altitude_m (corrected to the local atmosphere)"
                                         : "pressure";

  struct Row {
    int line;
    double t, z, gas, film, p, rate;
  };
  std::vector<Row> rows;
  int bad = 0;
  std::string first_bad;  // the first row skipped, for a file with more bad rows than good ones
  const auto warn = [&](int ln, const std::string& what) {
    ++bad;
    ++report.skipped_rows;
    if (first_bad.empty()) first_bad = "line " + std::to_string(ln) + ": " + what;
    if (report.warnings.size() < max_measured_warnings) report.warnings.push_back("line " + std::to_string(ln) + ": " + what);
  };
  // An optional reading left out, its row kept.
  const auto warn_cell = [&](int ln, const std::string& what) {
    ++report.skipped_cells;
    if (report.warnings.size() < max_measured_warnings)
      report.warnings.push_back("line " + std::to_string(ln) + ": " + what + "; cell skipped, the row kept");
  };
  double t_origin = std::nan("");
  bool clock_from_release = false;  // ISO timestamps counted from launch.time_utc
  bool utc_clock = false;           // ISO timestamps (t_origin in Unix seconds)
  double day_offset_s = 0.0;
  double previous_clock_s = 0.0;
  bool first_row_clock_noted = false;  // a note says that times count from the first row
  int unterminated_line = 0;           // the last row, when the file ends inside its altitude
  // The column the altitude is read from: a file cut inside its last row can
  // have cut its altitude only when that is the row's last field (QA: SHAB10V's
  // last fix, its altitude the 7th of 8 fields, was skipped as cut).
  const int altitude_source = alt_m >= 0 ? alt_m : alt_ft >= 0 ? alt_ft : palt_ft >= 0 ? palt_ft : palt_m >= 0 ? palt_m : p_pa >= 0 ? p_pa : p_hpa;
  while (std::getline(in, line)) {
    ++line_number;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    const std::vector<std::string> cells = split(line, delimiter);
    // More fields than the header names: the columns cannot be told apart.
    if (cells.size() > header.size() &&
        std::any_of(cells.begin() + static_cast<long>(header.size()), cells.end(), [](const std::string& c) { return !trim(c).empty(); })) {
      warn(line_number, "has " + std::to_string(cells.size()) + " fields where the header names " +
                            std::to_string(header.size()) + "; row skipped");
      continue;
    }
    // The file ends inside this row, short of the fields the header names:
    // it was cut there, and its last number may be cut too (QA: "5280.0,21",
    // the 21573 m of a file cut short, was read as 21 m).
    if (in.eof() && cells.size() < header.size()) {
      warn(line_number, "ends the file without a line break and with " + std::to_string(cells.size()) + " of the " +
                            std::to_string(header.size()) +
                            " fields the header names: the file was cut short in this row; row skipped");
      continue;
    }
    if (in.eof() && altitude_source == static_cast<int>(cells.size()) - 1) unterminated_line = line_number;
    const auto cell = [&](int c) { return c >= 0 && c < static_cast<int>(cells.size()) ? cells[static_cast<std::size_t>(c)] : std::string(); };
    const auto number = [&](int c, double& out) { return c >= 0 && parse_decimal(cell(c), out); };
    // An optional reading, in SI (times scale): a blank cell is a missing
    // one; one that is not a number or lies outside lo to hi (above lo when
    // it is 0) is left out, named with its line, its column and what is allowed.
    const auto reading = [&](int c, double lo, double hi, const char* unit, double scale = 1.0) {
      const std::string given = cell(c);
      double v = std::nan("");
      if (c < 0 || given.empty()) return v;
      const std::string& label = header[static_cast<std::size_t>(c)];
      const std::string allowed = (lo == 0.0 ? "above 0 and at most " : "from " + format_number(lo) + " to ") +
                                  format_number(hi) + " " + unit;
      if (!parse_decimal(given, v)) {
        warn_cell(line_number, label + " " + quoted(given) + " is not a number (allowed: " + allowed + ")");
        return std::nan("");
      }
      if (!(lo == 0.0 ? v > lo && v <= hi : v >= lo && v <= hi)) {
        warn_cell(line_number, label + " " + quoted(given) + " is out of range (allowed: " + allowed + ")");
        return std::nan("");
      }
      return v * scale;
    };
    Row r{line_number, 0, 0, std::nan(""), std::nan(""), std::nan(""), std::nan("")};
    if (time_col >= 0) {
      if (!number(time_col, r.t)) {
        warn(line_number, header[static_cast<std::size_t>(time_col)] + " is not a number (" + quoted(cell(time_col)) + ")");
        continue;
      }
    } else {
      const std::string stamp = trim(cell(utc_col));
      const std::string& label = header[static_cast<std::size_t>(utc_col)];
      double clock_s = 0.0;
      if (clock_seconds(stamp, clock_s)) {
        // A clock time without a date: a step back by more than 12 h is the next day.
        if (!std::isnan(t_origin)) {
          while (clock_s + day_offset_s < previous_clock_s - 43200.0) day_offset_s += 86400.0;
        }
        clock_s += day_offset_s;
        previous_clock_s = clock_s;
        if (std::isnan(t_origin)) t_origin = clock_s;
        r.t = clock_s - t_origin;
      } else {
        try {
          const double u = unix_seconds_from_iso8601(stamp, label);
          if (std::isnan(t_origin)) {
            t_origin = u;
            utc_clock = true;
            if (options.release_unix_s) {
              const double from_release_s = u - *options.release_unix_s;
              if (std::abs(from_release_s) <= release_window_s) {
                t_origin = *options.release_unix_s;
                clock_from_release = true;
              } else {
                first_row_clock_noted = true;
                report.notes.push_back("the first timestamp (line " + std::to_string(line_number) + ") is " +
                                       duration_text(from_release_s) + (from_release_s < 0.0 ? " before" : " after") +
                                       " launch.time_utc; times count from that row");
              }
            }
          }
          r.t = u - t_origin;
        } catch (const InputError&) {
          // Both forms the column takes (QA: a "time" column of seconds was
          // told only of the date-time), and where seconds go.
          double seconds = 0.0;
          warn(line_number, label + ": must be a UTC date-time like 2026-06-21T05:30:00Z or a clock time hh:mm:ss (got " +
                                quoted(stamp) + ")" +
                                (parse_decimal(stamp, seconds)
                                     ? "; seconds from release go in a column named time_s"
                                     : ""));
          continue;
        }
      }
    }
    // A flight lasts at most 30 days (the longest stop time): a time beyond
    // that was reported as integration.stop_time_s.
    if (!(std::abs(r.t) <= max_record_span_s)) {
      warn(line_number, "time " + format_number(r.t) + " s is more than 30 days from the record's start or release");
      continue;
    }
    // A pressure is the altitude (without an altitude column) or an optional reading.
    const bool altitude_from_pressure = alt_m < 0 && alt_ft < 0 && palt_ft < 0 && palt_m < 0;
    double pressure = std::nan("");
    double value = 0.0;
    if (altitude_from_pressure) {
      if (number(p_pa, value)) pressure = value;
      else if (number(p_hpa, value)) pressure = value * units::Pa_per_mb;
    }
    bool have_altitude = true;
    if (alt_m >= 0) have_altitude = number(alt_m, r.z);
    else if (alt_ft >= 0) {
      have_altitude = number(alt_ft, r.z);
      r.z *= units::m_per_ft;
    } else if (palt_ft >= 0 || palt_m >= 0) {
      have_altitude = number(palt_ft >= 0 ? palt_ft : palt_m, r.z);
      if (have_altitude) r.z = corrected_pressure_altitude_m(r.z * (palt_ft >= 0 ? units::m_per_ft : 1.0), *options.atmosphere);
    } else {
      have_altitude = std::isfinite(pressure) && pressure > 0.0 && pressure <= max_measured_pressure_Pa;
      if (have_altitude) r.z = altitude_for_pressure_m(pressure, *options.atmosphere);
    }
    if (!have_altitude || r.z < min_measured_altitude_m || r.z > max_measured_altitude_m) {
      // Its column, and what the column takes, as an optional reading's
      // (QA: "no usable altitude ("abc")" beside "gas_temperature_K "hot" is
      // not a number (allowed: from 100 to 400 K)").
      const std::string given = cell(altitude_source);
      const bool in_feet = alt_ft >= 0 || palt_ft >= 0;
      const std::string allowed =
          altitude_from_pressure
              ? "above 0 and at most " +
                    (p_pa >= 0 ? format_number(max_measured_pressure_Pa) + " Pa"
                               : format_number(max_measured_pressure_Pa / units::Pa_per_mb) + " hPa")
          : in_feet ? "from " + format_number(std::round(min_measured_altitude_m / units::m_per_ft)) + " to " +
                          format_number(std::round(max_measured_altitude_m / units::m_per_ft)) + " ft, -1 to 100 km"
                    : "from " + format_number(min_measured_altitude_m) + " to " + format_number(max_measured_altitude_m) + " m";
      // A number too long for a double (5,000,000 digits) is out of range too.
      char* end = nullptr;
      const bool decimal = !given.empty() && given.find_first_not_of("0123456789+-.eE") == std::string::npos &&
                           (std::strtod(given.c_str(), &end), end != nullptr && *end == '\0');
      const std::string what = trim(given).empty() ? "is empty" : decimal ? "is out of range" : "is not a number";
      warn(line_number, "no usable altitude: " + header[static_cast<std::size_t>(altitude_source)] + " " + quoted(given) +
                            " " + what + " (allowed: " + allowed + ")");
      continue;
    }
    r.p = altitude_from_pressure ? pressure
          : p_pa >= 0           ? reading(p_pa, 0.0, max_measured_pressure_Pa, "Pa")
                                : reading(p_hpa, 0.0, max_measured_pressure_Pa / units::Pa_per_mb, "hPa", units::Pa_per_mb);
    // In the column's own unit, its range too; in kelvin after.
    const auto temperature_K = [&](const TemperatureColumn& tc) {
      constexpr double lo = min_measured_temperature_K, hi = max_measured_temperature_K;
      if (tc.unit == 'C') return reading(tc.col, lo - 273.15, hi - 273.15, "\u00b0C") + 273.15;
      if (tc.unit == 'F')
        return (reading(tc.col, std::ceil(lo * 1.8 - 459.67), std::floor(hi * 1.8 - 459.67), "\u00b0F") + 459.67) / 1.8;
      return reading(tc.col, lo, hi, "K");
    };
    r.gas = temperature_K(gas_col);
    r.film = temperature_K(film_col);
    r.rate = reading(rate_col, -max_measured_ascent_rate_mps, max_measured_ascent_rate_mps, "m/s");
    rows.push_back(r);
  }
  if (rows.empty()) throw InputError(name, "has no usable rows" + (report.warnings.empty() ? std::string() : " (" + report.warnings.front() + ")"));
  if (bad > static_cast<int>(rows.size()))
    throw InputError(name, std::to_string(bad) + " bad rows against " + std::to_string(rows.size()) + " good ones; first: " +
                               first_bad);

  // Time order: rows out of order (packets relayed late) are sorted, with a
  // note; rows of one time are averaged.
  std::size_t out_of_order = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) out_of_order += rows[k].t < rows[k - 1].t;
  if (out_of_order > 0) {
    std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.t < b.t; });
    report.notes.push_back(std::to_string(out_of_order) + (out_of_order == 1 ? " row steps" : " rows step") +
                           " back in time: the rows are read in time order");
  }
  std::vector<Row> clean;
  int repeats = 1;  // rows averaged into clean.back()
  for (const Row& r : rows) {
    if (!clean.empty() && r.t == clean.back().t) {
      Row& prev = clean.back();
      ++repeats;
      prev.z += (r.z - prev.z) / repeats;
      if (!std::isfinite(prev.gas)) prev.gas = r.gas;
      if (!std::isfinite(prev.film)) prev.film = r.film;
      if (!std::isfinite(prev.p)) prev.p = r.p;
      if (!std::isfinite(prev.rate)) prev.rate = r.rate;
      ++report.merged_rows;
      if (report.warnings.size() < max_measured_warnings)
        report.warnings.push_back("line " + std::to_string(r.line) + ": repeats time " + format_number(r.t) +
                                  " s; averaged with line " + std::to_string(prev.line));
      continue;
    }
    repeats = 1;
    clean.push_back(r);
  }

  // GPS glitches: rows the record jumps to and back from, faster than
  // 50 m/s both ways, while the rows around them agree with each other (QA:
  // six rows 3 km off raised a clean record's misfit from 10 m to 326 m
  // without a word). No balloon moves like that: a fall after a burst is
  // fast one way only. First runs of up to six rows off together, then
  // single rows further off their neighbours' chord than 50 m/s for the
  // shorter of the times to them. Either way also more than 10 times the
  // record's scatter: at 4 rows a second, 5 m of noise is 20 m/s away and
  // back (QA: a 4 Hz record lost 8101 of its rows as glitches).
  {
    constexpr double glitch_speed_mps = 50.0;
    const auto speed = [](const Row& a, const Row& b) { return (b.z - a.z) / std::max(b.t - a.t, 1e-9); };
    const auto off_chord = [](const Row& a, const Row& r, const Row& b) {
      return std::abs(r.z - (a.z + (b.z - a.z) * (r.t - a.t) / std::max(b.t - a.t, 1e-9)));
    };
    // The rows' scatter: for noise of deviation s, a row lies s * sqrt(1.5)
    // off the chord through its neighbours, on average.
    double scatter_m = 0.0;
    if (clean.size() >= 3) {
      std::vector<double> off;
      for (std::size_t k = 1; k + 1 < clean.size(); ++k) off.push_back(off_chord(clean[k - 1], clean[k], clean[k + 1]));
      scatter_m = 1.4826 * median(off) / std::sqrt(1.5);
    }
    const double floor_m = 10.0 * scatter_m;
    const auto skip = [&](const Row& r, double off_m) {
      warn(r.line, "altitude " + format_number(r.z) + " m lies " + format_number(off_m) +
                       " m off the line through its neighbours, more than 50 m/s away and back and more than 10 times "
                       "the record's scatter; row skipped as a GPS glitch");
    };
    std::vector<Row> kept;
    for (std::size_t i = 0; i < clean.size();) {
      std::size_t end = i;  // one past a run of glitches starting at i, if any
      if (!kept.empty() && i + 1 < clean.size()) {
        const Row& before = kept.back();
        const double rate_in = speed(before, clean[i]);
        for (std::size_t j = i + 1; j < clean.size() && j <= i + 6 && end == i && std::abs(rate_in) > glitch_speed_mps;
             ++j) {
          const double rate_out = speed(clean[j - 1], clean[j]);
          if (std::abs(rate_out) > glitch_speed_mps && rate_out * rate_in < 0.0 &&
              std::abs(speed(before, clean[j])) < glitch_speed_mps)
            end = j;
        }
        for (std::size_t k = i; k < end; ++k)
          if (off_chord(before, clean[k], clean[end]) <= floor_m) end = i;
      }
      if (end == i) {
        kept.push_back(clean[i++]);
        continue;
      }
      for (; i < end; ++i) skip(clean[i], std::abs(clean[i].z - kept.back().z));
    }
    // In passes, each removing every row off that way (a file of a million
    // rows must not take a pass per glitch), until none is left.
    for (int pass = 0; pass < 10; ++pass) {
      std::vector<char> off_row(kept.size(), 0);
      std::vector<double> off_m(kept.size(), 0.0);
      bool any = false;
      for (std::size_t k = 1; k + 1 < kept.size(); ++k) {
        const Row &a = kept[k - 1], &r = kept[k], &b = kept[k + 1];
        const double rate_in = speed(a, r), rate_out = speed(r, b);
        // Off and back: the jumps of opposite signs, the neighbours' chord
        // slower than half of either (a burst's apex is slow up, fast down).
        if (!(rate_in * rate_out < 0.0 &&
              std::abs(speed(a, b)) < 0.5 * std::min(std::abs(rate_in), std::abs(rate_out))))
          continue;
        const double line_z = a.z + (b.z - a.z) * (r.t - a.t) / std::max(b.t - a.t, 1e-9);
        off_m[k] = std::abs(r.z - line_z);
        off_row[k] = off_m[k] > std::max(glitch_speed_mps * std::min(r.t - a.t, b.t - r.t), floor_m);
        any = any || off_row[k];
      }
      if (!any) break;
      std::vector<Row> next;
      for (std::size_t k = 0; k < kept.size(); ++k) {
        if (off_row[k]) skip(kept[k], off_m[k]);
        else next.push_back(kept[k]);
      }
      kept = std::move(next);
    }
    // Single rows off the line through their two neighbours on each side by
    // more than 10 times the record's scatter about such lines and theirs,
    // and by 100 m at least: slower than 50 m/s on a sparse record, but no
    // balloon's path (QA: four rows 500 m off among 60 s rows defeated the
    // diagnosis of a drag off by 15 %). A burst's apex is no line through
    // its neighbours, so their own scatter about it is large.
    if (kept.size() >= 9) {
      std::vector<double> dev(kept.size(), 0.0), own(kept.size(), 0.0);
      std::vector<double> all;
      for (std::size_t k = 2; k + 2 < kept.size(); ++k) {
        std::array<std::pair<double, double>, 4> n;
        for (std::size_t j = 0; j < 4; ++j) {
          const Row& r = kept[j < 2 ? k - 2 + j : k - 1 + j];  // k-2, k-1, k+1, k+2
          n[j] = {r.t, r.z};
        }
        const LineThrough fit = line_through(n, kept[k].t);
        double rss = 0.0;
        for (const auto& [t, z] : n) rss += std::pow(z - fit.z(t, kept[k].t), 2);
        dev[k] = kept[k].z - fit.at_m;
        own[k] = std::sqrt(rss / 2.0);
        all.push_back(std::abs(dev[k]));
      }
      const double scatter = 1.4826 * median(all);
      std::vector<Row> next;
      for (std::size_t k = 0; k < kept.size(); ++k) {
        const double limit = std::max({100.0, 10.0 * scatter, 10.0 * own[k]});
        if (k >= 2 && k + 2 < kept.size() && std::abs(dev[k]) > limit) {
          warn(kept[k].line, "altitude " + format_number(kept[k].z) + " m lies " + format_number(std::round(std::abs(dev[k]))) +
                                 " m off the line through its two neighbours on each side, more than " +
                                 format_number(std::round(limit)) +
                                 " m (10 times the record's scatter about such lines, 100 m at least); row skipped as a GPS glitch");
          continue;
        }
        next.push_back(kept[k]);
      }
      kept = std::move(next);
    }
    // The file ends inside its last row, which has all its fields and its
    // altitude last: that number may still be cut ("20400.0,21" from
    // 21573 m). Off the line
    // through the four rows before it by more than 10 times the record's
    // scatter, and 100 m at least, it is taken as cut.
    if (unterminated_line != 0 && kept.size() >= 5 && kept.back().line == unterminated_line) {
      const Row& last = kept.back();
      std::array<std::pair<double, double>, 4> before;
      for (std::size_t j = 0; j < 4; ++j) before[j] = {kept[kept.size() - 5 + j].t, kept[kept.size() - 5 + j].z};
      const double off_m = std::abs(last.z - line_through(before, last.t).at_m);
      const double limit_m = std::max(100.0, floor_m);
      if (off_m > limit_m) {
        warn(last.line, "ends the file without a line break, and its altitude " + format_number(last.z) + " m lies " +
                            format_number(std::round(off_m)) + " m off the line through the four rows before it (more than " +
                            format_number(std::round(limit_m)) +
                            " m): the file was cut short in this row; row skipped");
        kept.pop_back();
      }
    }
    clean = std::move(kept);
  }

  // Where time 0 is. time_s counts from release; ISO timestamps near
  // launch.time_utc count from it; other clocks from the record's first row.
  const bool clock_from_first_row = time_col < 0 && !clock_from_release;
  double offset = 0.0;
  std::optional<double> ground_m;  // the record's ground level, when it starts there
  bool clock_from_release_noted = false;
  if (options.detect_release && !clean.empty()) {
    // Rows before a gap of more than an hour that precedes the flight are
    // another day or another site (SHAB7V: four fixes, then 34 h of nothing):
    // the flight is the first stretch between such gaps that climbs 100 m.
    std::size_t from = 0;
    for (std::size_t i = 0; i < clean.size();) {
      std::size_t j = i + 1;
      while (j < clean.size() && clean[j].t - clean[j - 1].t <= 3600.0) ++j;
      double low = clean[i].z, high = clean[i].z;
      for (std::size_t k = i; k < j; ++k) low = std::min(low, k < i + 10 ? clean[k].z : low), high = std::max(high, clean[k].z);
      if (high > low + 100.0) {
        from = i;
        break;
      }
      i = j;
    }
    if (from > 0) {
      report.notes.push_back(std::to_string(from) + " rows before line " + std::to_string(clean[from].line) +
                             " are left out: a gap of " + duration_text(clean[from].t - clean[from - 1].t) +
                             " comes before the flight");
      clean.erase(clean.begin(), clean.begin() + static_cast<long>(from));
      if (clock_from_first_row) offset = clean.front().t;
    }
    std::vector<double> t, z;
    for (const Row& r : clean) t.push_back(r.t), z.push_back(r.z);
    if (const std::optional<Release> release = release_time(t, z, options.release_acceleration_mps2)) {
      offset = release->time_s;
      ground_m = release->ground_altitude_m;
      report.flight.release_range = ReleaseRange{release->earliest_s - offset, release->latest_s - offset};
      // launch.time_utc between the rows around the release found: the
      // record cannot place release more closely than its own sampling, and
      // the scenario's time is taken (QA: the pad's noisy rows put it 3.6 s
      // before a launch time the record matches, every 60 s, or 15.2 s
      // after, every 600 s, and the 4 to 44 m this left were "explained").
      if (clock_from_release && offset != 0.0) {
        const auto after = std::find_if(clean.begin(), clean.end(), [&](const Row& r) { return r.t > offset; });
        const double t_after = after == clean.end() ? offset : after->t;
        const double t_before = after == clean.begin() ? offset : std::prev(after)->t;
        if (t_before <= 0.0 && 0.0 <= t_after) {
          report.notes.push_back("the pad's rows put release " + format_number(std::round(std::abs(offset) * 10.0) / 10.0) +
                                 " s " + (offset >= 0.0 ? "after" : "before") +
                                 " launch.time_utc, which lies between the same two rows (" + format_number(t_before) +
                                 " s and " + format_number(t_after) + " s): the record cannot place it more closely, " +
                                 "so release is taken at launch.time_utc (on the ground until then, at " +
                                 format_number(release->ground_altitude_m) + " m), and times count from it");
          offset = 0.0;
          report.flight.release_range.reset();  // the scenario's release is the record's
          clock_from_release_noted = true;
        }
      }
      const double ground_s = offset - clean.front().t;
      const auto first_kept = std::find_if(clean.begin(), clean.end(), [&](const Row& r) { return r.t >= offset; });
      clean.erase(clean.begin(), first_kept);
      std::string where = format_number(ground_s) + " s after its first row";
      if (clock_from_release)
        where += ", " + format_number(std::abs(offset)) + " s " + (offset >= 0.0 ? "after" : "before") + " launch.time_utc";
      if (!clock_from_release_noted) {
        const ReleaseRange& range = *report.flight.release_range;
        const auto tenths = [](double s) { return format_number(std::round(std::abs(s) * 10.0) / 10.0); };
        report.notes.push_back("release found " + where + " (on the ground until then, at " + format_number(*ground_m) +
                               " m); times count from it, and a comparison places the model's release from " +
                               tenths(range.earliest_s) + " s before it to " + tenths(range.latest_s) +
                               " s after, where the model's climb meets the record's");
      }
    } else if (clock_from_release && clean.front().t < 0.0) {
      // Airborne before the scenario's release time: that time is not the record's.
      offset = clean.front().t;
      report.notes.push_back("the record climbs from " + format_number(-offset) +
                             " s before launch.time_utc with no time on the ground: its times count from its first row");
      clock_from_release = false;
    } else if (clock_from_release && clean.front().t > 0.0 && options.launch_elevation_m &&
               std::abs(clean.front().z - *options.launch_elevation_m) <= 30.0 &&
               *std::max_element(z.begin(), z.begin() + static_cast<long>(std::min<std::size_t>(10, z.size()))) >
                   clean.front().z + 100.0) {
      // It starts on the ground at the launch site, after launch.time_utc, and
      // climbs at once: released at its first row, not at the scenario's time.
      offset = clean.front().t;
      ground_m = clean.front().z;
      report.notes.push_back("the record starts on the ground at the launch site, " +
                             (offset >= 3600.0 ? duration_text(offset) : format_number(offset) + " s") +
                             " after launch.time_utc, and climbs at once: release is taken at its first row, and "
                             "times count from it");
      clock_from_release = false;
    } else if (time_col >= 0 && clean.front().t > 60.0 && options.launch_elevation_m &&
               std::abs(clean.front().z - *options.launch_elevation_m) <= 30.0 &&
               *std::max_element(z.begin(), z.begin() + static_cast<long>(std::min<std::size_t>(10, z.size()))) >
                   clean.front().z + 100.0) {
      // Seconds since release whose first row is on the ground at the site,
      // long after release, and climbs at once: a clock started before the
      // release (QA: a record 5000 s late was compared as it was, 11 km off,
      // and "explained" by vertical air motion).
      offset = clean.front().t;
      ground_m = clean.front().z;
      report.notes.push_back("the record starts on the ground at the launch site at " + format_number(offset) + " s (line " +
                             std::to_string(clean.front().line) + ") and climbs at once, so " +
                             header[static_cast<std::size_t>(time_col)] +
                             " does not count from release: release is taken at its first row, and times count from it");
    } else if (!z.empty() && *std::max_element(z.begin(), z.end()) <=
                                 *std::min_element(z.begin(), z.begin() + static_cast<long>(std::min<std::size_t>(10, z.size()))) + 100.0) {
      first_row_clock_noted = true;
      // No climb at all (a float segment, or the pad): say where its times count from.
      const std::string clock = clock_from_release     ? "times count from launch.time_utc"
                          : clock_from_first_row ? "times count from its first row"
                                                 : "its times are taken as they are, as time since release";
      report.notes.push_back("the record never climbs 100 m above its first rows, so no release is found: " + clock);
      if (clock_from_release) clock_from_release_noted = true;
    }
  }
  if (clock_from_release && offset == 0.0 && !clock_from_release_noted) report.notes.push_back("times count from launch.time_utc");
  // Clock times, or timestamps without launch.time_utc to count from, and no
  // release found on the pad: say where time 0 is (QA: hh:mm:ss times got
  // no note at all).
  if (clock_from_first_row && !ground_m && !first_row_clock_noted && !clean.empty())
    report.notes.push_back("times count from its first row (line " + std::to_string(clean.front().line) +
                           "), taken as release");
  // Rows before time 0 are not compared (QA: a record airborne 5000 s
  // before it lost 84 of its rows without a word). Before a release found on
  // the pad they are its ground, which that note gives.
  if (!ground_m && !clean.empty() && clean.front().t - offset < 0.0) {
    std::size_t before = 0;
    double highest_m = clean.front().z;
    while (before < clean.size() && clean[before].t - offset < 0.0) highest_m = std::max(highest_m, clean[before++].z);
    const double ground_ref_m = options.launch_elevation_m ? *options.launch_elevation_m : clean.front().z;
    std::string note = std::to_string(before) + (before == 1 ? " row" : " rows") + " (from line " +
                       std::to_string(clean.front().line) + ", at " + format_number(clean.front().t - offset) +
                       " s) come before release, time 0, and are left out of comparisons";
    if (highest_m > ground_ref_m + 100.0)
      note += ": they rise to " + format_number(std::round(highest_m)) + " m, " +
              format_number(std::round(highest_m - ground_ref_m)) + " m above " +
              (options.launch_elevation_m ? "launch.elevation_m" : "its first row") +
              ", so the balloon is in the air before time 0: do its times count from release?";
    report.notes.push_back(note);
  }
  if (utc_clock) {
    report.release_utc = iso8601_from_unix_seconds(std::round(t_origin + offset));
    // A record that starts in the air (a radiosonde's receiver that heard it
    // first at 2180 m) was released before its first row, which QA found
    // called its release next to a note that it starts after release.
    const bool starts_in_air = options.launch_elevation_m && !ground_m && !clean.empty() &&
                               clean.front().z > *options.launch_elevation_m + 100.0 && !clock_from_release;
    if (starts_in_air)
      report.notes.push_back("its first row, already in the air, is at " + *report.release_utc +
                             ", so its release came before, not at launch.time_utc: set launch.time_utc to its "
                             "release to fly under the record's sun");
    else if (!clock_from_release)
      report.notes.push_back("its release is at " + *report.release_utc +
                             ", not at launch.time_utc: set launch.time_utc to it to fly under the record's sun");
    else if (std::abs(offset) > 60.0)
      report.notes.push_back("its release is at " + *report.release_utc + ", " +
                             (std::abs(offset) >= 3600.0 ? duration_text(offset) : format_number(std::abs(offset)) + " s") +
                             (offset > 0.0 ? " after" : " before") +
                             " launch.time_utc: set launch.time_utc to it to fly under the record's sun");
  }
  if (options.launch_elevation_m && !clean.empty()) {
    const double site_m = *options.launch_elevation_m;
    if (ground_m && std::abs(*ground_m - site_m) > 100.0)
      report.notes.push_back("the record's ground is at " + format_number(*ground_m) + " m, " +
                             format_number(std::abs(*ground_m - site_m)) + " m " +
                             (*ground_m > site_m ? "above" : "below") + " launch.elevation_m (" +
                             format_number(site_m) + " m): is it the same site?");
    else if (!ground_m && clean.front().z < site_m - 100.0)
      // Below the site and climbing at once (QA: SHAB10V starts 152 m under
      // it, and only records that start above got a note).
      report.notes.push_back("the record starts at " + format_number(clean.front().z) + " m, " +
                             format_number(site_m - clean.front().z) + " m below launch.elevation_m (" +
                             format_number(site_m) + " m): is it the same site?");
    else if (!ground_m && clean.front().z > site_m + 100.0)
      report.notes.push_back("the record starts at " + format_number(clean.front().z) + " m, " +
                             format_number(clean.front().z - site_m) +
                             " m above launch.elevation_m, with no time on the ground: it is taken to start "
                             "after release, at " + format_number(clean.front().t - offset) + " s");
  }
  // Altitudes in feet read as metres: the top lies beyond any balloon's reach
  // (a latex record read so reached 92 km). The highest balloon flight,
  // ISAS's BU60-1 in 2002, reached 53.0 km.
  if (report.altitude_source == "altitude_m" && !clean.empty()) {
    const double top_m =
        std::max_element(clean.begin(), clean.end(), [](const Row& a, const Row& b) { return a.z < b.z; })->z;
    if (top_m > beyond_balloon_reach_m)
      report.notes.push_back("the record rises to " + format_number(std::round(top_m)) +
                             " m, above any balloon's reach (the highest flight reached 53.0 km): are its altitudes "
                             "in feet? Read as feet, it tops out at " +
                             format_number(std::round(top_m * units::m_per_ft)) + " m");
  }
  report.launch_offset_s = offset;

  MeasuredFlight& m = report.flight;
  m.source = name;
  bool any_gas = false, any_film = false, any_p = false, any_rate = false;
  for (const Row& r : clean) {
    any_gas = any_gas || std::isfinite(r.gas);
    any_film = any_film || std::isfinite(r.film);
    any_p = any_p || std::isfinite(r.p);
    any_rate = any_rate || std::isfinite(r.rate);
  }
  for (const Row& r : clean) {
    m.time_s.push_back(r.t - offset);
    m.altitude_m.push_back(r.z);
    if (any_gas) m.gas_temperature_K.push_back(r.gas);
    if (any_film) m.film_temperature_K.push_back(r.film);
    if (any_p) m.pressure_Pa.push_back(r.p);
    if (any_rate) m.ascent_rate_mps.push_back(r.rate);
  }
  return report;
}

MeasuredReadReport read_measured_csv_file(const std::string& path, const MeasuredReadOptions& options) {
  return read_measured_csv(read_text_file(path), path, options);
}

}  // namespace ascent
