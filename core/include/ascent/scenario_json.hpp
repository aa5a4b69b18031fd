// The scenario document: versioned JSON, SI, unit-suffixed field names.
// Reading is strict: an unknown key, a wrong type or a value out of range is
// an InputError naming the field path (README, "Scenario document").
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "ascent/scenario.hpp"

namespace ascent {

inline constexpr int scenario_format_version = 1;

Scenario scenario_from_json(const nlohmann::json& document);
Scenario scenario_from_json_text(const std::string& text);
nlohmann::ordered_json scenario_to_json(const Scenario& scenario);
// One entry of the document's "controls", as scenario_to_json writes it.
nlohmann::ordered_json control_to_json(const Control& control);

// The scenario document's "measured" block on its own: {time_s:[...], altitude_m:[...], ...}.
MeasuredFlight measured_from_json(const nlohmann::json& block, const std::string& path = "measured");
nlohmann::ordered_json measured_to_json(const MeasuredFlight& measured);

// A scenario JSON or a .FLY deck, told apart by content: a JSON document
// starts with '{' (after white space and a UTF-8 byte-order mark, which
// Windows editors write). `name` prefixes the messages (a path, "stdin").
Scenario read_scenario_text(const std::string& text, const std::string& name);
Scenario read_scenario_file(const std::string& path);
// The sounding format a text looks like ("University of Wyoming", "IGRA2",
// "RAOB", "SHARPpy"), or "": told to whoever gives one as a scenario.
std::string sounding_format(const std::string& text);
// The header row of a CSV table (a flight log, a sounding table), or "":
// told to whoever gives one as a scenario.
std::string csv_header(const std::string& text);

}  // namespace ascent
