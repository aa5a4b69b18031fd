#include "ascent/deck_io.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <istream>
#include <optional>
#include <ostream>
#include <sstream>
#include <string_view>

#include "ascent/atmosphere.hpp"
#include "ascent/error.hpp"
#include "ascent/flight_data.hpp"
#include "ascent/sun.hpp"
#include "ascent/text_file.hpp"
#include "ascent/units.hpp"

namespace ascent {

namespace {

// A real constant as Fortran list-directed input reads it (FROUDE's
// READ(3,*), as gfortran does): a sign, digits with at most one point (at
// least one digit), then optionally an exponent, a letter E, D or Q and a
// sign, or the sign alone ("5.142+06" is 5.142E+06), and its digits. Finite
// only: gfortran's "inf" and "nan" are refused, as is "1.5e" or "1.5+";
// `overflow` says a number's form was refused as beyond a double (1.0E+999).
bool parse_fortran_real(const std::string& text, double& out, bool& overflow) {
  const auto digit = [](char c) { return c >= '0' && c <= '9'; };
  const auto sign = [](char c) { return c == '+' || c == '-'; };
  std::string c;  // the same in C's form, for parse_decimal
  std::size_t i = 0;
  if (i < text.size() && sign(text[i])) c += text[i++];
  bool any_digit = false, point = false;
  for (; i < text.size() && (digit(text[i]) || (text[i] == '.' && !point)); ++i) {
    any_digit = any_digit || digit(text[i]);
    point = point || text[i] == '.';
    c += text[i];
  }
  if (!any_digit) return false;
  if (i < text.size()) {
    if (std::string_view("eEdDqQ").find(text[i]) != std::string_view::npos) ++i;
    else if (!sign(text[i])) return false;
    c += 'e';
    if (i < text.size() && sign(text[i])) c += text[i++];
    const std::size_t first = i;
    while (i < text.size() && digit(text[i])) c += text[i++];
    if (i == first || i != text.size()) return false;
  }
  // The form is a number's: parse_decimal refuses it only beyond a double.
  overflow = !parse_decimal(c, out);
  return !overflow;
}

// Fortran list-directed input, as FROUDE's READ(3,*) of each record reads
// it (gfortran's rules): a READ starts at the next record and takes its
// items from it and the records after it (blank records are skipped), then
// skips the rest of its last record (a comment). Values are separated by
// blanks or a comma; r*c is r copies of c; a null value (r*, a comma after a
// comma or first in the READ's first record) leaves its item unchanged, as
// does a slash for every item left. Lines may end in LF, CR LF or CR alone
// (an old Mac's); the text must be UTF-8 or ASCII.
class RecordReader {
 public:
  RecordReader(std::istream& in, std::string name) : name_(std::move(name)) {
    std::stringstream whole;
    whole << in.rdbuf();
    std::string text = whole.str();
    check_text(text, name_);
    in_.str(lf_line_endings(std::move(text)));
  }

  std::string title() {
    std::string line;
    if (!next_line(line)) throw InputError(name_, "is empty (expected a title line)");
    return line;
  }

  // The n numbers of a READ whose items FROUDE (or FINDCD, `program`) sets
  // nowhere before it: a null value, which would leave one undefined, is refused.
  std::vector<double> values(std::size_t n, const std::string& what, const char* program = "FROUDE") {
    return numbers(read(n, what), what, program);
  }

  double value(const std::string& what) { return values(1, what)[0]; }
  // One INTEGER item, as FROUDE's READ(3,*) of one reads it: digits after a
  // sign at most (QA: JSEG "3." or "3E0" flew here, where gfortran stops
  // with "Bad integer").
  double integer(const std::string& what) {
    const std::vector<Item> items = read(1, what);
    const double v = numbers(items, what, "FROUDE")[0];
    const std::string& form = items[0].form;
    const std::size_t digits = !form.empty() && (form[0] == '+' || form[0] == '-') ? 1 : 0;
    if (form.size() == digits || form.find_first_not_of("0123456789", digits) != std::string::npos)
      throw InputError(at(items[0].line), what + ": expected an integer, as FROUDE reads it, found " + quoted(form));
    return v;
  }
  // A READ of one item FROUDE's DATA statement sets first (.GAF, .CMV): a null value keeps `data`.
  // The value kept is noted (`kept`), at its line: FROUDE says nothing of it.
  double value_or(double data, const std::string& what) {
    const Item item = read(1, what)[0];
    if (item.value) return *item.value;
    kept_.push_back(at(item.line) + ": " + what + " is a null value (" + item.null_form + "): FROUDE keeps its DATA value " +
                    format_number(data));
    return data;
  }
  // The notes of the null values value_or kept.
  const std::vector<std::string>& kept() const { return kept_; }
  int line() const { return line_; }
  const std::string& name() const { return name_; }

 private:
  // An item of a READ: its value, or none for a null value, with the form
  // that gave the null ("'/'", "','", "'2*'") and its line.
  struct Item {
    std::optional<double> value;
    std::string null_form;
    int line = 0;
    std::string form;  // the constant as written, for an INTEGER's READ
  };

