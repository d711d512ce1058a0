#include "common/format.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>

namespace mixsim {
namespace {

TEST(FormatShortest, RoundTripsAndSpellsSpecialValues) {
  EXPECT_EQ(FormatShortest(0.1), "0.1");
  EXPECT_EQ(FormatShortest(-0.0), "0");
  EXPECT_EQ(FormatShortest(1e21), "1e+21");
  EXPECT_EQ(FormatShortest(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(FormatShortest(-std::numeric_limits<double>::infinity()), "-inf");
  for (double v : {1.0 / 3.0, 2413.7012345678901, -5.6e-300, 6.02214076e23}) {
    EXPECT_EQ(std::strtod(FormatShortest(v).c_str(), nullptr), v);
  }
}

TEST(FormatFixed, DigitsAfterThePoint) {
  EXPECT_EQ(FormatFixed(12.3, 2), "12.30");
  EXPECT_EQ(FormatFixed(2.675, 0), "3");
  EXPECT_EQ(FormatFixed(-0.001, 2), "0.00");  // no "-0.00"
  EXPECT_EQ(FormatFixed(-1.5, 1), "-1.5");
  EXPECT_EQ(FormatFixed(std::numeric_limits<double>::infinity(), 2), "inf");
  EXPECT_EQ(FormatFixed(1e300, 1).size(), 303u);
}

TEST(FormatSignificant, GeneralFormWithTheDigits) {
  EXPECT_EQ(FormatSignificant(0.0099996, 2), "0.01");
  EXPECT_EQ(FormatSignificant(1.23456e-6, 2), "1.2e-06");
  EXPECT_EQ(FormatSignificant(-0.0, 2), "0");
  EXPECT_EQ(FormatSignificant(std::numeric_limits<double>::quiet_NaN(), 2), "nan");
}

}  // namespace
}  // namespace mixsim
