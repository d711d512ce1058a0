#include "controllers/wave_damper/wave_damper.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/testing/error_of.h"
#include "tests/testing/param_entries.h"

namespace mixsim {
namespace {

using test_support::ErrorOf;
using test_support::ParamsOf;
using test_support::ScalarParam;

ControllerContext TwoAvs() {
  ControllerContext ctx;
  ctx.num_avs = 2;
  ctx.dt_s = 0.1;
  return ctx;
}

// av1 at 100 m and 10 m/s; av2 a bumper gap dx behind (4.9 m cars) at v2; reference 15 m/s.
Observation At(double dx, double v2) {
  Observation obs;
  obs.av_p_m = {100.0, 100.0 - 4.9 - dx};
  obs.av_v_mps = {10.0, v2};
  obs.av_a_mps2 = {0.0, 0.0};
  obs.v_ref_mps = {15.0};
  return obs;
}

double FollowerCommand(Controller* c, double dx, double v2) {
  Command cmd;
  Diagnostics d;
  c->Step(At(dx, v2), &cmd, &d);
  return cmd.av_a_mps2[1];
}

TEST(FollowerStopper, CommandedSpeedInEachRegionByHand) {
  // tau = 10 s, so the acceleration is (v_cmd - v) / 10. Closing at 2 m/s: dx1 = 4.5 + 4 / 3,
  // dx2 = 5.25 + 4 / 2 = 7.25, dx3 = 6 + 4 / 1 = 10; U = the reference, 15 m/s.
  const auto c = CreateFollowerStopper(TwoAvs(), ParamsOf({ScalarParam("speed_time_s", "10", 3)}));
  const double dx1 = 4.5 + 4.0 / 3.0;
  EXPECT_DOUBLE_EQ(FollowerCommand(c.get(), 5.0, 12.0), (0.0 - 12.0) / 10.0);  // v_cmd = 0
  EXPECT_DOUBLE_EQ(FollowerCommand(c.get(), 6.5, 12.0), (10.0 * (6.5 - dx1) / (7.25 - dx1) - 12.0) / 10.0);
  EXPECT_DOUBLE_EQ(FollowerCommand(c.get(), 8.0, 12.0), (10.0 + 5.0 * (8.0 - 7.25) / (10.0 - 7.25) - 12.0) / 10.0);
  EXPECT_DOUBLE_EQ(FollowerCommand(c.get(), 30.0, 12.0), (15.0 - 12.0) / 10.0);
  // Not closing: the gaps are the dx_k0; the leader tracks the reference.
  Command cmd;
  Diagnostics d;
  c->Step(At(5.0, 9.0), &cmd, &d);
  EXPECT_DOUBLE_EQ(cmd.av_a_mps2[1], (10.0 * (5.0 - 4.5) / (5.25 - 4.5) - 9.0) / 10.0);
  EXPECT_DOUBLE_EQ(cmd.av_a_mps2[0], (15.0 - 10.0) / 10.0);
  // One control period (the default tau) saturates at the limits.
  const auto fast = CreateFollowerStopper(TwoAvs(), ParamsOf({}));
  EXPECT_DOUBLE_EQ(FollowerCommand(fast.get(), 5.0, 12.0), -4.0);
  EXPECT_EQ(d.status, SolveStatus::kNoSolver);
}

TEST(PiSaturation, BlendsTheTargetAndTheLeadSpeedByHand) {
  const auto c = CreatePiSaturation(TwoAvs(), ParamsOf({ScalarParam("speed_time_s", "10", 3)}));
  // dx = 20, closing at 2 m/s: alpha = clamp((20 - max(2 * 2, 4)) / 2) = 1, beta = 1/2; U = 12 (one sample).
  const double target = 12.0 + 1.0 * (20.0 - 7.0) / (30.0 - 7.0);
  const double v1 = 0.5 * target + 0.5 * 12.0;  // the state starts at the own speed
  EXPECT_DOUBLE_EQ(FollowerCommand(c.get(), 20.0, 12.0), (v1 - 12.0) / 10.0);
  EXPECT_DOUBLE_EQ(FollowerCommand(c.get(), 20.0, 12.0), (0.5 * target + 0.5 * v1 - 12.0) / 10.0);
  // A short gap: alpha = clamp((5 - 4) / 2) = 1/2, beta = 3/4, half the lead's speed in the target;
  // closing at 3 m/s the safety gap is 6 m and the command is the lead's speed alone.
  c->Reset();
  const double t5 = 12.0 + 0.0;  // dx below g_l: no catch-up
  EXPECT_DOUBLE_EQ(FollowerCommand(c.get(), 5.0, 12.0), (0.75 * (0.5 * t5 + 0.5 * 10.0) + 0.25 * 12.0 - 12.0) / 10.0);
  c->Reset();
  EXPECT_DOUBLE_EQ(FollowerCommand(c.get(), 5.0, 13.0), (10.0 - 13.0) / 10.0);
}

TEST(PiSaturation, AveragesItsOwnSpeedOverTheWindow) {
  // window 0.3 s at dt 0.1: the last three speeds. alpha = 1 at dx = 40.
  const auto c = CreatePiSaturation(TwoAvs(), ParamsOf({ScalarParam("speed_time_s", "10", 3),
                                                       ScalarParam("window_s", "0.3", 4)}));
  const double speeds[] = {1.0, 2.0, 3.0, 4.0};
  const double means[] = {1.0, 1.5, 2.0, 3.0};
  double v_cmd = speeds[0];
  for (int k = 0; k < 4; ++k) {
    v_cmd = 0.5 * (means[k] + 1.0) + 0.5 * v_cmd;  // the target is U + v_catch beyond g_u
    EXPECT_DOUBLE_EQ(FollowerCommand(c.get(), 40.0, speeds[k]), (v_cmd - speeds[k]) / 10.0) << k;
  }
}

TEST(WaveDamper, ExactParameterErrors) {
  EXPECT_EQ(ErrorOf([] { CreateFollowerStopper(TwoAvs(), ParamsOf({ScalarParam("dx20_m", "7", 4)})); }),
            "w.yaml:4:20: controller.params.dx20_m: expected dx10_m < dx20_m < dx30_m, got 4.5, 7, 6");
  EXPECT_EQ(ErrorOf([] { CreatePiSaturation(TwoAvs(), ParamsOf({ScalarParam("g_u_m", "5", 5)})); }),
            "w.yaml:5:20: controller.params.g_u_m: expected a number > 7, got 5");
  // Each plugin reads its own keys only.
  EXPECT_EQ(ErrorOf([] { CreatePiSaturation(TwoAvs(), ParamsOf({ScalarParam("dx10_m", "4", 6)})); }),
            "w.yaml:6:5: controller.params.dx10_m: unknown key; expected one of speed_time_s, window_s, g_l_m, "
            "g_u_m, v_catch_mps, gamma_m, got 'dx10_m'");
}

TEST(WaveDamper, ResetForgetsTheHistoryAndTheCommand) {
  const auto c = CreatePiSaturation(TwoAvs(), ParamsOf({}));
  const double first = FollowerCommand(c.get(), 20.0, 12.0);
  FollowerCommand(c.get(), 25.0, 3.0);
  c->Reset();
  EXPECT_EQ(FollowerCommand(c.get(), 20.0, 12.0), first);
}

}  // namespace
}  // namespace mixsim