  // The numbers of a READ's items; a null value is refused, naming its line.
  std::vector<double> numbers(const std::vector<Item>& items, const std::string& what, const char* program) const {
    std::vector<double> out;
    for (std::size_t k = 0; k < items.size(); ++k) {
      if (!items[k].value)
        throw InputError(at(items[k].line), what + (items.size() > 1 ? ", value " + std::to_string(k + 1) : "") +
                                                ": a null value (" + items[k].null_form + ") leaves it undefined in " +
                                                program + "; give a number");
      out.push_back(*items[k].value);
    }
    return out;
  }

  // One list-directed READ of n items (Fortran list-directed input, as FROUDE's READ(3,*)).
  std::vector<Item> read(std::size_t n, const std::string& what) {
    static constexpr const char* blanks = " \t\v\f";
    static constexpr const char* separators = " \t\v\f,/";
    std::vector<Item> out;
    enum class After { start, value, comma } after = After::start;
    for (bool first_record = true; out.size() < n; first_record = false) {
      std::string line;
      if (!next_line(line)) throw InputError(at(line_), "file ends before " + what);
      for (std::size_t i = line.find_first_not_of(blanks); i != std::string::npos && out.size() < n;
           i = line.find_first_not_of(blanks, i)) {
        if (line[i] == '/') {
          out.resize(n, Item{std::nullopt, "'/'", line_, ""});
          break;
        }
        if (line[i] == ',') {
          // A comma after a value, or first in a later record, only separates.
          if (after == After::comma || (after == After::start && first_record))
            out.push_back(Item{std::nullopt, "','", line_, ""});
          after = After::comma;
          ++i;
          continue;
        }
        const std::size_t end = line.find_first_of(separators, i);
        add(line.substr(i, end - i), what, n, out);  // to the line's end if end is npos
        after = After::value;
        i = end;
      }
    }
    return out;
  }

  // A value of a READ, c, r*c (r copies of c) or r* (r null values), added
  // to `out` up to n items (Fortran list-directed input, as FROUDE's READ(3,*)).
  void add(const std::string& token, const std::string& what, std::size_t n, std::vector<Item>& out) {
    const auto refuse = [&](const std::string& why) {
      throw InputError(at(line_), what + ": expected a decimal number, found " + quoted(token) + why);
    };
    std::size_t copies = 1;
    std::string constant = token;
    if (const std::size_t star = token.find('*'); star != std::string::npos) {
      const std::string r = token.substr(0, star);
      if (r.empty() || r.find_first_not_of("0123456789") != std::string::npos) refuse("");
      const std::size_t first = r.find_first_not_of('0');
      const std::size_t repeat = first == std::string::npos ? 0
                                 : r.size() - first > 9     ? 1000000000  // past gfortran's limit either way
                                                            : std::stoul(r.substr(first));
      if (repeat == 0) refuse(" (a repeat count r* must be at least 1)");
      if (repeat > 200000000) refuse(" (a repeat count r* must be at most 200000000)");  // gfortran's MAX_REPEAT
      copies = repeat;
      constant = token.substr(star + 1);
    }
    std::optional<double> v;
    if (!constant.empty()) {
      double parsed = 0.0;
      bool overflow = false;
      if (!parse_fortran_real(constant, parsed, overflow)) refuse(overflow ? " (beyond what a number can hold)" : "");
      v = parsed;
    }
    out.resize(std::min(n, out.size() + copies), Item{v, v ? "" : "'" + shortened(token) + "'", line_, constant});
  }

  // "name:line", where a message names the file.
  std::string at(int line) const { return name_ + ":" + std::to_string(line); }

  // The next line, without the byte-order mark in front of the first.
  bool next_line(std::string& line) {
    if (!std::getline(in_, line)) return false;
    if (line_++ == 0 && line.rfind(utf8_bom, 0) == 0) line.erase(0, utf8_bom.size());
    return true;
  }

  std::istringstream in_;
  std::string name_;
  int line_ = 0;
  std::vector<std::string> kept_;
};

std::istringstream open_or_throw(const std::string& path) { return std::istringstream(read_text_file(path)); }

void print(std::ostream& out, double v, const char* comment) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%-18.10E ", v);
  out << buffer << comment << '\n';
}

// A model's .GAF values, in the file's order and units: ALF BET GAM CV CF WOW AYV RYV TYV AYR EYR RYR TYR AYRG.
std::array<double, 14> gaf_values(const ModelSpec& m) {
  const double bet = m.gas.viscosity_exponent;
  return {m.gas.viscosity_coefficient / units::Pa_s_per_lbm_ft_s / std::pow(1.8, bet),
          bet,
          m.gas.conductivity_factor_JpkgK / units::Jpkg_K_per_ft_R,
          m.gas.cv_JpkgK / units::Jpkg_K_per_ft_R,
          m.film.specific_heat_JpkgK / units::Jpkg_K_per_ft_R,
          m.film.density_kgpm3 * units::m_per_mil * units::m2_per_ft2 / units::kg_per_lb,
          m.film.solar_absorptivity,
          m.film.solar_reflectivity,
          m.film.solar_transmissivity,
          m.film.ir_absorptivity,
          m.film.ir_emissivity,
          m.film.ir_reflectivity,
          m.film.ir_transmissivity,
          m.film.gas_solar_absorptivity};
}

// A model's .CMV values, in the file's order and units: CQ1..CQ11, GN1, GN2, GN3, CM, VL.
std::array<double, 16> cmv_values(const ModelSpec& m) {
  std::array<double, 16> x{};
  std::copy(m.heat.correction.begin(), m.heat.correction.end(), x.begin());
  x[11] = m.heat.gas_film_nusselt_factor;
  x[12] = m.heat.film_air_free_nusselt_factor;
  x[13] = m.heat.film_air_forced_nusselt_factor;
  x[14] = m.added_mass_coefficient;
  x[15] = m.heat.effective_zero_velocity_mps / units::m_per_ft;
  return x;
}

// A .GAF's or .CMV's values after its title, one a line.
template <std::size_t N>
void write_values(std::ostream& out, const std::array<double, N>& values) {
  char buffer[32];
  for (double v : values) {
    std::snprintf(buffer, sizeof buffer, "%.8E\n", v);
    out << buffer;
  }
}

}  // namespace

