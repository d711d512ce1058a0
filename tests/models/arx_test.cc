#include "models/arx.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "models/driver_model.h"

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

// The driver's step response against eq. (2) iterated independently with plain arrays
// (index 0 = oldest), so a history-order mistake in the driver would show.
TEST(ArxDriver, StepResponseMatchesIndependentRecursion) {
  const ArxCoefficients a = ArxCoefficients::Paper();
  ArxDriver d(a);
  d.Reset(0.0, 0.0);
  const int n = 400;
  std::vector<double> y(n + 4, 0.0), u(n + 4, 0.0);
  for (int k = 4; k < n + 4; ++k) u[k] = 1.0;  // unit step applied from sample 0
  for (int k = 4; k < n + 4; ++k) {
    double v = 0.0;
    for (int i = 1; i <= 4; ++i) v += -a.c[i - 1] * y[k - i] + a.b[i - 1] * u[k - i];
    y[k] = v;
  }
  // y[4 + j] is v^H_j and u[4 + j] is v^{N_a}_j; Step(u_j) returns v^H_{j+1}.
  double peak = 0.0, t_peak = 0.0;
  for (int j = 0; j + 1 < n; ++j) {
    const double got = d.Step(u[4 + j]);
    ASSERT_NEAR(got, std::max(0.0, y[4 + j + 1]), 1e-12) << "j=" << j;
    if (got > peak) {
      peak = got;
      t_peak = 0.1 * (j + 1);
    }
  }
  // Platform notes: the ARX overshoots a unit step by about 25 %, peaking near 11 s.
  EXPECT_NEAR(peak, 1.25, 0.03);
  EXPECT_NEAR(t_peak, 11.1, 0.5);
}

TEST(ArxDriver, SettlesAtTheInputAndNeverReverses) {
  ArxDriver d(ArxCoefficients::Paper());
  d.Reset(10.0, 10.0);
  double v = 0.0;
  for (int k = 0; k < 3000; ++k) {
    v = d.Step(k < 50 ? 10.0 : 0.0);
    ASSERT_GE(v, 0.0);
  }
  EXPECT_NEAR(v, 0.0, 1e-3);
  ArxDriver cruise(ArxCoefficients::Paper());
  cruise.Reset(20.0, 20.0);
  for (int k = 0; k < 100; ++k) EXPECT_NEAR(cruise.Step(20.0), 20.0, 1e-6);
}

}  // namespace
}  // namespace mixsim
