#include "ascent/scenario_json.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "ascent/deck_io.hpp"
#include "ascent/error.hpp"
#include "ascent/flight_data.hpp"
#include "ascent/heat_transfer.hpp"
#include "ascent/simulation.hpp"
#include "ascent/text_file.hpp"

namespace ascent {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

// nlohmann-json's message without its "[json.exception.parse_error.101] " tag,
// which says nothing to the person who wrote the document.
std::string library_message(const std::string& what) {
  if (what.rfind("[json.exception.", 0) == 0) {
    const std::size_t end = what.find("] ");
    if (end != std::string::npos) return what.substr(end + 2);
  }
  return what;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// A JSON object with its path, for messages; remembers the keys it was asked
// for so that a misspelt key is reported instead of silently ignored.
class Node {
 public:
  Node(const json& j, std::string path) : j_(j), path_(std::move(path)) {
    if (!j_.is_object()) throw InputError(path_.empty() ? "document" : path_, "must be a JSON object");
  }

  std::string at(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  bool has(const std::string& key) {
    seen_.insert(key);
    return j_.contains(key) && !j_.at(key).is_null();
  }

  double number(const std::string& key, double fallback) { return has(key) ? number(key) : fallback; }
  double number(const std::string& key) {
    if (!has(key)) throw InputError(at(key), "is required (a number)" + near_miss(key));
    const json& v = j_.at(key);
    if (!v.is_number()) throw InputError(at(key), "must be a number (got " + std::string(v.type_name()) + ")");
    const double x = v.get<double>();
    if (!std::isfinite(x)) throw InputError(at(key), "must be a finite number");
    return x;
  }
  std::optional<double> optional_number(const std::string& key) {
    if (!has(key)) return std::nullopt;
    return number(key);
  }
  std::string text(const std::string& key, const std::string& fallback) {
    if (!has(key)) return fallback;
    const json& v = j_.at(key);
    if (!v.is_string()) throw InputError(at(key), "must be a string (got " + std::string(v.type_name()) + ")");
    return v.get<std::string>();
  }
  std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed) {
    const std::string v = text(key, fallback);
    for (const std::string& a : allowed)
      if (v == a) return v;
    throw InputError(at(key), "must be one of " + join(allowed) + " (got " + quoted(v) + ")");
  }
  bool flag(const std::string& key, bool fallback) {
    if (!has(key)) return fallback;
    const json& v = j_.at(key);
    if (v.is_boolean()) return v.get<bool>();
    if (v.is_number() && (v.get<double>() == 0.0 || v.get<double>() == 1.0)) return v.get<double>() == 1.0;
    throw InputError(at(key), "must be true or false");
  }
  const json& raw(const std::string& key) {
    seen_.insert(key);
    return j_.at(key);
  }
  Node child(const std::string& key) {
    seen_.insert(key);
    return Node(j_.at(key), at(key));
  }
  std::vector<double> numbers(const std::string& key) {
    std::vector<double> out;
    if (!has(key)) return out;
    const json& v = j_.at(key);
    if (!v.is_array()) throw InputError(at(key), "must be an array of numbers");
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (v[i].is_null()) {  // a missing reading (JSON has no NaN)
        out.push_back(std::nan(""));
        continue;
      }
      if (!v[i].is_number()) throw InputError(at(key) + "[" + std::to_string(i) + "]", "must be a number");
      out.push_back(v[i].get<double>());
    }
    return out;
  }

  // A key of this object that looks like the one required, said with the
  // requirement (QA: "payload_mass_kG" got only "payload_mass_kg: is
  // required"): the same but for case, or two edits from it.
  std::string near_miss(const std::string& key) const {
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (const std::size_t d = edit_distance(it.key(), key); it.key() != key && (d == 0 || (d <= 2 && key.size() >= 6)))
        return "; " + quoted(it.key()) + " is given: is that it?";
    return "";
  }
  static std::size_t edit_distance(const std::string& a, const std::string& b) {
    const auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diagonal = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1)});
        diagonal = up;
      }
    }
    return row[b.size()];
  }

  // Call after reading: any key not asked for is an error.
  void finish() const {
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (seen_.count(it.key())) continue;
      std::vector<std::string> known(seen_.begin(), seen_.end());
      throw InputError(at(shortened(it.key())), "is not a known field" +
                                         (known.empty() ? std::string() : " (known here: " + join(known) + ")"));
    }
  }

 private:
  const json& j_;
  std::string path_;
  std::set<std::string> seen_;
};

const std::vector<std::string> correction_keys = {"q1", "q2", "q3", "q4", "q5", "q6",
                                                  "q7", "q8", "q9", "q10", "q11"};

void read_balloon(Node n, BalloonSpec& b) {
  b.max_volume_m3 = n.number("max_volume_m3");
  b.gore_length_m = n.number("gore_length_m", 0.0);
  b.design_sigma = n.number("design_sigma", 0.0);
  b.cap_length_m = n.number("cap_length_m", 0.0);
  b.cap_thickness_m = n.number("cap_thickness_m", 0.0);
  b.film_thickness_m = n.number("film_thickness_m", 0.0);
  b.balloon_mass_kg = n.number("balloon_mass_kg", 0.0);
  b.duct_area_m2 = n.number("duct_area_m2", 0.0);
  n.finish();
}

void read_load(Node n, LoadSpec& l) {
  l.payload_mass_kg = n.number("payload_mass_kg");
  l.ballast_mass_kg = n.number("ballast_mass_kg", 0.0);
  l.free_lift_fraction = n.number("free_lift_fraction", 0.1);
  l.ballast_rate_kgps = n.number("ballast_rate_kgps", 0.0);
  n.finish();
}