Scenario read_fly(std::istream& in, const std::string& name) {
  RecordReader r(in, name);
  Scenario s;
  s.title = r.title();
  struct Field {
    const char* id;
    const char* meaning;
  };
  static const Field fields[28] = {
      {"SIG", "balloon shape factor sigma"},     {"GL", "gore length, ft"},
      {"CLEN", "cap length, ft"},                {"AD", "total duct area, ft2"},
      {"VTM", "maximum volume, ft3"},            {"THK", "film thickness, mil"},
      {"TCP", "cap thickness, mil"},             {"WB", "balloon weight, lb"},
      {"WP", "payload weight, lb"},              {"WT", "ballast weight, lb"},
      {"FL", "fractional free lift"},            {"DBB", "ballast flow rate, lb/min"},
      {"SPD", "ground wind, knots"},             {"PO", "launch-site pressure, mb"},
      {"CD", "estimated drag coefficient"},      {"ERR", "altitude closure tolerance"},
      {"DU3", "unused"},                         {"DCD", "drag coefficient adjustment"},
      {"DU5", "unused"},                         {"AGAS", "gas absorption 0/1"},
      {"ELL", "launch elevation, ft"},           {"GH", "Greenwich hour angle, deg"},
      {"XD", "declination, deg"},                {"XG", "longitude (west positive), deg"},
      {"XL", "latitude, deg"},                   {"TS", "stabilisation time, s"},
      {"XIN", "number of sounding levels"},      {"XINN", "number of flight points"},
  };
  double x[28];
  int line_of[28];
  for (int i = 0; i < 28; ++i) {
    x[i] = r.value(std::string("value ") + std::to_string(i + 1) + " " + fields[i].id + " (" + fields[i].meaning + ")");
    line_of[i] = r.line();
  }
  const auto where = [&](int i) { return name + ":" + std::to_string(line_of[i]) + " " + fields[i].id; };
  const auto check = [&](int i, double lo, double hi) {
    if (!(x[i] >= lo && x[i] <= hi))
      throw InputError(where(i), std::string(fields[i].meaning) + " must be between " + format_number(lo) + " and " +
                                     format_number(hi) + " (got " + format_number(x[i]) + ")");
  };
  // SIG as UPSON's fits take it, CLEN as the envelope takes it (at most
  // 0.7 GL) and PO from a launch site's lowest, 300 mb (the model takes the
  // site's pressure from 30 kPa): a deck's value that passed here was
  // refused later by its scenario field, in SI, with no line (QA).
  check(0, 0.0, 1.25);
  check(1, 3.0, 3000.0);
  check(2, 0.0, 2000.0);
  if (x[2] > 0.7 * x[1])
    throw InputError(where(2), std::string(fields[2].meaning) + " must be at most 0.7 GL, " + format_number(0.7 * x[1]) +
                                   " ft for GL " + format_number(x[1]) + " ft (got " + format_number(x[2]) + ")");
  check(3, 0.0, 10000.0);
  check(4, 100.0, 2e8);
  // The scenario's own limits (envelope.cpp, dynamics.cpp), in the deck's units.
  // Rounded inwards, so that a value at a printed limit is within both.
  check(5, 0.0, 39.37);  // 1 mm
  check(6, 0.0, 39.37);
  check(7, 0.01, 40000.0);
  check(8, 0.01, 100000.0);
  check(9, 0.0, 100000.0);
  check(10, -0.5, 3.0);
  check(11, 0.0, 132277.0);  // 1000 kg/s
  check(12, 0.0, 116.6);     // 60 m/s
  check(13, 300.0, 1100.0);
  check(19, 0.0, 1.0);
  check(20, -1500.0, 20000.0);
  check(21, -720.0, 720.0);
  check(22, -23.5, 23.5);
  check(23, -360.0, 360.0);
  check(24, -90.0, 90.0);
  check(25, 0.0, 86400.0);
  check(26, 2.0, 30.0);
  check(27, 0.0, 100000.0);
  // Counts (QA: XIN 2.5 flew on 2 levels, 29.5 dropped the 30th, without a word).
  for (const int i : {26, 27})
    if (x[i] != std::floor(x[i]))
      throw InputError(where(i), std::string(fields[i].meaning) + " must be a whole number (got " + format_number(x[i]) + ")");

  s.balloon.design_sigma = x[0];
  s.balloon.gore_length_m = x[1] * units::m_per_ft;
  s.balloon.cap_length_m = x[2] * units::m_per_ft;
  s.balloon.duct_area_m2 = x[3] * units::m2_per_ft2;
  s.balloon.max_volume_m3 = x[4] * units::m3_per_ft3;
  s.balloon.film_thickness_m = x[5] * units::m_per_mil;
  s.balloon.cap_thickness_m = x[6] * units::m_per_mil;
  s.balloon.balloon_mass_kg = x[7] * units::kg_per_lb;
  s.load.payload_mass_kg = x[8] * units::kg_per_lb;
  s.load.ballast_mass_kg = x[9] * units::kg_per_lb;
  s.load.free_lift_fraction = x[10];
  s.load.ballast_rate_kgps = x[11] * units::kg_per_lb / 60.0;
  s.launch.ground_wind_mps = x[12] * units::mps_per_knot;
  s.inversion.initial_drag_coefficient = x[14];
  s.inversion.closure_tolerance = x[15];
  s.inversion.initial_step = x[17];
  s.launch.elevation_m = x[20] * units::m_per_ft;
  s.launch.greenwich_hour_angle_deg = x[21];
  s.launch.declination_deg = x[22];
  s.launch.longitude_deg = -x[23];
  s.launch.latitude_deg = x[24];
  s.launch.stabilization_s = x[25];
  s.launch.site = s.title;
  // Where each field came from, for the messages of the checks that involve
  // several (the free lift against VTM): "deck.fly:12 FL (fractional free lift) = 0.1".
  static const std::pair<int, const char*> origins[] = {
      {0, "balloon.design_sigma"},    {1, "balloon.gore_length_m"},     {2, "balloon.cap_length_m"},
      {3, "balloon.duct_area_m2"},    {4, "balloon.max_volume_m3"},     {5, "balloon.film_thickness_m"},
      {6, "balloon.cap_thickness_m"}, {7, "balloon.balloon_mass_kg"},   {8, "load.payload_mass_kg"},
      {9, "load.ballast_mass_kg"},    {10, "load.free_lift_fraction"},  {11, "load.ballast_rate_kgps"},
      {12, "launch.ground_wind_mps"}, {13, "atmosphere.first_level_pressure_Pa"}, {20, "launch.elevation_m"},
      {21, "launch.greenwich_hour_angle_deg"}, {22, "launch.declination_deg"}, {23, "launch.longitude_deg"},
      {24, "launch.latitude_deg"},    {25, "launch.stabilization_s"}};
  for (const auto& [i, field] : origins)
    s.field_origins[field] = where(i) + " (" + fields[i].meaning + ") = " + format_number(x[i]);

  s.model = seed_1985_model();
  s.model.heat.gas_absorption = x[19] != 0.0;
  // A deck carries no drag model; FROUDE reads one from a .RFV. Without one
  // the flight uses DATAFORM's suggested estimate.
  s.model.drag = DragModel::constant(0.8);

  // FROUDE reads all 30 levels and takes XIN only as the layer VIRON's
  // search starts from (IN=INT(XIN); LL1=IN): so does the flight, whatever
  // XIN says (QA: XIN 11 before 30 real levels flew on 11, up to 11 gkm,
  // 1.2 km under the oracle's flight at 3 h). DATAFORM writes the levels
  // past a shorter sounding as 0.000 0.000, which FROUDE cannot fly (its
  // altitudes fall to zero): those are left out, and the flight uses XIN's.
  const int xin = static_cast<int>(x[26]);
  s.atmosphere.kind = AtmosphereSpec::Kind::sounding;
  s.atmosphere.tropopause = TropopauseRule::first_warming;
  s.atmosphere.first_level_pressure_Pa = x[13] * units::Pa_per_mb;
  s.atmosphere.source = name + " (30-level sounding)";
  std::vector<std::vector<double>> raw;
  std::vector<int> raw_line;
  for (int i = 0; i < 30; ++i) {
    raw.push_back(r.values(2, "sounding level " + std::to_string(i + 1) + " (geopotential km, K)"));
    raw_line.push_back(r.line());
  }
  const bool padded = std::all_of(raw.begin() + xin, raw.end(), [](const std::vector<double>& level) {
    return level[0] == 0.0 && level[1] == 0.0;
  });
  const int levels_used = padded ? xin : 30;
  if (padded && xin < 30) s.atmosphere.source = name + " (" + std::to_string(xin) + "-level sounding, XIN)";
  for (int i = 0; i < levels_used; ++i) {
    const std::vector<double>& level = raw[static_cast<std::size_t>(i)];
    const std::string at = name + ":" + std::to_string(raw_line[static_cast<std::size_t>(i)]);
    // Past XIN, with real levels after it: say why this level is read at all.
    const std::string past_xin = i >= xin ? " (a level past XIN = " + format_number(x[26]) +
                                                ": the deck's 30 levels are all read, as FROUDE reads them, unless "
                                                "all past XIN are 0.000 0.000)"
                                          : "";
    if (!(level[1] > 100.0 && level[1] < 400.0))
      throw InputError(at, "sounding temperature must be between 100 and 400 K (got " + format_number(level[1]) + ")" + past_xin);
    if (!(level[0] >= -5.0 && level[0] <= 120.0))
      throw InputError(at, "sounding altitude must be between -5 and 120 geopotential km (got " + format_number(level[0]) +
                               ")" + past_xin);
    if (!s.atmosphere.levels.empty() && !(level[0] * 1000.0 > s.atmosphere.levels.back().geopotential_altitude_m))
      throw InputError(at, "sounding altitudes must increase (got " + format_number(level[0]) + " gkm after " +
                               format_number(s.atmosphere.levels.back().geopotential_altitude_m / 1000.0) + ")" + past_xin);
    s.atmosphere.levels.push_back({level[0] * 1000.0, level[1]});
  }
  if (!padded && xin < 30)
    s.import_notes.push_back(where(26) + " = " + format_number(x[26]) +
                             ": the flight reads all 30 sounding levels, as FROUDE does, which takes XIN only as "
                             "the layer its search starts from (levels past XIN that are DATAFORM's 0.000 0.000 "
                             "padding are left out)");
  const int points = static_cast<int>(x[27]);
  if (points > 0) {
    MeasuredFlight m;
    m.source = name;
    for (int i = 0; i < points; ++i) {
      const std::vector<double> p = r.values(2, "flight point " + std::to_string(i + 1) + " (time s, altitude ft)", "FINDCD");
      if (!m.time_s.empty() && !(p[0] >= m.time_s.back()))
        throw InputError(name + ":" + std::to_string(r.line()),
                         "flight point times must not decrease (got " + format_number(p[0]) + " s after " +
                             format_number(m.time_s.back()) + " s)");
      const double altitude_m = p[1] * units::m_per_ft;
      if (!(altitude_m >= min_measured_altitude_m && altitude_m <= max_measured_altitude_m))
        throw InputError(name + ":" + std::to_string(r.line()),
                         "flight point " + std::to_string(i + 1) + ": altitude " + format_number(p[1]) +
                             " ft is outside " + format_number(min_measured_altitude_m / units::m_per_ft) + " to " +
                             format_number(max_measured_altitude_m / units::m_per_ft) + " ft (-1 to 100 km)");
      if (!(p[0] >= -86400.0 && p[0] <= 30.0 * 86400.0))
        throw InputError(name + ":" + std::to_string(r.line()),
                         "flight point " + std::to_string(i + 1) + ": time " + format_number(p[0]) +
                             " s is outside -86400 to 2592000 s (a day before release to 30 days after)");
      m.time_s.push_back(p[0]);
      m.altitude_m.push_back(altitude_m);
    }
    s.measured = std::move(m);
  }
  s.integration.stop_time_s = 10800.0;
  return s;
}

