#include "models/arx.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>


namespace mixsim {
namespace {

TEST(Arx, PaperCoefficientsHaveUnitDcGain) {
  const ArxCoefficients a = ArxCoefficients::Paper();
  // sum(b) = 0.0001 and 1 + sum(c) = 0.0001 with the Sec. IV-A values.
  EXPECT_NEAR(a.DcGain(), 1.0, 1e-9);
}

TEST(Arx, PredictMatchesTheDifferenceEquationTerms) {
  ArxCoefficients a;
  a.c = {0.1, 0.2, 0.3, 0.4};
  a.b = {1.0, 2.0, 3.0, 4.0};
  const History4 y = {1.0, -1.0, 2.0, 0.5};
  const History4 u = {0.5, 0.25, -2.0, 1.0};
  const double expected = -(0.1 * 1.0 + 0.2 * -1.0 + 0.3 * 2.0 + 0.4 * 0.5) +
                          (1.0 * 0.5 + 2.0 * 0.25 + 3.0 * -2.0 + 4.0 * 1.0);
  EXPECT_DOUBLE_EQ(ArxPredict(a, y, u), expected);
}

}  // namespace
}  // namespace mixsim
