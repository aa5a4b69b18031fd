// The seed's files: the .FLY flight deck (DATAFORM's layout, oracle README
// section 2.1), .GAF gas and film constants, .CMV heat-transfer coefficients
// and .RFV drag models, read into SI and written back.
#include "ascent/deck_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ascent/dynamics.hpp"
#include "ascent/error.hpp"
#include "ascent/simulation.hpp"
#include "ascent/text_file.hpp"
#include "core/oracle_units.hpp"

namespace ascent {
namespace {

using namespace ascent::test;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

Scenario read_fly_text(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  return read_fly(in, name);
}

// What a deck was read as, in SI (the scenario document), to compare two readings.
std::string scenario_summary_for_test(const Scenario& s) {
  std::ostringstream out;
  out.precision(17);
  out << s.title << '|' << s.balloon.max_volume_m3 << '|' << s.balloon.gore_length_m << '|' << s.load.payload_mass_kg
      << '|' << s.launch.elevation_m << '|' << s.launch.latitude_deg << '|' << s.launch.stabilization_s << '|'
      << s.atmosphere.levels.size() << '|' << s.atmosphere.levels.back().temperature_K << '|'
      << (s.measured ? s.measured->time_s.size() : 0);
  return out.str();
}

// The InputError a deck raises; fails the test if there is none.
InputError fly_error(const std::string& text, const std::string& name) {
  return input_error([&] { read_fly_text(text, name); });
}

const std::string night_fly = fixture_path("oracle/night.fly");

TEST(DeckIo, ReadsNightFlyIntoSi) {
  // tests/fixtures/oracle/night.fly (= shared/oracle/cases/night.fly), value by value.
  const Scenario s = read_fly_file(night_fly);
  EXPECT_EQ(s.title, "CASE A/C-NIGHT: 5.142E6 FT3 SV-017B-LIKE, HOLLOMAN, 22:00 LST");
  const BalloonSpec& b = s.balloon;
  EXPECT_REL(b.design_sigma, 1.0886282121E-01, 1e-15);                 // SIG
  EXPECT_REL(b.gore_length_m, 338.53845162 * 0.3048, 1e-15);           // GL ft
  EXPECT_REL(b.cap_length_m, 118.48845807 * 0.3048, 1e-15);            // CLEN ft
  EXPECT_REL(b.duct_area_m2, 20.0 * 0.09290304, 1e-15);                // AD ft2
  EXPECT_REL(b.max_volume_m3, 5.142e6 * 0.028316846592, 1e-15);        // VTM ft3
  EXPECT_REL(b.film_thickness_m, 0.8 * 25.4e-6, 1e-15);                // THK mil
  EXPECT_REL(b.cap_thickness_m, 0.8 * 25.4e-6, 1e-15);                 // TCP mil
  EXPECT_REL(b.balloon_mass_kg, 780.84055597 * 0.45359237, 1e-15);     // WB lb
  EXPECT_REL(s.load.payload_mass_kg, 2000.0 * 0.45359237, 1e-15);      // WP lb
  EXPECT_REL(s.load.ballast_mass_kg, 200.0 * 0.45359237, 1e-15);       // WT lb
  EXPECT_EQ(s.load.free_lift_fraction, 0.3);                           // FL
  EXPECT_EQ(s.load.ballast_rate_kgps, 0.0);                            // DBB lb/min
  // SPD knots: the core uses the exact knot (1852 m/h = 1.68781 ft/s); FROUDE's SPD=1.69*SPD
  // makes 3 kt 5.07 ft/s, 0.13 % more.
  EXPECT_REL(s.launch.ground_wind_mps, 3.0 * 1852.0 / 3600.0, 1e-15);
  ASSERT_TRUE(s.atmosphere.first_level_pressure_Pa.has_value());
  EXPECT_REL(*s.atmosphere.first_level_pressure_Pa, 87188.306243, 1e-15);  // PO 871.88306243 mb
  EXPECT_EQ(s.inversion.initial_drag_coefficient, 0.5);                    // CD (FINDCD)
  EXPECT_EQ(s.inversion.closure_tolerance, 0.002);                         // ERR
  EXPECT_EQ(s.inversion.initial_step, 0.125);                              // DCD
  EXPECT_FALSE(s.model.heat.gas_absorption);                               // AGAS 0
  EXPECT_REL(s.launch.elevation_m, 4100.0 * 0.3048, 1e-15);                // ELL ft
  EXPECT_EQ(s.launch.greenwich_hour_angle_deg, 256.1);                     // GH
  EXPECT_EQ(s.launch.declination_deg, 10.0);                               // XD
  EXPECT_EQ(s.launch.longitude_deg, -106.1);                               // XG 106.1 west -> east positive
  EXPECT_EQ(s.launch.latitude_deg, 32.85);                                 // XL
  EXPECT_EQ(s.launch.stabilization_s, 600.0);                              // TS
  EXPECT_FALSE(s.launch.time_utc.has_value());
  EXPECT_FALSE(s.launch.pressure_Pa.has_value());
  EXPECT_FALSE(s.measured.has_value());                                    // XINN 0
  // 30 sounding levels (XIN 30), geopotential km -> m.
  EXPECT_EQ(s.atmosphere.kind, AtmosphereSpec::Kind::sounding);
  EXPECT_EQ(s.atmosphere.tropopause, TropopauseRule::first_warming);
  ASSERT_EQ(s.atmosphere.levels.size(), 30u);
  EXPECT_REL(s.atmosphere.levels.front().geopotential_altitude_m, 1249.45, 1e-15);
  EXPECT_EQ(s.atmosphere.levels.front().temperature_K, 280.0286);
  EXPECT_REL(s.atmosphere.levels[10].geopotential_altitude_m, 11000.0, 1e-15);
  EXPECT_EQ(s.atmosphere.levels[10].temperature_K, 216.65);
  EXPECT_REL(s.atmosphere.levels.back().geopotential_altitude_m, 88743.0, 1e-15);
  EXPECT_EQ(s.atmosphere.levels.back().temperature_K, 180.65);
  // The deck carries FROUDE's DATA model and no drag model (a .RFV supplies it): CD 0.8.
  EXPECT_EQ(s.model.preset, "seed_1985");
  EXPECT_EQ(s.model.drag.kind, DragModel::Kind::constant);
  EXPECT_EQ(s.model.drag.constant_coefficient, 0.8);
}

TEST(DeckIo, ReadsFlightPointsOfAFindcdDeck) {
  // XINN flight points "time-s altitude-ft" after the sounding (oracle README 2.1).
  std::vector<std::string> lines = lines_of(slurp(night_fly));
  ASSERT_EQ(lines.size(), 59u);
  lines[28] = "3.0000000000E+00   XINN";
  lines.push_back("0 4100");
  lines.push_back("90  5850.5");
  lines.push_back("180 7702");
  const Scenario s = read_fly_text(joined(lines), "findcd.fly");
  ASSERT_TRUE(s.measured.has_value());
  EXPECT_EQ(s.measured->time_s, (std::vector<double>{0.0, 90.0, 180.0}));
  ASSERT_EQ(s.measured->altitude_m.size(), 3u);
  EXPECT_REL(s.measured->altitude_m[1], 5850.5 * 0.3048, 1e-15);
  // Times must not go back.
  lines.back() = "80 7702";
  const InputError e = fly_error(joined(lines), "findcd.fly");
  EXPECT_EQ(e.where(), "findcd.fly:62");
  // Altitudes from 1 km below sea level to 100 km (1e30 ft once compared, at 3.6e28 m rms).
  lines.back() = "180 1e30";
  const InputError huge = fly_error(joined(lines), "findcd.fly");
  EXPECT_EQ(huge.where(), "findcd.fly:62");
  EXPECT_NE(std::string(huge.what()).find("flight point 3: altitude 1e+30 ft is outside -3280.84 to 328084 ft"),
            std::string::npos) << huge.what();
}

TEST(DeckIo, GarbledValueNamesFileLineAndField) {
  std::vector<std::string> lines = lines_of(slurp(night_fly));
  lines[2] = "3.38538x5162E+02   GL    ft gore length";  // line 3: value 2, GL
  const InputError e = fly_error(joined(lines), "bad.fly");
  EXPECT_EQ(e.where(), "bad.fly:3");
  const std::string what = e.what();
  EXPECT_NE(what.find("GL"), std::string::npos) << what;
  EXPECT_NE(what.find("3.38538x5162E+02"), std::string::npos) << what;
  // A garbled sounding level (line 35 = level 6).
  lines = lines_of(slurp(night_fly));
  lines[34] = "   6.00000  2x49.1500";
  const InputError level = fly_error(joined(lines), "bad.fly");
  EXPECT_EQ(level.where(), "bad.fly:35");
  EXPECT_NE(std::string(level.what()).find("sounding level 6"), std::string::npos) << level.what();
}

TEST(DeckIo, OutOfRangeValueNamesFileLineAndField) {
  std::vector<std::string> lines = lines_of(slurp(night_fly));
  lines[14] = "8.7188306243E+04   PO    mb (Pa by mistake)";  // line 15: value 14, PO
  const InputError e = fly_error(joined(lines), "units.fly");
  EXPECT_EQ(e.where(), "units.fly:15 PO");
  EXPECT_NE(std::string(e.what()).find("1100"), std::string::npos) << e.what();
}

// Every value the scenario limits is refused at its line, in the deck's own
// units (the film thickness was refused as "0.000127 m" of a value in mils).
TEST(DeckIo, EveryLimitedValueIsRefusedAtItsLineInTheDecksUnits) {
  const struct {
    int line;
    const char* value;
    const char* where;
    const char* text;
  } cases[] = {
      {7, "-5", "THK", "film thickness, mil must be between 0 and 39.37 (got -5)"},
      {8, "50", "TCP", "cap thickness, mil must be between 0 and 39.37 (got 50)"},
      {13, "-1", "DBB", "ballast flow rate, lb/min must be between 0 and 132277 (got -1)"},
      {14, "200", "SPD", "ground wind, knots must be between 0 and 116.6 (got 200)"},
      {23, "1000", "GH", "Greenwich hour angle, deg must be between -720 and 720"},
      {24, "30", "XD", "declination, deg must be between -23.5 and 23.5 (got 30)"},
      {25, "400", "XG", "longitude (west positive), deg must be between -360 and 360"},
      {26, "-91", "XL", "latitude, deg must be between -90 and 90 (got -91)"},
      {27, "-600", "TS", "stabilisation time, s must be between 0 and 86400 (got -600)"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> lines = lines_of(slurp(night_fly));
    lines[static_cast<std::size_t>(c.line - 1)] = std::string(c.value) + "   value out of range";
    const InputError e = fly_error(joined(lines), "limits.fly");
    EXPECT_EQ(e.where(), "limits.fly:" + std::to_string(c.line) + " " + c.where);
    EXPECT_NE(std::string(e.what()).find(c.text), std::string::npos) << e.what();
  }
  // A value at a printed limit is within it, and within the scenario's (QA:
  // "must be between 0 and 39.3701 (got 39.3701)").
  for (const auto& [line, value] : {std::pair<int, const char*>{7, "39.37"}, {8, "39.37"}, {13, "132277"}, {14, "116.6"}}) {
    std::vector<std::string> lines = lines_of(slurp(night_fly));
    lines[static_cast<std::size_t>(line - 1)] = value;
    std::istringstream in(joined(lines));
    const Scenario s = read_fly(in, "limit.fly");
    EXPECT_NO_THROW(FlightModel{s}) << line;
  }
}

TEST(DeckIo, ShortFileNamesWhatIsMissing) {
  std::vector<std::string> lines = lines_of(slurp(night_fly));
  lines.resize(20);  // title + 19 values: ends before value 20, AGAS
  const InputError e = fly_error(joined(lines), "short.fly");
  EXPECT_EQ(e.where(), "short.fly:20");
  EXPECT_NE(std::string(e.what()).find("AGAS"), std::string::npos) << e.what();
  lines = lines_of(slurp(night_fly));
  lines.resize(40);  // 11 of 30 levels
  const InputError levels = fly_error(joined(lines), "short.fly");
  EXPECT_EQ(levels.where(), "short.fly:40");
  EXPECT_NE(std::string(levels.what()).find("sounding level 12"), std::string::npos) << levels.what();
  EXPECT_EQ(fly_error("", "empty.fly").where(), "empty.fly");
}

TEST(DeckIo, AByteOrderMarkBeforeTheTitleIsSkipped) {
  // Windows editors save UTF-8 with a mark in front; it is not part of the title.
  const std::string deck = slurp(night_fly);
  const Scenario plain = read_fly_text(deck, "night.fly");
  const Scenario marked = read_fly_text(std::string(utf8_bom) + deck, "night.fly");
  EXPECT_EQ(marked.title, plain.title);
  EXPECT_EQ(marked.balloon.gore_length_m, plain.balloon.gore_length_m);
  std::istringstream rfv(std::string(utf8_bom) + slurp(fixture_path("oracle/cd_const.rfv")));
  EXPECT_EQ(read_rfv(rfv, "cd_const.rfv").title, "CONSTANT CD = 0.8");
  // Only the first line's: one further on is a garbled value, named as such.
  std::vector<std::string> lines = lines_of(deck);
  lines[2] = std::string(utf8_bom) + lines[2];
  EXPECT_EQ(fly_error(joined(lines), "bom.fly").where(), "bom.fly:3");
}

TEST(DeckIo, NonIncreasingLevelsAreRejected) {
  std::vector<std::string> lines = lines_of(slurp(night_fly));
  lines[33] = "   4.00000  255.6500";  // line 34, level 5 at 4 gkm after level 4 at 4 gkm
  const InputError e = fly_error(joined(lines), "levels.fly");
  EXPECT_EQ(e.where(), "levels.fly:34");
  EXPECT_NE(std::string(e.what()).find("increase"), std::string::npos) << e.what();
  // In the deck's own units and line (once "atmosphere.levels[4] ... 500000 m").
  lines[33] = "   500.00000  255.6500";
  const InputError high = fly_error(joined(lines), "levels.fly");
  EXPECT_EQ(high.where(), "levels.fly:34");
  EXPECT_NE(std::string(high.what()).find("between -5 and 120 geopotential km (got 500)"), std::string::npos) << high.what();
}

// FROUDE reads all 30 levels and takes XIN as the layer VIRON's search
// starts from (IN=INT(XIN); LL1=IN). QA: XIN 11 before 30 real levels flew
// on 11, 1.2 km under the oracle at 3 h. DATAFORM's 0.000 0.000 padding past
// a shorter XIN, which FROUDE cannot fly, is left out.
TEST(DeckIo, AllThirtyLevelsAreReadWhateverXinUnlessThePastXinArePadding) {
  std::vector<std::string> lines = lines_of(slurp(night_fly));
  ASSERT_NE(lines[27].find("XIN"), std::string::npos);  // line 28
  lines[27] = "11.   XIN";
  const Scenario all = read_fly_text(joined(lines), "xin11.fly");
  EXPECT_EQ(all.atmosphere.levels.size(), 30u);
  ASSERT_EQ(all.import_notes.size(), 1u);
  EXPECT_EQ(all.import_notes[0].rfind("xin11.fly:28 XIN = 11: the flight reads all 30 sounding levels, as FROUDE does", 0), 0u)
      << all.import_notes[0];
  // Levels 12 to 30 (lines 41 to 59) as DATAFORM pads them.
  for (std::size_t i = 40; i < 59; ++i) lines[i] = "   0.000    0.000";
  const Scenario padded = read_fly_text(joined(lines), "pad11.fly");
  EXPECT_EQ(padded.atmosphere.levels.size(), 11u);
  EXPECT_TRUE(padded.import_notes.empty());
  // A real level among the padding is read, and refused with why.
  lines[45] = "  15.00000  216.6500";
  const InputError e = fly_error(joined(lines), "mixed.fly");
  EXPECT_EQ(e.where(), "mixed.fly:41");
  EXPECT_NE(std::string(e.what()).find("a level past XIN = 11: the deck's 30 levels are all read"), std::string::npos) << e.what();
  // XIN 30: no note.
  EXPECT_TRUE(read_fly_text(slurp(night_fly), "night.fly").import_notes.empty());
}

// A field's line is kept for the checks of several fields at once (the
// free lift against VTM), which name it: "deck.fly:12 FL (...) = 0.3".
TEST(DeckIo, EachFieldKeepsTheLineItWasReadFrom) {
  const Scenario s = read_fly_text(slurp(night_fly), "night.fly");
  EXPECT_EQ(s.field_origins.at("balloon.max_volume_m3"), "night.fly:6 VTM (maximum volume, ft3) = 5142000");
  EXPECT_EQ(s.field_origins.at("load.free_lift_fraction").rfind("night.fly:12 FL (fractional free lift) = ", 0), 0u);
  const InputError named = InputError("balloon.max_volume_m3", "holds too little").at_file("night.fly", s.field_origins);
  EXPECT_EQ(std::string(named.what()),
            "night.fly:6 VTM (maximum volume, ft3) = 5142000: balloon.max_volume_m3: holds too little");
  EXPECT_EQ(std::string(InputError("controls[0].mass_kg", "x").at_file("night.fly", s.field_origins).what()),
            "night.fly: controls[0].mass_kg: x");
}

TEST(DeckIo, ValuesMayCarryFortranExponentsAndComments) {
  // List-directed READ: "D" exponents, commas, and anything after the value is a comment.
  std::vector<std::string> lines = lines_of(slurp(night_fly));
  lines[2] = "3.3853845162D+02, GL, in ft";
  const Scenario s = read_fly_text(joined(lines), "d.fly");
  EXPECT_REL(s.balloon.gore_length_m, ft(338.53845162), 1e-15);
}

void expect_same_scenario(const Scenario& a, const Scenario& b, double rel) {
  EXPECT_EQ(a.title, b.title);
  EXPECT_TRUE(near_rel(a.balloon.design_sigma, b.balloon.design_sigma, rel));
  EXPECT_TRUE(near_rel(a.balloon.gore_length_m, b.balloon.gore_length_m, rel));
  EXPECT_TRUE(near_rel(a.balloon.cap_length_m, b.balloon.cap_length_m, rel));
  EXPECT_TRUE(near_rel(a.balloon.duct_area_m2, b.balloon.duct_area_m2, rel));
  EXPECT_TRUE(near_rel(a.balloon.max_volume_m3, b.balloon.max_volume_m3, rel));
  EXPECT_TRUE(near_rel(a.balloon.film_thickness_m, b.balloon.film_thickness_m, rel));
  EXPECT_TRUE(near_rel(a.balloon.cap_thickness_m, b.balloon.cap_thickness_m, rel));
  EXPECT_TRUE(near_rel(a.balloon.balloon_mass_kg, b.balloon.balloon_mass_kg, rel));
  EXPECT_TRUE(near_rel(a.load.payload_mass_kg, b.load.payload_mass_kg, rel));
  EXPECT_TRUE(near_rel(a.load.ballast_mass_kg, b.load.ballast_mass_kg, rel));
  EXPECT_TRUE(near_rel(a.load.free_lift_fraction, b.load.free_lift_fraction, rel));
  EXPECT_TRUE(near_rel(a.load.ballast_rate_kgps, b.load.ballast_rate_kgps, rel));
  EXPECT_TRUE(near_rel(a.launch.ground_wind_mps, b.launch.ground_wind_mps, rel));
  EXPECT_TRUE(near_rel(*a.atmosphere.first_level_pressure_Pa, *b.atmosphere.first_level_pressure_Pa, rel));
  EXPECT_TRUE(near_rel(a.inversion.initial_drag_coefficient, b.inversion.initial_drag_coefficient, rel));
  EXPECT_TRUE(near_rel(a.inversion.closure_tolerance, b.inversion.closure_tolerance, rel));
  EXPECT_TRUE(near_rel(a.inversion.initial_step, b.inversion.initial_step, rel));
  EXPECT_EQ(a.model.heat.gas_absorption, b.model.heat.gas_absorption);
  EXPECT_TRUE(near_rel(a.launch.elevation_m, b.launch.elevation_m, rel));
  EXPECT_TRUE(near_rel(a.launch.greenwich_hour_angle_deg, b.launch.greenwich_hour_angle_deg, rel));
  EXPECT_TRUE(near_rel(a.launch.declination_deg, b.launch.declination_deg, rel));
  EXPECT_TRUE(near_rel(a.launch.longitude_deg, b.launch.longitude_deg, rel));
  EXPECT_TRUE(near_rel(a.launch.latitude_deg, b.launch.latitude_deg, rel));
  EXPECT_TRUE(near_rel(a.launch.stabilization_s, b.launch.stabilization_s, rel));
  ASSERT_EQ(a.atmosphere.levels.size(), b.atmosphere.levels.size());
  for (std::size_t i = 0; i < a.atmosphere.levels.size(); ++i) {
    EXPECT_TRUE(near_rel(a.atmosphere.levels[i].geopotential_altitude_m, b.atmosphere.levels[i].geopotential_altitude_m,
                         rel))
        << "level " << i;
    EXPECT_TRUE(near_rel(a.atmosphere.levels[i].temperature_K, b.atmosphere.levels[i].temperature_K, rel))
        << "level " << i;
  }
  ASSERT_EQ(a.measured.has_value(), b.measured.has_value());
  if (a.measured) {
    ASSERT_EQ(a.measured->time_s.size(), b.measured->time_s.size());
    for (std::size_t i = 0; i < a.measured->time_s.size(); ++i) {
      EXPECT_TRUE(near_rel(a.measured->time_s[i], b.measured->time_s[i], rel, 1e-12));
      EXPECT_TRUE(near_rel(a.measured->altitude_m[i], b.measured->altitude_m[i], rel));
    }
  }
}

// FROUDE reads each record with a list-directed READ(3,*), which takes forms
// the reader once refused: an exponent without its letter (5.142+06 is
// 5.142E+06), a repeat count (1*0.3; 3*0 gives its first copy, the rest of the
// record is skipped), a value ended by a comma or a slash, a READ carried on
// over blank records, tabs. Each is read as gfortran reads it (checked with
// gfortran 12 on a READ(3,*) X per record).
TEST(DeckIo, FortranListDirectedFormsReadAsFroudeReadsThem) {
  const std::string deck = slurp(night_fly);
  const Scenario plain = read_fly_text(deck, "night.fly");
  std::vector<std::string> lines = lines_of(deck);
  lines[5] = "5.142+06   VTM   ft3 max volume";
  lines[11] = "1*0.3   FL    - fractional free lift";
  const Scenario forms = read_fly_text(joined(lines), "forms.fly");
  EXPECT_EQ(forms.balloon.max_volume_m3, plain.balloon.max_volume_m3);
  EXPECT_EQ(forms.load.free_lift_fraction, plain.load.free_lift_fraction);
  expect_same_scenario(forms, plain, 0.0);
  // And it flies the same flight.
  SimulationOptions o;
  o.sample_interval_s = 60.0;
  o.stop_time_s = 10800.0;
  o.diagnostics = false;
  const SimulationResult a = simulate(FlightModel(plain), o);
  const SimulationResult b = simulate(FlightModel(forms), o);
  ASSERT_GE(a.trajectory.column(Channel::altitude_m).size(), 181u);  // a row a minute for 3 h, and its events
  EXPECT_EQ(b.trajectory.column(Channel::altitude_m), a.trajectory.column(Channel::altitude_m));
  EXPECT_EQ(b.trajectory.column(Channel::gas_temperature_K), a.trajectory.column(Channel::gas_temperature_K));
  EXPECT_EQ(b.summary.float_altitude_m, a.summary.float_altitude_m);

  lines = lines_of(deck);
  lines[1] = "\n, 1.0886282121E-01";  // a blank record, then a comma: only a separator there
  lines[12] = "3*0   DBB";            // the first of three copies
  lines[13] = "\t+3.\tSPD";
  lines[15] = ".5/   CD";             // the slash after the value ends the READ
  lines[16] = "2.0-3, ERR";
  lines[17] = "1.D0,";
  lines[18] = "1.25q-1   DCD";        // gfortran's Q exponent
  lines[21] = "0.41+4   ELL";
  lines[29] = "1*1.24945,280.0286";   // sounding level 1
  lines[30] = "2.00000\n\n 275.1500";  // level 2 over three records
  lines[31] = "3.00000 268.6500 / km K";
  expect_same_scenario(read_fly_text(joined(lines), "forms.fly"), plain, 0.0);

  // .GAF and .CMV: FROUDE's DATA sets every value before its READ, so a null
  // value keeps FROUDE's (the seed_1985 preset's), whatever the model was.
  const ModelSpec seed = seed_1985_model();
  std::vector<std::string> gaf = lines_of(slurp(fixture_path("oracle/default.gaf")));
  gaf[1] = "/";      // ALF
  gaf[2] = "7.0-1";  // BET
  gaf[7] = ",";      // AYV
  gaf[9] = "2*";     // TYV
  ModelSpec m = calibrated_model();  // AYV 0.02 and TYV 0.866
  std::istringstream gaf_in(joined(gaf));
  std::vector<std::string> notes;
  read_gaf(gaf_in, "nulls.gaf", m, &notes);
  // Each value kept is said, at its line (FROUDE says nothing of it).
  ASSERT_EQ(notes.size(), 3u);
  EXPECT_EQ(notes[0], "nulls.gaf:2: value 1 ALF is a null value ('/'): FROUDE keeps its DATA value 1.83e-07");
  EXPECT_EQ(notes[1], "nulls.gaf:8: value 7 AYV is a null value (','): FROUDE keeps its DATA value 0.001");
  EXPECT_EQ(notes[2], "nulls.gaf:10: value 9 TYV is a null value ('2*'): FROUDE keeps its DATA value 0.885");
  EXPECT_EQ(m.gas.viscosity_exponent, 0.7);
  EXPECT_REL(m.gas.viscosity_coefficient, seed.gas.viscosity_coefficient * std::pow(1.8, 0.7 - 0.682), 1e-12);
  EXPECT_EQ(m.film.solar_absorptivity, seed.film.solar_absorptivity);
  EXPECT_EQ(m.film.solar_transmissivity, seed.film.solar_transmissivity);
  EXPECT_EQ(m.film.solar_reflectivity, 0.114);
  std::vector<std::string> cmv = lines_of(slurp(fixture_path("oracle/carlson.cmv")));
  cmv[12] = " , 2.5";  // GN1: null, then a value past the one item
  cmv[15] = "1*";      // CM
  cmv[16] = "1.0-2";   // VL
  m = calibrated_model();
  m.added_mass_coefficient = 0.3;
  std::istringstream cmv_in(joined(cmv));
  notes.clear();
  read_cmv(cmv_in, "nulls.cmv", m, &notes);
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_EQ(notes[1], "nulls.cmv:16: value 15 CM is a null value ('1*'): FROUDE keeps its DATA value 0.5");
  EXPECT_EQ(m.heat.gas_film_nusselt_factor, seed.heat.gas_film_nusselt_factor);
  EXPECT_EQ(m.added_mass_coefficient, seed.added_mass_coefficient);
  EXPECT_REL(m.heat.effective_zero_velocity_mps, 0.003048, 1e-15);

  std::istringstream rfv("CONSTANT\n1*1\n1*0.8 A\n0,\n\t0/\n+0.\n");
  const DragModel drag = read_rfv(rfv, "forms.rfv");
  ASSERT_EQ(drag.terms.size(), 1u);
  EXPECT_EQ(drag.coefficient(1e6, 0.1, 0.5), 0.8);
}

// A null value where FROUDE has none before the READ: no DATA sets the .FLY's
// values (SIG .. XINN), its sounding (COMMON E), FINDCD's flight points (FLY)
// or the .RFV's JSEG and terms (RFV), so the null would leave one undefined.
// Forms gfortran refuses stay refused, and so do its inf and nan.
TEST(DeckIo, FortranNullValuesAndFormsFroudeCannotUseAreRefusedAtTheirLine) {
  const std::string deck = slurp(night_fly);
  std::vector<std::string> lines = lines_of(deck);
  lines[10] = "/   WT";
  InputError e = fly_error(joined(lines), "deck.fly");
  EXPECT_EQ(e.where(), "deck.fly:11");
  EXPECT_EQ(std::string(e.what()),
            "deck.fly:11: value 10 WT (ballast weight, lb): a null value ('/') leaves it undefined in FROUDE; give a number");
  for (const auto& [text, form] : {std::pair<const char*, const char*>{",", "(',')"}, {" , 200", "(',')"},
                                   {"1*", "('1*')"}, {"3* 200", "('3*')"}, {"1*/", "('1*')"}, {"\n\n /", "('/')"}}) {
    lines = lines_of(deck);
    lines[10] = text;
    e = fly_error(joined(lines), "deck.fly");
    EXPECT_EQ(e.where(), "deck.fly:" + std::to_string(11 + std::count(text, text + std::strlen(text), '\n'))) << text;
    EXPECT_NE(std::string(e.what()).find(std::string("value 10 WT (ballast weight, lb): a null value ") + form),
              std::string::npos) << e.what();
  }
  lines = lines_of(deck);
  lines[34] = "   6.00000 /";  // sounding level 6
  e = fly_error(joined(lines), "deck.fly");
  EXPECT_EQ(e.where(), "deck.fly:35");
  EXPECT_NE(std::string(e.what()).find("sounding level 6 (geopotential km, K), value 2: a null value ('/') leaves it "
                                       "undefined in FROUDE; give a number"),
            std::string::npos) << e.what();
  lines = lines_of(deck);
  lines[28] = "2   XINN";
  lines.push_back("0 4100");
  lines.push_back("90,,");
  e = fly_error(joined(lines), "deck.fly");
  EXPECT_EQ(e.where(), "deck.fly:61");
  EXPECT_NE(std::string(e.what()).find("flight point 2 (time s, altitude ft), value 2: a null value (',') leaves it "
                                       "undefined in FINDCD"),
            std::string::npos) << e.what();
  const auto rfv_error = [](const std::string& text) {
    std::istringstream in(text);
    return input_error([&] { read_rfv(in, "m.rfv"); });
  };
  e = rfv_error("T\n/\n");
  EXPECT_EQ(e.where(), "m.rfv:2");
  EXPECT_NE(std::string(e.what()).find("JSEG (number of terms): a null value ('/')"), std::string::npos) << e.what();
  // A number's form beyond a double is said to be so (gfortran reads it as Inf).
  e = rfv_error("T\n1\n1.0E+999\n0\n0\n0\n");
  EXPECT_EQ(e.where(), "m.rfv:3");
  EXPECT_NE(std::string(e.what()).find("found \"1.0E+999\" (beyond what a number can hold)"), std::string::npos) << e.what();
  // JSEG is an INTEGER: gfortran stops at a real form of it ("Bad integer"),
  // and so does the reader; a sign and a repeat count are an integer's.
  for (const char* form : {"3.", "3.0", "3E0", "3D0", "1*1.", "+1.0E+00"}) {
    e = rfv_error(std::string("T\n") + form + "\n0.8\n0\n0\n0\n");
    EXPECT_EQ(e.where(), "m.rfv:2") << form;
    const std::string constant = std::string(form).substr(std::string(form).find('*') + 1);
    EXPECT_NE(std::string(e.what()).find("JSEG (number of terms): expected an integer, as FROUDE reads it, found \"" +
                                         constant + "\""),
              std::string::npos)
        << e.what();
  }
  for (const char* form : {"1", "+1", "01", "1*1", "1,"}) {
    std::istringstream in(std::string("T\n") + form + "\n0.8\n0\n0\n0\n");
    EXPECT_EQ(read_rfv(in, "m.rfv").terms.size(), 1u) << form;
  }
  e = rfv_error("T\n1\n,0.8\n0\n0\n0\n");
  EXPECT_EQ(e.where(), "m.rfv:3");
  EXPECT_NE(std::string(e.what()).find("term 1 coefficient: a null value (',')"), std::string::npos) << e.what();

  // gfortran refuses these, but ";5" (gfortran 12 takes a semicolon as a
  // comma, a bug later releases fix); it reads inf and nan, which the core never takes.
  for (const char* text : {"1.5e", "1.5+", "1.5e+", ".", "+", ".e5", "5.0abc", "1.0E+3+2", "1e", "*5", "+2*5", "2.0*5",
                           "1*1*5", "1*5e", ";5", "0x10", "inf", "nan", "-Infinity", "1*inf", "1.5E+400", "1.5+400"}) {
    lines = lines_of(deck);
    lines[10] = std::string(text) + "   WT";
    e = fly_error(joined(lines), "deck.fly");
    EXPECT_EQ(e.where(), "deck.fly:11") << text;
    EXPECT_NE(std::string(e.what()).find("value 10 WT (ballast weight, lb): expected a decimal number, found \"" +
                                         std::string(text) + "\""),
              std::string::npos) << e.what();
  }
  lines[10] = "0*200";
  EXPECT_NE(std::string(fly_error(joined(lines), "deck.fly").what()).find("(a repeat count r* must be at least 1)"),
            std::string::npos);
  lines[10] = "200000001*200";
  EXPECT_NE(std::string(fly_error(joined(lines), "deck.fly").what()).find("(a repeat count r* must be at most 200000000)"),
            std::string::npos);
  lines[10] = "200000000*200";
  EXPECT_EQ(read_fly_text(joined(lines), "deck.fly").load.ballast_mass_kg, read_fly_text(deck, "night.fly").load.ballast_mass_kg);
}

TEST(DeckIo, WriteFlyThenReadFlyReproducesTheDeck) {
  for (const char* fixture : {"oracle/night.fly", "oracle/day.fly"}) {
    const Scenario original = read_fly_file(fixture_path(fixture));
    std::ostringstream out;
    write_fly(out, original);
    const Scenario again = read_fly_text(out.str(), "written.fly");
    expect_same_scenario(again, original, 1e-9);
  }
  // With flight points, and with other values (written as 11 significant digits).
  Scenario s = read_fly_file(night_fly);
  s.balloon.gore_length_m = 101.234567891;
  s.load.free_lift_fraction = 0.123456789;
  s.load.ballast_rate_kgps = 0.0375;
  s.launch.longitude_deg = 12.3456;
  s.model.heat.gas_absorption = true;
  // Flight points are written as "%10.1f %12.3f" (s, ft): exact for these.
  MeasuredFlight m;
  m.time_s = {0.0, 60.0, 120.5};
  m.altitude_m = {ft(4100.0), ft(5249.5), ft(6397.25)};
  s.measured = m;
  std::ostringstream out;
  write_fly(out, s);
  expect_same_scenario(read_fly_text(out.str(), "written.fly"), s, 1e-9);
  // Other altitudes to the 0.001 ft (0.3 mm) of that format.
  s.measured->altitude_m = {1249.68, 1600.0, 1950.25};
  std::ostringstream rounded;
  write_fly(rounded, s);
  const Scenario back = read_fly_text(rounded.str(), "written.fly");
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(back.measured->altitude_m[i], s.measured->altitude_m[i], ft(0.0005) * (1.0 + 1e-9));
}

TEST(DeckIo, ReadsGafFixtureAsFroudeDefaults) {
  // tests/fixtures/oracle/default.gaf reproduces FROUDE's DATA (oracle README 2.3).
  ModelSpec m = seed_1985_model();
  m.gas = {};
  m.film = {};
  std::ifstream in(fixture_path("oracle/default.gaf"));
  read_gaf(in, "default.gaf", m);
  const GasProperties g = seed_gas_properties();
  const FilmProperties f = seed_film_properties();
  EXPECT_REL(m.gas.viscosity_coefficient, g.viscosity_coefficient, 1e-12);  // ALF 1.83E-7 lbm/ft/s/R^BET
  EXPECT_REL(m.gas.viscosity_exponent, 0.682, 1e-15);                        // BET
  EXPECT_REL(m.gas.conductivity_factor_JpkgK, g.conductivity_factor_JpkgK, 1e-12);  // GAM 1443 ft/R
  EXPECT_REL(m.gas.cv_JpkgK, g.cv_JpkgK, 1e-12);                                    // CV 586.73 ft/R
  EXPECT_REL(m.film.specific_heat_JpkgK, f.specific_heat_JpkgK, 1e-12);             // CF 428 ft/R
  EXPECT_REL(m.film.density_kgpm3, wow_density(0.0048), 1e-12);                     // WOW lb/ft2/mil
  EXPECT_NEAR(m.film.density_kgpm3, 922.7, 0.1);  // polyethylene, about 920 kg/m^3
  EXPECT_EQ(m.film.solar_absorptivity, 0.001);    // AYV
  EXPECT_EQ(m.film.solar_reflectivity, 0.114);    // RYV
  EXPECT_EQ(m.film.solar_transmissivity, 0.885);  // TYV
  EXPECT_EQ(m.film.ir_absorptivity, 0.031);       // AYR
  EXPECT_EQ(m.film.ir_emissivity, 0.031);         // EYR
  EXPECT_EQ(m.film.ir_reflectivity, 0.127);       // RYR
  EXPECT_EQ(m.film.ir_transmissivity, 0.842);     // TYR
  EXPECT_EQ(m.film.gas_solar_absorptivity, 0.0028);  // AYRG
}

TEST(DeckIo, ReadsCmvFixture) {
  // tests/fixtures/oracle/carlson.cmv: CQ1..CQ11 = 1, GN1 = 2.5 (Carlson's a), GN2 = GN3 = 1, CM .5, VL .01 ft/s.
  ModelSpec m = seed_1985_model();
  std::ifstream in(fixture_path("oracle/carlson.cmv"));
  read_cmv(in, "carlson.cmv", m);
  for (double c : m.heat.correction) EXPECT_EQ(c, 1.0);
  EXPECT_EQ(m.heat.gas_film_nusselt_factor, 2.5);
  EXPECT_EQ(m.heat.film_air_free_nusselt_factor, 1.0);
  EXPECT_EQ(m.heat.film_air_forced_nusselt_factor, 1.0);
  EXPECT_EQ(m.added_mass_coefficient, 0.5);
  EXPECT_REL(m.heat.effective_zero_velocity_mps, 0.003048, 1e-15);
}

TEST(DeckIo, ReadsRfvFixtures) {
  std::ifstream c(fixture_path("oracle/cd_const.rfv"));
  const DragModel constant = read_rfv(c, "cd_const.rfv");
  EXPECT_EQ(constant.title, "CONSTANT CD = 0.8");
  ASSERT_EQ(constant.terms.size(), 1u);
  EXPECT_EQ(constant.coefficient(1e6, 0.1, 0.5), 0.8);
  std::ifstream f(fixture_path("oracle/cd_frv.rfv"));
  const DragModel frv = read_rfv(f, "cd_frv.rfv");
  EXPECT_EQ(frv.kind, DragModel::Kind::power_sum);
  ASSERT_EQ(frv.terms.size(), 3u);
  // Term j: RFV(1..4,j) = coefficient, Re, Fr and VB exponents.
  EXPECT_EQ(frv.terms[1].coefficient, 0.6);
  EXPECT_EQ(frv.terms[1].reynolds_exponent, 0.0);
  EXPECT_EQ(frv.terms[1].froude_exponent, 0.25);
  EXPECT_EQ(frv.terms[1].fractional_volume_exponent, -0.1);
  EXPECT_EQ(frv.terms[2].reynolds_exponent, 0.05);
  EXPECT_REL(frv.coefficient(1e7, 0.08, 0.5), 0.3 + 0.6 * std::pow(0.08, 0.25) * std::pow(0.5, -0.1) +
                                                  0.05 * std::pow(1e7, 0.05),
             1e-14);
}

TEST(DeckIo, RfvErrorsNameFileLineAndField) {
  const auto rfv_error = [](const std::string& text) {
    std::istringstream in(text);
    return input_error([&] { read_rfv(in, "m.rfv"); });
  };
  EXPECT_EQ(rfv_error("title\n21\n").where(), "m.rfv:2 JSEG");
  const InputError e = rfv_error("title\n1\n0.5\n0\nabc\n0\n");
  EXPECT_EQ(e.where(), "m.rfv:5");
  EXPECT_NE(std::string(e.what()).find("term 1 Froude exponent"), std::string::npos) << e.what();
}

// Found by QA: an .RFV term out of the scenario's limits was named as a
// scenario field at the deck (night.fly: model.drag.terms[0].coefficient),
// not at its line in the .RFV; an exponent was named at the term's last line.
TEST(DeckIo, RfvValuesOutOfRangeAreNamedAtTheirLineInTheRfv) {
  const auto rfv_error = [](const std::string& text) {
    std::istringstream in(text);
    return input_error([&] { read_rfv(in, "m.rfv"); });
  };
  InputError e = rfv_error("T\n1\n1e7\n0\n0\n0\n");
  EXPECT_EQ(e.where(), "m.rfv:3");
  EXPECT_NE(std::string(e.what()).find("term 1 coefficient must be between -1000000 and 1000000 (got 10000000)"),
            std::string::npos) << e.what();
  e = rfv_error("T\n2\n0.5\n0\n0\n0\n6\n0\n-1\n0\n");  // term 2: 6 Fr^-1, a constant force
  EXPECT_EQ(e.where(), "m.rfv:8 and 9");  // its Reynolds and Froude exponents, either of which may be wrong
  EXPECT_NE(std::string(e.what()).find("term 2: its drag must grow at least as fast as the speed"), std::string::npos)
      << e.what();
  EXPECT_NE(std::string(e.what()).find("(got 2 + 0 + 2*-1 = 0)"), std::string::npos) << e.what();
  e = rfv_error("T\n1\n6\n-1.01\n0\n0\n");  // QA: named at the Froude exponent's line alone
  EXPECT_EQ(e.where(), "m.rfv:4 and 5");
  e = rfv_error("T\n1\n0.5\n9\n0\n0\n");
  EXPECT_EQ(e.where(), "m.rfv:4");
  EXPECT_NE(std::string(e.what()).find("term 1 Reynolds exponent must be between -5 and 5 (got 9)"), std::string::npos)
      << e.what();
}

// Found by QA: a deck with CR-only line endings (an old Mac's) was one line
// ("file ends before value 1 SIG"), which the CSV reader takes as lines; a
// UTF-16 deck gave the same; and strtod read a value "0x10" as 16.
TEST(DeckIo, CrOnlyAndCrlfLineEndingsAreReadAndUtf16AndHexadecimalAreRefused) {
  const std::string deck = slurp(night_fly);
  const std::string lf = scenario_summary_for_test(read_fly_text(deck, "lf.fly"));
  std::string cr = deck, crlf;
  std::replace(cr.begin(), cr.end(), '\n', '\r');
  for (char c : deck) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const Scenario from_cr = read_fly_text(cr, "cr.fly");
  EXPECT_EQ(scenario_summary_for_test(from_cr), lf);
  EXPECT_EQ(from_cr.title, read_fly_text(deck, "lf.fly").title);
  EXPECT_EQ(scenario_summary_for_test(read_fly_text(crlf, "crlf.fly")), lf);
  std::istringstream rfv("T\r1\r0.8\r0\r0\r0\r");
  EXPECT_EQ(read_rfv(rfv, "cr.rfv").terms.at(0).coefficient, 0.8);
  // A value out of range in a CR-only deck is named at its line.
  std::vector<std::string> lines = lines_of(deck);
  lines[14] = "8.7188306243E+04   PO";
  std::string bad = joined(lines);
  std::replace(bad.begin(), bad.end(), '\n', '\r');
  EXPECT_EQ(fly_error(bad, "cr.fly").where(), "cr.fly:15 PO");
  std::string utf16 = "\xFF\xFE";
  for (char c : deck) utf16 += std::string(1, c) + '\0';
  const InputError wide = fly_error(utf16, "wide.fly");
  EXPECT_EQ(wide.where(), "wide.fly");
  EXPECT_NE(std::string(wide.what()).find("must be UTF-8 or ASCII text"), std::string::npos) << wide.what();
  lines = lines_of(deck);
  lines[1] = "0x1   SIG";
  const InputError hex = fly_error(joined(lines), "hex.fly");
  EXPECT_EQ(hex.where(), "hex.fly:2");
  EXPECT_NE(std::string(hex.what()).find("expected a decimal number, found \"0x1\""), std::string::npos) << hex.what();
}

TEST(DeckIo, GafCmvRfvWriteThenReadRoundTrip) {
  // The fixtures' values and the calibrated preset's, written and read back: 1e-9 relative.
  for (const ModelSpec& original : {seed_1985_model(), calibrated_model()}) {
    ModelSpec m = original;
    m.heat.correction = {1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7, 1.8, 1.9, 2.0, 2.1};
    m.heat.gas_film_nusselt_factor = 2.5;
    m.heat.film_air_free_nusselt_factor = 1.25;
    m.heat.film_air_forced_nusselt_factor = 0.75;
    m.added_mass_coefficient = 0.4;
    m.heat.effective_zero_velocity_mps = 0.02;
    std::stringstream gaf, cmv;
    write_gaf(gaf, m);
    write_cmv(cmv, m);
    ModelSpec back = seed_1985_model();
    read_gaf(gaf, "w.gaf", back);
    read_cmv(cmv, "w.cmv", back);
    EXPECT_REL(back.gas.viscosity_coefficient, m.gas.viscosity_coefficient, 1e-9);
    EXPECT_REL(back.gas.viscosity_exponent, m.gas.viscosity_exponent, 1e-9);
    EXPECT_REL(back.gas.conductivity_factor_JpkgK, m.gas.conductivity_factor_JpkgK, 1e-9);
    EXPECT_REL(back.gas.cv_JpkgK, m.gas.cv_JpkgK, 1e-9);
    EXPECT_REL(back.film.specific_heat_JpkgK, m.film.specific_heat_JpkgK, 1e-9);
    EXPECT_REL(back.film.density_kgpm3, m.film.density_kgpm3, 1e-9);
    EXPECT_REL(back.film.solar_absorptivity, m.film.solar_absorptivity, 1e-9);
    EXPECT_REL(back.film.solar_reflectivity, m.film.solar_reflectivity, 1e-9);
    EXPECT_REL(back.film.solar_transmissivity, m.film.solar_transmissivity, 1e-9);
    EXPECT_REL(back.film.ir_absorptivity, m.film.ir_absorptivity, 1e-9);
    EXPECT_REL(back.film.ir_emissivity, m.film.ir_emissivity, 1e-9);
    EXPECT_REL(back.film.ir_reflectivity, m.film.ir_reflectivity, 1e-9);
    EXPECT_REL(back.film.ir_transmissivity, m.film.ir_transmissivity, 1e-9);
    EXPECT_REL(back.film.gas_solar_absorptivity, m.film.gas_solar_absorptivity, 1e-9);
    for (std::size_t i = 0; i < 11; ++i) EXPECT_REL(back.heat.correction[i], m.heat.correction[i], 1e-9);
    EXPECT_REL(back.heat.gas_film_nusselt_factor, 2.5, 1e-9);
    EXPECT_REL(back.heat.film_air_free_nusselt_factor, 1.25, 1e-9);
    EXPECT_REL(back.heat.film_air_forced_nusselt_factor, 0.75, 1e-9);
    EXPECT_REL(back.added_mass_coefficient, 0.4, 1e-9);
    EXPECT_REL(back.heat.effective_zero_velocity_mps, 0.02, 1e-9);
  }
  // .RFV: the case (c) model, and a constant (written as a one-term sum).
  const DragModel frv = DragModel::power_sum({{0.3, 0, 0, 0}, {0.6, 0, 0.25, -0.1}, {0.05, 0.05, 0, 0}}, "case c");
  for (const DragModel& d : {frv, DragModel::constant(0.65)}) {
    std::stringstream rfv;
    write_rfv(rfv, d);
    const DragModel back = read_rfv(rfv, "w.rfv");
    for (double re : {1e5, 1e7})
      for (double fr : {0.01, 0.2}) EXPECT_REL(back.coefficient(re, fr, 0.4), d.coefficient(re, fr, 0.4), 1e-9);
    if (d.kind == DragModel::Kind::power_sum) {
      EXPECT_EQ(back.title, "case c");
      ASSERT_EQ(back.terms.size(), 3u);
      EXPECT_REL(back.terms[1].fractional_volume_exponent, -0.1, 1e-9);
    }
  }
  // The sphere curve has no .RFV form.
  std::stringstream sphere;
  EXPECT_THROW(write_rfv(sphere, DragModel::sphere()), InputError);
}

TEST(DeckIo, GafRejectsOpticalValuesOutsideZeroToOne) {
  std::vector<std::string> lines = lines_of(slurp(fixture_path("oracle/default.gaf")));
  lines[8] = "1.2";  // line 9: value 8, RYV
  std::istringstream in(joined(lines));
  ModelSpec m = seed_1985_model();
  EXPECT_EQ(input_error([&] { read_gaf(in, "bad.gaf", m); }).where(), "bad.gaf:9 RYV");
  // Each within 0 to 1, but together more than all the light: named at TYV,
  // in this file (it was named against the deck, as a scenario field).
  lines[8] = "0.9";
  std::istringstream sum(joined(lines));
  const InputError e = input_error([&] { read_gaf(sum, "big.gaf", m); });
  EXPECT_EQ(e.where(), "big.gaf:10 TYV");
  EXPECT_NE(std::string(e.what()).find("AYV + RYV + TYV must be at most 1, within 0.03 (got 0.001 + 0.9 + 0.885 = 1.786)"),
            std::string::npos) << e.what();
  // The IR band adds AYR, RYR and TYR, as the model does; EYR, the
  // emissivity between them, is not light the film takes (QA: AYR 0.5 passed
  // here and the model refused it against the deck; EYR 0.5 was refused).
  lines = lines_of(slurp(fixture_path("oracle/default.gaf")));
  lines[10] = "0.5";  // line 11: value 10, AYR
  std::istringstream ayr(joined(lines));
  const InputError ir = input_error([&] { read_gaf(ayr, "ayr.gaf", m); });
  EXPECT_EQ(ir.where(), "ayr.gaf:14 TYR");
  EXPECT_NE(std::string(ir.what()).find("AYR + RYR + TYR must be at most 1, within 0.03 (got 0.5 + 0.127 + 0.842 = 1.469)"),
            std::string::npos) << ir.what();
  lines = lines_of(slurp(fixture_path("oracle/default.gaf")));
  lines[11] = "0.5";  // line 12: value 11, EYR
  std::istringstream eyr(joined(lines));
  EXPECT_NO_THROW(read_gaf(eyr, "eyr.gaf", m));
  EXPECT_EQ(m.film.ir_emissivity, 0.5);
}

// The gas and film constants the scenario limits are refused at their line,
// in the file's units (a CV of 1e30 was named as model.gas.cv_JpkgK against the deck).
TEST(DeckIo, GafRefusesConstantsOutsideTheScenarioLimitsInItsUnits) {
  const struct {
    std::size_t line;
    const char* value;
    const char* where;
    const char* text;
  } cases[] = {
      {3, "2", "BET", "must be between 0 and 1.5 (got 2)"},
      {4, "0", "GAM", "must be between 18.59 and 18580 ft lbf/(lb R) (got 0)"},
      {5, "1e30", "CV", "must be between 18.59 and 3717 ft lbf/(lb R) (got 1e+30)"},
      {6, "5000", "CF", "must be between 18.59 and 1858 ft lbf/(lb R) (got 5000)"},
      {7, "0.1", "WOW", "must be between 0.0005203 and 0.02601 lb/(ft2 mil) (got 0.1)"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> lines = lines_of(slurp(fixture_path("oracle/default.gaf")));
    lines[c.line - 1] = c.value;
    std::istringstream in(joined(lines));
    ModelSpec m = seed_1985_model();
    const InputError e = input_error([&] { read_gaf(in, "range.gaf", m); });
    EXPECT_EQ(e.where(), "range.gaf:" + std::to_string(c.line) + " " + c.where);
    EXPECT_NE(std::string(e.what()).find(c.text), std::string::npos) << e.what();
  }
  // Values at the printed limits are within them, and within the scenario's.
  for (const auto& [line, value] : {std::pair<std::size_t, const char*>{4, "18580"}, {5, "18.59"}, {6, "1858"}, {7, "0.0005203"}, {7, "0.02601"}}) {
    std::vector<std::string> lines = lines_of(slurp(fixture_path("oracle/default.gaf")));
    lines[line - 1] = value;
    std::istringstream in(joined(lines));
    Scenario s = default_scenario();
    EXPECT_NO_THROW(read_gaf(in, "limit.gaf", s.model)) << line << " " << value;
    EXPECT_NO_THROW(FlightModel{s}) << line << " " << value;
  }
  // And the .CMV's added mass CM at its line, to the scenario's limit.
  std::vector<std::string> cmv = lines_of(slurp(fixture_path("oracle/carlson.cmv")));
  cmv[15] = "7";
  std::istringstream in(joined(cmv));
  ModelSpec m = seed_1985_model();
  const InputError e = input_error([&] { read_cmv(in, "range.cmv", m); });
  EXPECT_EQ(e.where(), "range.cmv:16 CM");
  EXPECT_NE(std::string(e.what()).find("must be between 0 and 5 (got 7)"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace ascent
