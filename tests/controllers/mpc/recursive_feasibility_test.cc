// Recursive feasibility of the AV-AV gaps (controllers/README.md, "Recursive
// feasibility"), as a property over random states: whenever a solve succeeded, the
// plan shifted by one step and continued by full braking satisfies every hard
// constraint of the next step's problem (speed and acceleration bounds, (17f) from
// gap_from_step, the terminal rows; the states have no ceiling), so that problem is
// feasible; and the MPC then solves it.
#include "tests/controllers/mpc/fixtures.h"

namespace mixsim {
namespace {

using namespace mpc_test;  // NOLINT(build/namespaces): test fixtures only

Observation RandomState(std::mt19937* rng, int num_avs, int horizon) {
  std::uniform_real_distribution<double> speed(0.0, 30.0), extra(0.0, 25.0), accel(-4.0, 4.0);
  Observation obs;
  double p = 0.0;
  for (int n = 0; n < num_avs; ++n) {
    obs.av_p_m.push_back(p);
    obs.av_v_mps.push_back(speed(*rng));
    obs.av_a_mps2.push_back(accel(*rng));
    p -= 10.0 + extra(*rng);
  }
  obs.hv_p_m = p - extra(*rng);
  obs.hv_v_mps = speed(*rng);
  obs.hv_v_hist_mps.fill(obs.hv_v_mps);
  obs.last_av_v_hist_mps.fill(obs.av_v_mps.back());
  for (int i = 0; i < horizon; ++i) obs.v_ref_mps.push_back(speed(*rng));
  return obs;
}

// The next step's observation when the plant follows (9) exactly (the kinematic plant).
Observation Advance(const ControllerContext& ctx, const Observation& obs, const Command& cmd) {
  Observation next = obs;
  for (int n = 0; n < ctx.num_avs; ++n) {
    next.av_p_m[n] += ctx.dt_s * obs.av_v_mps[n];
    next.av_v_mps[n] += ctx.dt_s * cmd.av_a_mps2[n];
    next.av_a_mps2[n] = cmd.av_a_mps2[n];
  }
  next.hv_p_m += ctx.dt_s * obs.hv_v_mps;
  std::rotate(next.v_ref_mps.begin(), next.v_ref_mps.begin() + 1, next.v_ref_mps.end());
  return next;
}

struct Case {
  int num_avs, horizon;
};

class RecursiveFeasibility : public ::testing::TestWithParam<Case> {};

TEST_P(RecursiveFeasibility, ShiftedPlanThenBrakingKeepsEveryHardConstraint) {
  const Case c = GetParam();
  const ControllerContext ctx = Context(c.num_avs);
  const MpcConfig cfg = DefaultConfig(c.horizon);
  ASSERT_TRUE(cfg.terminal_safe_stop);
  const int n = c.horizon;
  std::mt19937 rng(77 + 13 * c.num_avs + n);
  int solved = 0, next_solved = 0;
  for (int trial = 0; trial < 40; ++trial) {
    PlatoonMpc mpc(ctx, cfg);
    Observation obs = RandomState(&rng, c.num_avs, n);
    const Solved s = StepOnce(&mpc, obs);
    if (!IsSuccess(s.diag.status) || s.diag.fallback_used) continue;
    ++solved;
    const std::vector<double> plan = mpc.last_plan()->accel_mps2;
    const Observation next = Advance(ctx, obs, s.cmd);
    const std::vector<double> a = ShiftedPlanThenBraking(ctx, next, plan, n, 1);
    // Bounds and (17f), from the next measured state.
    EXPECT_TRUE(PlanStillFeasible(ctx, cfg, next, a, n, 0)) << "trial " << trial;
    std::vector<double> v = next.av_v_mps;
    for (int i = 0; i < n; ++i) {
      for (int av = 0; av < c.num_avs; ++av) {
        EXPECT_GE(a[av * n + i], ctx.limits.a_min_mps2 - 1e-9);
        EXPECT_LE(a[av * n + i], ctx.limits.a_max_mps2 + 1e-9);
        v[av] += ctx.dt_s * a[av * n + i];
      }
    }
    for (int av = 1; av < c.num_avs; ++av) {  // the terminal rows
      EXPECT_LE(v[av], v[av - 1] + 1e-6) << "trial " << trial << " av " << av;
    }
    const Solved s2 = StepOnce(&mpc, next);
    EXPECT_TRUE(IsSuccess(s2.diag.status)) << "trial " << trial << ": " << s2.diag.message;
    EXPECT_FALSE(s2.diag.fallback_used) << "trial " << trial;
    if (IsSuccess(s2.diag.status)) ++next_solved;
  }
  EXPECT_GE(solved, 10) << "too few random states solved to test anything";
  EXPECT_EQ(next_solved, solved);
}

INSTANTIATE_TEST_SUITE_P(Sizes, RecursiveFeasibility,
                         ::testing::Values(Case{2, 6}, Case{3, 6}, Case{2, 10}, Case{3, 20}),
                         [](const auto& info) {
                           return "Na" + std::to_string(info.param.num_avs) + "N" +
                                  std::to_string(info.param.horizon);
                         });

// Without the terminal rows the property is false: the same search finds a state whose
// shifted plan cannot be continued (the paper's MPC loses feasibility, 41 failed solves
// on worlds/paper/emergency_braking.yaml).
TEST(RecursiveFeasibility, WithoutTerminalRowsSomeShiftedPlanFails) {
  const ControllerContext ctx = Context(2);
  MpcConfig cfg = Config(6);  // the paper's: no terminal rows
  std::mt19937 rng(5);
  int broken = 0;
  for (int trial = 0; trial < 200 && broken == 0; ++trial) {
    PlatoonMpc mpc(ctx, cfg);
    const Observation obs = RandomState(&rng, 2, 6);
    const Solved s = StepOnce(&mpc, obs);
    if (!IsSuccess(s.diag.status) || s.diag.fallback_used) continue;
    const Observation next = Advance(ctx, obs, s.cmd);
    const std::vector<double> a = ShiftedPlanThenBraking(ctx, next, mpc.last_plan()->accel_mps2, 6, 1);
    if (!PlanStillFeasible(ctx, cfg, next, a, 6, 0)) ++broken;
  }
  EXPECT_GT(broken, 0);
}

}  // namespace
}  // namespace mixsim