void read_launch(Node n, LaunchSpec& l) {
  l.site = n.text("site", "");
  // Where the balloon goes up sets the ground, the sun and the albedo: no
  // default (a missing block once launched from 0 m at 0°N 0°E).
  l.elevation_m = n.number("elevation_m");
  l.pressure_Pa = n.optional_number("pressure_Pa");
  l.latitude_deg = n.number("latitude_deg");
  l.longitude_deg = n.number("longitude_deg");
  if (n.has("time_utc")) {
    l.time_utc = n.text("time_utc", "");
    if (n.has("greenwich_hour_angle_deg") || n.has("declination_deg"))
      throw InputError(n.at("time_utc"),
                       "give either time_utc or greenwich_hour_angle_deg with declination_deg, not both");
  }
  // The sun at release, from the instant or from the two angles: without
  // either, a flight by day or by night would be a guess (once GHA 0, noon at Greenwich).
  const bool angle = n.has("greenwich_hour_angle_deg"), declination = n.has("declination_deg");
  if (!l.time_utc && !(angle && declination))
    throw InputError(n.at(angle ? "declination_deg" : declination ? "greenwich_hour_angle_deg" : "time_utc"),
                     "is missing: the sun's position at release needs time_utc (ISO 8601 UTC), or "
                     "greenwich_hour_angle_deg with declination_deg");
  l.greenwich_hour_angle_deg = n.number("greenwich_hour_angle_deg", 0.0);
  l.declination_deg = n.number("declination_deg", 0.0);
  l.ground_wind_mps = n.number("ground_wind_mps", 0.0);
  l.stabilization_s = n.number("stabilization_s", 0.0);
  n.finish();
}

void read_atmosphere(Node n, AtmosphereSpec& a) {
  const std::string kind = n.choice("kind", "us_standard_1962", {"us_standard_1962", "sounding"});
  a.kind = kind == "sounding" ? AtmosphereSpec::Kind::sounding : AtmosphereSpec::Kind::us_standard_1962;
  a.source = n.text("source", "");
  a.first_level_pressure_Pa = n.optional_number("first_level_pressure_Pa");
  a.tropopause = n.choice("tropopause", "wmo", {"first_warming", "wmo"}) == "wmo" ? TropopauseRule::wmo
                                                                                  : TropopauseRule::first_warming;
  if (n.has("levels")) {
    const json& levels = n.raw("levels");
    if (!levels.is_array()) throw InputError(n.at("levels"), "must be an array of levels");
    for (std::size_t i = 0; i < levels.size(); ++i) {
      const std::string where = n.at("levels") + "[" + std::to_string(i) + "]";
      const json& l = levels[i];
      SoundingLevel s{};
      if (l.is_array()) {
        if (l.size() != 2 || !l[0].is_number() || !l[1].is_number())
          throw InputError(where, "must be [geopotential_altitude_m, temperature_K]");
        s = {l[0].get<double>(), l[1].get<double>()};
      } else {
        Node ln(l, where);
        s.geopotential_altitude_m = ln.number("geopotential_altitude_m");
        s.temperature_K = ln.number("temperature_K");
        ln.finish();
      }
      a.levels.push_back(s);
    }
  }
  if (a.kind == AtmosphereSpec::Kind::sounding && a.levels.size() < 2)
    throw InputError(n.at("levels"), "a sounding needs at least two levels");
  n.finish();
}

NusseltCorrelation read_correlation(Node& n, const std::string& key, ConvectionKind kind,
                                    const NusseltCorrelation& current) {
  if (!n.has(key)) return current;
  return nusselt_preset(kind, n.text(key, current.name), n.at(key));
}

void read_heat(Node n, HeatTransferOptions& h) {
  h.gas_absorption = n.flag("gas_absorption", h.gas_absorption);
  if (n.has("correction_factors")) {
    const json& c = n.raw("correction_factors");
    if (c.is_array()) {
      if (c.size() != 11) throw InputError(n.at("correction_factors"), "must list CQ1..CQ11 (11 numbers)");
      for (std::size_t i = 0; i < 11; ++i) {
        if (!c[i].is_number())
          throw InputError(n.at("correction_factors") + "[" + std::to_string(i) + "]", "must be a number");
        h.correction[i] = c[i].get<double>();
      }
    } else {
      Node cn = n.child("correction_factors");
      for (std::size_t i = 0; i < 11; ++i) h.correction[i] = cn.number(correction_keys[i], h.correction[i]);
      cn.finish();
    }
  }
  if (n.has("nusselt_factors")) {
    Node f = n.child("nusselt_factors");
    h.gas_film_nusselt_factor = f.number("gas_film", h.gas_film_nusselt_factor);
    h.film_air_free_nusselt_factor = f.number("film_air_free", h.film_air_free_nusselt_factor);
    h.film_air_forced_nusselt_factor = f.number("film_air_forced", h.film_air_forced_nusselt_factor);
    f.finish();
  }
  if (n.has("correlations")) {
    Node c = n.child("correlations");
    h.gas_film = read_correlation(c, "gas_film", ConvectionKind::gas_film_free, h.gas_film);
    h.film_air_free = read_correlation(c, "film_air_free", ConvectionKind::film_air_free, h.film_air_free);
    h.film_air_forced = read_correlation(c, "film_air_forced", ConvectionKind::film_air_forced, h.film_air_forced);
    c.finish();
  }
  h.air_prandtl_number = n.number("air_prandtl_number", h.air_prandtl_number);
  h.effective_zero_velocity_mps = n.number("effective_zero_velocity_mps", h.effective_zero_velocity_mps);
  n.finish();
}

