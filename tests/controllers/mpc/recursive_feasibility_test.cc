// Recursive feasibility of the AV-AV gaps (controllers/README.md, "Recursive
// feasibility"), as a property over random states: whenever a solve succeeded, the
// plan shifted by one step and continued by full braking satisfies every hard
// constraint of the next step's problem (speed and acceleration bounds, (17f) from
// gap_from_step, the braking terminal set; the states have no ceiling), so that problem
// is feasible; and the MPC then solves it. The set lets a follower end the horizon
// faster than the AV in front when the gap allows (the old speed order did not).
#include "controllers/mpc/terminal_set.h"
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
  int solved = 0, next_solved = 0, faster = 0;
  for (int trial = 0; trial < 40; ++trial) {
    PlatoonMpc mpc(ctx, cfg);
    Observation obs = RandomState(&rng, c.num_avs, n);
    const Solved s = StepOnce(&mpc, obs);
    // A random state may lie outside the safe set (a follower too fast to stop behind its
    // leader): its rows are relaxed (solved_relaxed), and the argument starts from a plan
    // that keeps them, so such a state is no premise.
    if (!IsSuccess(s.diag.status) || s.diag.fallback_used || s.diag.status == SolveStatus::kSolvedRelaxed) continue;
    ++solved;
    const std::vector<double> plan = mpc.last_plan()->accel_mps2;
    const Observation next = Advance(ctx, obs, s.cmd);
    const std::vector<double> a = ShiftedPlanThenBraking(ctx, next, plan, n, 1);
    // Bounds and (17f), from the next measured state.
    EXPECT_TRUE(PlanStillFeasible(ctx, cfg, next, a, n, 0)) << "trial " << trial;
    std::vector<double> v = next.av_v_mps, p = next.av_p_m;
    for (int i = 0; i < n; ++i) {
      for (int av = 0; av < c.num_avs; ++av) {
        EXPECT_GE(a[av * n + i], ctx.limits.a_min_mps2 - 1e-9);
        EXPECT_LE(a[av * n + i], ctx.limits.a_max_mps2 + 1e-9);
        p[av] += ctx.dt_s * v[av];
        v[av] += ctx.dt_s * a[av * n + i];
      }
    }
    const double b = -ctx.limits.a_min_mps2;
    for (int av = 1; av < c.num_avs; ++av) {  // the terminal set at the candidate's end
      EXPECT_TRUE(CanStopBehind(p[av - 1], v[av - 1], p[av], v[av], ctx.delta_m, b, ctx.dt_s, 1e-6))
          << "trial " << trial << " av " << av;
      faster += v[av] > v[av - 1] + 0.1;
    }
    const Solved s2 = StepOnce(&mpc, next);
    EXPECT_TRUE(IsSuccess(s2.diag.status)) << "trial " << trial << ": " << s2.diag.message;
    EXPECT_NE(s2.diag.status, SolveStatus::kSolvedRelaxed) << "trial " << trial << ": the next rows were out of reach";
    EXPECT_FALSE(s2.diag.fallback_used) << "trial " << trial;
    if (IsSuccess(s2.diag.status)) ++next_solved;
  }
  EXPECT_GE(solved, 10) << "too few random states solved to test anything";
  EXPECT_EQ(next_solved, solved);
  EXPECT_GT(faster, 0) << "no follower ever ended the horizon faster than its leader";
}

INSTANTIATE_TEST_SUITE_P(Sizes, RecursiveFeasibility,
                         ::testing::Values(Case{2, 6}, Case{3, 6}, Case{2, 10}, Case{2, 20}, Case{3, 20}),
                         [](const auto& info) {
                           return "Na" + std::to_string(info.param.num_avs) + "N" +
                                  std::to_string(info.param.horizon);
                         });

// D is the distance (9) covers while braking to a stop, and one braking step keeps
// p + D(v): the invariance the argument rests on.
TEST(TerminalSet, StoppingDistanceIsExactAndInvariantUnderBraking) {
  const double T = 0.1, b = 4.0;
  for (double v0 : {0.0, 0.2, 0.4, 0.41, 3.0, 12.345, 36.9}) {
    double p = 0.0, v = v0;
    while (v > 0.0) {
      p += T * v;
      v = std::max(0.0, v - b * T);
    }
    EXPECT_NEAR(StoppingDistanceM(v0, b, T), p, 1e-9) << v0;
    if (v0 > 0.0) {
      EXPECT_NEAR(T * v0 + StoppingDistanceM(std::max(0.0, v0 - b * T), b, T), p, 1e-9) << v0;
    }
    // Every piece is below D: the leader's linearisation is conservative.
    for (int m = 0; m < 100; m += 7) {
      const StoppingPiece s = StoppingPieceOf(m, b, T);
      EXPECT_LE(s.slope_s * v0 + s.intercept_m, StoppingDistanceM(v0, b, T) + 1e-12) << v0 << " piece " << m;
    }
  }
}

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
