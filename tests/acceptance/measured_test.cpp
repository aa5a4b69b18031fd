// Measured flights: the CSV reader, the noise estimate, the comparison and
// its segments, and the drag inversion against the seed's own FINDCD.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "ascent/compare.hpp"
#include "ascent/deck_io.hpp"
#include "ascent/diagnosis.hpp"
#include "ascent/drag_inversion.hpp"
#include "ascent/drag_regression.hpp"
#include "ascent/error.hpp"
#include "ascent/flight_data.hpp"
#include "ascent/scenario_json.hpp"
#include "ascent/simulation.hpp"
#include "ascent/sun.hpp"
#include "core/oracle_units.hpp"
#include "hidden_flight.hpp"
#include "test_support.hpp"

namespace ascent {
namespace {

TEST(MeasuredCsv, ReadsFeetSkipsBadRowsByLineAndAveragesRepeatedTimes) {
  const std::string csv =
      "# a comment\n"
      "time_s,altitude_ft,gas_temperature_K\n"
      "0,4100,280\n"
      "10,4300,279.5\n"
      "10,4310,\n"      // line 5: the same time again
      "20,oops,279\n"   // line 6: not a number
      "5,4400,279\n"    // line 7: goes back in time, read in its place
      "10,4320,\n"      // line 8: the time of lines 4 and 5 again
      "30,4700,278.9\n"
      "40,4900,278.5\n";
  MeasuredReadOptions o;
  o.detect_release = false;
  const MeasuredReadReport r = read_measured_csv(csv, "flight.csv", o);
  ASSERT_EQ(r.flight.time_s.size(), 5u);
  EXPECT_NEAR(r.flight.altitude_m[0], 4100 * 0.3048, 1e-9);
  EXPECT_EQ(r.flight.time_s[1], 5.0);
  EXPECT_NEAR(r.flight.altitude_m[1], 4400 * 0.3048, 1e-9);
  EXPECT_NEAR(r.flight.altitude_m[2], 4310 * 0.3048, 1e-9);  // the three rows at t = 10 s averaged
  EXPECT_NEAR(r.flight.gas_temperature_K[2], 279.5, 1e-12);
  ASSERT_EQ(r.warnings.size(), 3u);
  EXPECT_EQ(r.warnings[0].rfind("line 6:", 0), 0u) << r.warnings[0];
  EXPECT_EQ(r.warnings[1].rfind("line 5:", 0), 0u) << r.warnings[1];
  EXPECT_EQ(r.warnings[2].rfind("line 8:", 0), 0u) << r.warnings[2];
  EXPECT_EQ(r.skipped_rows, 1);
  EXPECT_EQ(r.merged_rows, 2);
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("1 row steps back in time"), std::string::npos) << r.notes[0];
  EXPECT_EQ(r.flight.gas_temperature_K.size(), 5u);
}

// Found by QA: GPS glitches (rows 3 km off, alone, in pairs of opposite
// sign, or a run of six) were read as flight, and a clean record's misfit
// rose from 10 m to 326 m without a word. A burst's apex is kept: the fall
// after it is fast one way only.
TEST(MeasuredCsv, GpsGlitchesAreSkippedAndABurstIsKept) {
  std::string csv = "time_s,altitude_m\n";
  std::vector<double> truth;
  for (int k = 0; k <= 200; ++k) {
    const double t = 30.0 * k;
    // Up at 5 m/s to 30 km, then a fall at 100 m/s.
    const double z = t <= 5748.0 ? 1260.0 + 5.0 * t : 30000.0 - 100.0 * (t - 5748.0);
    if (z < 1000.0) break;
    double logged = z;
    if (k == 50) logged += 3135.0;                   // alone
    if (k == 90) logged += 3000.0;                   // a pair of opposite signs
    if (k == 91) logged -= 2500.0;
    if (k >= 120 && k < 126) logged -= 3000.0;       // a run of six
    csv += format_number(t) + "," + format_number(logged) + "\n";
    truth.push_back(z);
  }
  MeasuredReadOptions o;
  o.detect_release = false;
  const MeasuredReadReport r = read_measured_csv(csv, "glitches.csv", o);
  EXPECT_EQ(r.skipped_rows, 9);
  ASSERT_EQ(r.flight.time_s.size(), truth.size() - 9);
  for (std::size_t k = 0; k < r.flight.time_s.size(); ++k)
    EXPECT_EQ(r.flight.altitude_m[k], truth[static_cast<std::size_t>(r.flight.time_s[k] / 30.0)]) << r.flight.time_s[k];
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("GPS glitch"), std::string::npos) << r.warnings[0];
  const double top = *std::max_element(r.flight.altitude_m.begin(), r.flight.altitude_m.end());
  EXPECT_GT(top, 29900.0) << "the burst's apex is kept";
}

// QA: four rows 500 m off among 60 s rows (8 m/s away and back, under the
// 50 m/s above) were kept, and the diagnosis of a drag off by 15 % said
// something else was missing. Rows off the line through their neighbours by
// more than 10 times the record's scatter about such lines go too; the noisy
// rows, the float's oscillation and a burst's apex stay (SHAB15V's APRS log
// has four such rows, 250 to 470 m under its smooth climb, each between two
// regular fixes).
TEST(MeasuredCsv, RowsFarOffTheirNeighboursLineOnASparseRecordAreGlitches) {
  test::Noise noise(7);
  std::string csv = "time_s,altitude_m\n";
  int spikes = 0;
  for (int k = 0; k <= 240; ++k) {
    const double t = 60.0 * k;
    // Up at 5 m/s to 30 km, a float oscillating by 20 m, then a burst and a fall at 30 m/s.
    double z = t <= 5748.0 ? 1260.0 + 5.0 * t : 30000.0 + 20.0 * std::sin((t - 5748.0) / 200.0 * 6.283);
    if (t > 12000.0) z = 30000.0 - 30.0 * (t - 12000.0);
    if (z < 1000.0) break;
    z += noise.gaussian(10.0);
    if (k == 30 || k == 150) z += 500.0, ++spikes;
    if (k == 60 || k == 170) z -= 500.0, ++spikes;
    csv += format_number(t) + "," + format_number(z) + "\n";
  }
  MeasuredReadOptions o;
  o.detect_release = false;
  const MeasuredReadReport r = read_measured_csv(csv, "spikes.csv", o);
  EXPECT_EQ(r.skipped_rows, spikes);
  ASSERT_EQ(r.warnings.size(), 4u);
  EXPECT_NE(r.warnings[0].find("line 32: "), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("off the line through its two neighbours on each side"), std::string::npos) << r.warnings[0];
  const double top = *std::max_element(r.flight.altitude_m.begin(), r.flight.altitude_m.end());
  EXPECT_GT(top, 29980.0) << "the float and the burst's apex are kept";
}

// Found by QA: a shuffled record (packets relayed out of order) kept only the
// rows that happened to rise in time (6 of 481), and the count of rows left
// out stopped at the 50 warnings listed.
TEST(MeasuredCsv, AShuffledRecordIsReadInTimeOrderAndEveryRowLeftOutIsCounted) {
  std::vector<std::string> lines;
  for (int k = 0; k < 481; ++k) lines.push_back(std::to_string(30 * k) + "," + std::to_string(1260 + 5 * 30 * k));
  std::mt19937 engine(7);
  std::shuffle(lines.begin(), lines.end(), engine);
  std::string csv = "time_s,altitude_m\n";
  for (const std::string& l : lines) csv += l + "\n";
  for (int k = 0; k < 80; ++k) csv += "x,1\n";  // 80 bad rows
  MeasuredReadOptions o;
  o.detect_release = false;
  const MeasuredReadReport r = read_measured_csv(csv, "shuffled.csv", o);
  ASSERT_EQ(r.flight.time_s.size(), 481u);
  for (std::size_t k = 0; k < 481; ++k) EXPECT_EQ(r.flight.time_s[k], 30.0 * static_cast<double>(k));
  EXPECT_EQ(r.skipped_rows, 80);
  EXPECT_EQ(r.warnings.size(), max_measured_warnings);
}

// Found by trying the CLI: a row with extra fields was read as if its columns
// lined up, the last of two altitude_m columns was read without a word, and
// a file with CR-only line endings (old Mac) was one line.
TEST(MeasuredCsv, RowsAndHeadersWhoseColumnsCannotBeToldApartAreReported) {
  MeasuredReadOptions o;
  o.detect_release = false;
  const std::string rows = "0,1260\n60,1560\n120,1860\n180,2160\n";
  const MeasuredReadReport extra = read_measured_csv("time_s,altitude_m\n" + rows + "240,1,2,3\n300,2760,\n", "extra.csv", o);
  EXPECT_EQ(extra.flight.time_s.size(), 5u);  // the trailing empty field of line 7 is harmless
  ASSERT_EQ(extra.warnings.size(), 1u);
  EXPECT_EQ(extra.warnings[0], "line 6: has 4 fields where the header names 2; row skipped");
  const InputError twice = test::input_error([&] { read_measured_csv("time_s,altitude_m,altitude_m\n0,1260,5\n", "twice.csv", o); });
  EXPECT_NE(std::string(twice.what()).find("has more than one column named \"altitude_m\""), std::string::npos) << twice.what();
  // A repeated column that is not read is no matter.
  EXPECT_EQ(read_measured_csv("time_s,altitude_m,note,note\n" + rows, "notes.csv", o).flight.time_s.size(), 4u);
  // Decimal numbers only: strtod alone read "0x16FF" as 5887.
  const MeasuredReadReport hex = read_measured_csv("time_s,altitude_m\n" + rows + "240,0x16FF\n", "hex.csv", o);
  EXPECT_EQ(hex.flight.time_s.size(), 4u);
  ASSERT_EQ(hex.warnings.size(), 1u);
  EXPECT_EQ(hex.warnings[0],
            "line 6: no usable altitude: altitude_m \"0x16FF\" is not a number (allowed: from -1000 to 100000 m)");
  // In feet, or as a pressure, what the column takes in its own unit (QA:
  // "no usable altitude ("abc")" named neither the column nor the range).
  const MeasuredReadReport feet =
      read_measured_csv("time_s,altitude_ft\n0,4134\n60,5118\n120,6102\n180,7086\n240,abc\n", "feet.csv", o);
  ASSERT_EQ(feet.warnings.size(), 1u);
  EXPECT_EQ(feet.warnings[0], "line 6: no usable altitude: altitude_ft \"abc\" is not a number (allowed: from -3281 to "
                              "328084 ft, -1 to 100 km)");
  const Atmosphere standard = Atmosphere::us_standard_1962();
  MeasuredReadOptions in_air = o;
  in_air.atmosphere = &standard;
  const MeasuredReadReport hpa =
      read_measured_csv("time_s,pressure_hPa\n0,870\n60,840\n120,810\n180,780\n240,1e308\n", "hpa.csv", in_air);
  ASSERT_EQ(hpa.warnings.size(), 1u);
  EXPECT_EQ(hpa.warnings[0], "line 6: no usable altitude: pressure_hPa \"1e308\" is out of range (allowed: above 0 and "
                             "at most 1100 hPa)");
  // A time beyond 30 days is a bad row (it was reported as integration.stop_time_s).
  const MeasuredReadReport far = read_measured_csv("time_s,altitude_m\n" + rows + "1e12,2760\n", "far.csv", o);
  EXPECT_EQ(far.flight.time_s.size(), 4u);
  ASSERT_EQ(far.warnings.size(), 1u);
  EXPECT_EQ(far.warnings[0], "line 6: time 1e+12 s is more than 30 days from the record's start or release");
  std::string cr = "time_s,altitude_m\n" + rows;
  std::replace(cr.begin(), cr.end(), '\n', '\r');
  EXPECT_EQ(read_measured_csv(cr, "mac.csv", o).flight.altitude_m.back(), 2160.0);
}

