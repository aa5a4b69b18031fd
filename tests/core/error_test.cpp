// Message formatting (error.hpp): input errors, fitted values with their standard errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "ascent/error.hpp"

namespace ascent {
namespace {

std::string shown(double value, double sigma) {
  const ValueWithError v = format_with_error(value, sigma);
  return v.value + " +- " + v.error;
}

// Numbers in messages: whole ones under a billion in all their digits (the
// longest stop time, 2592000 s, was "2.592e+06 s"), others to six digits.
TEST(Format, NumbersInMessagesReadAsTyped) {
  EXPECT_EQ(format_number(2592000.0), "2592000");
  EXPECT_EQ(format_number(-1e6), "-1000000");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(0.3), "0.3");
  EXPECT_EQ(format_number(1e12), "1e+12");
  EXPECT_EQ(format_number(1234567.5), "1.23457e+06");
  EXPECT_EQ(format_number(2.032e-5), "2.032e-05");
}

// The balloon's sunsets counted in a command's events ("at the balloon's 2nd sunset").
// QA: the printed ends of a range were refused when typed back ("between
// -6.28319 rad and 6.28319 rad (got -6.2831900000000003 rad)"). Each end is
// printed rounded into the range; ends that print exactly stay as they are.
TEST(Format, RangeEndsArePrintedInsideTheRange) {
  const double two_pi = 6.283185307179586;
  EXPECT_EQ(format_range_end(two_pi, RangeEnd::upper), "6.28318");
  EXPECT_EQ(format_range_end(-two_pi, RangeEnd::lower), "-6.28318");
  EXPECT_EQ(format_range_end(two_pi, RangeEnd::lower), "6.28319");
  EXPECT_EQ(format_range_end(0.01, RangeEnd::lower), "0.01");
  EXPECT_EQ(format_range_end(2592000.0, RangeEnd::upper), "2592000");
  try {
    require_range("phase_rad", -6.28319, -two_pi, two_pi, "rad");
    FAIL() << "-6.28319 is below -2 pi";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "must be between -6.28318 rad and 6.28318 rad (got -6.28319 rad)");
  }
}

// A quoted value shows control characters as \xNN, so that it does not
// read as the number it seems on a terminal (QA: "1.00000000E-02^Z"); a
// long one is cut to 40 characters and says its length.
TEST(Format, QuotedValuesShowTheirControlCharacters) {
  EXPECT_EQ(quoted("1.00000000E-02\x1a"), "\"1.00000000E-02\\x1A\"");
  EXPECT_EQ(quoted("a\tb\x7f"), "\"a\\x09b\\x7F\"");
  EXPECT_EQ(quoted("5 \xc2\xb0" "C"), "\"5 \xc2\xb0" "C\"");  // UTF-8 is text
  EXPECT_EQ(quoted(std::string(39, 'x') + "\ryz"), "\"" + std::string(39, 'x') + "\\x0D\"... (42 characters)");
}

TEST(Format, OrdinalsReadAsWords) {
  const std::vector<std::string> expected = {"1st", "2nd", "3rd", "4th", "10th", "11th", "12th", "13th", "21st", "22nd", "23rd", "101st", "111th", "112th"};
  const std::vector<int> n = {1, 2, 3, 4, 10, 11, 12, 13, 21, 22, 23, 101, 111, 112};
  for (std::size_t i = 0; i < n.size(); ++i) EXPECT_EQ(ordinal(n[i]), expected[i]);
}

// A message that quotes another's keeps its own field in front once: the
// diagnosis quotes the nominal flight's input error without "where: ".
TEST(InputError, ItsMessageIsWhatWithoutTheField) {
  const InputError e("model.drag.terms", "the drag terms sum to a negative drag coefficient");
  EXPECT_EQ(e.where(), "model.drag.terms");
  EXPECT_EQ(e.message(), "the drag terms sum to a negative drag coefficient");
  EXPECT_STREQ(e.what(), "model.drag.terms: the drag terms sum to a negative drag coefficient");
  const InputError global("", "no scenario");
  EXPECT_EQ(global.message(), "no scenario");
  EXPECT_STREQ(global.what(), "no scenario");
  // Its copies too (WithPartial holds one).
  const InputError copy = e;
  EXPECT_EQ(copy.message(), e.message());
}

