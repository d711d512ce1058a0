#include "controllers/acc/acc.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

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
  ctx.delta_m = 10.0;
  return ctx;
}

Observation At(double v_ref, double v0, double v1, double gap_m) {
  Observation obs;
  obs.av_p_m = {100.0, 100.0 - gap_m};
  obs.av_v_mps = {v0, v1};
  obs.av_a_mps2 = {0.0, 0.0};
  obs.v_ref_mps = {v_ref};
  return obs;
}

TEST(Acc, LeaderTracksTheReferenceAndFollowerKeepsTheTimeGap) {
  const auto acc = CreateAcc(TwoAvs(), ParamsOf({}));
  Command cmd;
  Diagnostics diag;
  acc->Step(At(20.0, 18.0, 17.0, 30.0), &cmd, &diag);
  ASSERT_EQ(cmd.av_a_mps2.size(), 2u);
  EXPECT_DOUBLE_EQ(cmd.av_a_mps2[0], 0.5 * (20.0 - 18.0));
  // d_des = 12 + 1.2 * 17 = 32.4: 0.25 * (30 - 32.4) + 0.8 * (18 - 17).
  EXPECT_DOUBLE_EQ(cmd.av_a_mps2[1], 0.25 * (30.0 - 32.4) + 0.8 * 1.0);
  EXPECT_EQ(diag.status, SolveStatus::kNoSolver);
}

TEST(Acc, CommandsAreClippedToTheLimits) {
  const auto acc = CreateAcc(TwoAvs(), ParamsOf({}));
  Command cmd;
  Diagnostics diag;
  acc->Step(At(0.0, 30.0, 30.0, 2.0), &cmd, &diag);
  EXPECT_DOUBLE_EQ(cmd.av_a_mps2[0], -4.0);
  EXPECT_DOUBLE_EQ(cmd.av_a_mps2[1], -4.0);
}

TEST(Acc, StandstillGapDefaultsToDeltaWhenLarger) {
  ControllerContext ctx = TwoAvs();
  ctx.delta_m = 15.0;
  EXPECT_DOUBLE_EQ(ReadAccConfig(ctx, ParamsOf({})).standstill_m, 15.0);
  EXPECT_DOUBLE_EQ(ReadAccConfig(TwoAvs(), ParamsOf({})).standstill_m, 12.0);
  EXPECT_DOUBLE_EQ(ReadAccConfig(ctx, ParamsOf({ScalarParam("standstill_m", "3", 4)})).standstill_m, 3.0);
}

TEST(Acc, ExactParameterErrors) {
  EXPECT_EQ(ErrorOf([] { ReadAccConfig(TwoAvs(), ParamsOf({ScalarParam("k_ref", "0", 4)})); }),
            "w.yaml:4:20: controller.params.k_ref: expected a number > 0, got 0");
  EXPECT_EQ(ErrorOf([] { ReadAccConfig(TwoAvs(), ParamsOf({ScalarParam("time_gap_s", "-1", 5)})); }),
            "w.yaml:5:20: controller.params.time_gap_s: expected a number >= 0, got -1");
  EXPECT_EQ(ErrorOf([] { ReadAccConfig(TwoAvs(), ParamsOf({ScalarParam("time_gap", "1", 6)})); }),
            "w.yaml:6:5: controller.params.time_gap: unknown key; expected one of time_gap_s, "
            "standstill_m, k_gap, k_speed, k_ref, got 'time_gap'; did you mean time_gap_s?");
}

TEST(Acc, ResetThenStepGivesTheSameCommand) {
  const auto acc = CreateAcc(TwoAvs(), ParamsOf({}));
  Command a, b;
  Diagnostics d;
  acc->Step(At(20.0, 18.0, 17.0, 30.0), &a, &d);
  acc->Step(At(5.0, 1.0, 2.0, 50.0), &b, &d);
  acc->Reset();
  acc->Step(At(20.0, 18.0, 17.0, 30.0), &b, &d);
  EXPECT_EQ(a.av_a_mps2, b.av_a_mps2);
}

}  // namespace
}  // namespace mixsim