// Found by QA: a file cut short in its last row read the 21573 m cut to
// "21" as 21 m; only a row that ends the file without its line break and
// short of the header's fields is taken as cut.
TEST(MeasuredCsv, ARowTheFileWasCutShortInIsSkipped) {
  MeasuredReadOptions o;
  o.detect_release = false;
  const std::string rows = "0,1260,280\n60,1560,279\n120,1860,278\n180,2160,277\n";
  const MeasuredReadReport cut = read_measured_csv("time_s,altitude_m,gas_temperature_K\n" + rows + "240,21", "cut.csv", o);
  EXPECT_EQ(cut.flight.time_s.size(), 4u);
  ASSERT_EQ(cut.warnings.size(), 1u);
  EXPECT_EQ(cut.warnings[0], "line 6: ends the file without a line break and with 2 of the 3 fields the header names: "
                             "the file was cut short in this row; row skipped");
  // With its line break, or all its fields, the last row is read.
  EXPECT_EQ(read_measured_csv("time_s,altitude_m,gas_temperature_K\n" + rows + "240,2460\n", "short.csv", o).flight.time_s.size(), 5u);
  EXPECT_EQ(read_measured_csv("time_s,altitude_m,gas_temperature_K\n" + rows + "240,2460,276", "whole.csv", o).flight.time_s.size(), 5u);
}

// QA: a 4 Hz record with 5 m of noise lost 8101 of its 97132 rows as GPS
// glitches, since 5 m between rows a quarter of a second apart is 20 m/s.
// A glitch must also lie 10 times the record's scatter off its neighbours.
TEST(MeasuredCsv, ADenseRecordsNoiseIsNotTakenForGlitches) {
  test::Noise noise(3);
  std::string csv = "time_s,altitude_m\n";
  for (int k = 0; k < 4000; ++k) {
    const double t = 0.25 * k;
    double z = 1260.0 + 5.0 * t + noise.gaussian(5.0);
    if (k == 2000) z += 800.0;  // one real glitch: row 2001, after the header line 2002
    csv += format_number(t) + "," + format_number(z) + "\n";
  }
  MeasuredReadOptions o;
  o.detect_release = false;
  const MeasuredReadReport r = read_measured_csv(csv, "dense.csv", o);
  EXPECT_EQ(r.skipped_rows, 1);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("line 2002: "), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("more than 10 times the record's scatter"), std::string::npos) << r.warnings[0];
}

// QA: a file cut inside the last number of its last row ("20400.0,21" of
// 21573 m), with all the row's fields, was read as 21 m. Unterminated and far
// off the line through the rows before it, the row is taken as cut; with its
// line break, or near that line, it is read.
TEST(MeasuredCsv, ALastRowCutInItsLastNumberIsSkipped) {
  MeasuredReadOptions o;
  o.detect_release = false;
  std::string rows = "time_s,altitude_m\n";
  for (int k = 0; k < 10; ++k) rows += std::to_string(18000 + 300 * k) + "," + std::to_string(20000 + 150 * k) + "\n";
  // The rows climb 0.5 m/s, so the line through the last four is at 21500 m
  // at 21000 s: 21479 m above the cut row's 21 m.
  const MeasuredReadReport cut = read_measured_csv(rows + "21000.0,21", "cut.csv", o);
  EXPECT_EQ(cut.flight.time_s.size(), 10u);
  ASSERT_EQ(cut.warnings.size(), 1u);
  EXPECT_EQ(cut.warnings[0], "line 12: ends the file without a line break, and its altitude 21 m lies 21479 m off the "
                             "line through the four rows before it (more than 100 m): the file was cut short in this "
                             "row; row skipped");
  EXPECT_EQ(read_measured_csv(rows + "21000.0,21\n", "ended.csv", o).flight.time_s.size(), 11u);
  EXPECT_EQ(read_measured_csv(rows + "21000.0,21500", "whole.csv", o).flight.time_s.size(), 11u);
  // A cut can have shortened the altitude only when it is the row's last
  // field (QA: SHAB10V's real last fix, 6354 m after a 51-minute gap, its
  // altitude the 7th of 8 fields, was skipped as cut).
  std::string three = "time_s,altitude_m,gas_temperature_K\n";
  for (int k = 0; k < 10; ++k)
    three += std::to_string(18000 + 300 * k) + "," + std::to_string(20000 + 150 * k) + ",250\n";
  const MeasuredReadReport fell = read_measured_csv(three + "24000.0,8000,25", "fell.csv", o);
  EXPECT_EQ(fell.flight.time_s.size(), 11u);
  EXPECT_DOUBLE_EQ(fell.flight.altitude_m.back(), 8000.0);
}

// QA: seconds whose first row is on the ground at the site 5000 s "after
// release", climbing at once, were compared as they were: 11 km off, and the
// diagnosis explained it by vertical air motion. Release is that first row.
TEST(MeasuredCsv, SecondsThatStartOnTheGroundLongAfterReleaseCountFromTheFirstRow) {
  MeasuredReadOptions o;
  o.launch_elevation_m = 1260.0;
  std::string late = "time_s,altitude_m\n";
  for (int k = 0; k < 20; ++k) late += std::to_string(5000 + 30 * k) + "," + std::to_string(1262 + 150 * k) + "\n";
  const MeasuredReadReport r = read_measured_csv(late, "late.csv", o);
  ASSERT_EQ(r.flight.time_s.size(), 20u);
  EXPECT_EQ(r.flight.time_s.front(), 0.0);
  EXPECT_EQ(r.launch_offset_s, 5000.0);
  ASSERT_FALSE(r.notes.empty());
  EXPECT_EQ(r.notes[0], "the record starts on the ground at the launch site at 5000 s (line 2) and climbs at once, "
                        "so time_s does not count from release: release is taken at its first row, and times count "
                        "from it");
  // A minute late is the logger's start, not another clock: read as it is.
  std::string minute = "time_s,altitude_m\n";
  for (int k = 0; k < 20; ++k) minute += std::to_string(50 + 30 * k) + "," + std::to_string(1262 + 150 * k) + "\n";
  EXPECT_EQ(read_measured_csv(minute, "minute.csv", o).flight.time_s.front(), 50.0);
}

// Found by QA: rows before time 0 were left out of comparisons without a
// word, also when the balloon was in the air there; and a record of clock
// times, or one that starts well below the launch site, had no note.
TEST(MeasuredCsv, RowsBeforeReleaseAndTheClockAndAGroundBelowTheSiteAreNoted) {
  MeasuredReadOptions o;
  o.launch_elevation_m = 1260.0;
  std::string early = "time_s,altitude_m\n";
  for (int k = -10; k <= 20; ++k) early += std::to_string(60 * k) + "," + std::to_string(1260 + 300 * (k + 10)) + "\n";
  const MeasuredReadReport airborne = read_measured_csv(early, "early.csv", o);
  EXPECT_EQ(airborne.flight.time_s.size(), 31u);  // the rows are kept; comparisons leave them out
  ASSERT_FALSE(airborne.notes.empty());
  EXPECT_EQ(airborne.notes.back(), "10 rows (from line 2, at -600 s) come before release, time 0, and are left out of "
                                   "comparisons: they rise to 3960 m, 2700 m above launch.elevation_m, so the balloon "
                                   "is in the air before time 0: do its times count from release?");
  std::string clock = "time_utc,altitude_m\n";
  for (int k = 0; k < 20; ++k) {
    const int minute_of_day = 23 * 60 + 40 + k;  // 23:40 to 00:19
    char line[64];
    std::snprintf(line, sizeof line, "%02d:%02d:00,%d\n", minute_of_day / 60 % 24, minute_of_day % 60, 1260 + 300 * k);
    clock += line;
  }
  const MeasuredReadReport clocked = read_measured_csv(clock, "clock.csv", o);
  EXPECT_EQ(clocked.flight.time_s.back(), 19 * 60.0);  // past midnight
  EXPECT_NE(std::find(clocked.notes.begin(), clocked.notes.end(), "times count from its first row (line 2), taken as release"),
            clocked.notes.end());
  std::string below = "time_s,altitude_m\n";
  for (int k = 0; k < 20; ++k) below += std::to_string(60 * k) + "," + std::to_string(1107 + 300 * k) + "\n";
  const MeasuredReadReport low = read_measured_csv(below, "below.csv", o);
  EXPECT_NE(std::find(low.notes.begin(), low.notes.end(),
                      "the record starts at 1107 m, 153 m below launch.elevation_m (1260 m): is it the same site?"),
            low.notes.end());
  for (const std::string& n : low.notes) EXPECT_EQ(n.find("before release"), std::string::npos) << n;
}

// Found by QA: the optional columns were read as given (a gas at -5 K or
// 1e9 K gave an rmse of 4.47e8 K), and a cell that was not a number was
// dropped without a word. Each is now skipped with its line, its column and
// what is allowed, and its row's altitude is kept.
TEST(MeasuredCsv, OptionalReadingsThatAreNotNumbersOrOutOfRangeAreSkippedByLineAndTheRowKept) {
  MeasuredReadOptions o;
  o.detect_release = false;
  const std::string csv =
      "time_s,altitude_m,gas_temperature_K,film_temperature_K,ascent_rate_mps,pressure_Pa\n"
      "0,1260,-5,290,5,87000\n"      // line 2: a gas below 100 K
      "60,1500,1e9,0,5,86000\n"      // line 3: a gas far too warm, a film at 0 K
      "120,1800,abc,290,1e9,85000\n" // line 4: a gas that is not a number, a rate beyond 100 m/s
      "180,2100,290,290,-1e9,-5\n"   // line 5: a rate beyond -100 m/s, a negative pressure
      "240,2400,nan,1e12,5,2e5\n"    // line 6: "nan", a film beyond 400 K, a pressure above 110000 Pa
      "300,2700,280,280,5,80000\n"
      "360,3000,,280,5,79000\n";     // a blank cell is a missing reading, not a warning
  const MeasuredReadReport r = read_measured_csv(csv, "cells.csv", o);
  ASSERT_EQ(r.flight.time_s.size(), 7u);  // every row kept, with its altitude
  EXPECT_EQ(r.flight.altitude_m[4], 2400.0);
  EXPECT_EQ(r.skipped_rows, 0);
  ASSERT_EQ(r.flight.gas_temperature_K.size(), 7u);
  for (int i : {0, 1, 2, 4, 6}) EXPECT_TRUE(std::isnan(r.flight.gas_temperature_K[i])) << i;
  EXPECT_EQ(r.flight.gas_temperature_K[3], 290.0);
  EXPECT_TRUE(std::isnan(r.flight.film_temperature_K[1]));
  EXPECT_TRUE(std::isnan(r.flight.film_temperature_K[4]));
  EXPECT_TRUE(std::isnan(r.flight.ascent_rate_mps[2]));
  EXPECT_TRUE(std::isnan(r.flight.ascent_rate_mps[3]));
  EXPECT_TRUE(std::isnan(r.flight.pressure_Pa[3]));
  EXPECT_TRUE(std::isnan(r.flight.pressure_Pa[4]));
  EXPECT_EQ(r.flight.pressure_Pa[5], 80000.0);
  const std::vector<std::string> expected = {
      "line 2: gas_temperature_K \"-5\" is out of range (allowed: from 100 to 400 K); cell skipped, the row kept",
      "line 3: gas_temperature_K \"1e9\" is out of range (allowed: from 100 to 400 K); cell skipped, the row kept",
      "line 3: film_temperature_K \"0\" is out of range (allowed: from 100 to 400 K); cell skipped, the row kept",
      "line 4: gas_temperature_K \"abc\" is not a number (allowed: from 100 to 400 K); cell skipped, the row kept",
      "line 4: ascent_rate_mps \"1e9\" is out of range (allowed: from -100 to 100 m/s); cell skipped, the row kept",
      "line 5: pressure_Pa \"-5\" is out of range (allowed: above 0 and at most 110000 Pa); cell skipped, the row kept",
      "line 5: ascent_rate_mps \"-1e9\" is out of range (allowed: from -100 to 100 m/s); cell skipped, the row kept",
      "line 6: pressure_Pa \"2e5\" is out of range (allowed: above 0 and at most 110000 Pa); cell skipped, the row kept",
      "line 6: gas_temperature_K \"nan\" is not a number (allowed: from 100 to 400 K); cell skipped, the row kept",
      "line 6: film_temperature_K \"1e12\" is out of range (allowed: from 100 to 400 K); cell skipped, the row kept",
  };
  EXPECT_EQ(r.warnings, expected);
  // Cells skipped are not bad rows: a record of them is still read.
  std::string all_bad = "time_s,altitude_m,gas_temperature_K\n";
  for (int k = 0; k < 10; ++k) all_bad += std::to_string(60 * k) + "," + std::to_string(1260 + 300 * k) + ",-5\n";
  const MeasuredReadReport bad = read_measured_csv(all_bad, "cold.csv", o);
  EXPECT_EQ(bad.flight.time_s.size(), 10u);
  EXPECT_EQ(bad.warnings.size(), 10u);
}