// Independent checks name every field they refuse at once, each field once,
// the first thrown with the others on it, and named at a file together.
TEST(InputErrors, EveryFieldRefusedIsNamedOnceWithTheFirst) {
  InputErrors none;
  none.check([] {});
  EXPECT_FALSE(none.any());
  EXPECT_NO_THROW(none.throw_if_any());
  InputErrors problems;
  problems.check([] { require_range("load.payload_mass_kg", -5.0, 0.01, 50000.0, "kg"); });
  problems.check([] { require_range("launch.elevation_m", 9000.0, -500.0, 6000.0, "m"); });
  problems.check([] {
    InputErrors inner;  // a check that collects its own, one of them a field already named
    inner.check([] { require_range("balloon.film_thickness_m", 0.002, 0.0, 1e-3, "m"); });
    inner.check([] { require_above("load.payload_mass_kg", -5.0, 0.0, "kg"); });
    inner.throw_if_any();
  });
  ASSERT_TRUE(problems.any());
  try {
    problems.throw_if_any();
    FAIL() << "nothing thrown";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "load.payload_mass_kg");
    ASSERT_EQ(e.others().size(), 2u);
    EXPECT_EQ(e.others()[0].where(), "launch.elevation_m");
    EXPECT_EQ(e.others()[1].where(), "balloon.film_thickness_m");
    EXPECT_STREQ(e.others()[1].what(), "balloon.film_thickness_m: must be between 0 m and 0.001 m (got 0.002 m)");
    const InputError named = e.at_file("day.json");
    EXPECT_STREQ(named.what(), "day.json: load.payload_mass_kg: must be between 0.01 kg and 50000 kg (got -5 kg)");
    ASSERT_EQ(named.others().size(), 2u);
    EXPECT_EQ(named.others()[0].where(), "day.json: launch.elevation_m");
    EXPECT_EQ(InputError("", "is empty").at_file("day.json").where(), "day.json");
  }
}

TEST(FormatWithError, TheErrorHasTwoSignificantDigitsAndTheValueItsDecimalPlace) {
  // Figures from the page's diagnosis of the example flight, as the fit gave them.
  EXPECT_EQ(shown(1.96447, 0.0192661), "1.964 +- 0.019");
  EXPECT_EQ(shown(-1975.3, 20.7669), "-1975 +- 21");
  EXPECT_EQ(shown(7.02757, 0.235863), "7.03 +- 0.24");
  EXPECT_EQ(shown(0.300579, 0.000196982), "0.30058 +- 0.00020");
  EXPECT_EQ(shown(6024.52, 13.0806), "6025 +- 13");
  EXPECT_EQ(shown(4.990325061972199, 0.00041628704563077763), "4.99033 +- 0.00042");
}

TEST(FormatWithError, ErrorsOfHundredsRoundTheValueToTens) {
  EXPECT_EQ(shown(6024.52, 130.4), "6020 +- 130");
  EXPECT_EQ(shown(-31987.0, 1540.0), "-32000 +- 1500");
}

TEST(FormatWithError, RoundingThatCarriesKeepsTwoDigits) {
  EXPECT_EQ(shown(1.23456, 0.0996), "1.23 +- 0.10");
  EXPECT_EQ(shown(512.0, 99.7), "510 +- 100");
  EXPECT_EQ(shown(3.0, 0.995), "3.0 +- 1.0");
}

TEST(FormatWithError, AValueThatRoundsToZeroHasNoSign) {
  EXPECT_EQ(shown(-0.0004, 0.021), "0.000 +- 0.021");
  EXPECT_EQ(shown(-3.0, 150.0), "0 +- 150");
}

TEST(FormatWithError, ErrorsOutsideTheRangeKeepTheValueAsItWas) {
  // A leak fitted to a record of a balloon on the ground once had "+- 5e8".
  EXPECT_EQ(shown(0.002, 5e8), "0.002 +- 5e+08");
  EXPECT_EQ(shown(0.5, 0.0), "0.5 +- 0");
  EXPECT_EQ(shown(2.5, 1e-12), "2.5 +- 1e-12");
  EXPECT_EQ(format_with_error(1.0, std::numeric_limits<double>::quiet_NaN()).value, "1");
  EXPECT_EQ(format_with_error(std::numeric_limits<double>::infinity(), 1.0).value, "inf");
  EXPECT_EQ(shown(1e13, 2.0), "1e+13 +- 2");
}

}  // namespace
}  // namespace ascent