DragModel read_drag(Node n) {
  const std::string kind = n.choice("kind", "constant", {"constant", "power_sum", "sphere"});
  DragModel d;
  if (kind == "constant") {
    d = DragModel::constant(n.number("drag_coefficient"));
  } else if (kind == "sphere") {
    d = DragModel::sphere();
  } else {
    std::vector<DragTerm> terms;
    if (!n.has("terms") || !n.raw("terms").is_array())
      throw InputError(n.at("terms"), "is required: an array of 1 to 20 terms");
    const json& t = n.raw("terms");
    for (std::size_t i = 0; i < t.size(); ++i) {
      Node tn(t[i], n.at("terms") + "[" + std::to_string(i) + "]");
      DragTerm term{};
      term.coefficient = tn.number("coefficient");
      term.reynolds_exponent = tn.number("reynolds_exponent", 0.0);
      term.froude_exponent = tn.number("froude_exponent", 0.0);
      term.fractional_volume_exponent = tn.number("fractional_volume_exponent", 0.0);
      for (const char* e : {"reynolds_exponent", "froude_exponent", "fractional_volume_exponent"}) {
        const double x = tn.number(e, 0.0);
        if (!(x >= -5.0 && x <= 5.0)) throw InputError(tn.at(e), "must be between -5 and 5 (got " + format_number(x) + ")");
      }
      tn.finish();
      terms.push_back(term);
    }
    if (terms.empty() || terms.size() > 20)
      throw InputError(n.at("terms"), "needs 1 to 20 terms (got " + std::to_string(terms.size()) + ")");
    d = DragModel::power_sum(std::move(terms), n.text("title", ""));
  }
  if (kind != "power_sum") n.text("title", "");
  n.finish();
  return d;
}

ModelSpec read_model(Node n) {
  ModelSpec m = model_preset(n.text("preset", "calibrated_carlson_horn"), n.at("preset"));
  if (n.has("gas")) {
    Node g = n.child("gas");
    m.gas.viscosity_coefficient = g.number("viscosity_coefficient", m.gas.viscosity_coefficient);
    m.gas.viscosity_exponent = g.number("viscosity_exponent", m.gas.viscosity_exponent);
    m.gas.conductivity_factor_JpkgK = g.number("conductivity_factor_JpkgK", m.gas.conductivity_factor_JpkgK);
    m.gas.cv_JpkgK = g.number("cv_JpkgK", m.gas.cv_JpkgK);
    m.gas.gas_constant_JpkgK = g.number("gas_constant_JpkgK", m.gas.gas_constant_JpkgK);
    m.gas.prandtl_number = g.number("prandtl_number", m.gas.prandtl_number);
    g.finish();
  }
  if (n.has("film")) {
    Node f = n.child("film");
    FilmProperties& p = m.film;
    p.specific_heat_JpkgK = f.number("specific_heat_JpkgK", p.specific_heat_JpkgK);
    p.density_kgpm3 = f.number("density_kgpm3", p.density_kgpm3);
    p.solar_absorptivity = f.number("solar_absorptivity", p.solar_absorptivity);
    p.solar_reflectivity = f.number("solar_reflectivity", p.solar_reflectivity);
    p.solar_transmissivity = f.number("solar_transmissivity", p.solar_transmissivity);
    p.ir_absorptivity = f.number("ir_absorptivity", p.ir_absorptivity);
    p.ir_emissivity = f.number("ir_emissivity", p.ir_emissivity);
    p.ir_reflectivity = f.number("ir_reflectivity", p.ir_reflectivity);
    p.ir_transmissivity = f.number("ir_transmissivity", p.ir_transmissivity);
    p.gas_solar_absorptivity = f.number("gas_solar_absorptivity", p.gas_solar_absorptivity);
    for (const char* k : {"solar_absorptivity", "solar_reflectivity", "solar_transmissivity", "ir_absorptivity",
                          "ir_emissivity", "ir_reflectivity", "ir_transmissivity", "gas_solar_absorptivity"})
      require_range(f.at(k), f.number(k, 0.0), 0.0, 1.0);
    f.finish();
  }
  if (n.has("heat_transfer")) read_heat(n.child("heat_transfer"), m.heat);
  if (n.has("drag")) m.drag = read_drag(n.child("drag"));
  m.added_mass_coefficient = n.number("added_mass_coefficient", m.added_mass_coefficient);
  m.solar_radiation_factor = n.number("solar_radiation_factor", m.solar_radiation_factor);
  if (n.has("effects")) {
    const json& list = n.raw("effects");
    if (!list.is_array()) throw InputError(n.at("effects"), "must be an array of {id, params}");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string where = n.at("effects") + "[" + std::to_string(i) + "]";
      Node e(list[i], where);
      AppliedEffect applied;
      applied.id = e.text("id", "");
      find_effect(applied.id, where + ".id");
      if (e.has("params")) {
        const json& params = e.raw("params");
        if (!params.is_object()) throw InputError(where + ".params", "must be an object of parameter values");
        for (auto it = params.begin(); it != params.end(); ++it) {
          if (!it.value().is_number()) throw InputError(where + ".params." + it.key(), "must be a number");
          applied.params[it.key()] = it.value().get<double>();
        }
      }
      e.finish();
      m.effects.push_back(applied);
    }
  }
  if (n.has("readings")) {
    Node r = n.child("readings");
    SeedReadings& s = m.readings;
    s.venting_heats_gas =
        r.choice("venting_energy", s.venting_heats_gas ? "seed" : "open_system", {"seed", "open_system"}) == "seed";
    s.reflected_solar_at_night =
        r.choice("reflected_solar_at_night", s.reflected_solar_at_night ? "seed" : "zero", {"seed", "zero"}) == "seed";
    m.heat.seed_gas_emissivity =
        r.choice("gas_emissivity", m.heat.seed_gas_emissivity ? "seed" : "consistent", {"seed", "consistent"}) ==
        "seed";
    s.air_mass_from_launch_site = r.choice("air_mass_reference", s.air_mass_from_launch_site ? "launch_site" : "sea_level",
                                           {"launch_site", "sea_level"}) == "launch_site";
    s.seed_hydrostatics =
        r.choice("hydrostatics", s.seed_hydrostatics ? "seed" : "consistent", {"seed", "consistent"}) == "seed";
    r.finish();
  }
  n.finish();
  return m;
}