// Found by QA: a 5 MB cell was quoted whole (a 5,000,455-byte message), and a
// UTF-16 file was read as bytes ("found \xEF\xBF\xBD\xEF\xBF\xBDt").
TEST(MeasuredCsv, ALongCellIsQuotedShortAndAUtf16FileIsRefusedAsNotUtf8) {
  MeasuredReadOptions o;
  o.detect_release = false;
  const std::string rows = "0,1260\n60,1560\n120,1860\n180,2160\n";
  const MeasuredReadReport r =
      read_measured_csv("time_s,altitude_m\n" + rows + "240," + std::string(5000000, '1') + "\n", "long.csv", o);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0], "line 6: no usable altitude: altitude_m \"" + std::string(40, '1') +
                             "\"... (5000000 characters) is out of range (allowed: from -1000 to 100000 m)");
  const InputError header = test::input_error(
      [&] { read_measured_csv(std::string(100000, 'x') + ",altitude_m\n" + rows, "header.csv", o); });
  EXPECT_LT(std::string(header.what()).size(), 300u) << std::string(header.what()).substr(0, 300);
  // UTF-16 with its byte-order mark, either way round, and without one (NUL bytes).
  std::string utf16 = "\xFF\xFE";
  for (char c : std::string("time_s,altitude_m\n") + rows) utf16 += std::string(1, c) + '\0';
  const InputError le = test::input_error([&] { read_measured_csv(utf16, "utf16.csv", o); });
  EXPECT_EQ(le.where(), "utf16.csv");
  EXPECT_NE(std::string(le.what()).find("is UTF-16 text"), std::string::npos) << le.what();
  EXPECT_NE(std::string(le.what()).find("must be UTF-8 or ASCII text"), std::string::npos) << le.what();
  const InputError be = test::input_error([&] { read_measured_csv("\xFE\xFF" + utf16.substr(2), "be.csv", o); });
  EXPECT_NE(std::string(be.what()).find("is UTF-16 text"), std::string::npos) << be.what();
  const InputError nul = test::input_error([&] { read_measured_csv(utf16.substr(2), "nul.csv", o); });
  EXPECT_EQ(nul.where(), "nul.csv:1");
  EXPECT_NE(std::string(nul.what()).find("must be UTF-8 or ASCII text"), std::string::npos) << nul.what();
  const InputError utf32 =
      test::input_error([&] { read_measured_csv(std::string("\xFF\xFE\0\0t\0\0\0", 8), "utf32.csv", o); });
  EXPECT_NE(std::string(utf32.what()).find("is UTF-32 text"), std::string::npos) << utf32.what();
}

TEST(MeasuredCsv, FindsReleaseInARecordThatStartsOnTheGround) {
  std::string csv = "time_utc,altitude_m\n";
  for (int i = 0; i < 60; ++i) {
    const double t = i * 10.0;
    const double z = t < 200.0 ? 1250.0 : 1250.0 + 5.0 * (t - 200.0);
    char line[80];
    std::snprintf(line, sizeof line, "2026-09-15T20:%02d:%02dZ,%.1f\n", 30 + i / 6, (i % 6) * 10, z);
    csv += line;
  }
  const MeasuredReadReport r = read_measured_csv(csv, "log.csv");
  EXPECT_NEAR(r.launch_offset_s, 200.0, 10.0);
  EXPECT_NEAR(r.flight.time_s.front(), 0.0, 1e-9);
  EXPECT_NEAR(r.flight.altitude_m.front(), 1250.0, 1e-9);
}

// Found by QA: release found on the pad came 3 to 9 s late, because a line
// through the first airborne rows ignores the climb's first seconds from rest,
// and a record with nothing hidden in it left 11 to 13 m rms without noise
// (and a "significant" drag effect with noise). With the balloon's
// acceleration at release the climb from rest is fitted instead.
TEST(MeasuredCsv, ReleaseOnThePadIsFittedToTheClimbFromRest) {
  const Scenario s = default_scenario();
  const FlightModel model(s);
  for (const double interval_s : {1.0, 10.0, 60.0}) {
    SimulationOptions so;
    for (double t = 0.0; t <= 1800.0; t += interval_s) so.sample_times_s.push_back(t);
    so.diagnostics = false;
    so.stop_time_s = 1800.0;
    const SimulationResult flight = simulate(model, so);
    const std::vector<double>& z = flight.trajectory.column(Channel::altitude_m);
    std::string csv = "time_s,altitude_m\n";
    for (double t = 0.0; t < 1200.0; t += interval_s) csv += format_number(t) + "," + format_number(z.front()) + "\n";
    for (std::size_t k = 1; k < z.size(); ++k) csv += format_number(1200.0 + so.sample_times_s[k]) + "," + format_number(z[k]) + "\n";
    const MeasuredReadReport fitted = read_measured_csv(csv, "pad.csv", read_options_for(s, model.atmosphere()));
    EXPECT_NEAR(fitted.launch_offset_s, 1200.0, 1.5) << interval_s << " s rows";
    const MeasuredReadReport line_only = read_measured_csv(csv, "pad.csv");
    EXPECT_GT(line_only.launch_offset_s, 1202.5) << interval_s << " s rows: the line's lag this test is about";
    // With 10 m of noise on 60 s rows the release scattered by 17.5 s rms
    // over these twenty noise seeds when fitted through 1000 m; through
    // 3000 m, with the speed's drift and its change, by 3.15 s.
    if (interval_s != 60.0) continue;
    double sum_squares = 0.0;
    for (std::uint32_t seed = 1; seed <= 20; ++seed) {
      test::Noise noise(seed);
      std::string noisy = "time_s,altitude_m\n";
      for (double t = 0.0; t < 1200.0; t += interval_s) noisy += format_number(t) + "," + format_number(z.front() + noise.gaussian(10.0)) + "\n";
      for (std::size_t k = 1; k < z.size(); ++k)
        noisy += format_number(1200.0 + so.sample_times_s[k]) + "," + format_number(z[k] + noise.gaussian(10.0)) + "\n";
      const double error_s = read_measured_csv(noisy, "pad.csv", read_options_for(s, model.atmosphere())).launch_offset_s - 1200.0;
      EXPECT_LT(std::abs(error_s), 10.0) << "seed " << seed;
      sum_squares += error_s * error_s;
    }
    std::printf("  60 s rows, 10 m noise: release within %.2f s rms\n", std::sqrt(sum_squares / 20.0));
    EXPECT_LT(std::sqrt(sum_squares / 20.0), 3.5);
  }
}

// Found by QA: a UTC record that starts on the ground at the launch site an
// hour after launch.time_utc, and climbs at once, was counted from
// launch.time_utc (9,328 m rms against the model).
TEST(MeasuredCsv, AUtcRecordStartingOnThePadAfterTheLaunchTimeIsReleasedAtItsFirstRow) {
  const double launch = unix_seconds_from_iso8601("2026-09-15T20:40:00Z", "t");
  std::string csv = "time_utc,altitude_m\n";
  for (double t = 0.0; t <= 3000.0; t += 30.0)
    csv += iso8601_from_unix_seconds(launch + 3600.0 + t) + "," + std::to_string(1262.0 + 5.0 * t) + "\n";
  MeasuredReadOptions o;
  o.release_unix_s = launch;
  o.launch_elevation_m = 1260.0;
  const MeasuredReadReport r = read_measured_csv(csv, "late.csv", o);
  EXPECT_EQ(r.launch_offset_s, 3600.0);
  EXPECT_EQ(r.flight.time_s.front(), 0.0);
  ASSERT_TRUE(r.release_utc.has_value());
  EXPECT_EQ(*r.release_utc, "2026-09-15T21:40:00Z");
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes[0].find("starts on the ground at the launch site, 1 h after"), std::string::npos) << r.notes[0];
  // 200 m above the site it is a record that started after release, and keeps its times.
  o.launch_elevation_m = 1060.0;
  EXPECT_EQ(read_measured_csv(csv, "late.csv", o).launch_offset_s, 0.0);
}

// Found by QA: a UTC record with pad time, released an hour after
// launch.time_utc, got no note that its sun is not the scenario's.
TEST(MeasuredCsv, AUtcPadRecordReleasedAnHourLateSaysSo) {
  const double launch = unix_seconds_from_iso8601("2026-09-15T20:40:00Z", "t");
  std::string csv = "time_utc,altitude_m\n";
  for (double t = 3000.0; t <= 6000.0; t += 30.0)
    csv += iso8601_from_unix_seconds(launch + t) + "," + std::to_string(t < 3600.0 ? 1260.0 : 1260.0 + 5.0 * (t - 3600.0)) + "\n";
  MeasuredReadOptions o;
  o.release_unix_s = launch;
  const MeasuredReadReport r = read_measured_csv(csv, "late-pad.csv", o);
  EXPECT_NEAR(r.launch_offset_s, 3600.0, 1.0);
  const bool noted = std::any_of(r.notes.begin(), r.notes.end(), [](const std::string& n) {
    return n.find("1 h after launch.time_utc: set launch.time_utc") != std::string::npos;
  });
  EXPECT_TRUE(noted) << (r.notes.empty() ? std::string() : r.notes.back());
}