Scenario read_fly_file(const std::string& path) {
  std::istringstream in = open_or_throw(path);
  return read_fly(in, path);
}

void write_fly(std::ostream& out, const Scenario& s) {
  // Sounding: the scenario's levels, or DATAFORM's standard table above the launch site.
  std::vector<SoundingLevel> levels = s.atmosphere.levels;
  double first_pressure = s.atmosphere.first_level_pressure_Pa.value_or(0.0);
  if (s.atmosphere.kind == AtmosphereSpec::Kind::us_standard_1962 || s.launch.pressure_Pa) {
    Atmosphere a = s.atmosphere.kind == AtmosphereSpec::Kind::us_standard_1962
                       ? Atmosphere::us_standard_1962()
                       : Atmosphere(levels, levels.front().geopotential_altitude_m,
                                    first_pressure > 0 ? first_pressure : 101325.0, s.atmosphere.tropopause);
    if (s.launch.pressure_Pa)
      a = a.with_reference_pressure(geopotential_from_geometric(s.launch.elevation_m), *s.launch.pressure_Pa);
    const double h0 = geopotential_from_geometric(s.launch.elevation_m);
    std::vector<SoundingLevel> source = s.atmosphere.kind == AtmosphereSpec::Kind::us_standard_1962
                                            ? std::vector<SoundingLevel>{}
                                            : levels;
    if (source.empty())
      for (double km : {2., 3., 4., 5., 6., 7., 8., 9., 10., 11., 13., 15., 17., 20., 22., 24., 26., 28., 30., 32., 35.,
                        38., 41., 44., 47., 52., 61., 79., 88.743})
        source.push_back({km * 1000.0, 0.0});
    levels.clear();
    levels.push_back({h0, a.temperature_at_geopotential(h0)});
    for (const SoundingLevel& l : source)
      if (l.geopotential_altitude_m > h0 + 1.0 && levels.size() < 30)
        levels.push_back({l.geopotential_altitude_m, a.temperature_at_geopotential(l.geopotential_altitude_m)});
    first_pressure = a.pressure_at_geopotential(h0);
  }
  if (levels.size() > 30)
    throw InputError("atmosphere.levels", "a .FLY deck holds at most 30 levels (got " + std::to_string(levels.size()) +
                                              "); thin the sounding first");
  double gh = s.launch.greenwich_hour_angle_deg;
  double dec = s.launch.declination_deg;
  if (s.launch.time_utc) {
    const SunAngles a = sun_angles_at(unix_seconds_from_iso8601(*s.launch.time_utc, "launch.time_utc"));
    gh = a.greenwich_hour_angle_deg;
    dec = a.declination_deg;
  }
  const std::size_t points = s.measured ? s.measured->time_s.size() : 0;
  out << (s.title.empty() ? std::string("ASCENT SCENARIO") : s.title) << '\n';
  print(out, s.balloon.design_sigma, "SIG   -  balloon shape factor sigma");
  print(out, s.balloon.gore_length_m / units::m_per_ft, "GL    ft gore length");
  print(out, s.balloon.cap_length_m / units::m_per_ft, "CLEN  ft cap length");
  print(out, s.balloon.duct_area_m2 / units::m2_per_ft2, "AD    ft2 total duct area");
  print(out, s.balloon.max_volume_m3 / units::m3_per_ft3, "VTM   ft3 max volume");
  print(out, s.balloon.film_thickness_m / units::m_per_mil, "THK   mil film thickness");
  print(out, s.balloon.cap_thickness_m / units::m_per_mil, "TCP   mil sum of cap thicknesses");
  print(out, s.balloon.balloon_mass_kg / units::kg_per_lb, "WB    lb balloon weight");
  print(out, s.load.payload_mass_kg / units::kg_per_lb, "WP    lb irreducible payload");
  print(out, s.load.ballast_mass_kg / units::kg_per_lb, "WT    lb ballast");
  print(out, s.load.free_lift_fraction, "FL    - fractional free lift");
  print(out, s.load.ballast_rate_kgps / units::kg_per_lb * 60.0, "DBB   lb/min ballast rate");
  print(out, s.launch.ground_wind_mps / units::mps_per_knot, "SPD   knots ground wind");
  print(out, first_pressure / units::Pa_per_mb, "PO    mb pressure at the first level");
  print(out, s.inversion.initial_drag_coefficient, "CD    - FINDCD initial drag coefficient");
  print(out, s.inversion.closure_tolerance, "ERR   - FINDCD relative altitude closure");
  print(out, 1.0, "DU3   - unused");
  print(out, s.inversion.initial_step, "DCD   - FINDCD initial CD increment");
  print(out, 1.0, "DU5   - unused");
  print(out, s.model.heat.gas_absorption ? 1.0 : 0.0, "AGAS  0/1 gas absorption");
  print(out, s.launch.elevation_m / units::m_per_ft, "ELL   ft launch elevation MSL");
  print(out, gh, "GH    deg Greenwich hour angle of the sun at launch");
  print(out, dec, "XD    deg solar declination");
  print(out, -s.launch.longitude_deg, "XG    deg longitude (west positive)");
  print(out, s.launch.latitude_deg, "XL    deg latitude");
  print(out, s.launch.stabilization_s, "TS    s pre-launch stabilisation time");
  print(out, static_cast<double>(levels.size()), "XIN   - number of sounding levels");
  print(out, static_cast<double>(points), "XINN  - number of flight points");
  char buffer[64];
  for (std::size_t i = 0; i < 30; ++i) {
    const SoundingLevel l = i < levels.size() ? levels[i] : levels.back();
    std::snprintf(buffer, sizeof buffer, "%10.5f %9.4f\n", l.geopotential_altitude_m / 1000.0, l.temperature_K);
    out << buffer;
  }
  for (std::size_t i = 0; i < points; ++i) {
    std::snprintf(buffer, sizeof buffer, "%10.1f %12.3f\n", s.measured->time_s[i],
                  s.measured->altitude_m[i] / units::m_per_ft);
    out << buffer;
  }
}

