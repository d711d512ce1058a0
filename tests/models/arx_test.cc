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

// The HV's distance lost to the AV ahead, ∫(u - y) dt, after a unit speed step: the
// negative of the model's mean delay. For the Sec. IV-A coefficients it is +0.2 s of
// lead, not a lag: at a steady speed v the HV sits 0.2 v closer than at rest, which is
// why the paper's worlds (12 m apart at rest, Δ = 10 m) cannot keep Δ above 10 m/s
// with this driver (docs/reproduction.md).
TEST(ArxDriver, MeanDelayOfThePaperModelIsALeadOfPointTwoSeconds) {
  ArxDriver d(ArxCoefficients::Paper());
  d.Reset(0.0, 0.0);
  double gap_change_m = 0.0, v_prev = 0.0;
  // 500 s: long enough for the response to settle (the model also has a very slow
  // pole, 1 + sum(c) = 1e-4, whose drift shows only over far longer runs).
  for (int k = 0; k < 5000; ++k) {
    const double v = d.Step(1.0);
    gap_change_m += 0.1 * (1.0 - v_prev);  // p_AV += T u, p_HV += T v_k
    v_prev = v;
  }
  // -0.2 s from the linear model; the clamp of its small initial dip below zero
  // (min -0.011) costs another 2 mm per m/s.
  EXPECT_NEAR(gap_change_m, -0.202, 5e-4);
}

}  // namespace
}  // namespace mixsim