// QA: gas and film temperatures in degrees F (as the page's imperial
// trajectory CSV writes them) or C were dropped without a word.
TEST(MeasuredCsv, TemperaturesInDegreesCelsiusOrFahrenheitAreRead) {
  const std::string csv =
      "time_s,altitude_m,gas_temperature_F,film_temperature_C\n0,1260,50,10\n60,1560,-400,-273.15\n120,1860,32,0\n";
  MeasuredReadOptions o;
  o.detect_release = false;
  const MeasuredReadReport r = read_measured_csv(csv, "degrees.csv", o);
  ASSERT_EQ(r.flight.gas_temperature_K.size(), 3u);
  EXPECT_NEAR(r.flight.gas_temperature_K[0], 283.15, 1e-9);
  EXPECT_NEAR(r.flight.film_temperature_K[0], 283.15, 1e-9);
  EXPECT_NEAR(r.flight.gas_temperature_K[2], 273.15, 1e-9);
  EXPECT_TRUE(std::isnan(r.flight.gas_temperature_K[1]));
  EXPECT_TRUE(std::isnan(r.flight.film_temperature_K[1]));
  EXPECT_EQ(r.skipped_cells, 2);
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_NE(r.warnings[0].find("gas_temperature_F \"-400\" is out of range (allowed: from -279 to 260 \u00b0F)"), std::string::npos)
      << r.warnings[0];
}

// QA: a UTC record on the pad, released at launch.time_utc, every 60 s with
// 10 m of noise: the pad's rows put release a few seconds off, the times
// counted from there, and the 14.5 m this left against the model itself was
// "explained" by a drag exponent of -0.001. launch.time_utc between the two
// rows around the release found is taken.
TEST(MeasuredCsv, AUtcPadRecordWhoseReleaseFallsBetweenTheRowsAroundTheLaunchTimeKeepsIt) {
  const double launch = unix_seconds_from_iso8601("2026-09-15T20:40:00Z", "t");
  test::Noise noise(3);
  std::string csv = "time_utc,altitude_m\n";
  for (double t = -1800.0; t <= 3000.0; t += 60.0)
    csv += iso8601_from_unix_seconds(launch + t) + "," + format_number(1260.0 + std::max(0.0, 5.0 * t) + noise.gaussian(10.0)) + "\n";
  MeasuredReadOptions o;
  o.release_unix_s = launch;
  const MeasuredReadReport r = read_measured_csv(csv, "pad-utc.csv", o);
  ASSERT_FALSE(r.flight.time_s.empty());
  EXPECT_EQ(r.flight.time_s.front(), 0.0);
  EXPECT_EQ(r.flight.time_s[1], 60.0);
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes.front().find("which lies between the same two rows (0 s and 60 s): the record cannot place it more closely, "
                                 "so release is taken at launch.time_utc"),
            std::string::npos)
      << r.notes.front();
  EXPECT_FALSE(r.flight.release_range) << "the scenario's release is the record's: nothing for a comparison to place";
}

// QA: a fast climb (the default at 62 % free lift) on 36 s rows with 10 m of
// noise, from 600 s on the pad: the rows put its release 3.1 s late, and the
// truth itself then missed its record by 25.5 m rms. The reader gives the
// range its rows allow (8 standard errors of its fit, 5 s at least, never
// past the first row off the pad), and a comparison places the model's
// release in it, where the model's climb meets the record's.
TEST(MeasuredCsv, AComparisonPlacesTheReleaseThePadRowsFoundWhereTheModelsClimbMeetsTheRecords) {
  Scenario s = default_scenario();
  s.load.free_lift_fraction = 0.62;
  s.integration.stop_time_s = 5400.0;
  const FlightModel model(s);
  double worst_unplaced_m = 0.0;
  for (std::uint32_t seed = 1; seed <= 8; ++seed) {
    // The release between rows, at a different phase for each seed.
    const double release_s = 600.0 + 4.5 * seed;
    const std::string csv = test::pad_record_csv(s, 36.0, release_s, 5400.0, 10.0, seed);
    const MeasuredReadReport r = read_measured_csv(csv, "pad.csv", read_options_for(s, model.atmosphere()));
    ASSERT_TRUE(r.flight.release_range) << "seed " << seed;
    const double truth_s = release_s - r.launch_offset_s;  // where the release is, in the record's times
    const ReleaseRange range = *r.flight.release_range;
    EXPECT_LE(range.earliest_s, std::min(truth_s, -5.0)) << "seed " << seed;
    EXPECT_GE(range.latest_s, std::max(truth_s, 5.0)) << "seed " << seed;
    ASSERT_FALSE(r.notes.empty());
    EXPECT_NE(r.notes.back().find("a comparison places the model's release from "), std::string::npos) << r.notes.back();

    const Comparison placed = compare_flight(model, r.flight);
    ASSERT_TRUE(placed.release) << "seed " << seed;
    EXPECT_NEAR(placed.release->time_s, truth_s, 0.5) << "seed " << seed << ": found " << -truth_s << " s off";
    EXPECT_FALSE(placed.release->at_bound);
    EXPECT_GT(placed.release->standard_error_s, 0.01);
    EXPECT_LT(placed.release->standard_error_s, 0.5);
    EXPECT_LT(placed.metrics.rmse_altitude_m, 11.5) << "seed " << seed;
    // The series on the model's clock: the record's times less the shift.
    EXPECT_NEAR(placed.time_s.front(), r.flight.time_s.front() - placed.release->time_s, 1e-9);
    // The fits see the same residuals.
    const std::vector<double> fitted = altitude_errors(model, r.flight);
    ASSERT_EQ(fitted.size(), placed.altitude_error_m.size());
    for (std::size_t k = 0; k < fitted.size(); ++k) EXPECT_NEAR(fitted[k], placed.altitude_error_m[k], 1e-6);

    MeasuredFlight unplaced = r.flight;
    unplaced.release_range.reset();
    const Comparison as_found = compare_flight(model, unplaced);
    EXPECT_FALSE(as_found.release);
    worst_unplaced_m = std::max(worst_unplaced_m, as_found.metrics.rmse_altitude_m);
    std::printf("  seed %u: release found %+.2f s off, placed %+.2f +- %.2f s: rmse %.1f m (as found %.1f m)\n", seed,
                -truth_s, placed.release->time_s - truth_s, placed.release->standard_error_s,
                placed.metrics.rmse_altitude_m, as_found.metrics.rmse_altitude_m);
  }
  EXPECT_GT(worst_unplaced_m, 15.0) << "no seed's release was found far enough off for this test to mean anything";

  // A model whose climb is wrong (the scenario's 12 % free lift against the
  // record's 62 %) asks for a release beyond the range: held at its end, and
  // the note says whose the rest of the misfit is.
  const Scenario slow = default_scenario();
  const MeasuredReadReport r = read_measured_csv(test::pad_record_csv(s, 36.0, 604.5, 5400.0, 10.0, 1), "pad.csv",
                                                 read_options_for(slow, FlightModel(slow).atmosphere()));
  ASSERT_TRUE(r.flight.release_range);
  const Comparison wrong = compare_flight(FlightModel(slow), r.flight);
  ASSERT_TRUE(wrong.release);
  EXPECT_TRUE(wrong.release->at_bound);
  EXPECT_EQ(wrong.release->time_s, r.flight.release_range->earliest_s) << "the slow model's climb comes late: its release earlier";
  ASSERT_FALSE(wrong.notes.empty());
  EXPECT_NE(wrong.notes.back().find("s before the release found that its pad rows allow: it is placed there, and what is "
                                    "left of the climb's misfit is the model's (its free lift, its drag)"),
            std::string::npos)
      << wrong.notes.back();
}

// The range a reader found travels with the record in the scenario document,
// and a range that does not hold t = 0 is refused by name.
TEST(MeasuredCsv, TheReleaseRangeTravelsWithTheRecordAndIsCheckedByName) {
  MeasuredFlight m;
  m.time_s = {0.0, 60.0, 120.0, 180.0, 240.0};
  m.altitude_m = {1260.0, 1560.0, 1860.0, 2160.0, 2460.0};
  m.release_range = ReleaseRange{-12.5, 7.25};
  const MeasuredFlight back = measured_from_json(nlohmann::json::parse(measured_to_json(m).dump()), "measured");
  ASSERT_TRUE(back.release_range);
  EXPECT_EQ(back.release_range->earliest_s, -12.5);
  EXPECT_EQ(back.release_range->latest_s, 7.25);
  const auto refusal = [](const nlohmann::json& block) -> std::string {
    try {
      measured_from_json(block, "measured");
    } catch (const InputError& e) {
      return e.what();
    }
    return "(accepted)";
  };
  nlohmann::json j = nlohmann::json::parse(measured_to_json(m).dump());
  j["release_range"]["earliest_s"] = 3.0;
  EXPECT_EQ(refusal(j), "measured.release_range.earliest_s: must be between -3600 s and 0 s (got 3 s)");
  j["release_range"] = {{"earliest_s", -1.0}};
  EXPECT_EQ(refusal(j), "measured.release_range.latest_s: is required (a number)");
  MeasuredFlight none = m;
  none.release_range.reset();
  EXPECT_FALSE(nlohmann::json::parse(measured_to_json(none).dump()).contains("release_range"));
}

// A 1 Hz pad log with GPS wander (about 10 m, and one 33 m jump for a few
// seconds, as EOSS-323 has): release is the start of the sustained climb, not
// the first three rising rows on the pad (which once put t = 0 minutes early).
TEST(MeasuredCsv, FindsReleaseAtTheSustainedClimbDespiteGpsWanderOnThePad) {
  std::string csv = "time_s,altitude_m\n";
  unsigned seed = 11;
  const auto wander = [&] { return (static_cast<double>((seed = seed * 1103515245u + 12345u) >> 16 & 0x7fff) / 32767.0 - 0.5) * 20.0; };
  for (int i = 0; i < 1500; ++i) {
    const double t = i;
    double z = 1600.0 + wander();
    if (t >= 300.0 && t < 304.0) z += 33.0;
    if (t > 700.0) z = 1600.0 + 5.0 * (t - 700.0) + wander() * 0.2;
    csv += std::to_string(t) + "," + std::to_string(z) + "\n";
  }
  const MeasuredReadReport r = read_measured_csv(csv, "pad.csv");
  EXPECT_NEAR(r.launch_offset_s, 700.0, 3.0);
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes.front().find("release found 699."), std::string::npos) << r.notes.front();
  EXPECT_GE(r.flight.time_s.front(), 0.0);
  EXPECT_LT(r.flight.time_s.front(), 1.0);
}