void read_gaf(std::istream& in, const std::string& name, ModelSpec& m, std::vector<std::string>* notes) {
  RecordReader r(in, name);
  r.title();
  const char* ids[14] = {"ALF", "BET", "GAM", "CV", "CF", "WOW", "AYV", "RYV", "TYV", "AYR", "EYR", "RYR", "TYR", "AYRG"};
  double x[14];
  // The scenario's own limits (dynamics.cpp) in the file's units, so that a
  // value out of range is named at its line as the file states it.
  const double per_ft_R = 1.0 / units::Jpkg_K_per_ft_R;
  const double per_kgpm3 = units::m_per_mil * units::m2_per_ft2 / units::kg_per_lb;
  // Rounded inwards (to 4 figures), so that a value at a printed limit is within both.
  const auto inwards = [](double lo, double hi) {
    const auto figures = [](double v, bool up) {
      const double scale = std::pow(10.0, std::floor(std::log10(v)) - 3.0);
      return (up ? std::ceil(v / scale) : std::floor(v / scale)) * scale;
    };
    return std::array<double, 2>{figures(lo, true), figures(hi, false)};
  };
  const std::array<double, 2> range[6] = {{0.0, 0.0},
                                          {0.0, 1.5},
                                          inwards(100.0 * per_ft_R, 100000.0 * per_ft_R),
                                          inwards(100.0 * per_ft_R, 20000.0 * per_ft_R),
                                          inwards(100.0 * per_ft_R, 10000.0 * per_ft_R),
                                          inwards(100.0 * per_kgpm3, 5000.0 * per_kgpm3)};
  const char* unit_of[6] = {"", "", " ft lbf/(lb R)", " ft lbf/(lb R)", " ft lbf/(lb R)",
                            " lb/(ft2 mil)"};
  // A null value keeps FROUDE's DATA value, the seed_1985 preset's (a deck's model without a .GAF).
  const std::array<double, 14> data = gaf_values(seed_1985_model());
  for (int i = 0; i < 14; ++i) {
    x[i] = r.value_or(data[static_cast<std::size_t>(i)], std::string("value ") + std::to_string(i + 1) + " " + ids[i]);
    const std::string at = name + ":" + std::to_string(r.line()) + " " + ids[i];
    if (i == 0 && !(x[i] > 0.0))
      throw InputError(at, "must be greater than 0 (got " + format_number(x[i]) + ")");
    if (i > 0 && i < 6 && !(x[i] >= range[i][0] && x[i] <= range[i][1]))
      throw InputError(at, "must be between " + format_number(range[i][0]) + " and " + format_number(range[i][1]) +
                               unit_of[i] + " (got " + format_number(x[i]) + ")");
    if (i >= 6 && !(x[i] >= 0.0 && x[i] <= 1.0))
      throw InputError(at, "must be between 0 and 1 (got " + format_number(x[i]) + ")");
    // The film absorbs, reflects or lets through what falls on it, no more:
    // checked here, at TYV and TYR, so that the message names this file (the
    // model's own check, within the same 0.03, named the deck).
    // The IR band's are AYR, RYR and TYR: EYR, between them, is the
    // emissivity, which the model does not add in (QA: AYR 0.5 passed here
    // and was refused by the model, naming the deck; EYR 0.5 was refused).
    if (i == 8 || i == 12) {
      const int absorbed = i == 8 ? 6 : 9, reflected = i - 1, through = i;
      const double sum = x[absorbed] + x[reflected] + x[through];
      if (!(sum <= 1.03))
        throw InputError(at, std::string(ids[absorbed]) + " + " + ids[reflected] + " + " + ids[through] +
                                 " must be at most 1, within 0.03 (got " + format_number(x[absorbed]) + " + " +
                                 format_number(x[reflected]) + " + " + format_number(x[through]) + " = " +
                                 format_number(sum) + ")");
    }
  }
  m.gas.viscosity_exponent = x[1];
  m.gas.viscosity_coefficient = x[0] * units::Pa_s_per_lbm_ft_s * std::pow(1.8, x[1]);
  m.gas.conductivity_factor_JpkgK = x[2] * units::Jpkg_K_per_ft_R;
  m.gas.cv_JpkgK = x[3] * units::Jpkg_K_per_ft_R;
  m.film.specific_heat_JpkgK = x[4] * units::Jpkg_K_per_ft_R;
  m.film.density_kgpm3 = x[5] * units::kg_per_lb / units::m2_per_ft2 / units::m_per_mil;
  m.film.solar_absorptivity = x[6];
  m.film.solar_reflectivity = x[7];
  m.film.solar_transmissivity = x[8];
  m.film.ir_absorptivity = x[9];
  m.film.ir_emissivity = x[10];
  m.film.ir_reflectivity = x[11];
  m.film.ir_transmissivity = x[12];
  m.film.gas_solar_absorptivity = x[13];
  if (notes) notes->insert(notes->end(), r.kept().begin(), r.kept().end());
}