Control read_control(Node n) {
  Control c;
  c.kind = n.choice("kind", "ballast", {"ballast", "valve"}) == "valve" ? Control::Kind::valve : Control::Kind::ballast;
  c.at_time_s = n.optional_number("at_time_s");
  c.at_altitude_m = n.optional_number("at_altitude_m");
  const std::string sun = n.has("at_sun") ? n.choice("at_sun", "", {"sunset", "sunrise"}) : "";
  c.at_sun = sun == "sunset" ? Control::Sun::sunset : sun == "sunrise" ? Control::Sun::sunrise : Control::Sun::none;
  const int triggers = int{c.at_time_s.has_value()} + int{c.at_altitude_m.has_value()} + int{c.at_sun != Control::Sun::none};
  if (triggers != 1)
    throw InputError(n.at(c.at_time_s || triggers == 0 ? "at_time_s" : "at_altitude_m"),
                     "give exactly one of at_time_s, at_altitude_m and at_sun (got " +
                         (triggers == 0 ? std::string("none") : std::to_string(triggers)) + ")");
  c.when_descending = n.choice("when", "ascending", {"ascending", "descending"}) == "descending";
  // "when" picks the crossing of an altitude; elsewhere it would do nothing, silently.
  if (!c.at_altitude_m && n.has("when"))
    throw InputError(n.at("when"), std::string("applies to at_altitude_m only (this control is ") +
                                       (c.at_time_s ? "at_time_s" : "at_sun") + ")");
  c.delay_s = n.number("delay_s", 0.0);
  c.every = n.flag("every", false);
  for (const char* key : {"delay_s", "every"})
    if (c.at_sun == Control::Sun::none && n.has(key))
      throw InputError(n.at(key), std::string("applies to at_sun only (this control is ") +
                                      (c.at_time_s ? "at_time_s" : "at_altitude_m") + ")");
  if (c.kind == Control::Kind::ballast) {
    // A valve opening without its kind reads as a drop (QA: the message
    // named mass_kg, not the kind left out).
    if (!n.has("kind") && !n.has("mass_kg") && n.has("duration_s"))
      throw InputError(n.at("kind"), "is required for a valve opening (\"kind\": \"valve\"): without it a control "
                                     "is a ballast drop, which needs mass_kg");
    c.mass_kg = n.number("mass_kg");
    c.rate_kgps = n.number("rate_kgps", 0.0);
  } else {
    c.duration_s = n.number("duration_s");
  }
  n.finish();
  return c;
}

// A release range beyond an hour either way is no record's pad.
constexpr double max_release_range_s = 3600.0;