// Found in QA: a pad before a gap of hours (another day, another site) set
// release and the ground there; one GPS spike 80 m up on the pad, or four at
// 70 m, turned the detection off; a slow climb was found 40 s late, its ground
// 12 m high. A 10 s log: pad at 1260 m until 600 s, then the climb.
TEST(MeasuredCsv, ReleaseSurvivesGapsSpikesAndSlowClimbs) {
  const auto record = [](double rate_mps, const std::map<int, double>& spikes, bool early_site) {
    std::string csv = "time_s,altitude_m\n";
    if (early_site)
      for (int i = 0; i < 10; ++i) csv += std::to_string(i * 10 - 8000) + ",780\n";
    for (int t = 0; t <= 3000; t += 10) {
      double z = 1260.0 + (t > 600 ? rate_mps * (t - 600) : 0.0);
      if (auto it = spikes.find(t); it != spikes.end()) z += it->second;
      csv += std::to_string(t) + "," + std::to_string(z) + "\n";
    }
    return csv;
  };
  struct Case {
    const char* what;
    std::string csv;
  };
  const Case cases[] = {
      {"plain", record(5.0, {}, false)},
      {"spike of 80 m", record(5.0, {{300, 80.0}}, false)},
      {"four spikes of 70 m", record(5.0, {{300, 70.0}, {310, 70.0}, {320, 70.0}, {330, 70.0}}, false)},
      {"slow climb", record(0.3, {}, false)},
      {"a pad at another site before a gap of 2.2 h", record(5.0, {}, true)},
  };
  for (const Case& c : cases) {
    MeasuredReadOptions o;
    o.launch_elevation_m = 1260.0;
    const MeasuredReadReport r = read_measured_csv(c.csv, "log.csv", o);
    EXPECT_NEAR(r.launch_offset_s, 600.0, 2.0) << c.what;
    std::string notes;
    for (const std::string& n : r.notes) notes += n + "\n";
    EXPECT_NE(notes.find("(on the ground until then, at 1260 m)"), std::string::npos) << c.what << "\n" << notes;
    EXPECT_EQ(notes.find("is it the same site?"), std::string::npos) << c.what << "\n" << notes;
  }
  const MeasuredReadReport gap = read_measured_csv(cases[4].csv, "log.csv");
  EXPECT_NE(gap.notes.front().find("10 rows before line 12 are left out: a gap of 2.2 h comes before the flight"),
            std::string::npos) << gap.notes.front();
}

// Found by fuzzing: a record whose first rows are all far above its lowest
// early row has no rows before its climb, and the pad's median was taken of none.
TEST(MeasuredCsv, ARecordWithNoRowsBeforeItsClimbHasNoReleaseFound) {
  const std::string csv = "time_s,altitude_m\n0.0,1260.39\n60,1470\n120.0,1702.53\n240.,265.38\n540.0,3229.24\n720.0,2.04\n";
  const MeasuredReadReport r = read_measured_csv(csv, "fuzz.csv");
  EXPECT_EQ(r.launch_offset_s, 0.0);
  EXPECT_EQ(r.flight.time_s.size(), 6u);
}

// A record that never climbs 100 m (a float segment) has no release to find,
// and its note says so and where its times count from (it used to say nothing).
TEST(MeasuredCsv, ARecordThatNeverClimbsSaysWhereItsTimesCountFrom) {
  const double start = unix_seconds_from_iso8601("2026-09-15T20:40:00Z", "t");
  std::string csv = "time_utc,altitude_m\n";
  for (int k = 0; k < 60; ++k)
    csv += iso8601_from_unix_seconds(start + 60.0 * k) + "," + std::to_string(32000.0 + 40.0 * std::sin(0.1 * k)) + "\n";
  const MeasuredReadReport from_rows = read_measured_csv(csv, "float.csv");
  EXPECT_EQ(from_rows.launch_offset_s, 0.0);
  ASSERT_FALSE(from_rows.notes.empty());
  EXPECT_NE(from_rows.notes[0].find("never climbs 100 m"), std::string::npos) << from_rows.notes[0];
  EXPECT_NE(from_rows.notes[0].find("from its first row"), std::string::npos) << from_rows.notes[0];

  const MeasuredReadReport as_given = read_measured_csv("time_s,altitude_m\n600,32000\n660,32010\n720,31990\n780,32005\n", "f.csv");
  ASSERT_EQ(as_given.notes.size(), 1u);
  EXPECT_NE(as_given.notes[0].find("as time since release"), std::string::npos) << as_given.notes[0];
  EXPECT_EQ(as_given.flight.time_s.front(), 600.0);
}

// A UTC record that climbs from before launch.time_utc: its times count from
// its first row, not from a release time it contradicts (its first 31
// minutes were negative times, dropped by the comparison without a word).
TEST(MeasuredCsv, AUtcRecordAirborneBeforeTheLaunchTimeCountsFromItsFirstRow) {
  const double launch = unix_seconds_from_iso8601("2026-09-15T20:40:00Z", "t");
  std::string csv = "time_utc,altitude_m\n";
  for (double t = -1890.0; t <= 3000.0; t += 30.0)
    csv += iso8601_from_unix_seconds(launch + t) + "," + std::to_string(3810.0 + 5.0 * (t + 1890.0)) + "\n";
  MeasuredReadOptions o;
  o.release_unix_s = launch;
  const MeasuredReadReport r = read_measured_csv(csv, "early.csv", o);
  EXPECT_EQ(r.flight.time_s.front(), 0.0);
  EXPECT_NEAR(r.launch_offset_s, -1890.0, 1e-6);
  ASSERT_TRUE(r.release_utc.has_value());
  EXPECT_EQ(*r.release_utc, "2026-09-15T20:08:30Z");
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes.front().find("climbs from 1890 s before launch.time_utc"), std::string::npos) << r.notes.front();
}

// A record that starts in the climb, after release, keeps its times: they are
// seconds from release (it was once shifted to start at t = 0).
TEST(MeasuredCsv, ARecordThatStartsInTheClimbKeepsItsTimes) {
  for (const double step_s : {1.0, 300.0}) {
    std::string csv = "time_s,altitude_m\n";
    for (double t = 1200.0; t <= 4800.0; t += step_s) csv += std::to_string(t) + "," + std::to_string(1260.0 + 4.0 * t) + "\n";
    MeasuredReadOptions o;
    o.launch_elevation_m = 1260.0;
    const MeasuredReadReport r = read_measured_csv(csv, "late.csv", o);
    EXPECT_EQ(r.launch_offset_s, 0.0) << step_s;
    EXPECT_EQ(r.flight.time_s.front(), 1200.0) << step_s;
    ASSERT_EQ(r.notes.size(), 1u) << step_s;
    EXPECT_NE(r.notes[0].find("4800 m above launch.elevation_m, with no time on the ground"), std::string::npos) << r.notes[0];
  }
}

// Timestamps count from launch.time_utc when they start within 12 h of it: a
// record from 20 min after release keeps its place, and one that sits on the
// pad until 2 min after the planned time has release found there.
TEST(MeasuredCsv, TimestampsNearTheLaunchTimeCountFromIt) {
  const double launch = unix_seconds_from_iso8601("2026-09-15T20:40:00Z", "t");
  const auto record = [&](double from_s, double to_s, double release_s) {
    std::string csv = "time_utc,altitude_m\n";
    for (double t = from_s; t <= to_s; t += 10.0)
      csv += iso8601_from_unix_seconds(launch + t) + "," + std::to_string(1260.0 + 5.0 * std::max(0.0, t - release_s)) + "\n";
    return csv;
  };
  MeasuredReadOptions o;
  o.release_unix_s = launch;
  const MeasuredReadReport late = read_measured_csv(record(1200.0, 4800.0, 0.0), "late.csv", o);
  EXPECT_NEAR(late.flight.time_s.front(), 1200.0, 1e-6);
  EXPECT_EQ(late.launch_offset_s, 0.0);
  const MeasuredReadReport pad = read_measured_csv(record(-600.0, 3600.0, 120.0), "pad.csv", o);
  EXPECT_NEAR(pad.launch_offset_s, 120.0, 1e-6);
  EXPECT_NEAR(pad.flight.time_s.front(), 0.0, 1e-6);
  ASSERT_FALSE(pad.notes.empty());
  EXPECT_NE(pad.notes.front().find(", 120 s after launch.time_utc (on the ground until then, at 1260 m)"), std::string::npos)
      << pad.notes.front();
  ASSERT_TRUE(pad.release_utc.has_value());
  EXPECT_EQ(*pad.release_utc, "2026-09-15T20:42:00Z");
  // A day away from the launch time, the first row is the clock's zero, as
  // before, and a note gives the record's own release to fly at.
  o.release_unix_s = launch - 86400.0;
  const MeasuredReadReport other = read_measured_csv(record(-600.0, 3600.0, 120.0), "other-day.csv", o);
  EXPECT_NEAR(other.launch_offset_s, 720.0, 1e-6);
  EXPECT_NEAR(other.flight.time_s.front(), 0.0, 1e-6);
  ASSERT_TRUE(other.release_utc.has_value());
  EXPECT_EQ(*other.release_utc, "2026-09-15T20:42:00Z");
  EXPECT_NE(other.notes.back().find("its release is at 2026-09-15T20:42:00Z, not at launch.time_utc"), std::string::npos)
      << other.notes.back();
  // A record that starts in the air was released before its first row (QA:
  // a radiosonde heard first at 2180 m had that row called its release).
  o.launch_elevation_m = 1260.0;
  // Rows from a day and 20 minutes after launch.time_utc (20:40Z + 87600 s
  // = 21:00Z on the 16th), released 20 minutes before them: 7260 m at first.
  const MeasuredReadReport aloft = read_measured_csv(record(87600.0, 91200.0, 86400.0), "aloft.csv", o);
  ASSERT_GE(aloft.notes.size(), 2u);
  EXPECT_TRUE(std::any_of(aloft.notes.begin(), aloft.notes.end(), [](const std::string& n) {
    return n.find("its first row, already in the air, is at 2026-09-16T21:00:00Z, so its release came before") == 0;
  })) << aloft.notes[1];
  o.launch_elevation_m.reset();
  // Seconds from release carry no instant.
  EXPECT_FALSE(read_measured_csv("time_s,altitude_m\n0,1260\n60,1560\n", "s.csv", o).release_utc.has_value());
}

TEST(MeasuredCsv, TurnsPressuresIntoAltitudesInTheFlightsAtmosphere) {
  const Atmosphere standard = Atmosphere::us_standard_1962();
  MeasuredReadOptions o;
  o.atmosphere = &standard;
  o.detect_release = false;
  const MeasuredReadReport r = read_measured_csv("time_s,pressure_hPa\n0,1013.25\n60,500\n120,100\n", "p.csv", o);
  ASSERT_EQ(r.flight.altitude_m.size(), 3u);
  EXPECT_NEAR(r.flight.altitude_m[0], 0.0, 0.01);
  // 500 hPa is at 5574 m' geopotential in the standard atmosphere (standard
  // tables), 5578.9 m geometric.
  EXPECT_NEAR(r.flight.altitude_m[1], 5578.9, 2.0);
  EXPECT_THROW(read_measured_csv("time_s,pressure_hPa\n0,1000\n", "p.csv"), InputError);
}

TEST(MeasuredCsv, PressureAltitudesAreCorrectedToTheLocalSoundingLikeDataform) {
  // A sounding 15 K warmer than standard: a pressure altitude read off the
  // standard table lies below the true altitude (the warm column is taller).
  std::vector<SoundingLevel> warm = Atmosphere::us_standard_1962_levels();
  for (SoundingLevel& l : warm) l.temperature_K += 15.0;
  const Atmosphere local(warm, 0.0, 101325.0);
  const double corrected = corrected_pressure_altitude_m(10000.0, local);
  EXPECT_GT(corrected, 10300.0);
  // The corrected altitude has, locally, the pressure the standard gives the pressure altitude.
  EXPECT_NEAR(local.pressure_Pa(corrected), Atmosphere::us_standard_1962().pressure_Pa(10000.0), 0.05);
  EXPECT_NEAR(corrected_pressure_altitude_m(10000.0, Atmosphere::us_standard_1962()), 10000.0, 0.01);
}