void write_gaf(std::ostream& out, const ModelSpec& m) {
  out << "GAF: ALF BET GAM CV CF WOW AYV RYV TYV AYR EYR RYR TYR AYRG\n";
  write_values(out, gaf_values(m));
}

void read_cmv(std::istream& in, const std::string& name, ModelSpec& m, std::vector<std::string>* notes) {
  RecordReader r(in, name);
  r.title();
  static const char* ids[16] = {"CQ1", "CQ2", "CQ3", "CQ4",  "CQ5", "CQ6", "CQ7", "CQ8",
                                "CQ9", "CQ10", "CQ11", "GN1", "GN2", "GN3", "CM", "VL"};
  double x[16];
  // A null value keeps FROUDE's DATA value, the seed_1985 preset's (a deck's model without a .CMV).
  const std::array<double, 16> data = cmv_values(seed_1985_model());
  for (int i = 0; i < 16; ++i) {
    x[i] = r.value_or(data[static_cast<std::size_t>(i)], std::string("value ") + std::to_string(i + 1) + " " + ids[i]);
    // VL in ft/s, CM the scenario's model.added_mass_coefficient limit (dynamics.cpp).
    const double hi = i == 15 ? 30.0 : i == 14 ? 5.0 : 100.0;
    if (!(x[i] >= 0.0 && x[i] <= hi))
      throw InputError(name + ":" + std::to_string(r.line()) + " " + ids[i],
                       "must be between 0 and " + format_number(hi) + " (got " + format_number(x[i]) + ")");
  }
  for (int i = 0; i < 11; ++i) m.heat.correction[static_cast<std::size_t>(i)] = x[i];
  m.heat.gas_film_nusselt_factor = x[11];
  m.heat.film_air_free_nusselt_factor = x[12];
  m.heat.film_air_forced_nusselt_factor = x[13];
  m.added_mass_coefficient = x[14];
  m.heat.effective_zero_velocity_mps = x[15] * units::m_per_ft;
  if (notes) notes->insert(notes->end(), r.kept().begin(), r.kept().end());
}

