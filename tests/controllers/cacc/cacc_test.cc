#include "controllers/cacc/cacc.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/testing/error_of.h"
#include "tests/testing/param_entries.h"

namespace mixsim {
namespace {

using test_support::ErrorOf;
using test_support::ParamsOf;
using test_support::ScalarParam;

ControllerContext ThreeAvs() {
  ControllerContext ctx;
  ctx.num_avs = 3;
  ctx.dt_s = 0.1;
  ctx.delta_m = 10.0;
  return ctx;
}

// Leader at 100 m, 20 m/s; av2 30 m behind at 19 m/s (a = 0.5); av3 25 m behind av2 at 21 m/s.
Observation At(double age_s) {
  Observation obs;
  obs.av_p_m = {100.0, 70.0, 45.0};
  obs.av_v_mps = {20.0, 19.0, 21.0};
  obs.av_a_mps2 = {0.0, 0.5, -0.2};
  obs.v_ref_mps = {22.0};
  obs.v2v_a_mps2 = {1.0, -0.6, 0.3};
  obs.v2v_age_s = {age_s, age_s, age_s};
  return obs;
}

TEST(Cacc, PloegLawOneEulerStepFromRest) {
  const auto c = CreateCacc(ThreeAvs(), ParamsOf({}));
  Command cmd;
  Diagnostics diag;
  c->Step(At(0.1), &cmd, &diag);
  ASSERT_EQ(cmd.av_a_mps2.size(), 3u);
  EXPECT_DOUBLE_EQ(cmd.av_a_mps2[0], 0.5 * (22.0 - 20.0));  // the leader's cruise control
  // av2: e = 30 - (12 + 0.7 * 19), de = 20 - 19 - 0.7 * 0.5; u = 0 + 0.1 / 0.7 (kp e + kd de + u_1).
  const double e2 = 30.0 - (12.0 + 0.7 * 19.0), de2 = 1.0 - 0.7 * 0.5;
  EXPECT_DOUBLE_EQ(cmd.av_a_mps2[1], 0.1 / 0.7 * (0.2 * e2 + 0.7 * de2 + 1.0));
  const double e3 = 25.0 - (12.0 + 0.7 * 21.0), de3 = -2.0 - 0.7 * -0.2;
  EXPECT_DOUBLE_EQ(cmd.av_a_mps2[2], 0.1 / 0.7 * (0.2 * e3 + 0.7 * de3 + -0.6));
  EXPECT_EQ(diag.status, SolveStatus::kNoSolver);
  // The state integrates: a second identical step moves u on from there.
  const double u2 = cmd.av_a_mps2[1];
  c->Step(At(0.1), &cmd, &diag);
  EXPECT_DOUBLE_EQ(cmd.av_a_mps2[1], u2 + 0.1 / 0.7 * (-u2 + 0.2 * e2 + 0.7 * de2 + 1.0));
}

TEST(Cacc, PathLawByHand) {
  const auto c = CreateCacc(ThreeAvs(), ParamsOf({ScalarParam("law", "path", 3)}));
  Command cmd;
  Diagnostics diag;
  c->Step(At(0.1), &cmd, &diag);
  // xi = 1: a = 0.5 a_prev + 0.5 a_0 - 1.5 w eps_dot - 0.5 w (v - v_0) - w^2 eps, w = 0.2.
  const double w = 0.2;
  EXPECT_DOUBLE_EQ(cmd.av_a_mps2[1], 0.5 * 1.0 + 0.5 * 1.0 - 1.5 * w * (19.0 - 20.0) - 0.5 * w * (19.0 - 20.0) -
                                         w * w * (12.0 - 30.0));
  EXPECT_DOUBLE_EQ(cmd.av_a_mps2[2], 0.5 * -0.6 + 0.5 * 1.0 - 1.5 * w * (21.0 - 19.0) - 0.5 * w * (21.0 - 20.0) -
                                         w * w * (12.0 - 25.0));
}

TEST(Cacc, StaleOrMissingV2vDataIsNotUsed) {
  const auto fresh = CreateCacc(ThreeAvs(), ParamsOf({ScalarParam("law", "path", 3)}));
  const auto stale = CreateCacc(ThreeAvs(), ParamsOf({ScalarParam("law", "path", 3)}));
  Command a, b, never;
  Diagnostics d;
  fresh->Step(At(0.1), &a, &d);
  stale->Step(At(1.5), &b, &d);  // older than max_age_s = 1
  EXPECT_DOUBLE_EQ(a.av_a_mps2[1] - b.av_a_mps2[1], 0.5 * 1.0 + 0.5 * 1.0);
  stale->Step(At(std::numeric_limits<double>::infinity()), &never, &d);
  EXPECT_DOUBLE_EQ(never.av_a_mps2[1], b.av_a_mps2[1]);
}

TEST(Cacc, CommandsAndThePloegStateStayWithinTheLimits) {
  const auto c = CreateCacc(ThreeAvs(), ParamsOf({ScalarParam("time_gap_s", "0.1", 3)}));
  Observation obs = At(0.1);
  obs.av_p_m = {100.0, 99.0, 98.0};  // far too close and closing fast: a full brake, held, not wound up
  obs.av_v_mps = {20.0, 30.0, 21.0};
  Command cmd;
  Diagnostics d;
  for (int k = 0; k < 50; ++k) c->Step(obs, &cmd, &d);
  EXPECT_DOUBLE_EQ(cmd.av_a_mps2[1], -4.0);
  obs = At(0.1);
  c->Step(obs, &cmd, &d);
  EXPECT_GT(cmd.av_a_mps2[1], -4.0);  // recovers at once
}

TEST(Cacc, ExactParameterErrors) {
  EXPECT_EQ(ErrorOf([] { ReadCaccConfig(ThreeAvs(), ParamsOf({ScalarParam("law", "plexe", 4)})); }),
            "w.yaml:4:20: controller.params.law: expected ploeg or path, got 'plexe'");
  EXPECT_EQ(ErrorOf([] { ReadCaccConfig(ThreeAvs(), ParamsOf({ScalarParam("xi", "0.5", 5)})); }),
            "w.yaml:5:20: controller.params.xi: expected a number >= 1, got 0.5");
  EXPECT_EQ(ErrorOf([] { ReadCaccConfig(ThreeAvs(), ParamsOf({ScalarParam("time_gap_s", "0", 6)})); }),
            "w.yaml:6:20: controller.params.time_gap_s: expected a number > 0, got 0");
}

TEST(Cacc, ResetForgetsThePloegState) {
  const auto c = CreateCacc(ThreeAvs(), ParamsOf({}));
  Command first, again;
  Diagnostics d;
  c->Step(At(0.1), &first, &d);
  c->Step(At(0.1), &again, &d);
  c->Reset();
  c->Step(At(0.1), &again, &d);
  EXPECT_EQ(first.av_a_mps2, again.av_a_mps2);
}

}  // namespace
}  // namespace mixsim
