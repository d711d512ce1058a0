#include "models/idm/idm_driver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace mixsim {
namespace {

IdmDriverOptions Options() {
  IdmDriverOptions o;
  o.params = IdmParams{30.0, 1.2, 3.0, 1.5, 2.0, 0.0, 1e-6, 1.0};
  return o;
}

DriverInput In(double v, double lead_v, double gap, double dt = 0.1) {
  DriverInput in;
  in.v_mps = v;
  in.front_v_mps = lead_v;
  in.gap_m = gap;
  in.dt_s = dt;
  return in;
}

// The IDM's equilibrium gap at speed v behind a leader at the same speed.
double EquilibriumGap(const IdmParams& p, double v) {
  return (p.s0_m + v * p.time_gap_s) / std::sqrt(1.0 - std::pow(v / p.v0_mps, 4));
}

TEST(IdmDriver, AccelerationIsZeroAtTheClosedFormEquilibriumGap) {
  const IdmParams p = Options().params;
  for (const double v : {1.0, 10.0, 20.0, 28.0}) {
    EXPECT_NEAR(IdmAcceleration(p, EquilibriumGap(p, v), v, v), 0.0, 1e-12) << v;
  }
  // Free road: a (1 - (v/v0)^4); standing still at the standstill gap: -a... s*/s = 1.
  EXPECT_NEAR(IdmAcceleration(p, 1e9, 15.0, 15.0), 1.5 * (1.0 - std::pow(0.5, 4)), 1e-9);
  EXPECT_NEAR(IdmAcceleration(p, 3.0, 0.0, 0.0), 0.0, 1e-12);
}

TEST(IdmDriver, ClosedLoopSettlesAtTheEquilibriumGap) {
  IdmDriverOptions o = Options();
  o.params.reaction_s = 0.5;
  o.params.lag_s = 0.3;
  const IdmDriver d(o);
  DriverState s;
  double v = 15.0, gap = 60.0;
  d.Reset(In(v, 15.0, gap), &s);
  for (int k = 0; k < 3000; ++k) {
    const DesiredMotion m = d.Step(In(v, 15.0, gap), &s);
    v = m.v_end_mps;
    gap += (15.0 - v) * 0.1;
  }
  EXPECT_NEAR(v, 15.0, 1e-6);
  EXPECT_NEAR(gap, EquilibriumGap(o.params, 15.0), 1e-4);
}

TEST(IdmDriver, SeesTheCarAheadReactionSecondsLateInterpolated) {
  for (const double tau : {0.5, 0.25}) {
    IdmDriverOptions o = Options();
    o.params.reaction_s = tau;
    const IdmDriver d(o);
    DriverState s;
    d.Reset(In(10.0, 10.0, 40.0), &s);
    for (int k = 0; k < 20; ++k) {
      const double t = 0.1 * k;
      const double lead = k < 10 ? 10.0 : 14.0;  // steps at t = 1.0 s
      const double a = d.Step(In(10.0, lead, 40.0), &s).a_mps2;
      // The leader speed seen at t - tau, linear between the samples 1.0 s apart by 0.1 s.
      const double tq = t - tau;
      double seen = 10.0;
      if (tq >= 1.0) seen = 14.0;
      else if (tq > 0.9) seen = 10.0 + 4.0 * (tq - 0.9) / 0.1;
      EXPECT_NEAR(a, IdmAcceleration(o.params, 40.0, 10.0, seen), 1e-9) << "tau " << tau << " k " << k;
    }
  }
}

TEST(IdmDriver, ActuationLagIsFirstOrder) {
  IdmDriverOptions o = Options();
  o.params.lag_s = 0.5;
  const IdmDriver d(o);
  DriverState s;
  d.Reset(In(10.0, 10.0, 1e6), &s);
  const double a_cmd = IdmAcceleration(o.params, 1e6, 10.0, 10.0);
  for (int k = 0; k < 30; ++k) {
    const double a = d.Step(In(10.0, 10.0, 1e6), &s).a_mps2;
    EXPECT_NEAR(a, a_cmd * (1.0 - std::pow(1.0 - 0.1 / 0.5, k + 1)), 1e-12) << k;
  }
}

TEST(IdmDriver, DepartsDepartureSecondsAfterTheLeaderStarts) {
  const IdmDriver d(Options());  // departure 1.0 s
  DriverState s;
  d.Reset(In(0.0, 0.0, 20.0), &s);
  double v = 0.0;
  int first_move = -1;
  for (int k = 0; k < 30; ++k) {
    const double lead = k >= 3 ? 2.0 : 0.0;  // the leader starts at t = 0.3 s
    const DesiredMotion m = d.Step(In(v, lead, 20.0), &s);
    if (m.v_end_mps > 0.0 && first_move < 0) first_move = k;
    v = m.v_end_mps;
  }
  EXPECT_EQ(first_move, 13);  // t = 1.3 s: the first step with t >= 0.3 + 1.0
}

TEST(IdmDriver, NeverLeavesTheVehicleLimitsNorReverses) {
  IdmDriverOptions o = Options();
  o.params.a_max_mps2 = 6.0;  // the driver would like more than the car has
  const IdmDriver d(o);
  DriverState s;
  d.Reset(In(10.0, 10.0, 1e6), &s);
  EXPECT_DOUBLE_EQ(d.Step(In(10.0, 10.0, 1e6), &s).a_mps2, 4.0);
  d.Reset(In(20.0, 0.0, 1.0), &s);
  const DesiredMotion brake = d.Step(In(20.0, 0.0, 1.0), &s);
  EXPECT_DOUBLE_EQ(brake.a_mps2, -8.0);
  d.Reset(In(0.3, 0.0, 0.5), &s);
  const DesiredMotion stop = d.Step(In(0.3, 0.0, 0.5), &s);
  EXPECT_DOUBLE_EQ(stop.v_end_mps, 0.0);
  EXPECT_DOUBLE_EQ(stop.a_mps2, -3.0);
}

// In equilibrium with no lag and wide limits the output is sigma * eta: check the OU's
// stationary standard deviation and its one-step autocorrelation exp(-dt/theta).
TEST(IdmDriver, SampleModeIsAnOrnsteinUhlenbeckProcess) {
  IdmDriverOptions o = Options();
  o.limits = DriverAccelLimits{-100.0, 100.0};
  o.sample = true;
  o.ou = OuParams{1.0, 1.5};
  o.seed = 7;
  const IdmDriver d(o);
  DriverState s;
  const double gap = EquilibriumGap(o.params, 15.0);
  d.Reset(In(15.0, 15.0, gap), &s);
  const int n = 400000;
  std::vector<double> a(n);
  for (int k = 0; k < n; ++k) a[k] = d.Step(In(15.0, 15.0, gap), &s).a_mps2;
  double m = 0.0;
  for (const double x : a) m += x;
  m /= n;
  double var = 0.0, cov = 0.0;
  for (int k = 0; k < n; ++k) var += (a[k] - m) * (a[k] - m);
  for (int k = 1; k < n; ++k) cov += (a[k] - m) * (a[k - 1] - m);
  EXPECT_NEAR(std::sqrt(var / n), 1.5, 0.03 * 1.5);
  EXPECT_NEAR(cov / var, std::exp(-0.1 / 1.0), 0.01);
  // Deterministic per seed: a Reset replays the stream.
  d.Reset(In(15.0, 15.0, gap), &s);
  EXPECT_DOUBLE_EQ(d.Step(In(15.0, 15.0, gap), &s).a_mps2, a[0]);
}

}  // namespace
}  // namespace mixsim