TEST(MeasuredCsv, ReportsAFileWithoutUsableColumns) {
  try {
    read_measured_csv("t,height\n0,1\n", "bad.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("time_s"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_measured_csv("time_s,altitude_m\nx,y\nz,w\n", "bad.csv"), InputError);
}

TEST(MeasuredCsv, ReadsALogWhoseAltitudeNamesNoUnitOnlyInTheUnitGiven) {
  // A byte-order mark, a clock time without a date that passes midnight, "GPS altitude" in feet.
  const std::string csv =
      "\xEF\xBB\xBFTime,Baro altitude,GPS altitude\n"
      "23:59:40,5000,5010\n"
      "23:59:50,5100,5110\n"
      "00:00:00,5200,5210\n"
      "00:00:10,5300,5310\n";
  MeasuredReadOptions o;
  o.detect_release = false;
  try {
    read_measured_csv(csv, "eoss.csv", o);
    FAIL() << "a unit-less altitude must not be read in a guessed unit";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("GPS altitude"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("altitude_ft"), std::string::npos) << e.what();
  }
  o.altitude_unit = "ft";
  const MeasuredReadReport r = read_measured_csv(csv, "eoss.csv", o);
  ASSERT_EQ(r.flight.time_s.size(), 4u);
  EXPECT_DOUBLE_EQ(r.flight.time_s[2], 20.0);  // across midnight
  EXPECT_DOUBLE_EQ(r.flight.time_s[3], 30.0);
  EXPECT_NEAR(r.flight.altitude_m[0], 5010 * 0.3048, 1e-9);
  o.altitude_column = "baro altitude";
  EXPECT_NEAR(read_measured_csv(csv, "eoss.csv", o).flight.altitude_m[0], 5000 * 0.3048, 1e-9);
  o.altitude_column = "radar altitude";
  // The columns it has are listed (QA: EOSS spells them "Baro altitude" in
  // one file and "Baro_altitude" in another).
  try {
    read_measured_csv(csv, "eoss.csv", o);
    FAIL() << "no such column";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no column \"radar altitude\" (the altitude column asked for); its "
                                         "columns are Time, Baro altitude, GPS altitude"),
              std::string::npos)
        << e.what();
  }
}

// QA: a "time" column of seconds was told it must be a UTC date-time, though
// clock times are taken too; seconds from release go in time_s.
TEST(MeasuredCsv, ATimeColumnOfSecondsIsToldBothFormsAndWhereSecondsGo) {
  MeasuredReadOptions o;
  o.detect_release = false;
  try {
    read_measured_csv("time,altitude_m\n0.0,1260\n60,1500\n", "seconds.csv", o);
    FAIL() << "seconds in a time column";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2: time: must be a UTC date-time like 2026-06-21T05:30:00Z or a clock "
                                         "time hh:mm:ss (got \"0.0\"); seconds from release go in a column named time_s"),
              std::string::npos)
        << e.what();
  }
}

TEST(MeasuredCsv, ARecordInMetresThatRisesBeyondAnyBalloonsReachAsksWhetherItIsInFeet) {
  // A latex flight logged in feet (top 92,113 ft) read as metres.
  std::string csv = "time_s,altitude_m\n";
  for (int i = 0; i <= 60; ++i) csv += std::to_string(i * 60) + "," + std::to_string(5200 + i * 1448) + "\n";
  MeasuredReadOptions o;
  o.detect_release = false;
  const auto notes_of = [&](const std::string& text) {
    std::string all;
    for (const std::string& n : read_measured_csv(text, "eoss.csv", o).notes) all += n + "\n";
    return all;
  };
  const std::string read_as_m = notes_of(csv);
  EXPECT_NE(read_as_m.find("the record rises to 92080 m, above any balloon's reach (the highest flight reached 53.0 "
                           "km): are its altitudes in feet? Read as feet, it tops out at 28066 m"),
            std::string::npos) << read_as_m;
  // The same numbers in feet, and a record that stays within 55 km, get no such note.
  std::string in_ft = csv;
  in_ft.replace(in_ft.find("altitude_m"), 10, "altitude_ft");
  EXPECT_EQ(notes_of(in_ft).find("balloon's reach"), std::string::npos);
  std::string high = "time_s,altitude_m\n0,1200\n600,20000\n1200,40000\n1800,54990\n";
  EXPECT_EQ(notes_of(high).find("balloon's reach"), std::string::npos);
}

// Real flight logs published by others (../shared/data), read where present.
TEST(MeasuredCsv, ReadsPublishedFlightLogs) {
  const std::string dir = std::string(ASCENT_SHARED_DIR) + "/data/";
  // The highest altitude each SOURCE.md states: EOSS-322 "max GPS alt ft"
  // 92113; the RS41 "max 18277 m"; SHAB12V/14V/15V together span 1557-21107 m.
  struct Log {
    std::string path, unit, column;
    double lowest_top_m, highest_top_m;
  };
  const std::vector<Log> logs = {
      {"earthshab-solar-balloon-flights/SHAB14V-APRS.csv", "m", "", 15000.0, 21107.0},
      {"eoss-latex-flights/EOSS-322-22.csv", "ft", "GPS altitude", 92113 * 0.3048 - 5.0, 92113 * 0.3048 + 5.0},
      {"rs41-autorx-hanoi/20260708-115249_Y0532363_RS41_403000_sonde.log", "m", "alt", 18277.0 - 5.0,
       18277.0 + 5.0},
  };
  int read = 0;
  for (const Log& log : logs) {
    if (!std::ifstream(dir + log.path)) continue;
    MeasuredReadOptions o;
    o.altitude_unit = log.unit;
    o.altitude_column = log.column;
    const MeasuredReadReport r = read_measured_csv_file(dir + log.path, o);
    ++read;
    ASSERT_GT(r.flight.time_s.size(), 30u) << log.path;
    double top = 0.0;
    for (std::size_t i = 0; i < r.flight.time_s.size(); ++i) {
      if (i > 0) EXPECT_GT(r.flight.time_s[i], r.flight.time_s[i - 1]) << log.path;
      top = std::max(top, r.flight.altitude_m[i]);
    }
    EXPECT_GE(top, log.lowest_top_m) << log.path;
    EXPECT_LE(top, log.highest_top_m) << log.path;
    // Release falls between two rows (1 Hz here), where the climb's line meets the ground.
    EXPECT_GE(r.flight.time_s.front(), 0.0) << log.path;
    EXPECT_LT(r.flight.time_s.front(), 1.5) << log.path;
    if (log.path.find("EOSS-322") != std::string::npos) {
      // The log sits on the pad for nearly 15 minutes (the first three rising
      // rows of the pad's GPS wander once gave 17 s) and lifts off between
      // 883 s (1588.9 m) and 884 s (1592.6 m); found at 884.6 s.
      EXPECT_NEAR(r.launch_offset_s, 884.0, 1.0);
    }
  }
  // SHAB7V: four fixes at another site, 34.5 h of nothing, then the flight,
  // which climbs from its first row after the gap (its pad and its release
  // were once put at the fixes before the gap).
  const std::string shab7 = dir + "earthshab-solar-balloon-flights/SHAB7V-APRS.csv";
  if (std::ifstream(shab7)) {
    MeasuredReadOptions o;
    o.altitude_unit = "m";
    const MeasuredReadReport r = read_measured_csv_file(shab7, o);
    ASSERT_TRUE(r.release_utc.has_value());
    EXPECT_EQ(*r.release_utc, "2021-11-07T15:09:51Z");
    EXPECT_NEAR(r.flight.altitude_m.front(), 1277.72, 1e-9);
    EXPECT_EQ(r.flight.time_s.front(), 0.0);
    EXPECT_NE(r.notes.front().find("4 rows before line 6 are left out: a gap of 34.5 h"), std::string::npos) << r.notes.front();
  }
  if (read == 0) GTEST_SKIP() << "no published flight logs under " << dir;
}

TEST(Measured, NoiseEstimateRecoversTheNoiseOfASmoothRecord) {
  Scenario s = default_scenario();
  s.integration.stop_time_s = 10800.0;
  const MeasuredFlight m = test::synthesize(s, 15.0, 99);
  EXPECT_NEAR(estimate_noise(m.time_s, m.altitude_m), 15.0, 15.0 * 0.2);
}

// Found by QA: on a record every 10 minutes the flight's own curvature passed
// for scatter (10 m of noise read as 60 m), and a 44 m misfit was called
// "within the noise". The comparison takes the scatter of the residual when
// it is less.
TEST(Measured, TheComparisonsNoiseOfASparseRecordIsNotTheFlightsCurvature) {
  Scenario s = default_scenario();
  s.integration.stop_time_s = 6.0 * 3600.0;
  const MeasuredFlight m = test::synthesize(s, 10.0, 5, 37, 6.0 * 3600.0);  // every 600 s
  EXPECT_GT(estimate_noise(m.time_s, m.altitude_m), 30.0) << "the record's own scatter this test is about";
  // 35 second differences: a median estimate within about 35 % (it gives 6.6 m).
  EXPECT_NEAR(compare_flight(FlightModel(s), m).noise_m, 10.0, 3.5);
}

TEST(Measured, ComparisonBreaksTheErrorDownAndFindsWhereItExceedsTheNoise) {
  Scenario s = default_scenario();
  s.integration.stop_time_s = 10800.0;
  // The record: the flight with a 0.6 m/s downdraft for 20 minutes from t = 3000 s.
  Scenario truth = test::with_effect(s, "vertical_air_motion", {{"amplitude_mps", 0.6}, {"period_s", 2400.0}, {"phase_rad", 3.14159}});
  const MeasuredFlight m = test::synthesize(truth, 5.0, 5);
  const Comparison c = compare_flight(FlightModel(s), m);
  EXPECT_EQ(c.metrics.points, 300u);
  EXPECT_GT(c.metrics.rmse_altitude_m, 50.0);
  std::set<std::string> kinds;
  for (const SegmentStats& g : c.segments) kinds.insert(g.kind);
  for (const char* k : {"phase", "tropopause", "daylight", "envelope", "fractional_volume"}) EXPECT_TRUE(kinds.count(k)) << k;
  ASSERT_FALSE(c.exceedances.empty());
  EXPECT_GT(c.exceedances.front().max_abs_error_m, 3.0 * c.noise_m);
  ASSERT_TRUE(c.measured_float.has_value());
  ASSERT_TRUE(c.metrics.float_altitude_error_m.has_value());
  // Against itself the model fails nowhere.
  const Comparison self = compare_flight(FlightModel(s), test::synthesize(s, 5.0, 6));
  EXPECT_LT(self.metrics.rmse_altitude_m, 6.0);
  EXPECT_LT(std::abs(*self.metrics.time_to_float_error_s), 120.0);
}

