// The flight's events (flight_events.hpp): the float's oscillation among them,
// which the CLI's text summary and the page's timeline show as one entry.
#include <gtest/gtest.h>

#include "ascent/flight_events.hpp"

namespace ascent {
namespace {

using K = FlightEvent::Kind;

std::vector<FlightEvent> events_of(const std::vector<K>& kinds) {
  std::vector<FlightEvent> events;
  for (std::size_t i = 0; i < kinds.size(); ++i)
    events.push_back({kinds[i], 100.0 * static_cast<double>(i), 32000.0 + 10.0 * static_cast<double>(i % 3), {}, {}, {}, {}});
  return events;
}

TEST(FloatOscillations, FourFillsAndSlacksInARowAreNotOne) {
  EXPECT_TRUE(float_oscillations(events_of({K::release, K::full, K::slack, K::full, K::slack, K::stop_time})).empty());
  EXPECT_TRUE(float_oscillations({}).empty());
}

TEST(FloatOscillations, AlongRunIsItsMiddleWithTheTimesAndAltitudesItSpans) {
  //                      0           1        2        3        4        5        6        7             8
  const auto events = events_of({K::release, K::full, K::slack, K::full, K::slack, K::full, K::slack, K::ballast_start, K::stop_time});
  const std::vector<Oscillation> runs = float_oscillations(events);
  ASSERT_EQ(runs.size(), 1u);
  const Oscillation& o = runs[0];
  EXPECT_EQ(o.begin, 2u);  // the first fill is kept as it is
  EXPECT_EQ(o.end, 6u);    // and so is the last slack (events[6])
  EXPECT_EQ(o.count(), 4u);
  EXPECT_EQ(o.time_s, 200.0);
  EXPECT_EQ(o.to_time_s, 500.0);
  EXPECT_EQ(o.lowest_m, 32000.0);   // events[3]
  EXPECT_EQ(o.highest_m, 32020.0);  // events[2] and [5]
}

TEST(FloatOscillations, ACommandBetweenTwoRunsSeparatesThem) {
  const auto events = events_of({K::full, K::slack, K::full, K::slack, K::full, K::valve_open, K::slack, K::full, K::slack,
                                 K::full, K::slack, K::full, K::landed});
  const std::vector<Oscillation> runs = float_oscillations(events);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].begin, 1u);
  EXPECT_EQ(runs[0].end, 4u);
  EXPECT_EQ(runs[1].begin, 7u);
  EXPECT_EQ(runs[1].end, 11u);
}

}  // namespace
}  // namespace ascent
