// The command-line contract, checked from outside: the `ascent` binary is run
// as a user runs it, and its exit codes, JSON fields and CSV columns are the
// ones the issues name.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string fixtures = ASCENT_FIXTURES_DIR;

struct Outcome {
  int exit_code;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs `ascent ARGS`, capturing stdout and stderr.
Outcome ascent(const std::string& args) {
  const fs::path err_file = fs::temp_directory_path() / ("ascent_cli_test_" + std::to_string(::getpid()) + ".err");
  const std::string command = std::string("'") + ASCENT_CLI + "' " + args + " 2>'" + err_file.string() + "'";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return {-1, "", "popen failed"};
  std::string out;
  std::array<char, 4096> buffer{};
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) out.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  std::ifstream in(err_file);
  std::stringstream err;
  err << in.rdbuf();
  fs::remove(err_file);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, err.str()};
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ascent_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

// A command line the CLI must refuse: exit code 2, and the error names this.
struct Refusal {
  std::string args;
  std::string named;
};

void expect_refused(const std::vector<Refusal>& cases) {
  for (const Refusal& c : cases) {
    const Outcome r = ascent(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.named), std::string::npos) << c.args << "\n" << r.err;
  }
}

const std::string day_deck = fixtures + "/oracle/day.fly";
// A deck with measured flight points (the FINDCD case).
const std::string findcd_deck = fixtures + "/oracle/findcd_c.fly";

