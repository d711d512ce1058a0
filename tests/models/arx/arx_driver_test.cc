#include "models/arx/arx_driver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/models/driver_harness.h"

namespace mixsim {
namespace {

// The driver's step response against eq. (2) iterated independently with plain arrays
// (index 0 = oldest), so a history-order mistake in the driver would show.
TEST(ArxDriver, StepResponseMatchesIndependentRecursion) {
  const ArxCoefficients a = ArxCoefficients::Paper();
  const ArxDriver d_model(a);
  DriverHarness d(d_model);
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
  const ArxDriver d_model(ArxCoefficients::Paper());
  DriverHarness d(d_model);
  d.Reset(10.0, 10.0);
  double v = 0.0;
  for (int k = 0; k < 3000; ++k) {
    v = d.Step(k < 50 ? 10.0 : 0.0);
    ASSERT_GE(v, 0.0);
  }
  EXPECT_NEAR(v, 0.0, 1e-3);
  const ArxDriver cruise_model(ArxCoefficients::Paper());
  DriverHarness cruise(cruise_model);
  cruise.Reset(20.0, 20.0);
  for (int k = 0; k < 100; ++k) EXPECT_NEAR(cruise.Step(20.0), 20.0, 1e-6);
}

// The HV's distance lost to the AV ahead, ∫(u - y) dt, after a unit speed step: the
// negative of the model's mean delay. For the Sec. IV-A coefficients it is +0.2 s of
// lead, not a lag: at a steady speed v the HV sits 0.2 v closer than at rest, which is
// why the paper's worlds (12 m apart at rest, Δ = 10 m) cannot keep Δ above 10 m/s
// with this driver (docs/reproduction.md).
TEST(ArxDriver, MeanDelayOfThePaperModelIsALeadOfPointTwoSeconds) {
  const ArxDriver d_model(ArxCoefficients::Paper());
  DriverHarness d(d_model);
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