MeasuredFlight read_measured(Node n) {
  MeasuredFlight m;
  m.source = n.text("source", "");
  m.time_s = n.numbers("time_s");
  m.altitude_m = n.numbers("altitude_m");
  m.gas_temperature_K = n.numbers("gas_temperature_K");
  m.film_temperature_K = n.numbers("film_temperature_K");
  m.pressure_Pa = n.numbers("pressure_Pa");
  m.ascent_rate_mps = n.numbers("ascent_rate_mps");
  if (m.time_s.size() != m.altitude_m.size())
    throw InputError(n.at("altitude_m"), "must have one value per time_s (" + std::to_string(m.time_s.size()) +
                                             " times, " + std::to_string(m.altitude_m.size()) + " altitudes)");
  const std::pair<const char*, const std::vector<double>*> optional_columns[] = {
      {"gas_temperature_K", &m.gas_temperature_K}, {"film_temperature_K", &m.film_temperature_K},
      {"pressure_Pa", &m.pressure_Pa}, {"ascent_rate_mps", &m.ascent_rate_mps}};
  for (const auto& [key, values] : optional_columns)
    if (!values->empty() && values->size() != m.time_s.size())
      throw InputError(n.at(key), "must be empty or have one value per time_s");
  // The column that holds the null is named (QA: a null altitude was
  // reported at time_s).
  for (std::size_t i = 0; i < m.time_s.size(); ++i)
    for (const auto& [key, values] : {std::pair{"time_s", &m.time_s}, std::pair{"altitude_m", &m.altitude_m}})
      if (!std::isfinite((*values)[i]))
        throw InputError(n.at(key) + "[" + std::to_string(i) + "]", "must be a number: every time has its altitude");
  for (std::size_t i = 0; i < m.altitude_m.size(); ++i) {
    require_range(n.at("altitude_m") + "[" + std::to_string(i) + "]", m.altitude_m[i], min_measured_altitude_m,
                  max_measured_altitude_m, "m");
    require_range(n.at("time_s") + "[" + std::to_string(i) + "]", m.time_s[i], -2592000.0, 2592000.0, "s");
  }
  for (std::size_t i = 1; i < m.time_s.size(); ++i)
    if (!(m.time_s[i] > m.time_s[i - 1]))
      throw InputError(n.at("time_s") + "[" + std::to_string(i) + "]", "times must increase");
  // The other readings, as the CSV reader takes them (null is a missing one).
  const auto readings = [&](const char* key, const std::vector<double>& values, double lo, double hi, const char* unit) {
    for (std::size_t i = 0; i < values.size(); ++i)
      if (!std::isnan(values[i])) require_range(n.at(key) + "[" + std::to_string(i) + "]", values[i], lo, hi, unit);
  };
  readings("gas_temperature_K", m.gas_temperature_K, min_measured_temperature_K, max_measured_temperature_K, "K");
  readings("film_temperature_K", m.film_temperature_K, min_measured_temperature_K, max_measured_temperature_K, "K");
  readings("ascent_rate_mps", m.ascent_rate_mps, -max_measured_ascent_rate_mps, max_measured_ascent_rate_mps, "m/s");
  for (std::size_t i = 0; i < m.pressure_Pa.size(); ++i)
    if (const double p = m.pressure_Pa[i]; !std::isnan(p) && !(p > 0.0 && p <= max_measured_pressure_Pa))
      throw InputError(n.at("pressure_Pa") + "[" + std::to_string(i) + "]",
                       "must be above 0 Pa and at most " + format_number(max_measured_pressure_Pa) + " Pa (got " +
                           format_number(p) + " Pa)");
  if (n.has("release_range")) {
    // Where the reader's release may lie: around t = 0, within an hour.
    Node r = n.child("release_range");
    ReleaseRange range{r.number("earliest_s"), r.number("latest_s")};
    require_range(r.at("earliest_s"), range.earliest_s, -max_release_range_s, 0.0, "s");
    require_range(r.at("latest_s"), range.latest_s, 0.0, max_release_range_s, "s");
    r.finish();
    m.release_range = range;
  }
  n.finish();
  return m;
}

ordered_json heat_to_json(const HeatTransferOptions& h) {
  ordered_json c = ordered_json::object();
  for (std::size_t i = 0; i < 11; ++i) c[correction_keys[i]] = h.correction[i];
  return {{"gas_absorption", h.gas_absorption},
          {"correction_factors", c},
          {"nusselt_factors",
           {{"gas_film", h.gas_film_nusselt_factor},
            {"film_air_free", h.film_air_free_nusselt_factor},
            {"film_air_forced", h.film_air_forced_nusselt_factor}}},
          {"correlations",
           {{"gas_film", h.gas_film.name}, {"film_air_free", h.film_air_free.name}, {"film_air_forced", h.film_air_forced.name}}},
          {"air_prandtl_number", h.air_prandtl_number},
          {"effective_zero_velocity_mps", h.effective_zero_velocity_mps}};
}

ordered_json drag_to_json(const DragModel& d) {
  switch (d.kind) {
    case DragModel::Kind::constant: return {{"kind", "constant"}, {"drag_coefficient", d.constant_coefficient}};
    case DragModel::Kind::sphere: return {{"kind", "sphere"}};
    case DragModel::Kind::power_sum: {
      ordered_json terms = ordered_json::array();
      for (const DragTerm& t : d.terms)
        terms.push_back({{"coefficient", t.coefficient},
                         {"reynolds_exponent", t.reynolds_exponent},
                         {"froude_exponent", t.froude_exponent},
                         {"fractional_volume_exponent", t.fractional_volume_exponent}});
      ordered_json j = {{"kind", "power_sum"}, {"terms", terms}};
      if (!d.title.empty()) j["title"] = d.title;
      return j;
    }
  }
  return {};
}

}  // namespace

Scenario scenario_from_json(const json& document) {
  Node n(document, "");
  const std::string format = n.text("format", "ascent-scenario");
  if (format != "ascent-scenario")
    throw InputError("format", "must be \"ascent-scenario\" (got " + quoted(format) + ")");
  const double version = n.number("version", scenario_format_version);
  if (version != scenario_format_version)
    throw InputError("version", "this Ascent reads scenario version " + std::to_string(scenario_format_version) +
                                    " (got " + format_number(version) + ")");
  Scenario s;
  s.title = n.text("title", "");
  if (!n.has("balloon")) throw InputError("balloon", "is required");
  read_balloon(n.child("balloon"), s.balloon);
  if (!n.has("load")) throw InputError("load", "is required");
  read_load(n.child("load"), s.load);
  if (!n.has("launch")) throw InputError("launch", "is required (elevation_m, latitude_deg, longitude_deg, and time_utc or the sun's angles)");
  read_launch(n.child("launch"), s.launch);
  if (n.has("atmosphere")) read_atmosphere(n.child("atmosphere"), s.atmosphere);
  s.model = n.has("model") ? read_model(n.child("model")) : calibrated_model();
  if (n.has("controls")) {
    const json& c = n.raw("controls");
    if (!c.is_array()) throw InputError("controls", "must be an array");
    for (std::size_t i = 0; i < c.size(); ++i) s.controls.push_back(read_control(Node(c[i], "controls[" + std::to_string(i) + "]")));
  }
  if (n.has("integration")) {
    Node i = n.child("integration");
    s.integration.relative_tolerance = i.number("relative_tolerance", s.integration.relative_tolerance);
    s.integration.ascent_tolerance_factor =
        i.number("ascent_tolerance_factor", s.integration.ascent_tolerance_factor);
    s.integration.output_interval_s = i.number("output_interval_s", s.integration.output_interval_s);
    s.integration.stop_time_s = i.number("stop_time_s", s.integration.stop_time_s);
    s.integration.stop_altitude_m = i.optional_number("stop_altitude_m");
    // 1e-10 at the tightest: at 1e-12 a fuzzed flight ran 2,000,000 steps in
    // 7.6 s before release (the convergence test and the reference flights use 3e-8 and 1e-10).
    require_range(i.at("relative_tolerance"), s.integration.relative_tolerance, 1e-10, 1e-2);
    require_range(i.at("ascent_tolerance_factor"), s.integration.ascent_tolerance_factor, 1.0, 1000.0);
    require_range(i.at("output_interval_s"), s.integration.output_interval_s, 1e-3, 86400.0, "s");
    require_range(i.at("stop_time_s"), s.integration.stop_time_s, 1.0, max_stop_time_s, "s");
    i.finish();
  }
  if (n.has("inversion")) {
    Node i = n.child("inversion");
    s.inversion.initial_drag_coefficient = i.number("initial_drag_coefficient", s.inversion.initial_drag_coefficient);
    s.inversion.closure_tolerance = i.number("closure_tolerance", s.inversion.closure_tolerance);
    s.inversion.initial_step = i.number("initial_step", s.inversion.initial_step);
    i.finish();
  }
  if (n.has("measured")) s.measured = measured_from_json(n.raw("measured"), "measured");
  n.finish();
  return s;
}

