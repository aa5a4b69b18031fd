// The flight's events: what happened, when and where (release, fills and
// slacks, commands, the end), and the float's oscillation among them, the
// run of fills and slacks that a timeline shows as one entry.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ascent {

struct FlightEvent {
  enum class Kind { release, full, slack, ballast_start, ballast_end, valve_open, valve_close, stop_time,
                    stop_altitude, landed, gas_exhausted };
  Kind kind;
  double time_s;
  double altitude_m;
  std::string description;
  // ballast_start: the mass this drop lets go (what the command asks, or
  // what is left when that is less) and its rate.
  std::optional<double> drop_kg;
  std::optional<double> drop_rate_kgps;
  // valve_open: how long the command holds the valve open.
  std::optional<double> open_s;
};
const char* event_name(FlightEvent::Kind kind);

// A run of more fills and slacks in a row than this is the float's
// oscillation (ten or more an hour), not a change a reader follows event by event.
inline constexpr std::size_t oscillation_run_events = 4;

// The float's oscillation in a list of events: [begin, end) are the run's
// events but its first and its last, which a timeline keeps as they are.
struct Oscillation {
  std::size_t begin;
  std::size_t end;
  double time_s;
  double to_time_s;
  double lowest_m;
  double highest_m;
  std::size_t count() const { return end - begin; }
};
std::vector<Oscillation> float_oscillations(const std::vector<FlightEvent>& events);

}  // namespace ascent