// Day and night as the balloon sees them: its day ends at its own sunset,
// 20 to 30 minutes after the ground's at float, not when the sun leaves the level.
TEST(Measured, TheDaylightSegmentsEndAtTheBalloonsSunset) {
  Scenario s = default_scenario();
  s.integration.stop_time_s = 21600.0;
  const FlightModel model(s);
  const Comparison c = compare_flight(model, test::synthesize(s, 5.0, 7, 1081, 21600.0));  // every 20 s
  ASSERT_EQ(c.simulation.summary.sunsets_and_sunrises.size(), 1u);
  const double sunset_s = c.simulation.summary.sunsets_and_sunrises[0].time_s;  // 17001 s, at 23.6 km
  const auto day = std::find_if(c.segments.begin(), c.segments.end(),
                                [](const SegmentStats& g) { return g.kind == "daylight" && g.name == "day"; });
  const auto night = std::find_if(c.segments.begin(), c.segments.end(),
                                  [](const SegmentStats& g) { return g.kind == "daylight" && g.name == "night"; });
  ASSERT_NE(day, c.segments.end());
  ASSERT_NE(night, c.segments.end());
  EXPECT_LE(day->last_time_s, sunset_s);
  EXPECT_GT(day->last_time_s, sunset_s - 20.0);
  EXPECT_GE(night->first_time_s, sunset_s);
  EXPECT_LT(night->first_time_s, sunset_s + 20.0);
  // The launch site's sunset, where the sun leaves the level, came well before.
  EXPECT_LT(model.solar_clock().cos_zenith(sunset_s - 600.0), 0.0);
}

// A measured ascent rate is an instant's, and meets the model's vertical
// velocity: the model's own rates every 300 s once gave 0.84 m/s rms, the
// regression having smoothed the model's side alone.
TEST(Measured, AMeasuredAscentRateMeetsTheModelsOwnVelocity) {
  Scenario s = default_scenario();
  s.integration.stop_time_s = 10800.0;
  SimulationOptions o;
  o.sample_interval_s = 300.0;
  o.include_prelaunch = false;
  const SimulationResult truth = simulate(FlightModel(s), o);
  MeasuredFlight m;
  m.time_s = truth.trajectory.column(Channel::time_s);
  m.altitude_m = truth.trajectory.column(Channel::altitude_m);
  m.ascent_rate_mps = truth.trajectory.column(Channel::velocity_mps);
  const Comparison c = compare_flight(FlightModel(s), m);
  EXPECT_LT(c.metrics.rmse_altitude_m, 1e-6);
  EXPECT_LT(c.metrics.rmse_ascent_rate_mps, 1e-6);  // 2.7e-5 m/s through a CSV with rates to 0.1 mm/s
}

TEST(Measured, ARecordWithoutAFloatHasNoFloatErrors) {
  // A steady 4 m/s climb for 30 minutes; its top was once taken for a float,
  // with a float altitude error of -156 m against the model (found on the page).
  std::vector<double> t, z;
  for (int i = 0; i <= 180; ++i) t.push_back(10.0 * i), z.push_back(1260.0 + 40.0 * i);
  EXPECT_FALSE(find_float(t, z).has_value());
  // A latex balloon's burst at 8,460 m, then a 10 m/s descent: no float either.
  for (int i = 1; i <= 80; ++i) t.push_back(1800.0 + 10.0 * i), z.push_back(8460.0 - 100.0 * i);
  EXPECT_FALSE(find_float(t, z).has_value());
  // The same climb levelling off for an hour at 8,460 m, +-50 m: float where it tops out.
  t.resize(181), z.resize(181);
  for (int i = 1; i <= 360; ++i) t.push_back(1800.0 + 10.0 * i), z.push_back(8460.0 + 50.0 * std::sin(i / 10.0));
  const auto f = find_float(t, z);
  ASSERT_TRUE(f.has_value());
  EXPECT_NEAR(f->time_s, 1800.0, 60.0);
  EXPECT_NEAR(f->altitude_m, 8460.0, 50.0);
  // A sparse record (every 700 s) of a climb that tops out and falls: two
  // samples in the band, 700 s apart, are no float (QA: EOSS-322 every 700th
  // row "floated" 7 km above the model). Every 700 s through a float, one is.
  const std::vector<double> ts = {0, 700, 1400, 2100, 2800, 3500, 4200, 4900, 5600, 6300, 7000};
  const std::vector<double> burst = {1600, 5000, 9800, 14700, 18700, 21800, 24200, 25240, 25340, 13400, 7700};
  EXPECT_FALSE(find_float(ts, burst).has_value());
  const std::vector<double> floating = {1600, 5000, 9800, 14700, 18700, 21800, 24900, 25240, 25340, 25300, 25320};
  const auto sparse = find_float(ts, floating);
  ASSERT_TRUE(sparse.has_value());
  EXPECT_EQ(sparse->time_s, 4200.0);  // 24,900 m is within 2 % of the climb
  // Through the comparison: the record's metrics leave the float errors out.
  MeasuredFlight m;
  m.source = "test";
  for (int i = 0; i <= 180; ++i) m.time_s.push_back(10.0 * i), m.altitude_m.push_back(1260.0 + 4.0 * 10.0 * i);
  const Comparison c = compare_flight(FlightModel(default_scenario()), m);
  EXPECT_FALSE(c.metrics.float_altitude_error_m.has_value());
  EXPECT_FALSE(c.metrics.time_to_float_error_s.has_value());
  EXPECT_TRUE(c.notes.empty());
  // A burst and its fall: said so, and the fall is its own phase, not
  // "ascent" (QA: EOSS-322's parachute descent counted in the ascent).
  for (int i = 1; i <= 80; ++i) m.time_s.push_back(1800.0 + 10.0 * i), m.altitude_m.push_back(8460.0 - 80.0 * i);
  const Comparison fell = compare_flight(FlightModel(default_scenario()), m);
  ASSERT_EQ(fell.notes.size(), 1u);
  EXPECT_NE(fell.notes[0].find("tops out at 8460 m after 1800 s and falls 6400 m without floating"), std::string::npos)
      << fell.notes[0];
  const auto descent = std::find_if(fell.segments.begin(), fell.segments.end(), [](const SegmentStats& g) {
    return g.kind == "phase" && g.name == "descent";
  });
  ASSERT_NE(descent, fell.segments.end());
  EXPECT_EQ(descent->points, 80u);
  // A fall from the float is a descent too, after the record last holds
  // its float's band (QA: the night's fall to the ground was "float").
  MeasuredFlight night;
  night.source = "night";
  for (int i = 0; i <= 180; ++i) night.time_s.push_back(10.0 * i), night.altitude_m.push_back(1260.0 + 40.0 * i);
  for (int i = 1; i <= 120; ++i) night.time_s.push_back(1800.0 + 10.0 * i), night.altitude_m.push_back(8460.0);
  for (int i = 1; i <= 50; ++i) night.time_s.push_back(3000.0 + 10.0 * i), night.altitude_m.push_back(8460.0 - 60.0 * i);
  // The float's band is 2 % of the 7200 m climb, 144 m, under the 8460 m top:
  // the fall's 8340 m at 3020 s is its last point in it, and 48 of the 50 are
  // after.
  const Comparison sank = compare_flight(FlightModel(default_scenario()), night);
  ASSERT_TRUE(sank.measured_float.has_value());
  ASSERT_EQ(sank.notes.size(), 1u);
  EXPECT_EQ(sank.notes[0], "the record leaves its float after 3020 s and falls 3000 m: its 48 points after are the "
                           "phase \"descent\"");
  std::map<std::string, std::size_t> phases;
  for (const SegmentStats& g : sank.segments)
    if (g.kind == "phase") phases[g.name] = g.points;
  // The float from 1770 s (8340 m, the climb's first point in the band) to
  // 3020 s: 4 points of the climb, the 120 at the top and 2 of the fall.
  EXPECT_EQ(phases, (std::map<std::string, std::size_t>{{"ascent", 177u}, {"float", 126u}, {"descent", 48u}}));
}

// The record's superheat is its gas less the air at its own altitude (QA:
// against the model's air at the same time, a record 11 km below the model
// read 65 K of superheat); none where it has no gas reading.
TEST(Measured, TheRecordsSuperheatIsAgainstTheAirAtItsOwnAltitude) {
  const FlightModel model(default_scenario());
  MeasuredFlight m;
  m.source = "low";
  for (int i = 0; i <= 30; ++i) {
    m.time_s.push_back(60.0 * i);
    m.altitude_m.push_back(1260.0 + 100.0 * i);  // slower than the model's 4 to 5 m/s
    m.gas_temperature_K.push_back(i == 7 ? std::nan("") : 290.0 - 0.5 * i);
  }
  const Comparison c = compare_flight(model, m);
  ASSERT_EQ(c.measured_superheat_K.size(), c.time_s.size());
  for (std::size_t k = 0; k < c.time_s.size(); ++k) {
    const std::size_t i = static_cast<std::size_t>(c.time_s[k] / 60.0);
    if (i == 7) {
      EXPECT_TRUE(std::isnan(c.measured_superheat_K[k]));
      continue;
    }
    EXPECT_DOUBLE_EQ(c.measured_superheat_K[k], m.gas_temperature_K[i] - model.atmosphere().at(m.altitude_m[i]).temperature_K);
  }
  m.gas_temperature_K.clear();
  EXPECT_TRUE(compare_flight(model, m).measured_superheat_K.empty());
}

// A model that fails before the record's end is compared as far as it flew:
// the comparison once ended with the message alone. The steep drag of
// Integration.AFlightTheModelFailsOnKeepsItsRowsUpToTheFailure fails 75 s
// after release; a record every 10 s for 30 minutes is compared at its 8
// points from 0 to 70 s, as the same record cut at 70 s is, and the failure
// says where and how many points it leaves.
// A steady 5 m/s climb from the default launch: `points` every `interval_s`.
MeasuredFlight steady_climb(int points, double interval_s) {
  MeasuredFlight m;
  m.source = "test";
  for (int i = 0; i < points; ++i)
    m.time_s.push_back(interval_s * i), m.altitude_m.push_back(1260.0 + 5.0 * interval_s * i);
  return m;
}