TEST_F(Cli, SimulateJsonSummaryHasTheContractFields) {
  const Outcome r = ascent("simulate '" + day_deck + "' --until 10800 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json s = json::parse(r.out);
  for (const char* key : {"time_to_float_s", "float_altitude_m", "max_ascent_rate_mps", "min_ascent_rate_mps",
                          "gas_vented_kg", "ballast_used_kg"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_GT(s["float_altitude_m"].get<double>(), 30000.0);  // the oracle's day case floats near 33 km
  // The highest altitude and when it was reached (QA: the README named a
  // max_altitude_time_s that the JSON did not write).
  EXPECT_GE(s["max_altitude_m"].get<double>(), s["float_altitude_m"].get<double>());
  EXPECT_GT(s["max_altitude_time_s"].get<double>(), s["time_to_float_s"].get<double>() - 1e-9);
  EXPECT_LE(s["max_altitude_time_s"].get<double>(), 10800.0);
  EXPECT_GT(s["max_ascent_rate_mps"].get<double>(), s["min_ascent_rate_mps"].get<double>());
  EXPECT_EQ(s["ballast_used_kg"].get<double>(), 0.0);  // the deck drops none
  EXPECT_EQ(s["controls_not_done"], json::array());
  // The sun: at release, and the balloon's sunsets and sunrises, in the JSON
  // and on the text summary's "sun at release" line, which agree.
  const double elevation = s["sun_at_release"]["elevation_deg"].get<double>();
  const double solar_time_h = s["sun_at_release"]["local_solar_time_h"].get<double>();
  EXPECT_GE(solar_time_h, 0.0);
  EXPECT_LT(solar_time_h, 24.0);
  const Outcome text = ascent("simulate '" + day_deck + "' --until 10800");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  char line[160];
  const int minutes = static_cast<int>(std::lround(solar_time_h * 60.0)) % 1440;
  std::snprintf(line, sizeof line, "  sun at release: %.1f deg %s the horizon, %02d:%02d local solar time",
                std::abs(elevation), elevation >= 0.0 ? "above" : "below", minutes / 60, minutes % 60);
  std::string expected = line;
  for (const json& c : s["sunsets_and_sunrises"]) {
    std::snprintf(line, sizeof line, "; %s at %.0f s (%.2f h), %.0f m", c["kind"].get<std::string>().c_str(),
                  c["time_s"].get<double>(), c["time_s"].get<double>() / 3600.0, c["altitude_m"].get<double>());
    expected += line;
  }
  EXPECT_NE(text.out.find(expected + "\n"), std::string::npos) << expected << "\n" << text.out;
}

// The float's fills and slacks, ten or more an hour, on one line of the text
// summary between the first and the last (a 2-day flight once listed 96);
// --json keeps every one.
TEST_F(Cli, TheTextSummaryListsTheFloatsOscillationOnOneLine) {
  ASSERT_EQ(ascent("example default --to '" + path("s.json") + "'").exit_code, 0);
  const Outcome text = ascent("simulate '" + path("s.json") + "' --until 10800");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  const json s = json::parse(ascent("simulate '" + path("s.json") + "' --until 10800 --json").out);
  std::vector<json> toggles;
  for (const json& e : s["events"])
    if (e["kind"] == "full" || e["kind"] == "slack") toggles.push_back(e);
  ASSERT_GT(toggles.size(), 6u);
  char line[200];
  std::snprintf(line, sizeof line, "  %-13s t=%9.1f s to %.1f s  z=", "full/slack", toggles[1]["time_s"].get<double>(),
                toggles[toggles.size() - 2]["time_s"].get<double>());
  EXPECT_NE(text.out.find(line), std::string::npos) << line << "\n" << text.out;
  EXPECT_NE(text.out.find("in turn, " + std::to_string(toggles.size() - 2) + " times (the float's oscillation)\n"),
            std::string::npos)
      << text.out;
  // The first fill and the last slack keep their own lines.
  std::snprintf(line, sizeof line, "  %-13s t=%9.1f s", "full", toggles.front()["time_s"].get<double>());
  EXPECT_NE(text.out.find(line), std::string::npos) << text.out;
  std::snprintf(line, sizeof line, "  %-13s t=%9.1f s", toggles.back()["kind"].get<std::string>().c_str(),
                toggles.back()["time_s"].get<double>());
  EXPECT_NE(text.out.find(line), std::string::npos) << text.out;
  std::size_t lines = 0;
  for (std::size_t at = text.out.find("\n  slack "); at != std::string::npos; at = text.out.find("\n  slack ", at + 1)) ++lines;
  EXPECT_EQ(lines, 1u) << text.out;
  // --json names the run the line shows, by its events.
  ASSERT_EQ(s["float_oscillations"].size(), 1u) << s["float_oscillations"];
  const json& o = s["float_oscillations"][0];
  EXPECT_EQ(o["count"], toggles.size() - 2);
  EXPECT_EQ(o["time_s"], toggles[1]["time_s"]);
  EXPECT_EQ(o["to_time_s"], toggles[toggles.size() - 2]["time_s"]);
  EXPECT_EQ(s["events"][o["first_event"].get<std::size_t>() - 1]["time_s"], toggles.front()["time_s"]);
  EXPECT_EQ(s["events"][o["last_event"].get<std::size_t>() + 1]["time_s"], toggles.back()["time_s"]);
  EXPECT_LT(o["lowest_m"].get<double>(), o["highest_m"].get<double>());
}

// What the reader said of a record's times (QA: only on stderr, and the
// diagnosis's JSON had no notes at all).
TEST_F(Cli, CompareAndDiagnoseJsonCarryTheRecordsNotes) {
  {
    std::ofstream csv(path("pad.csv"));
    csv << "time_s,altitude_m\n";
    for (int t = 0; t < 300; t += 60) csv << t << ",1250\n";
    for (int t = 300; t <= 3000; t += 60) csv << t << "," << 1250 + 4.5 * (t - 300) << "\n";
  }
  for (const std::string command : {"compare", "diagnose"}) {
    const Outcome r = ascent(command + " '" + day_deck + "' --measured '" + path("pad.csv") + "' --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json j = json::parse(r.out);
    ASSERT_TRUE(j["record_notes"].is_array()) << command;
    ASSERT_FALSE(j["record_notes"].empty()) << command;
    EXPECT_NE(j["record_notes"][0].get<std::string>().find("release found"), std::string::npos) << j["record_notes"];
    EXPECT_TRUE(j["notes"].is_array()) << command;
  }
}

TEST_F(Cli, SimulateWritesTheContractColumnsInSi) {
  const Outcome r = ascent("simulate '" + day_deck + "' --rfv '" + fixtures + "/oracle/cd_frv.rfv' --cmv '" + fixtures +
                       "/oracle/carlson.cmv' --agas 1 --until 1200 --out '" + path("t.csv") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream csv(read_text(path("t.csv")));
  std::string header;
  std::getline(csv, header);
  std::vector<std::string> columns;
  for (std::stringstream h(header); h.good();) {
    std::string c;
    std::getline(h, c, ',');
    columns.push_back(c);
  }
  std::vector<std::string> contract = {"time_s", "altitude_m", "velocity_mps", "gas_temperature_K",
                                       "film_temperature_K", "air_temperature_K", "volume_m3", "fractional_volume",
                                       "gas_mass_kg", "vented_gas_kg", "ballast_kg", "drag_coefficient",
                                       "reynolds_number", "froude_number", "venting"};
  for (int q = 1; q <= 11; ++q) contract.push_back("q" + std::to_string(q) + "_W");
  for (const std::string& c : contract) EXPECT_NE(std::find(columns.begin(), columns.end(), c), columns.end()) << c;
  int rows = 0;
  double last_time = -1.0;
  for (std::string line; std::getline(csv, line); ++rows) last_time = std::stod(line.substr(0, line.find(',')));
  EXPECT_GT(rows, 10);
  EXPECT_DOUBLE_EQ(last_time, 1200.0);
}

TEST_F(Cli, ConvertWritesAScenarioThatSimulatesTheSame) {
  ASSERT_EQ(ascent("convert '" + day_deck + "' --to '" + path("day.json") + "'").exit_code, 0);
  const json scenario = json::parse(read_text(path("day.json")));
  EXPECT_EQ(scenario["format"], "ascent-scenario");
  const Outcome from_deck = ascent("simulate '" + day_deck + "' --until 3600 --json");
  const Outcome from_json = ascent("simulate '" + path("day.json") + "' --until 3600 --json");
  ASSERT_EQ(from_json.exit_code, 0) << from_json.err;
  EXPECT_EQ(json::parse(from_deck.out)["final_altitude_m"], json::parse(from_json.out)["final_altitude_m"]);
}

TEST_F(Cli, ConvertKeepsADeckWhoseTitleIsNotUtf8) {
  // Found by fuzzing: a title byte from an old code page (0xC8, "E" grave in
  // Latin-1) made the JSON writer throw, and convert wrote nothing. The byte
  // becomes U+FFFD; the numbers are the deck's.
  std::string deck = read_text(day_deck);
  deck.insert(0, "\xC8 ");
  std::ofstream(path("latin1.fly"), std::ios::binary) << deck;
  const Outcome r = ascent("convert '" + path("latin1.fly") + "' --to '" + path("latin1.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json scenario = json::parse(read_text(path("latin1.json")));
  EXPECT_EQ(scenario["title"].get<std::string>().rfind("\xEF\xBF\xBD ", 0), 0u) << scenario["title"];
  const Outcome summary = ascent("simulate '" + path("latin1.fly") + "' --until 600 --json");
  ASSERT_EQ(summary.exit_code, 0) << summary.err;
  EXPECT_EQ(json::parse(summary.out)["final_altitude_m"],
            json::parse(ascent("simulate '" + day_deck + "' --until 600 --json").out)["final_altitude_m"]);
}

TEST_F(Cli, CompareInvertAndDiagnoseUseTheDecksFlightPoints) {
  const Outcome compared = ascent("compare '" + findcd_deck + "' --json");
  ASSERT_EQ(compared.exit_code, 0) << compared.err;
  const json c = json::parse(compared.out);
  for (const char* key : {"rmse_altitude_m", "max_abs_altitude_error_m", "rmse_ascent_rate_mps",
                          "float_altitude_error_m", "time_to_float_error_s"})
    EXPECT_TRUE(c["metrics"].contains(key)) << key;
  ASSERT_TRUE(c["segments"].is_array());
  EXPECT_FALSE(c["segments"].empty());

  const Outcome inverted = ascent("invert-drag '" + findcd_deck + "' --json");
  ASSERT_EQ(inverted.exit_code, 0) << inverted.err;
  const json i = json::parse(inverted.out);
  ASSERT_FALSE(i["intervals"].empty());
  for (const char* key : {"t0_s", "t1_s", "reynolds_number", "froude_number", "fractional_volume",
                          "drag_coefficient", "closure_error_m"})
    EXPECT_TRUE(i["intervals"][0].contains(key)) << key;

  const Outcome diagnosed = ascent("diagnose '" + findcd_deck + "' --effects drag.scale,free_lift --json");
  ASSERT_EQ(diagnosed.exit_code, 0) << diagnosed.err;
  const json d = json::parse(diagnosed.out);
  EXPECT_TRUE(d.contains("metrics"));
  EXPECT_GT(d["noise_m"].get<double>(), 0.0);
  ASSERT_FALSE(d["effects"].empty());
  double previous_bic = -1e300;
  for (const json& e : d["effects"]) {
    for (const char* key : {"id", "significant", "rmse_before_m", "rmse_after_m", "reduction", "bic_delta", "params"})
      EXPECT_TRUE(e.contains(key)) << key;
    for (const auto& [name, p] : e["params"].items()) {
      EXPECT_TRUE(p.contains("value")) << name;
      EXPECT_TRUE(p.contains("sigma")) << name;
    }
    EXPECT_GE(e["bic_delta"].get<double>(), previous_bic);  // ranked best first
    previous_bic = e["bic_delta"].get<double>();
  }
}

TEST_F(Cli, DiagnoseApplyWritesTheEffectAndTheErrorFalls) {
  // A measured flight with a hidden Froude-number drag, made by the CLI itself.
  ASSERT_EQ(ascent("example default --to '" + path("s.json") + "'").exit_code, 0);
  const Outcome made = ascent("synthesize '" + path("s.json") +
                          "' --effect drag.froude:froude_exponent=0.3 --noise 10 --interval 60 --until 7200 --seed 7"
                          " --out '" + path("m.csv") + "'");
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const std::string measured = " --measured '" + path("m.csv") + "'";
  const Outcome applied = ascent("diagnose '" + path("s.json") + "'" + measured +
                             " --effects drag.froude,drag.scale,free_lift --apply drag.froude --out '" +
                             path("fixed.json") + "'");
  ASSERT_EQ(applied.exit_code, 0) << applied.err;
  const json fixed = json::parse(read_text(path("fixed.json")));
  ASSERT_EQ(fixed["model"]["effects"].size(), 1u);
  EXPECT_EQ(fixed["model"]["effects"][0]["id"], "drag.froude");
  // The hidden exponent is recovered to 10 % (its fitted sigma is below 0.001).
  EXPECT_NEAR(fixed["model"]["effects"][0]["params"]["froude_exponent"].get<double>(), 0.3, 0.03);

  const json before = json::parse(ascent("compare '" + path("s.json") + "'" + measured + " --json").out);
  const json after = json::parse(ascent("compare '" + path("fixed.json") + "'" + measured + " --json").out);
  const double rmse_before = before["metrics"]["rmse_altitude_m"].get<double>();
  const double rmse_after = after["metrics"]["rmse_altitude_m"].get<double>();
  EXPECT_GT(rmse_before, 100.0);  // hidden_effect_test: drag.froude 0.3 misses by ~230 m rms
  EXPECT_LT(rmse_after, 20.0);  // 2x the 10 m noise
}

// synthesize --pad: a record that sits on the pad before release, its rows on
// its own clock, which the reader finds the release in and compare places.
TEST_F(Cli, SynthesizeWithAPadWritesARecordWhoseReleaseIsFoundAndPlaced) {
  ASSERT_EQ(ascent("example default --to '" + path("s.json") + "'").exit_code, 0);
  const Outcome made = ascent("synthesize '" + path("s.json") + "' --noise 10 --interval 60 --until 5400 --seed 25 --pad 922.6"
                          " --out '" + path("pad.csv") + "'");
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const std::string csv = read_text(path("pad.csv"));
  EXPECT_EQ(csv.rfind("time_s,altitude_m,gas_temperature_K\n0.0,", 0), 0u) << csv.substr(0, 80);
  EXPECT_NE(csv.find("\n900.0,"), std::string::npos) << "the rows keep the record's clock";
  EXPECT_NE(csv.find("\n960.0,"), std::string::npos) << "the first row after release, 37.4 s into the flight";
  const Outcome compared = ascent("compare '" + path("s.json") + "' --measured '" + path("pad.csv") + "' --json");
  ASSERT_EQ(compared.exit_code, 0) << compared.err;
  EXPECT_NE(compared.err.find("release found "), std::string::npos) << compared.err;
  const json c = json::parse(compared.out);
  ASSERT_TRUE(c["release"].is_object()) << compared.out.substr(0, 400);
  for (const char* key : {"time_s", "standard_error_s", "earliest_s", "latest_s", "at_bound"})
    EXPECT_TRUE(c["release"].contains(key)) << key;
  EXPECT_FALSE(c["release"]["at_bound"].get<bool>());
  EXPECT_LT(c["metrics"]["rmse_altitude_m"].get<double>(), 12.0);
  // Without --pad the record is as before: from release, nothing to place.
  ASSERT_EQ(ascent("synthesize '" + path("s.json") + "' --interval 60 --until 600 --out '" + path("plain.csv") + "'").exit_code, 0);
  EXPECT_EQ(read_text(path("plain.csv")).rfind("time_s,altitude_m,gas_temperature_K\n0.0,1260.00,", 0), 0u);
  const json plain = json::parse(ascent("compare '" + path("s.json") + "' --measured '" + path("plain.csv") + "' --json").out);
  EXPECT_TRUE(plain["release"].is_null());
  const Outcome refused = ascent("synthesize '" + path("s.json") + "' --pad -3 --out '" + path("m.csv") + "'");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--pad: must be a number of seconds from 0 to 86400, in decimal (got \"-3\")"), std::string::npos)
      << refused.err;
}

// synthesize --noise 0 is no noise, as without the flag; compare and
// diagnose still need a noise above 0 (QA: synthesize refused 0).
TEST_F(Cli, SynthesizeTakesNoiseZeroAsNoNoise) {
  ASSERT_EQ(ascent("example default --to '" + path("s.json") + "'").exit_code, 0);
  ASSERT_EQ(ascent("synthesize '" + path("s.json") + "' --interval 60 --until 600 --out '" + path("plain.csv") + "'").exit_code, 0);
  const Outcome zero =
      ascent("synthesize '" + path("s.json") + "' --noise 0 --interval 60 --until 600 --out '" + path("zero.csv") + "'");
  ASSERT_EQ(zero.exit_code, 0) << zero.err;
  EXPECT_EQ(read_text(path("zero.csv")), read_text(path("plain.csv")));
  const Outcome compared = ascent("compare '" + path("s.json") + "' --measured '" + path("zero.csv") + "' --noise 0");
  EXPECT_EQ(compared.exit_code, 2);
  EXPECT_NE(compared.err.find("--noise: must be a number of metres above 0"), std::string::npos) << compared.err;
}

// Scenario documents that were read as something else (QA): an empty .json
// file, and a valve opening without its kind.
TEST_F(Cli, AScenarioIsRefusedForWhatItIsNot) {
  std::ofstream(path("empty.json")).flush();
  const Outcome empty = ascent("simulate '" + path("empty.json") + "'");
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_NE(empty.err.find("empty.json: is empty (expected a scenario JSON document"), std::string::npos) << empty.err;
  ASSERT_EQ(ascent("example default --to '" + path("s.json") + "'").exit_code, 0);
  json scenario = json::parse(read_text(path("s.json")));
  scenario["controls"] = json::array({{{"at_time_s", 9000.0}, {"duration_s", 600.0}}});
  std::ofstream(path("valve.json")) << scenario.dump();
  const Outcome valve = ascent("simulate '" + path("valve.json") + "'");
  EXPECT_EQ(valve.exit_code, 2);
  EXPECT_NE(valve.err.find("controls[0].kind: is required for a valve opening"), std::string::npos) << valve.err;
  // Values refused by independent checks are all named, each once.
  scenario = json::parse(read_text(path("s.json")));
  scenario["launch"]["elevation_m"] = 9000.0;
  scenario["balloon"]["film_thickness_m"] = 0.002;
  scenario["load"]["payload_mass_kg"] = -5.0;
  std::ofstream(path("three.json")) << scenario.dump();
  const Outcome three = ascent("simulate '" + path("three.json") + "'");
  EXPECT_EQ(three.exit_code, 2);
  const std::string at = path("three.json") + ": ";
  EXPECT_EQ(three.err, "ascent: " + at + "load.payload_mass_kg: must be between 0.01 kg and 50000 kg (got -5 kg)\n" +
                           "ascent: also " + at + "launch.elevation_m: must be between -500 m and 6000 m (got 9000 m)\n" +
                           "ascent: also " + at + "balloon.film_thickness_m: must be between 0 m and 0.001 m (got 0.002 m)\n");
  // A refusal of two fields together names both: either may be the one to change.
  scenario = json::parse(read_text(path("s.json")));
  scenario["balloon"]["max_volume_m3"] = 10.0;
  std::ofstream(path("small.json")) << scenario.dump();
  const Outcome small = ascent("simulate '" + path("small.json") + "'");
  EXPECT_EQ(small.exit_code, 2);
  const std::string small_at = path("small.json") + ": ";
  EXPECT_NE(small.err.find("ascent: " + small_at + "load.free_lift_fraction: fills the balloon on the ground"), std::string::npos)
      << small.err;
  EXPECT_NE(small.err.find("ascent: also " + small_at + "balloon.max_volume_m3: holds 10 m3 at launch, less than the launch volume"),
            std::string::npos)
      << small.err;
}

// QA's slips, each named: a range's printed end refused ("between -149.865
// and 149.865 (got 149.86500000000001)"), --json given twice, a null
// altitude reported at time_s, a key mistyped in its case reported only as
// missing, and a deck's level count of 2.5 flown on 2 levels.
TEST_F(Cli, PrintedRangeEndsAreTakenAndSlipsAreNamed) {
  ASSERT_EQ(ascent("example default --to '" + path("s.json") + "'").exit_code, 0);
  const Outcome listed = ascent("effects '" + path("s.json") + "'");
  EXPECT_NE(listed.out.find("balloon_mass_change_kg [kg]: nominal 0, range -149.864 to 149.864,"), std::string::npos)
      << listed.out;
  EXPECT_NE(listed.out.find("phase_rad [rad]: nominal 0, range -6.28318 to 6.28318,"), std::string::npos) << listed.out;
  // Each effect's physics is printed under its title, as the README says.
  EXPECT_NE(listed.out.find("drag.scale: Drag coefficient off by a constant factor\n  The drag model's level is wrong:"),
            std::string::npos)
      << listed.out;
  const Outcome edge = ascent("synthesize '" + path("s.json") +
                              "' --effect balloon_mass:balloon_mass_change_kg=149.864 --until 600 --out '" + path("m.csv") + "'");
  EXPECT_EQ(edge.exit_code, 0) << edge.err;
  const Outcome beyond = ascent("synthesize '" + path("s.json") +
                                "' --effect balloon_mass:balloon_mass_change_kg=149.865 --until 600 --out '" + path("m.csv") + "'");
  EXPECT_EQ(beyond.exit_code, 2);
  EXPECT_NE(beyond.err.find("must be between -149.864 kg and 149.864 kg (got 149.865 kg)"), std::string::npos) << beyond.err;

  const Outcome twice = ascent("simulate '" + path("s.json") + "' --json --json");
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_EQ(twice.err, "ascent: --json: is given twice: give it once\n");

  json scenario = json::parse(read_text(path("s.json")));
  scenario["measured"] = {{"time_s", {0, 60, 120, 180, 240, 300}}, {"altitude_m", {1260, nullptr, 1750, 2000, 2250, 2500}}};
  std::ofstream(path("null.json")) << scenario.dump();
  const Outcome null_altitude = ascent("compare '" + path("null.json") + "'");
  EXPECT_EQ(null_altitude.exit_code, 2);
  EXPECT_NE(null_altitude.err.find("measured.altitude_m[1]: must be a number: every time has its altitude"), std::string::npos)
      << null_altitude.err;

  scenario = json::parse(read_text(path("s.json")));
  scenario["load"]["payload_mass_kG"] = scenario["load"]["payload_mass_kg"];
  scenario["load"].erase("payload_mass_kg");
  std::ofstream(path("case.json")) << scenario.dump();
  const Outcome case_slip = ascent("simulate '" + path("case.json") + "'");
  EXPECT_EQ(case_slip.exit_code, 2);
  EXPECT_NE(case_slip.err.find("load.payload_mass_kg: is required (a number); \"payload_mass_kG\" is given: is that it?"),
            std::string::npos)
      << case_slip.err;

  std::string deck = read_text(fixtures + "/oracle/night.fly");
  const std::size_t xin = deck.find("3.0000000000E+01   XIN");
  ASSERT_NE(xin, std::string::npos);
  deck.replace(xin, 16, "2.5000000000E+00");
  std::ofstream(path("half.fly")) << deck;
  const Outcome half = ascent("simulate '" + path("half.fly") + "' --until 600");
  EXPECT_EQ(half.exit_code, 2);
  EXPECT_NE(half.err.find("half.fly:28 XIN: number of sounding levels must be a whole number (got 2.5)"), std::string::npos)
      << half.err;
}

// The gas a leak lets out is not called vented (QA: a balloon that never
// filled "vented" 40.88 kg).
TEST_F(Cli, TheSummaryCallsALeaksGasLeaked) {
  ASSERT_EQ(ascent("example default --to '" + path("s.json") + "'").exit_code, 0);
  EXPECT_NE(ascent("simulate '" + path("s.json") + "'").out.find("  gas vented: "), std::string::npos);
  json scenario = json::parse(read_text(path("s.json")));
  scenario["model"]["effects"] = json::array({{{"id", "gas_leak"}, {"params", {{"leak_fraction_per_hour", 0.05}}}}});
  std::ofstream(path("leak.json")) << scenario.dump();
  const Outcome leak = ascent("simulate '" + path("leak.json") + "'");
  ASSERT_EQ(leak.exit_code, 0) << leak.err;
  EXPECT_NE(leak.out.find("  gas vented or leaked: "), std::string::npos) << leak.out;
}

// A sounding that ends below the flight: the air above its top is held at
// the top's temperature (the seed's VIRON has no rule there), and the summary says so.
TEST_F(Cli, AFlightAboveItsSoundingsTopSaysSo) {
  ASSERT_EQ(ascent("example default --to '" + path("s.json") + "'").exit_code, 0);
  json scenario = json::parse(read_text(path("s.json")));
  scenario["atmosphere"] = {{"kind", "sounding"},
                            {"levels", json::array({json::array({0.0, 288.15}), json::array({11000.0, 216.65}),
                                                    json::array({20000.0, 216.65})})},
                            {"first_level_pressure_Pa", 101325.0},
                            {"tropopause", "wmo"}};
  std::ofstream(path("low.json")) << scenario.dump();
  const Outcome text = ascent("simulate '" + path("low.json") + "'");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("above the atmosphere's top level (20063 m) from "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("the air there is taken at the top level's 216.7 K (the seed's VIRON has no rule there)"), std::string::npos)
      << text.out;
  const json j = json::parse(ascent("simulate '" + path("low.json") + "' --json").out);
  ASSERT_TRUE(j["above_atmosphere"].is_object());
  // 20 km geopotential is 20063 m geometric (the 1962 Standard Atmosphere's r0 = 6356766 m).
  EXPECT_NEAR(j["above_atmosphere"]["top_m"].get<double>(), 20063.2, 0.5);
  EXPECT_DOUBLE_EQ(j["above_atmosphere"]["top_temperature_K"].get<double>(), 216.65);
  EXPECT_GT(j["above_atmosphere"]["time_s"].get<double>(), 3000.0);
  EXPECT_LT(j["above_atmosphere"]["time_s"].get<double>(), j["time_to_float_s"].get<double>());
  // The standard atmosphere reaches 88.7 km: nothing to say.
  const json standard = json::parse(ascent("simulate '" + path("s.json") + "' --json").out);
  EXPECT_TRUE(standard["above_atmosphere"].is_null());
}

TEST_F(Cli, BadInputExitsWithCodeTwoAndNamesTheField) {
  ASSERT_EQ(ascent("example default --to '" + path("s.json") + "'").exit_code, 0);
  json scenario = json::parse(read_text(path("s.json")));
  scenario["load"]["payload_mass_kg"] = -5.0;
  std::ofstream(path("bad.json")) << scenario.dump();
  const Outcome bad = ascent("simulate '" + path("bad.json") + "' --json");
  EXPECT_EQ(bad.exit_code, 2);
  // With the file it came from (a deck's range errors once named no file).
  EXPECT_NE(bad.err.find("ascent: " + path("bad.json") + ": load.payload_mass_kg: must be between"), std::string::npos) << bad.err;
  EXPECT_TRUE(bad.out.empty());

  const Outcome missing = ascent("simulate '" + path("nowhere.json") + "'");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("nowhere.json"), std::string::npos);

  const Outcome agas = ascent("simulate '" + day_deck + "' --agas 2");
  EXPECT_EQ(agas.exit_code, 2);
  EXPECT_NE(agas.err.find("--agas"), std::string::npos) << agas.err;

  const Outcome unknown = ascent("diagnose '" + findcd_deck + "' --effects drag.nonsense --json");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("drag.nonsense"), std::string::npos) << unknown.err;

  std::ofstream(path("broken.csv")) << "time_s,altitude_m\n0,1200\n60,abc\n";
  const Outcome rows = ascent("compare '" + findcd_deck + "' --measured '" + path("broken.csv") + "' --json");
  EXPECT_NE(rows.err.find("line 3"), std::string::npos) << rows.err;
}

TEST_F(Cli, FlagValuesOutOfRangeExitWithCodeTwoAndNameTheFlag) {
  // Each was once a crash, an internal error or a run that would not end.
  expect_refused({
      {"simulate '" + day_deck + "' --until inf", "--until: must be a positive number"},
      {"simulate '" + day_deck + "' --until 1e400", "--until: must be a positive number"},
      {"simulate '" + day_deck + "' --until 0.5", "--until: must be between 1 s and"},
      {"synthesize '" + day_deck + "' --seed abc --out '" + path("m.csv") + "'", "--seed: must be a whole number"},
      {"synthesize '" + day_deck + "' --seed -1 --out '" + path("m.csv") + "'", "--seed: must be a whole number"},
      // 28.8 million points: minutes and gigabytes before.
      {"synthesize '" + day_deck + "' --interval 0.001 --until 28800 --out '" + path("m.csv") + "'",
       "--interval: 0.001 s would give more than 500000 points"},
      // A folder opened as a file read as empty: "expected a title line".
      {"simulate '" + dir_.string() + "'", dir_.string() + ": is a folder, not a file"},
      {"simulate '" + day_deck + "' --rfv '" + dir_.string() + "'", ": is a folder, not a file"},
  });
  EXPECT_FALSE(fs::exists(path("m.csv")));
}

// Found by QA: an effect that keeps the balloon on the ground wrote a
// one-row record and exited 0; diagnose then asked for 5 points.
TEST_F(Cli, SynthesizeOfABalloonThatDoesNotLiftOffIsRefused) {
  ASSERT_EQ(ascent("example default --to '" + path("s.json") + "'").exit_code, 0);  // free lift 0.12
  expect_refused({
      {"synthesize '" + path("s.json") + "' --effect free_lift:free_lift_change=-0.2 --out '" + path("m.csv") + "'",
       "--effect: the balloon does not lift off (it is on the ground at 0 s): no record is written"},
  });
  EXPECT_FALSE(fs::exists(path("m.csv")));
}

// Found by QA: an --effect value out of its range was named at
// "model.effects[0].params...", a document the user never wrote, and a record
// too short to compare at "measured", with no file.
TEST_F(Cli, RefusalsNameTheFlagOrTheFileTheUserGave) {
  ASSERT_EQ(ascent("example default --to '" + path("s.json") + "'").exit_code, 0);
  std::ofstream(path("three.csv")) << "time_s,altitude_m\n0,1260\n10,1300\n20,1350\n";
  json scenario = json::parse(read_text(path("s.json")));
  scenario["measured"] = {{"time_s", {0, 10, 20}}, {"altitude_m", {1260, 1300, 1350}}};
  std::ofstream(path("short.json")) << scenario.dump();
  expect_refused({
      {"synthesize '" + path("s.json") + "' --effect gas_leak:leak_fraction_per_hour=0.9 --out '" + path("m.csv") + "'",
       "ascent: --effect: leak_fraction_per_hour in \"gas_leak:leak_fraction_per_hour=0.9\" must be between 0 1/h "
       "and 0.5 1/h (got 0.9 1/h)"},
      {"synthesize '" + path("s.json") + "' --effect gas_leak:rate=0.1 --out '" + path("m.csv") + "'",
       "ascent: --effect: rate in \"gas_leak:rate=0.1\" is not a parameter of gas_leak (parameters: "
       "leak_fraction_per_hour)"},
      {"compare '" + path("s.json") + "' --measured '" + path("three.csv") + "'",
       "ascent: " + path("three.csv") + ": needs at least 5 points after release to compare (got 3)"},
      {"diagnose '" + path("short.json") + "'",
       "ascent: " + path("short.json") + ": measured: needs at least 5 points after release to compare (got 3)"},
  });
  EXPECT_FALSE(fs::exists(path("m.csv")));
  // A sounding given as FILE is told for what it is, not read as a deck
  // ("value 1 SIG (balloon shape factor sigma): expected a decimal number").
  std::ofstream(path("oun.txt")) << "72357 OUN Norman Observations at 12Z 22 May 2023\n"
                                    "   PRES   HGHT   TEMP   DWPT\n    hPa     m      C      C\n"
                                    " 1000.0    357   25.0   18.0\n  925.0   1040   20.6   16.6\n";
  expect_refused({{"simulate '" + path("oun.txt") + "'",
                   "ascent: " + path("oun.txt") + ": is a sounding (University of Wyoming), not a scenario or a .FLY "
                   "deck: a scenario takes it as atmosphere.levels"}});
  // So is a flight log, or a sounding table, in CSV (QA: "mf.csv:4 CLEN: cap
  // length, ft must be at most 0.7 GL"); a deck whose title holds commas is
  // still a deck.
  std::ofstream(path("log.csv")) << "# logger 3\ntime_s,altitude_m\n0,1260\n10,1300\n20,1350\n";
  std::ofstream(path("table.csv")) << "height_ft;pressure_mb;temperature_F\n0;1013.25;59\n";
  expect_refused({
      {"simulate '" + path("log.csv") + "'",
       "ascent: " + path("log.csv") + ": is a CSV table (\"time_s,altitude_m\"), not a scenario or a .FLY deck: a "
       "measured flight is given with --measured " + path("log.csv")},
      {"compare '" + path("table.csv") + "'",
       "ascent: " + path("table.csv") + ": is a CSV table (\"height_ft;pressure_mb;temperature_F\"), not a scenario "
       "or a .FLY deck: a sounding is given to a scenario as atmosphere.levels"},
  });
  std::string titled = read_text(day_deck);
  titled.replace(0, titled.find('\n'), "SV-017B, HOLLOMAN, 08:00 LST");
  std::ofstream(path("titled.fly")) << titled;
  EXPECT_EQ(ascent("simulate '" + path("titled.fly") + "' --until 60").exit_code, 0);
  std::string broken = titled;
  const std::size_t line4 = broken.find('\n', broken.find('\n', broken.find('\n') + 1) + 1) + 1;
  broken.replace(line4, broken.find('\n', line4) - line4, "xyz");
  std::ofstream(path("broken.fly")) << broken;
  expect_refused({{"simulate '" + path("broken.fly") + "'",
                   "ascent: " + path("broken.fly") + ":4: value 3 CLEN (cap length, ft): expected a decimal number"}});
  // The drag inversion needs only two: the short record is inverted.
  EXPECT_EQ(ascent("invert-drag '" + path("short.json") + "'").exit_code, 0);
}

// QA: --altitude-unit given for a log whose column names its unit was passed
// over without a word; it is used for a column without one.
TEST_F(Cli, AnAltitudeUnitThatIsNotUsedIsSaidSo) {
  ASSERT_EQ(ascent("example default --to '" + path("s.json") + "'").exit_code, 0);
  std::ofstream(path("m.csv")) << "time_s,altitude_m\n0,1260\n60,1560\n120,1860\n180,2160\n240,2460\n300,2760\n";
  std::ofstream(path("bare.csv")) << "time_s,altitude\n0,4134\n60,5118\n120,6102\n180,7087\n240,8071\n300,9055\n";
  const Outcome named = ascent("compare '" + path("s.json") + "' --measured '" + path("m.csv") + "' --altitude-unit ft");
  EXPECT_EQ(named.exit_code, 0) << named.err;
  EXPECT_NE(named.err.find("note: --altitude-unit ft is not used: the altitudes come from altitude_m, which names its unit"),
            std::string::npos)
      << named.err;
  const Outcome bare = ascent("compare '" + path("s.json") + "' --measured '" + path("bare.csv") + "' --altitude-unit ft");
  EXPECT_EQ(bare.exit_code, 0) << bare.err;
  EXPECT_EQ(bare.err.find("is not used"), std::string::npos) << bare.err;
}

// QA: a balloon too heavy to rise printed "float: not reached by 0 s" and
// nothing about why; the page says it, and so does the text summary.
TEST_F(Cli, ABalloonTooHeavyToRiseIsSaidSo) {
  ASSERT_EQ(ascent("example default --to '" + path("s.json") + "'").exit_code, 0);
  std::string doc = read_text(path("s.json"));
  const std::string key = "\"free_lift_fraction\": ";
  const auto at = doc.find(key);
  ASSERT_NE(at, std::string::npos);
  doc.replace(at + key.size(), doc.find_first_of(",\n", at + key.size()) - (at + key.size()), "-0.1");
  std::ofstream(path("heavy.json")) << doc;
  const Outcome heavy = ascent("simulate '" + path("heavy.json") + "'");
  EXPECT_EQ(heavy.exit_code, 0) << heavy.err;
  EXPECT_NE(heavy.out.find("  float: none, landed at release: it is too heavy to rise: the free lift is negative (-10 %)\n"),
            std::string::npos)
      << heavy.out;
}

// Found by QA: `simulate self.fly --out self.fly` replaced the deck with its
// trajectory, and /dev/zero as FILE was read until the process was killed.
TEST_F(Cli, AnOutputThatIsAnInputAndAFileWithoutEndAreRefused) {
  fs::copy_file(day_deck, path("self.fly"));
  const std::string deck = read_text(path("self.fly"));
  fs::create_symlink(path("self.fly"), path("link.fly"));
  std::ofstream(path("cd.rfv")) << "constant\n1\n0.5\n0\n0\n0\n";
  expect_refused({
      {"simulate '" + path("self.fly") + "' --out '" + path("self.fly") + "'",
       "ascent: --out: \"" + path("self.fly") + "\" is the input FILE: writing it would overwrite the input"},
      {"convert '" + path("self.fly") + "' --to '" + path("link.fly") + "'", "is the input FILE"},
      {"simulate '" + path("self.fly") + "' --rfv '" + path("cd.rfv") + "' --out '" + path("cd.rfv") + "'",
       "is the --rfv file"},
      {"simulate '" + path("self.fly") + "' --rfv -", "ascent: --rfv: reads a file"},
      {"simulate /dev/zero", "ascent: /dev/zero:1: holds a NUL byte"},
      {"simulate - < /dev/zero", "ascent: stdin:1: holds a NUL byte"},
      {"simulate '" + path("self.fly") + "' --out '" + dir_.string() + "'", "cannot be written (Is a directory)"},
  });
  EXPECT_EQ(read_text(path("self.fly")), deck);
  EXPECT_EQ(read_text(path("cd.rfv")), "constant\n1\n0.5\n0\n0\n0\n");
}

// Found by QA: a deck's value that its line's check let through was refused
// by a scenario field in SI ("balloon.cap_length_m: must be between 0 m and
// 72.2305 m (got 121.92 m)"), with no line. The deck checks SIG, CLEN and PO
// as the model does, and the checks of several fields name their lines.
TEST_F(Cli, ADecksValuesAreRefusedAtTheirLinesInTheDecksUnits) {
  const std::string deck = read_text(day_deck);
  const auto with_value = [&](int line, const std::string& value, const std::string& name) {
    std::istringstream in(deck);
    std::ostringstream out;
    std::string text;
    for (int n = 1; std::getline(in, text); ++n) out << (n == line ? value + "   changed" : text) << '\n';
    std::ofstream(path(name)) << out.str();
    return "simulate '" + path(name) + "'";
  };
  expect_refused({
      {with_value(2, "2.4", "sig.fly"), "sig.fly:2 SIG: balloon shape factor sigma must be between 0 and 1.25 (got 2.4)"},
      {with_value(4, "400", "clen.fly"), "clen.fly:4 CLEN: cap length, ft must be at most 0.7 GL"},
      {with_value(15, "200", "po.fly"), "po.fly:15 PO: launch-site pressure, mb must be between 300 and 1100 (got 200)"},
      {with_value(6, "1000", "vtm.fly"), "vtm.fly:6 VTM (maximum volume, ft3) = 1000: balloon.max_volume_m3: holds"},
      {with_value(6, "1000", "vtm2.fly"), "vtm2.fly:12 FL (fractional free lift) = "},
  });
}

// Found by QA: CLI numbers were read by strtod, which takes hexadecimal
// (--until 0x10 ran 16 s) while the CSV reader refuses 0x10.
TEST_F(Cli, NumericFlagsAreDecimalNumbersOnly) {
  expect_refused({
      {"simulate '" + day_deck + "' --until 0x10", "--until: must be a positive number of seconds, in decimal (got \"0x10\")"},
      {"synthesize '" + day_deck + "' --interval 0x3C --out '" + path("m.csv") + "'", "--interval: must be a positive number of seconds, in decimal"},
      {"synthesize '" + day_deck + "' --noise 0x10 --out '" + path("m.csv") + "'", "--noise: must be a number of metres from 0 and at most 10000, in decimal"},
      {"synthesize '" + day_deck + "' --seed 0x10 --out '" + path("m.csv") + "'", "--seed: must be a whole number from 0 to 4294967295, in decimal"},
      {"synthesize '" + day_deck + "' --effect drag.scale:factor=0x2 --out '" + path("m.csv") + "'", "--effect: expected ID:NAME=VALUE[,NAME=VALUE], each VALUE a decimal number"},
  });
  EXPECT_FALSE(fs::exists(path("m.csv")));
}

// The diagnosis measures the residual against hypot(noise, the model's own
// accuracy); --model-accuracy sets the latter, and says what it allows.
TEST_F(Cli, TheModelAccuracyIsAFlagOfTheDiagnosis) {
  for (const char* value : {"-1", "abc", "1e9"}) {
    const Outcome r = ascent("diagnose '" + findcd_deck + "' --effects drag.scale --model-accuracy " + value + " --json");
    EXPECT_EQ(r.exit_code, 2) << value;
    EXPECT_NE(r.err.find("--model-accuracy: must be a number of metres from 0 to 1000, in decimal"), std::string::npos)
        << r.err;
  }
  const Outcome r = ascent("diagnose '" + findcd_deck + "' --effects drag.scale --model-accuracy 12.5 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["model_accuracy_m"].get<double>(), 12.5);
  EXPECT_NEAR(j["tolerance_m"].get<double>(), std::hypot(j["noise_m"].get<double>(), 12.5), 1e-9);
}

// Found by QA: a repeated option kept its last value without a word
// (--effects drag.froude --effects gas_leak fitted gas_leak alone), and so did
// a parameter repeated in --effect. --effect itself may be repeated.
TEST_F(Cli, AnOptionOrAnEffectParameterGivenTwiceIsAnError) {
  expect_refused({
      {"diagnose '" + findcd_deck + "' --effects drag.froude --effects gas_leak --json",
       "--effects: is given twice (\"drag.froude\" and \"gas_leak\"): give it once, with the ids separated by commas"},
      {"simulate '" + day_deck + "' --until 100 --until 200", "--until: is given twice (\"100\" and \"200\"): give it once"},
      {"synthesize '" + day_deck + "' --effect drag.scale:factor=1.2,factor=1.3 --out '" + path("m.csv") + "'",
       "--effect: factor is given twice in \"drag.scale:factor=1.2,factor=1.3\": give each parameter once"},
  });
  EXPECT_FALSE(fs::exists(path("m.csv")));
}

// Found by QA: --effects "" and --effects ,, fitted the whole catalog.
TEST_F(Cli, AnEmptyEffectListOrAnEmptyIdIsAnErrorThatListsTheKnownIds) {
  for (const char* list : {"''", "','", "',,'", "'drag.scale,,free_lift'", "'drag.scale,'"}) {
    const Outcome r = ascent("diagnose '" + findcd_deck + "' --effects " + list + " --json");
    EXPECT_EQ(r.exit_code, 2) << list << "\n" << r.err;
    EXPECT_NE(r.err.find("--effects: must list effect ids separated by commas, none of them empty"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("known: drag.scale, "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("vertical_air_motion"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << list;
  }
}

// Found by QA: errors in a scenario's controls and output grid named no file,
// an .RFV's values were named at the deck (or the JSON) they were applied to,
// and terms summing below zero in flight named no file at all.
TEST_F(Cli, EveryScenarioFieldAndRfvErrorNamesItsFile) {
  json scenario = json::parse(ascent("example default").out);
  scenario["controls"] = {{{"kind", "ballast"}, {"at_time_s", 600}, {"mass_kg", -50}}};
  std::ofstream(path("ballast.json")) << scenario.dump();
  scenario["controls"] = json::array();
  scenario["integration"]["output_interval_s"] = 0.01;
  std::ofstream(path("grid.json")) << scenario.dump();
  scenario["integration"]["output_interval_s"] = 20;
  scenario["model"]["drag"] = {{"kind", "power_sum"},
                               {"terms", {{{"coefficient", 0.5}}, {{"coefficient", -1}, {"froude_exponent", 0.5}}}}};
  std::ofstream(path("negsum.json")) << scenario.dump();
  std::ofstream(path("huge.rfv")) << "T\n1\n1e7\n0\n0\n0\n";
  std::ofstream(path("stokes.rfv")) << "T\n1\n6\n0\n-1\n0\n";
  std::ofstream(path("negsum.rfv")) << "T\n2\n0.5\n0\n0\n0\n-1\n0\n0.5\n0\n";
  expect_refused({
      {"simulate '" + path("ballast.json") + "'", path("ballast.json") + ": controls[0].mass_kg: must be greater than 0 kg"},
      {"compare '" + path("ballast.json") + "' --measured x.csv", path("ballast.json") + ": controls[0].mass_kg"},
      {"simulate '" + path("grid.json") + "'", path("grid.json") + ": integration.output_interval_s: 0.01 s would give"},
      {"simulate '" + path("negsum.json") + "'", path("negsum.json") + ": model.drag.terms: the drag terms sum to a negative"},
      {"simulate '" + day_deck + "' --rfv '" + path("huge.rfv") + "'",
       "ascent: " + path("huge.rfv") + ":3: term 1 coefficient must be between -1000000 and 1000000 (got 10000000)"},
      {"simulate '" + path("ballast.json") + "' --rfv '" + path("huge.rfv") + "'", "ascent: " + path("huge.rfv") + ":3: "},
      {"simulate '" + day_deck + "' --rfv '" + path("stokes.rfv") + "'",
       "ascent: " + path("stokes.rfv") + ":4 and 5: term 1: its drag must grow at least as fast as the speed"},
      {"simulate '" + day_deck + "' --rfv '" + path("negsum.rfv") + "'",
       "ascent: " + path("negsum.rfv") + ": the drag terms sum to a negative drag coefficient"},
  });
  // The sum goes below zero 12 s after release: the flight up to there is written, and the status is still 2.
  const Outcome partial = ascent("simulate '" + path("negsum.json") + "' --out '" + path("neg.csv") + "' --json");
  EXPECT_EQ(partial.exit_code, 2) << partial.err;
  EXPECT_NE(partial.err.find(path("negsum.json") + ": model.drag.terms: the drag terms sum to a negative"), std::string::npos)
      << partial.err;
  EXPECT_NE(partial.err.find(path("neg.csv") + " holds the "), std::string::npos) << partial.err;
  const json summary = json::parse(partial.out);
  EXPECT_EQ(summary["termination"], "input_error");
  EXPECT_NE(summary["error"].get<std::string>().find("model.drag.terms"), std::string::npos);
  EXPECT_GT(summary["final_time_s"].get<double>(), 5.0);
  // --until shortens the grid's flight: the same interval is then fine.
  EXPECT_EQ(ascent("simulate '" + path("grid.json") + "' --until 60 --json").exit_code, 0);
}

// Found by QA: optional measured columns were taken as given (a gas at 1e9 K
// gave an rmse of 4.47e8 K), a 5 MB cell was echoed whole, a UTF-16 file was
// read as bytes, and a CR-only deck was one line.
TEST_F(Cli, MeasuredCellsLongCellsUtf16AndCrOnlyDecks) {
  std::ofstream(path("gas.csv")) << "time_s,altitude_m,gas_temperature_K\n0,1260,-5\n60,1500,1e9\n120,1800,abc\n"
                                    "180,2100,290\n240,2400,nan\n300,2700,280\n360,3000,280\n";
  const Outcome gas = ascent("compare '" + day_deck + "' --measured '" + path("gas.csv") + "' --json");
  ASSERT_EQ(gas.exit_code, 0) << gas.err;
  for (const char* w : {"gas.csv: line 2: gas_temperature_K \"-5\" is out of range (allowed: from 100 to 400 K)",
                        "gas.csv: line 3: gas_temperature_K \"1e9\"", "gas.csv: line 4: gas_temperature_K \"abc\" is not a number",
                        "gas.csv: line 6: gas_temperature_K \"nan\""})
    EXPECT_NE(gas.err.find(w), std::string::npos) << w << "\n" << gas.err;
  EXPECT_LT(json::parse(gas.out)["metrics"]["rmse_gas_temperature_K"].get<double>(), 100.0);
  std::ofstream(path("long.csv")) << "time_s,altitude_m\n0,1260\n60," << std::string(5000000, '1')
                                  << "\n120,1800\n180,2100\n240,2400\n300,2700\n360,3000\n";
  const Outcome long_cell = ascent("compare '" + day_deck + "' --measured '" + path("long.csv") + "'");
  EXPECT_LT(long_cell.err.size(), 2000u);
  EXPECT_NE(long_cell.err.find("line 3: no usable altitude: altitude_m \"" + std::string(40, '1') + "\"... (5000000 characters)"),
            std::string::npos) << long_cell.err.substr(0, 2000);
  {
    std::ofstream wide(path("wide.csv"), std::ios::binary);
    wide << "\xFF\xFE";
    for (char c : std::string("time_s,altitude_m\n0,1260\n")) wide << c << '\0';
  }
  const Outcome utf16 = ascent("compare '" + day_deck + "' --measured '" + path("wide.csv") + "'");
  EXPECT_EQ(utf16.exit_code, 2);
  EXPECT_NE(utf16.err.find(path("wide.csv") + ": is UTF-16 text"), std::string::npos) << utf16.err;
  EXPECT_NE(utf16.err.find("must be UTF-8 or ASCII text"), std::string::npos) << utf16.err;
  std::string deck = read_text(day_deck);
  std::replace(deck.begin(), deck.end(), '\n', '\r');
  std::ofstream(path("mac.fly"), std::ios::binary) << deck;
  const Outcome mac = ascent("simulate '" + path("mac.fly") + "' --until 600 --json");
  ASSERT_EQ(mac.exit_code, 0) << mac.err;
  EXPECT_EQ(json::parse(mac.out)["final_altitude_m"],
            json::parse(ascent("simulate '" + day_deck + "' --until 600 --json").out)["final_altitude_m"]);
}

// "--measured -" reads the record from standard input ("-: cannot be opened" before).
TEST_F(Cli, TheMeasuredFlightMayComeFromStandardInput) {
  {
    std::ofstream csv(path("m.csv"));
    csv << "time_s,altitude_m\n";
    for (int t = 0; t <= 1200; t += 60) csv << t << "," << 1260 + 4 * t << "\n";
  }
  const Outcome piped = ascent("compare '" + day_deck + "' --measured - --json < '" + path("m.csv") + "'");
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  const Outcome from_file = ascent("compare '" + day_deck + "' --measured '" + path("m.csv") + "' --json");
  EXPECT_EQ(json::parse(piped.out)["metrics"], json::parse(from_file.out)["metrics"]);
  const Outcome both = ascent("compare - --measured - < '" + path("m.csv") + "'");
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("--measured: \"-\" (standard input) is already FILE"), std::string::npos) << both.err;
  // A JSON array is JSON, not a deck whose first value is missing.
  { std::ofstream(path("array.json")) << "[1, 2, 3]\n"; }
  const Outcome array = ascent("simulate '" + path("array.json") + "'");
  EXPECT_EQ(array.exit_code, 2);
  EXPECT_NE(array.err.find("document: must be a JSON object"), std::string::npos) << array.err;
}

// The default scenario with a drag that pins the balloon at VL: the model
// fails in the event storm 75 s after release
// (Integration.AFlightTheModelFailsOnKeepsItsRowsUpToTheFailure).
void write_steep_scenario(const std::string& file) {
  json scenario = json::parse(ascent("example default").out);
  scenario["model"]["drag"] = {
      {"kind", "power_sum"},
      {"terms", {{{"coefficient", 1}, {"reynolds_exponent", 2.5}, {"froude_exponent", -1}, {"fractional_volume_exponent", 0.05}}}}};
  std::ofstream(file) << scenario.dump();
}

// The CLI once wrote no trajectory when the model failed: the flight up to
// the failure was lost with the message. A drag that pins the balloon at VL
// ends in the event storm 75 s after release (Integration.AFlightTheModel-
// FailsOnKeepsItsRowsUpToTheFailure); the exit status is 3, the CSV holds
// the rows up to the last sound state, and the JSON summary ends there.
TEST_F(Cli, AModelFailureWritesTheFlightUpToIt) {
  write_steep_scenario(path("steep.json"));
  const Outcome r = ascent("simulate '" + path("steep.json") + "' --until 900 --out '" + path("p.csv") + "' --json");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("ascent: the model failed: the film-air convection switched"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(path("p.csv") + " holds the "), std::string::npos) << r.err;
  const json summary = json::parse(r.out);
  EXPECT_EQ(summary["termination"], "model_error");
  EXPECT_NE(summary["error"].get<std::string>().find("model.drag"), std::string::npos) << summary.dump();
  const double end_s = summary["final_time_s"].get<double>();
  EXPECT_GT(end_s, 60.0);
  EXPECT_LT(end_s, 80.0);
  std::istringstream csv(read_text(path("p.csv")));
  std::string line, last;
  int rows = -1;
  while (std::getline(csv, line)) last = line, ++rows;
  EXPECT_NE(r.err.find(" holds the " + std::to_string(rows) + " rows up to t = "), std::string::npos) << r.err;
  EXPECT_GE(rows, 35);  // 600 s on the pad and 75 s of flight at 20 s, and the last sound state
  EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), end_s, 1e-9 * end_s);
  // Without --out or --json, the message alone, and the same status.
  const Outcome plain = ascent("simulate '" + path("steep.json") + "' --until 900");
  EXPECT_EQ(plain.exit_code, 3);
  EXPECT_TRUE(plain.out.empty()) << plain.out;
  EXPECT_EQ(plain.err.find(" holds the "), std::string::npos) << plain.err;
}

// compare of a model that fails before the record's end prints the
// comparison up to the failure, text or JSON, and exits 3 as simulate does.
TEST_F(Cli, CompareOfAModelThatFailsComparesUpToTheFailure) {
  write_steep_scenario(path("steep.json"));
  std::ofstream record(path("m.csv"));
  record << "time_s,altitude_m\n";
  for (int i = 0; i < 180; ++i) record << 10 * i << ',' << 1260 + 50 * i << '\n';
  record.close();
  const Outcome j = ascent("compare '" + path("steep.json") + "' --measured '" + path("m.csv") + "' --json");
  EXPECT_EQ(j.exit_code, 3) << j.err;
  EXPECT_NE(j.err.find("ascent: the model failed: the film-air convection switched"), std::string::npos) << j.err;
  const json c = json::parse(j.out);
  EXPECT_EQ(c["metrics"]["points"], 8);
  EXPECT_EQ(c["model_failure"]["code"], "model");
  EXPECT_EQ(c["model_failure"]["points_after"], 172);
  EXPECT_GT(c["model_failure"]["time_s"].get<double>(), 70.0);
  EXPECT_NE(c["model_failure"]["message"].get<std::string>().find("model.drag"), std::string::npos) << c.dump();
  const Outcome text = ascent("compare '" + path("steep.json") + "' --measured '" + path("m.csv") + "'");
  EXPECT_EQ(text.exit_code, 3);
  EXPECT_EQ(text.out.rfind("8 points, noise ", 0), 0u) << text.out;
  EXPECT_NE(text.out.find(" m: compared over the 8 points up to there; the record's 172 points after it are not"),
            std::string::npos)
      << text.out;
  // An input error the flight finds partway: compared up to it, exit 2.
  std::ofstream dense(path("dense.csv"));
  dense << "time_s,altitude_m\n";
  for (int i = 0; i < 300; ++i) dense << 2 * i << ',' << 1260 + 10 * i << '\n';
  dense.close();
  json negative = json::parse(ascent("example default").out);
  negative["model"]["drag"] = {{"kind", "power_sum"},
                               {"terms", {{{"coefficient", 0.5}}, {{"coefficient", -1}, {"froude_exponent", 0.5}}}}};
  std::ofstream(path("negsum.json")) << negative.dump();
  const Outcome input = ascent("compare '" + path("negsum.json") + "' --measured '" + path("dense.csv") + "' --json");
  EXPECT_EQ(input.exit_code, 2) << input.err;
  EXPECT_NE(input.err.find("model.drag.terms: the drag terms sum to a negative"), std::string::npos) << input.err;
  EXPECT_EQ(json::parse(input.out)["model_failure"]["code"], "input");
  // A model that flies the whole record has no failure.
  std::ofstream(path("default.json")) << ascent("example default").out;
  const Outcome nominal = ascent("compare '" + path("default.json") + "' --measured '" + path("m.csv") + "' --json");
  EXPECT_EQ(nominal.exit_code, 0) << nominal.err;
  EXPECT_TRUE(json::parse(nominal.out)["model_failure"].is_null());
}

// An option the command does not read was once ignored without a word.
TEST_F(Cli, OptionsACommandDoesNotTakeAreErrorsThatNameThem) {
  expect_refused({
      {"compare '" + day_deck + "' --until 600", "--until: is not an option of compare (it takes --rfv"},
      {"simulate '" + day_deck + "' --measured x.csv", "--measured: is not an option of simulate"},
      {"convert '" + day_deck + "' --until 600 --to '" + path("s.json") + "'", "--until: is not an option of convert"},
      {"example --json", "--json: is not an option of example (it takes --to)"},
      {"simulate '" + day_deck + "' '" + day_deck + "'", ": is a second FILE: simulate reads one"},
      {"diagnose '" + day_deck + "' --out '" + path("s.json") + "'", "--out: writes the scenario with an effect added"},
      {"simulate '" + day_deck + "' --out - --json", "--out: \"-\" and --json would both write to standard output"},
      {"synthesize '" + day_deck + "' --noise 1e300 --out '" + path("m.csv") + "'", "--noise: must be a number of metres from 0 and at most 10000"},
      {"synthesize '" + day_deck + "' --effect drag.scale --out '" + path("m.csv") + "'", "without a value the effect would change nothing"},
  });
  EXPECT_FALSE(fs::exists(path("s.json")));
  EXPECT_FALSE(fs::exists(path("m.csv")));
}

}  // namespace
