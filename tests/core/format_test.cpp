// The printed forms of numbers: three significant digits, units and SI prefixes, never an
// exponent.
#include "core/format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace prisme {
namespace {

TEST(Format, DurationsPickTheUnitThatKeepsThreeDigits) {
  EXPECT_EQ(formatDuration(0.0848195), "84.8 ms");
  EXPECT_EQ(formatDuration(2.80449), "2.8 s");
  EXPECT_EQ(formatDuration(12.345), "12.3 s");
  EXPECT_EQ(formatDuration(3.1e-6), "3.1 µs");
  EXPECT_EQ(formatDuration(4.12e-7), "412 ns");
  EXPECT_EQ(formatDuration(0.0), "0 s");
}

TEST(Format, DurationsRoundBeforeChoosingTheUnit) {
  EXPECT_EQ(formatDuration(0.99996), "1 s");  // not "1000 ms"
  EXPECT_EQ(formatDuration(0.0009996), "1 ms");
  EXPECT_EQ(formatDuration(59.996), "1 min 0 s");
}

TEST(Format, LongDurationsInMinutesAndHours) {
  EXPECT_EQ(formatDuration(192.4), "3 min 12 s");
  EXPECT_EQ(formatDuration(7500.0), "2 h 05 min");
}

TEST(Format, RatesUseSiPrefixes) {
  EXPECT_EQ(formatRate(1.24067e6, "rays"), "1.24 M rays/s");
  EXPECT_EQ(formatRate(1.5e6, "samples"), "1.5 M samples/s");
  EXPECT_EQ(formatRate(12400.0, "rays"), "12.4 k rays/s");
  EXPECT_EQ(formatRate(850.0, "rays"), "850 rays/s");
  EXPECT_EQ(formatRate(3.2e9, "rays"), "3.2 G rays/s");
}

TEST(Format, CountPrefixFollowsTheRoundedValue) {
  EXPECT_EQ(formatCount(999999.0), "1 M");  // not "1000 k"
  EXPECT_EQ(formatCount(999.6), "1 k");
  EXPECT_EQ(formatCount(999.4), "999");
}

TEST(Format, SignificantDigitsNeverUseAnExponent) {
  EXPECT_EQ(formatSignificant(1.24067e6), "1240000");
  EXPECT_EQ(formatSignificant(0.000123456), "0.000123");
  EXPECT_EQ(formatSignificant(-3.5), "-3.5");
  EXPECT_EQ(formatSignificant(2.0), "2");
  EXPECT_EQ(formatSignificant(0.123456, 4), "0.1235");
}

TEST(Format, NonFiniteValuesAreNamed) {
  EXPECT_EQ(formatSignificant(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(formatRate(std::numeric_limits<double>::infinity(), "rays"), "inf rays/s");
  EXPECT_EQ(formatDuration(-std::numeric_limits<double>::infinity()), "-inf s");
}

}  // namespace
}  // namespace prisme