Scenario scenario_from_json_text(const std::string& text) {
  // A key given twice in one object: nlohmann-json keeps the last without a
  // word (payload_mass_kg 800, then 500, flew with 500). Named by its path.
  // Each open object's keys so far (a scenario's objects hold a few dozen);
  // the path is spelled only for the error.
  struct Frame {
    bool object;
    std::vector<std::string> keys;
  };
  std::vector<Frame> frames;
  const auto path_to = [&](const std::string& key) {
    std::string path;
    for (const Frame& f : frames) {
      if (&f == &frames.back()) break;
      path += f.object ? (path.empty() ? "" : ".") + f.keys.back() : "[]";
    }
    return path.empty() ? key : path + "." + key;
  };
  const json::parser_callback_t check = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: frames.push_back({true, {}}); break;
      case json::parse_event_t::array_start: frames.push_back({false, {}}); break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end: frames.pop_back(); break;
      case json::parse_event_t::key: {
        std::vector<std::string>& keys = frames.back().keys;
        const std::string& key = parsed.get_ref<const std::string&>();
        if (std::find(keys.begin(), keys.end(), key) != keys.end())
          throw InputError(path_to(key), "is given twice; the document would keep only the last: keep one");
        keys.push_back(key);
        break;
      }
      case json::parse_event_t::value: break;
    }
    return true;
  };
  json document;
  try {
    document = json::parse(text, check);
  } catch (const json::out_of_range& e) {
    // nlohmann-json reports a number beyond double's range (1E400) this way.
    throw InputError("document", "holds a number beyond the range of a double (about 1.8E308): " +
                                     library_message(e.what()));
  } catch (const json::exception& e) {
    throw InputError("document", "is not valid JSON: " + library_message(e.what()));
  }
  return scenario_from_json(document);
}

ordered_json control_to_json(const Control& c) {
  ordered_json cj = {{"kind", c.kind == Control::Kind::valve ? "valve" : "ballast"}};
  if (c.at_time_s) cj["at_time_s"] = *c.at_time_s;
  if (c.at_altitude_m) {
    cj["at_altitude_m"] = *c.at_altitude_m;
    cj["when"] = c.when_descending ? "descending" : "ascending";
  }
  if (c.at_sun != Control::Sun::none) {
    cj["at_sun"] = c.at_sun == Control::Sun::sunset ? "sunset" : "sunrise";
    if (c.every) cj["every"] = true;
    cj["delay_s"] = c.delay_s;
  }
  if (c.kind == Control::Kind::ballast) {
    cj["mass_kg"] = c.mass_kg;
    cj["rate_kgps"] = c.rate_kgps;
  } else {
    cj["duration_s"] = c.duration_s;
  }
  return cj;
}