void write_cmv(std::ostream& out, const ModelSpec& m) {
  out << "CMV: CQ1..CQ11, GN1, GN2, GN3, CM, VL\n";
  write_values(out, cmv_values(m));
}

DragModel read_rfv(std::istream& in, const std::string& name) {
  RecordReader r(in, name);
  const std::string title = r.title();
  const double jseg = r.integer("JSEG (number of terms)");
  if (!(jseg >= 1.0 && jseg <= 20.0 && jseg == std::floor(jseg)))
    throw InputError(name + ":" + std::to_string(r.line()) + " JSEG",
                     "number of terms must be a whole number from 1 to 20 (got " + format_number(jseg) + ")");
  std::vector<DragTerm> terms;
  for (int j = 0; j < static_cast<int>(jseg); ++j) {
    const std::string term = "term " + std::to_string(j + 1);
    const auto at = [&] { return name + ":" + std::to_string(r.line()); };
    DragTerm t{};
    // The scenario's own limits (dynamics.cpp), checked here so that a value
    // out of range is named at its line in this file (they named the deck).
    t.coefficient = r.value(term + " coefficient");
    if (!(t.coefficient >= -1e6 && t.coefficient <= 1e6))
      throw InputError(at(), term + " coefficient must be between -1000000 and 1000000 (got " +
                                 format_number(t.coefficient) + ")");
    const auto exponent = [&](const char* which) {
      const double e = r.value(term + " " + which + " exponent");
      if (!(e >= -5.0 && e <= 5.0))
        throw InputError(at(), term + " " + which + " exponent must be between -5 and 5 (got " + format_number(e) + ")");
      return e;
    };
    t.reynolds_exponent = exponent("Reynolds");
    const int reynolds_line = r.line();
    t.froude_exponent = exponent("Froude");
    // A term's drag goes as v^(2 + a + 2b): below v^1 (Stokes drag) it does
    // not vanish with the speed (dynamics.cpp). Named at both exponents' lines
    // (QA: it named the Froude exponent's alone, for a Reynolds exponent of -1.01).
    const double speed_exponent = 2.0 + t.reynolds_exponent + 2.0 * t.froude_exponent;
    if (t.coefficient != 0.0 && !(speed_exponent >= 1.0))
      throw InputError(name + ":" + std::to_string(reynolds_line) + " and " + std::to_string(r.line()),
                       term + ": its drag must grow at least as fast as the speed, as Stokes drag (CD ~ 1/RN) "
                              "does: 2 + Reynolds exponent + 2*Froude exponent must be at least 1 (got 2 + " +
                           format_number(t.reynolds_exponent) + " + 2*" + format_number(t.froude_exponent) + " = " +
                           format_number(speed_exponent) + ")");
    t.fractional_volume_exponent = exponent("fractional volume");
    terms.push_back(t);
  }
  DragModel drag = DragModel::power_sum(std::move(terms), title);
  drag.source = name;
  return drag;
}

