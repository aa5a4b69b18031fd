#include "ascent/flight_events.hpp"

#include <algorithm>

namespace ascent {

const char* event_name(FlightEvent::Kind kind) {
  switch (kind) {
    case FlightEvent::Kind::release: return "release";
    case FlightEvent::Kind::full: return "full";
    case FlightEvent::Kind::slack: return "slack";
    case FlightEvent::Kind::ballast_start: return "ballast_start";
    case FlightEvent::Kind::ballast_end: return "ballast_end";
    case FlightEvent::Kind::valve_open: return "valve_open";
    case FlightEvent::Kind::valve_close: return "valve_close";
    case FlightEvent::Kind::stop_time: return "stop_time";
    case FlightEvent::Kind::stop_altitude: return "stop_altitude";
    case FlightEvent::Kind::landed: return "landed";
    case FlightEvent::Kind::gas_exhausted: return "gas_exhausted";
  }
  return "event";
}

std::vector<Oscillation> float_oscillations(const std::vector<FlightEvent>& events) {
  const auto toggles = [&](std::size_t i) {
    return events[i].kind == FlightEvent::Kind::full || events[i].kind == FlightEvent::Kind::slack;
  };
  std::vector<Oscillation> runs;
  for (std::size_t i = 0; i < events.size();) {
    std::size_t j = i;
    while (j < events.size() && toggles(j)) ++j;
    if (j - i > oscillation_run_events) {
      Oscillation o{i + 1, j - 1, events[i + 1].time_s, events[j - 2].time_s, events[i + 1].altitude_m,
                    events[i + 1].altitude_m};
      for (std::size_t k = o.begin; k < o.end; ++k) {
        o.lowest_m = std::min(o.lowest_m, events[k].altitude_m);
        o.highest_m = std::max(o.highest_m, events[k].altitude_m);
      }
      runs.push_back(o);
    }
    i = std::max(j, i + 1);
  }
  return runs;
}

}  // namespace ascent