TEST(Comparison, AModelThatFailsBeforeTheRecordsEndIsComparedUpToTheFailure) {
  Scenario s = default_scenario();
  s.model.drag = DragModel::power_sum({{1.0, 2.5, -1.0, 0.05}}, "steep");
  const MeasuredFlight m = steady_climb(180, 10.0);
  try {
    compare_flight(FlightModel(s), m);
    FAIL() << "the steep drag flew the whole record";
  } catch (const ComparisonFailure& failure) {
    const Comparison& c = failure.partial();
    ASSERT_TRUE(c.model_failure.has_value());
    EXPECT_EQ(c.model_failure->code, "model");
    EXPECT_EQ(c.model_failure->message, failure.what());
    EXPECT_NE(c.model_failure->message.find("model.drag"), std::string::npos) << c.model_failure->message;
    EXPECT_GT(c.model_failure->time_s, 70.0);
    EXPECT_LT(c.model_failure->time_s, 80.0);
    EXPECT_EQ(c.metrics.points, 8u);
    EXPECT_EQ(c.model_failure->points_after, 172u);
    ASSERT_EQ(c.time_s.size(), 8u);
    EXPECT_EQ(c.time_s.back(), 70.0);
    EXPECT_EQ(c.simulation.trajectory.size(), 8u);  // without the row at the last sound state
    EXPECT_EQ(c.simulation.summary.termination, "model_error");
    ASSERT_FALSE(c.notes.empty());
    EXPECT_NE(c.notes.back().find("compared over the 8 points up to there; the record's 172 points after it are not"),
              std::string::npos)
        << c.notes.back();

    MeasuredFlight cut = m;
    cut.time_s.resize(8);
    cut.altitude_m.resize(8);
    const Comparison upto = compare_flight(FlightModel(s), cut);
    EXPECT_FALSE(upto.model_failure.has_value());
    ASSERT_EQ(upto.altitude_error_m.size(), 8u);
    for (std::size_t k = 0; k < 8; ++k) EXPECT_NEAR(c.altitude_error_m[k], upto.altitude_error_m[k], 0.05) << k;
    EXPECT_NEAR(c.metrics.rmse_altitude_m, upto.metrics.rmse_altitude_m, 0.05);
  }
  // The diagnosis needs the whole nominal flight, and says so.
  try {
    diagnose(s, m);
    FAIL() << "diagnosed a nominal model that fails";
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("the nominal model fails 75 s after release, before the record's end", 0), 0u)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("model.drag"), std::string::npos) << e.what();
  }
  // An input error the flight finds partway likewise: 0.5 - Fr^0.5 below
  // zero 12 s after release, against a record every 2 s.
  Scenario negative = default_scenario();
  negative.model.drag = DragModel::power_sum({{0.5, 0, 0, 0}, {-1.0, 0, 0.5, 0}});
  try {
    compare_flight(FlightModel(negative), steady_climb(300, 2.0));
    FAIL() << "the drag's sum below zero flew";
  } catch (const ComparisonInputError& refused) {
    EXPECT_EQ(refused.where(), "model.drag.terms");
    const Comparison& c = refused.partial();
    ASSERT_TRUE(c.model_failure.has_value());
    EXPECT_EQ(c.model_failure->code, "input");
    EXPECT_EQ(c.metrics.points + c.model_failure->points_after, 300u);
    EXPECT_GE(c.metrics.points, 5u);
    EXPECT_LE(c.time_s.back(), c.model_failure->time_s);
    EXPECT_EQ(c.notes.back().rfind("the flight stopped on the input error after 1", 0), 0u) << c.notes.back();
  }
  // Its diagnosis says so, as for a model failure, and still names the field.
  try {
    diagnose(negative, steady_climb(300, 2.0));
    FAIL() << "diagnosed a nominal flight that stops on an input error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "model.drag.terms");
    EXPECT_EQ(std::string(e.what()).rfind("model.drag.terms: the nominal flight stops on this input error 1", 0), 0u)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(" s after release, before the record's end, so no effect can be fitted to the "
                                         "whole record (compare shows the flight and its residuals up to there): "),
              std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("model.drag.terms", 1), std::string::npos) << "the field named once: " << e.what();
  }
  // A failure before the record's fifth point leaves nothing to compare: the flight's own failure.
  MeasuredFlight late = m;
  late.time_s.erase(late.time_s.begin(), late.time_s.begin() + 4);
  late.altitude_m.erase(late.altitude_m.begin(), late.altitude_m.begin() + 4);
  for (double& t : late.time_s) t += 30.0;  // from 70 s: 1 point before the failure
  EXPECT_THROW(compare_flight(FlightModel(s), late), FlightFailure);
}

// The scenario's flight sampled every minute for `minutes`, without diagnostics.
SimulationResult every_minute(const Scenario& s, int minutes, std::vector<double>& times) {
  times.clear();
  for (int i = 0; i <= minutes; ++i) times.push_back(60.0 * i);
  SimulationOptions o;
  o.sample_times_s = times;
  o.diagnostics = false;
  return simulate(FlightModel(s), o);
}

// QA: a record that goes on after the model lands met the model at its last
// sample before landing, not on the ground: the default flight every 60 s
// for 8 h, against itself, was 21.3 m rms off (53 m over the last 77 min),
// and "film mass" explained that.
TEST(Measured, AfterTheModelLandsItIsOnTheGround) {
  Scenario s = default_scenario();
  s.integration.stop_time_s = 28800.0;
  std::vector<double> times;
  const SimulationResult r = every_minute(s, 480, times);
  ASSERT_EQ(r.summary.termination, "landed");
  std::vector<double> z = r.trajectory.column(Channel::altitude_m);
  ASSERT_LT(z.size(), times.size());
  z.resize(times.size(), s.launch.elevation_m);  // the record: on the ground after landing
  const MeasuredFlight m = test::measured_from(times, z, 0.0, 1);
  const Comparison c = compare_flight(FlightModel(s), m);
  EXPECT_LT(c.metrics.rmse_altitude_m, 1e-6);
  EXPECT_LT(c.metrics.max_abs_altitude_error_m, 1e-6);
  EXPECT_NEAR(c.model_rate_mps.back(), 0.0, 1e-9);  // a regression over held values, to rounding
  const std::vector<double> e = altitude_errors(FlightModel(s), m);
  for (double err : e) EXPECT_LT(std::abs(err), 1e-6);
}

// The comparison holds a model flight that stopped at its stop altitude
// where it stopped; its rate there is that of a held altitude, zero, not the
// climb rate of its last row (3.7 m/s before).
TEST(Measured, AModelHeldAtItsStopAltitudeHasNoRatePastIt) {
  Scenario s = default_scenario();
  s.integration.stop_altitude_m = 20000.0;
  std::vector<double> times;
  const SimulationResult r = every_minute(s, 180, times);
  ASSERT_EQ(r.summary.termination, "stop_altitude");
  MeasuredFlight m;
  m.time_s = times;
  m.altitude_m = r.trajectory.column(Channel::altitude_m);
  ASSERT_LT(m.altitude_m.size(), times.size());
  m.altitude_m.resize(times.size(), 20000.0);
  m.ascent_rate_mps = r.trajectory.column(Channel::velocity_mps);
  m.ascent_rate_mps.resize(times.size(), 0.0);
  const Comparison c = compare_flight(FlightModel(s), m);
  EXPECT_GT(r.trajectory.column(Channel::velocity_mps).back(), 3.0);
  EXPECT_EQ(c.model_rate_mps.back(), 0.0);
  EXPECT_LT(c.metrics.rmse_altitude_m, 1e-6);
}

TEST(DragInversion, ReproducesFindcdOnTheVariableDragCase) {
  // FINDCD (../shared/oracle) on FROUDE case (c') sampled every 90 s, whose
  // CD = 0.30 + 0.60 Fr^.25 VB^-.10 + 0.05 Re^.05 varies from 0.94 to 0.6;
  // reference numbers: tests/fixtures/oracle/findcd_c.ref.csv.
  Scenario s = read_fly_file(test::fixture_path("oracle/findcd_c.fly"));
  s.model.heat.gas_absorption = true;
  ASSERT_TRUE(s.measured.has_value());
  InversionOptions o;
  o.min_interval_s = 60.0;
  o.min_ascent_rate_mps = 0.5;
  const DragInversion inv = invert_drag(s, *s.measured, o);
  const auto rows = test::read_csv(test::fixture_path("oracle/findcd_c.ref.csv"));
  ASSERT_GE(inv.intervals.size(), rows.size() - 3);
  // Up to 6000 s; in the last few intervals before float (ascent rate below
  // 3 m/s) the closing CD hangs on tenths of a kelvin of gas temperature, and
  // the two models' small thermal differences show (printed, not asserted).
  double worst = 0.0, sum = 0.0, near_float = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 1; i < rows.size() && i - 1 < inv.intervals.size(); ++i) {
    const DragInterval& iv = inv.intervals[i - 1];
    ASSERT_DOUBLE_EQ(iv.t0_s, std::stod(rows[i][0]));
    EXPECT_TRUE(iv.converged) << iv.t0_s;
    const double rel = iv.drag_coefficient / std::stod(rows[i][5]) - 1.0;
    if (iv.t0_s >= 6000.0) {
      near_float = std::max(near_float, std::abs(rel));
      continue;
    }
    worst = std::max(worst, std::abs(rel));
    sum += rel * rel;
    ++n;
    EXPECT_NEAR(iv.reynolds_number / std::stod(rows[i][2]), 1.0, 0.01) << iv.t0_s;
    EXPECT_NEAR(iv.froude_number / std::stod(rows[i][3]), 1.0, 0.02) << iv.t0_s;
    EXPECT_NEAR(iv.fractional_volume / std::stod(rows[i][4]), 1.0, 0.01) << iv.t0_s;
  }
  std::printf("  %zu intervals to 6000 s: CD against FINDCD %.3f %% rms, %.3f %% worst; near float %.1f %% worst\n", n,
              100 * std::sqrt(sum / n), 100 * worst, 100 * near_float);
  EXPECT_GT(n, 60u);
  EXPECT_LT(std::sqrt(sum / n), 0.003);
  EXPECT_LT(worst, 0.01);
}

TEST(DragRegression, NamesTheFroudeNumberForAFroudeDrag) {
  // A flight whose drag follows CD = 0.6*(Fr/0.05)^0.3, inverted and regressed.
  Scenario s = default_scenario();
  s.integration.stop_time_s = 10800.0;
  const MeasuredFlight m = test::synthesize(test::with_effect(s, "drag.froude", {{"froude_exponent", 0.3}}), 2.0, 8);
  const DragInversion inv = invert_drag(s, m);
  ASSERT_GE(inv.intervals.size(), 20u);
  const std::vector<DragFit> fits = fit_drag_models(inv.intervals);
  ASSERT_FALSE(fits.empty());
  EXPECT_EQ(fits[0].segment, "all");
  EXPECT_EQ(fits[0].dominant_group, "froude_number");
  const DragFit& nonlinear = fits[1];
  EXPECT_EQ(nonlinear.method, "nonlinear");
  EXPECT_NEAR(nonlinear.froude_exponent.value, 0.3, 0.08);
  EXPECT_GT(nonlinear.r_squared, 0.9);
  // The fitted model flies the flight back to within a few metres.
  Scenario refitted = s;
  refitted.model.drag = nonlinear.model;
  const Comparison c = compare_flight(FlightModel(refitted), m);
  EXPECT_LT(c.metrics.rmse_altitude_m, 60.0);
  EXPECT_TRUE(nonlinear.warnings.empty()) << nonlinear.warnings.front();
}

// QA: a fit whose drag falls as the balloon climbs faster, or with
// exponents of 16, was shown as "the fit" with R^2 0.997. Such fits say why
// they are no drag law to use; a physical one says nothing.
TEST(DragRegression, AFitThatIsNoDragLawSaysWhy) {
  std::vector<DragInterval> intervals;
  for (int i = 0; i < 12; ++i) {
    DragInterval iv{};
    iv.reynolds_number = 1e6 * (1.0 + 0.3 * i);
    iv.froude_number = 0.01 * (1.0 + 0.2 * ((i * 7) % 12));  // not in step with Re
    iv.fractional_volume = 0.1 + 0.05 * ((i * 5) % 12);
    iv.drag_coefficient = 0.05 * std::pow(iv.froude_number, -1.2);  // drag as v^-0.4
    iv.converged = true;
    intervals.push_back(iv);
  }
  const std::vector<DragFit> bad = fit_drag_models(intervals);
  ASSERT_FALSE(bad.empty());
  EXPECT_NEAR(bad[0].froude_exponent.value, -1.2, 1e-9);
  ASSERT_FALSE(bad[0].warnings.empty());
  EXPECT_EQ(bad[0].warnings[0], "its drag goes as the speed to the power -0.4 (2 + Re's exponent + 2 x Fr's), slower "
                                "than Stokes drag's 1: no drag law, and the model refuses it");
  for (DragInterval& iv : intervals) iv.drag_coefficient = 0.6 * std::pow(iv.froude_number / 0.05, 0.3);
  for (const DragFit& f : fit_drag_models(intervals)) EXPECT_TRUE(f.warnings.empty()) << f.method << ": " << f.warnings.front();
}

}  // namespace
}  // namespace ascent