void write_rfv(std::ostream& out, const DragModel& drag) {
  std::vector<DragTerm> terms = drag.terms;
  if (drag.kind == DragModel::Kind::constant) terms = {{drag.constant_coefficient, 0, 0, 0}};
  if (drag.kind == DragModel::Kind::sphere)
    throw InputError("model.drag", "the sphere drag curve has no .RFV form (power terms only)");
  out << (drag.title.empty() ? std::string("DRAG MODEL") : drag.title) << '\n' << terms.size() << '\n';
  char buffer[32];
  for (const DragTerm& t : terms)
    for (double v : {t.coefficient, t.reynolds_exponent, t.froude_exponent, t.fractional_volume_exponent}) {
      std::snprintf(buffer, sizeof buffer, "%.8E\n", v);
      out << buffer;
    }
}

void apply_gaf_file(Scenario& s, const std::string& path) {
  std::istringstream in = open_or_throw(path);
  read_gaf(in, path, s.model, &s.import_notes);
}

void apply_cmv_file(Scenario& s, const std::string& path) {
  std::istringstream in = open_or_throw(path);
  read_cmv(in, path, s.model, &s.import_notes);
}

void apply_rfv_file(Scenario& s, const std::string& path) {
  std::istringstream in = open_or_throw(path);
  s.model.drag = read_rfv(in, path);
}

}  // namespace ascent