ordered_json scenario_to_json(const Scenario& s) {
  ordered_json j;
  j["format"] = "ascent-scenario";
  j["version"] = scenario_format_version;
  j["title"] = s.title;
  const BalloonSpec& b = s.balloon;
  j["balloon"] = {{"max_volume_m3", b.max_volume_m3},     {"gore_length_m", b.gore_length_m},
                  {"design_sigma", b.design_sigma},       {"cap_length_m", b.cap_length_m},
                  {"cap_thickness_m", b.cap_thickness_m}, {"film_thickness_m", b.film_thickness_m},
                  {"balloon_mass_kg", b.balloon_mass_kg}, {"duct_area_m2", b.duct_area_m2}};
  j["load"] = {{"payload_mass_kg", s.load.payload_mass_kg},
               {"ballast_mass_kg", s.load.ballast_mass_kg},
               {"free_lift_fraction", s.load.free_lift_fraction},
               {"ballast_rate_kgps", s.load.ballast_rate_kgps}};
  const LaunchSpec& l = s.launch;
  ordered_json launch = {{"site", l.site},
                 {"elevation_m", l.elevation_m},
                 {"latitude_deg", l.latitude_deg},
                 {"longitude_deg", l.longitude_deg},
                 {"ground_wind_mps", l.ground_wind_mps},
                 {"stabilization_s", l.stabilization_s}};
  if (l.pressure_Pa) launch["pressure_Pa"] = *l.pressure_Pa;
  if (l.time_utc) {
    launch["time_utc"] = *l.time_utc;
  } else {
    launch["greenwich_hour_angle_deg"] = l.greenwich_hour_angle_deg;
    launch["declination_deg"] = l.declination_deg;
  }
  j["launch"] = launch;
  const AtmosphereSpec& a = s.atmosphere;
  if (a.kind == AtmosphereSpec::Kind::us_standard_1962) {
    j["atmosphere"] = {{"kind", "us_standard_1962"},
                       {"tropopause", a.tropopause == TropopauseRule::wmo ? "wmo" : "first_warming"}};
  } else {
    ordered_json levels = ordered_json::array();
    for (const SoundingLevel& lv : a.levels) levels.push_back({lv.geopotential_altitude_m, lv.temperature_K});
    j["atmosphere"] = {{"kind", "sounding"},
                       {"levels", levels},
                       {"tropopause", a.tropopause == TropopauseRule::wmo ? "wmo" : "first_warming"}};
    if (a.first_level_pressure_Pa) j["atmosphere"]["first_level_pressure_Pa"] = *a.first_level_pressure_Pa;
    if (!a.source.empty()) j["atmosphere"]["source"] = a.source;
  }
  const ModelSpec& m = s.model;
  const FilmProperties& f = m.film;
  j["model"] = {
      {"preset", m.preset.empty() ? "calibrated_carlson_horn" : m.preset},
      {"gas",
       {{"viscosity_coefficient", m.gas.viscosity_coefficient},
        {"viscosity_exponent", m.gas.viscosity_exponent},
        {"conductivity_factor_JpkgK", m.gas.conductivity_factor_JpkgK},
        {"cv_JpkgK", m.gas.cv_JpkgK},
        {"gas_constant_JpkgK", m.gas.gas_constant_JpkgK},
        {"prandtl_number", m.gas.prandtl_number}}},
      {"film",
       {{"specific_heat_JpkgK", f.specific_heat_JpkgK},
        {"density_kgpm3", f.density_kgpm3},
        {"solar_absorptivity", f.solar_absorptivity},
        {"solar_reflectivity", f.solar_reflectivity},
        {"solar_transmissivity", f.solar_transmissivity},
        {"ir_absorptivity", f.ir_absorptivity},
        {"ir_emissivity", f.ir_emissivity},
        {"ir_reflectivity", f.ir_reflectivity},
        {"ir_transmissivity", f.ir_transmissivity},
        {"gas_solar_absorptivity", f.gas_solar_absorptivity}}},
      {"heat_transfer", heat_to_json(m.heat)},
      {"drag", drag_to_json(m.drag)},
      {"added_mass_coefficient", m.added_mass_coefficient},
      {"solar_radiation_factor", m.solar_radiation_factor},
      {"readings",
       {{"venting_energy", m.readings.venting_heats_gas ? "seed" : "open_system"},
        {"reflected_solar_at_night", m.readings.reflected_solar_at_night ? "seed" : "zero"},
        {"gas_emissivity", m.heat.seed_gas_emissivity ? "seed" : "consistent"},
        {"air_mass_reference", m.readings.air_mass_from_launch_site ? "launch_site" : "sea_level"},
        {"hydrostatics", m.readings.seed_hydrostatics ? "seed" : "consistent"}}}};
  if (!m.effects.empty()) {
    ordered_json effects = ordered_json::array();
    for (const AppliedEffect& e : m.effects) effects.push_back({{"id", e.id}, {"params", e.params}});
    j["model"]["effects"] = effects;
  }
  ordered_json controls = ordered_json::array();
  for (const Control& c : s.controls) controls.push_back(control_to_json(c));
  j["controls"] = controls;
  j["integration"] = {{"relative_tolerance", s.integration.relative_tolerance},
                      {"ascent_tolerance_factor", s.integration.ascent_tolerance_factor},
                      {"output_interval_s", s.integration.output_interval_s},
                      {"stop_time_s", s.integration.stop_time_s}};
  if (s.integration.stop_altitude_m) j["integration"]["stop_altitude_m"] = *s.integration.stop_altitude_m;
  j["inversion"] = {{"initial_drag_coefficient", s.inversion.initial_drag_coefficient},
                    {"closure_tolerance", s.inversion.closure_tolerance},
                    {"initial_step", s.inversion.initial_step}};
  if (s.measured) j["measured"] = measured_to_json(*s.measured);
  return j;
}

MeasuredFlight measured_from_json(const json& block, const std::string& path) {
  return read_measured(Node(block, path));
}

ordered_json measured_to_json(const MeasuredFlight& mf) {
  ordered_json mj = {{"source", mf.source}, {"time_s", mf.time_s}, {"altitude_m", mf.altitude_m}};
  if (!mf.gas_temperature_K.empty()) mj["gas_temperature_K"] = mf.gas_temperature_K;
  if (!mf.film_temperature_K.empty()) mj["film_temperature_K"] = mf.film_temperature_K;
  if (!mf.pressure_Pa.empty()) mj["pressure_Pa"] = mf.pressure_Pa;
  if (!mf.ascent_rate_mps.empty()) mj["ascent_rate_mps"] = mf.ascent_rate_mps;
  if (mf.release_range)
    mj["release_range"] = {{"earliest_s", mf.release_range->earliest_s}, {"latest_s", mf.release_range->latest_s}};
  return mj;
}

Scenario read_scenario_text(const std::string& text, const std::string& name) {
  check_text(text, name);
  const std::size_t start = text.rfind(utf8_bom, 0) == 0 ? utf8_bom.size() : 0;
  const std::size_t first = text.find_first_not_of(" \t\r\n", start);
  // JSON starts with an object; an array (or a stray "[") is JSON too, and is told it is not one.
  if (first != std::string::npos && (text[first] == '{' || text[first] == '[')) {
    try {
      Scenario s = scenario_from_json_text(text);  // nlohmann-json skips the mark itself
      // A drag found in flight to sum below zero is named at this file too.
      if (s.model.drag.source.empty()) s.model.drag.source = name + ": model.drag.terms";
      return s;
    } catch (const InputError& e) {
      throw e.at_file(name);
    }
  }
  // An empty file named as JSON is an empty document, not an empty deck
  // (QA: "x.json: is empty (expected a title line)").
  const bool json_name = name.size() >= 5 && std::equal(name.end() - 5, name.end(), ".json", [](char a, char b) {
                           return std::tolower(static_cast<unsigned char>(a)) == b;
                         });
  if (first == std::string::npos && json_name)
    throw InputError(name, "is empty (expected a scenario JSON document; `ascent example default --to FILE` writes one)");
  std::istringstream deck(text);
  try {
    return read_fly(deck, name);
  } catch (const InputError&) {
    // QA: a Wyoming sounding given as FILE was told "value 1 SIG (balloon
    // shape factor sigma): expected a decimal number".
    if (const std::string kind = sounding_format(text); !kind.empty())
      throw InputError(name, "is a sounding (" + kind +
                                 "), not a scenario or a .FLY deck: a scenario takes it as atmosphere.levels "
                                 "(geopotential_altitude_m and temperature_K of each level) with "
                                 "atmosphere.first_level_pressure_Pa; the page's sounding slot reads this file itself");
    if (const std::string header = csv_header(text); !header.empty()) {
      std::string lower = header;
      for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      const bool has_time = lower.find("time") != std::string::npos || lower.find("date") != std::string::npos;
      const bool has_temperature = lower.find("temp") != std::string::npos;
      const std::string what = "is a CSV table (" + quoted(header) + "), not a scenario or a .FLY deck: ";
      // QA: a flight log given as FILE was told "CLEN: cap length, ft must be at most 0.7 GL".
      if (has_time)
        throw InputError(name, what + "a measured flight is given with --measured " + name +
                                   " (FILE is the scenario or deck it is compared with), or in the page's measured slot");
      if (has_temperature)
        throw InputError(name, what + "a sounding is given to a scenario as atmosphere.levels "
                                      "(geopotential_altitude_m and temperature_K of each level); the page's "
                                      "sounding slot reads this file itself");
      throw InputError(name, what + "FILE is a scenario JSON document (`ascent example default --to FILE` writes one) "
                                    "or a .FLY deck");
    }
    throw;
  }
}

// The header row of a CSV table: the first line that is not blank or a
// comment ('#'), when it has two or more cells, none of them a number, and
// the next two such lines (or the one there is) have as many cells. A deck's
// title may hold commas, but the lines after it hold one value each.
// Empty when the text is no such table.
std::string csv_header(const std::string& text) {
  std::istringstream in(text.substr(0, 65536));
  std::vector<std::string> lines;
  for (std::string line; lines.size() < 3 && std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    lines.push_back(line);
  }
  if (lines.size() < 2) return "";
  const char separator = lines[0].find(',') != std::string::npos   ? ','
                         : lines[0].find('\t') != std::string::npos ? '\t'
                         : lines[0].find(';') != std::string::npos  ? ';'
                                                                    : '\0';
  if (separator == '\0') return "";
  const auto cells = [&](const std::string& line) {
    std::vector<std::string> out;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, separator);) out.push_back(cell);
    if (!line.empty() && line.back() == separator) out.emplace_back();
    return out;
  };
  const std::vector<std::string> header = cells(lines[0]);
  if (header.size() < 2) return "";
  for (std::size_t i = 1; i < lines.size(); ++i)
    if (cells(lines[i]).size() != header.size()) return "";
  for (std::string cell : header) {
    cell.erase(0, cell.find_first_not_of(" \t\""));
    cell.erase(cell.find_last_not_of(" \t\"") + 1);
    double v = 0.0;
    if (cell.empty() || parse_decimal(cell, v)) return "";
  }
  return lines[0];
}

std::string sounding_format(const std::string& text) {
  std::string head = text.substr(0, 4096);
  for (char& c : head) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (head.find("%RAW%") != std::string::npos) return "SHARPpy";
  if (head.find("LINTYP") != std::string::npos) return "RAOB";
  if (head.find("PRES") != std::string::npos && head.find("HGHT") != std::string::npos) return "University of Wyoming";
  if (head.find("PRESSURE_HPA") != std::string::npos && head.find("GEOPOTENTIAL HEIGHT") != std::string::npos)
    return "University of Wyoming CSV";
  // IGRA2: "#USM00070026 2010 06 01 00 2303 ..." (an 11-character station id, then the year).
  if (head.size() > 17 && head[0] == '#' && std::isalpha(static_cast<unsigned char>(head[1])) && head[12] == ' ' &&
      std::isdigit(static_cast<unsigned char>(head[13])) && std::isdigit(static_cast<unsigned char>(head[16])))
    return "IGRA2";
  return "";
}

Scenario read_scenario_file(const std::string& path) {
  return read_scenario_text(read_text_file(path), path);
}

}  // namespace ascent
