// controllers/mpc/platoon_mpc.cc: the optimum against independent dense solutions, the HV
// prediction, feasibility on random states, infeasible situations and the fallback, warm starts.
#include "tests/controllers/mpc/fixtures.h"

namespace mixsim {
namespace {

using namespace mpc_test;  // NOLINT(build/namespaces): test fixtures only

// ---------------------------------------------------------------------------
// An independent dense formulation: the QP in the accelerations alone, written
// from eq. (9) and (17a) without PlatoonQp, and solved exactly by enumerating the
// active sets of a chosen set of inequality rows C a >= d.

struct DenseQp {
  MatrixXd h;  // cost 0.5 a'Ha + g'a
  VectorXd g;
  MatrixXd c;  // candidate rows, C a >= d
  VectorXd d;
};

// Least squares rows: cost = sum (M a - b)^2 gives H = 2 M'M, g = -2 M'b.
struct Rows {
  std::vector<VectorXd> m;
  std::vector<double> b;
  void Add(const VectorXd& row, double target, double weight) {
    m.push_back(std::sqrt(weight) * row);
    b.push_back(std::sqrt(weight) * target);
  }
};

// a[n * N + i]; speeds v_{n,i} = v0 + T sum_{j<i} a_{n,j}, i = 1..N.
VectorXd SpeedRow(int n, int i, int num_avs, int horizon, double T) {
  VectorXd r = VectorXd::Zero(num_avs * horizon);
  for (int j = 0; j < i; ++j) r[n * horizon + j] = T;
  return r;
}
// p_{n,i} = p0 + i T v0 + T^2 sum_{j<=i-2} (i-1-j) a_{n,j}
VectorXd PositionRow(int n, int i, int num_avs, int horizon, double T) {
  VectorXd r = VectorXd::Zero(num_avs * horizon);
  for (int j = 0; j <= i - 2; ++j) r[n * horizon + j] = T * T * (i - 1 - j);
  return r;
}

DenseQp DenseNominal(const ControllerContext& ctx, const MpcConfig& cfg, const Observation& obs) {
  const int na = ctx.num_avs, N = cfg.horizon_steps, nu = na * N;
  const double T = ctx.dt_s;
  Rows rows;
  for (int n = 0; n < na; ++n) {
    for (int i = 0; i < N; ++i) {
      VectorXd e = VectorXd::Zero(nu);
      e[n * N + i] = 1.0;
      rows.Add(e, 0.0, cfg.r_acc);
      VectorXd da = e;
      if (i > 0) da[n * N + i - 1] = -1.0;
      rows.Add(da, i == 0 ? obs.av_a_mps2[n] : 0.0, cfg.q_da);
      rows.Add(T * e, 0.0, cfg.q_dv);  // v_{i+1} - v_i = T acc_i
    }
    for (int i = 1; i <= N; ++i) {
      const VectorXd v = SpeedRow(n, i, na, N, T);
      if (n == 0) {
        rows.Add(v, obs.v_ref_mps[i - 1] - obs.av_v_mps[0], cfg.q_ref);
      } else {
        rows.Add(v - SpeedRow(n - 1, i, na, N, T), obs.av_v_mps[n - 1] - obs.av_v_mps[n], cfg.q_follow);
      }
    }
  }
  DenseQp qp;
  MatrixXd m(rows.m.size(), nu);
  VectorXd b(rows.b.size());
  for (size_t k = 0; k < rows.m.size(); ++k) {
    m.row(k) = rows.m[k].transpose();
    b[k] = rows.b[k];
  }
  qp.h = 2.0 * m.transpose() * m;
  qp.g = -2.0 * m.transpose() * b;
  return qp;
}

// Adds acceleration bounds and AV-AV gap rows (17f) as candidates.
void AddAccBounds(const ControllerContext& ctx, int horizon, DenseQp* qp) {
  const int nu = ctx.num_avs * horizon;
  std::vector<std::pair<VectorXd, double>> r;
  for (int k = 0; k < nu; ++k) {
    VectorXd e = VectorXd::Zero(nu);
    e[k] = 1.0;
    r.emplace_back(e, ctx.limits.a_min_mps2);
    r.emplace_back(-e, -ctx.limits.a_max_mps2);
  }
  const int old = static_cast<int>(qp->c.rows());
  qp->c.conservativeResize(old + r.size(), nu);
  qp->d.conservativeResize(old + r.size());
  for (size_t k = 0; k < r.size(); ++k) {
    qp->c.row(old + k) = r[k].first.transpose();
    qp->d[old + k] = r[k].second;
  }
}
void AddGapRows(const ControllerContext& ctx, const MpcConfig& cfg, const Observation& obs, DenseQp* qp) {
  const int na = ctx.num_avs, N = cfg.horizon_steps, nu = na * N;
  const double T = ctx.dt_s;
  for (int n = 1; n < na; ++n) {
    for (int i = cfg.gap_from_step; i <= N; ++i) {
      const VectorXd row = PositionRow(n - 1, i, na, N, T) - PositionRow(n, i, na, N, T);
      const double known = obs.av_p_m[n - 1] - obs.av_p_m[n] + i * T * (obs.av_v_mps[n - 1] - obs.av_v_mps[n]);
      const int k = static_cast<int>(qp->c.rows());
      qp->c.conservativeResize(k + 1, nu);
      qp->d.conservativeResize(k + 1);
      qp->c.row(k) = row.transpose();
      qp->d[k] = ctx.delta_m - known;
    }
  }
}

// Exact solution by enumeration: for every subset of active rows, the equality-
// constrained KKT system; the one that is primal feasible with multipliers >= 0
// is the optimum of the strictly convex QP.
VectorXd SolveByActiveSets(const DenseQp& qp, int* active_count) {
  const int nu = static_cast<int>(qp.g.size()), m = static_cast<int>(qp.c.rows());
  for (long mask = 0; mask < (1L << m); ++mask) {
    std::vector<int> act;
    for (int r = 0; r < m; ++r) {
      if (mask & (1L << r)) act.push_back(r);
    }
    if (static_cast<int>(act.size()) > nu) continue;
    const int k = static_cast<int>(act.size());
    MatrixXd kkt = MatrixXd::Zero(nu + k, nu + k);
    VectorXd rhs(nu + k);
    kkt.topLeftCorner(nu, nu) = qp.h;
    rhs.head(nu) = -qp.g;
    for (int j = 0; j < k; ++j) {
      kkt.block(0, nu + j, nu, 1) = -qp.c.row(act[j]).transpose();
      kkt.block(nu + j, 0, 1, nu) = qp.c.row(act[j]);
      rhs[nu + j] = qp.d[act[j]];
    }
    Eigen::FullPivLU<MatrixXd> lu(kkt);
    if (lu.rank() < nu + k) continue;
    const VectorXd sol = lu.solve(rhs);
    const VectorXd a = sol.head(nu);
    bool ok = (sol.tail(k).array() >= -1e-9).all();
    for (int r = 0; r < m && ok; ++r) ok = qp.c.row(r).dot(a) >= qp.d[r] - 1e-9;
    if (ok) {
      *active_count = k;
      return a;
    }
  }
  ADD_FAILURE() << "no active set satisfies the KKT conditions";
  return VectorXd::Zero(nu);
}

// ---------------------------------------------------------------------------
// 1. Optimum against the independent solutions.

class OptimumTest : public ::testing::TestWithParam<QpFormulation> {};

TEST_P(OptimumTest, MatchesUnconstrainedKktWhenNothingIsActive) {
  const ControllerContext ctx = Context(2);
  MpcConfig cfg = Config(3, GetParam());
  cfg.q_da = 2.0;  // the optional terms too, with acc_{-1} from the observation
  cfg.q_dv = 30.0;
  Observation obs = Cruise(2, 3, 20.0, 30.0, 40.0, 21.0);
  obs.av_a_mps2 = {0.3, -0.2};
  obs.av_v_mps[1] = 19.5;

  DenseQp dense = DenseNominal(ctx, cfg, obs);
  const VectorXd expected = dense.h.ldlt().solve(-dense.g);
  // Nothing may be active for this to be the optimum: bounds and gaps are far.
  ASSERT_LT(expected.cwiseAbs().maxCoeff(), 3.0);

  PlatoonMpc mpc(ctx, cfg);
  const Solved s = StepOnce(&mpc, obs);
  ASSERT_EQ(s.diag.status, SolveStatus::kOptimal) << s.diag.message;
  const MpcPlan& plan = *mpc.last_plan();
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(plan.accel_mps2[k], expected[k], 1e-5) << k;
  EXPECT_NEAR(s.cmd.av_a_mps2[0], expected[0], 1e-5);
  EXPECT_NEAR(s.cmd.av_a_mps2[1], expected[3], 1e-5);
  EXPECT_EQ(s.diag.slack_max_m, 0.0);
  EXPECT_FALSE(s.diag.fallback_used);
}

TEST_P(OptimumTest, MatchesActiveSetSolutionWithAccelerationBoundActive) {
  const ControllerContext ctx = Context(1);
  const MpcConfig cfg = Config(3, GetParam());
  // At rest with the reference at v_max: the leader wants more than a_max at first.
  const Observation obs = Cruise(1, 3, 0.0, 0.0, 60.0, 37.0);
  DenseQp dense = DenseNominal(ctx, cfg, obs);
  AddAccBounds(ctx, 3, &dense);
  int active = 0;
  const VectorXd expected = SolveByActiveSets(dense, &active);
  ASSERT_GE(active, 1);  // the case must exercise an active bound
  EXPECT_NEAR(expected[0], ctx.limits.a_max_mps2, 1e-9);

  PlatoonMpc mpc(ctx, cfg);
  const Solved s = StepOnce(&mpc, obs);
  ASSERT_EQ(s.diag.status, SolveStatus::kOptimal) << s.diag.message;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(mpc.last_plan()->accel_mps2[k], expected[k], 1e-5) << k;
}

TEST_P(OptimumTest, MatchesActiveSetSolutionWithGapActive) {
  const ControllerContext ctx = Context(2);
  const MpcConfig cfg = Config(3, GetParam());
  // The follower closes on the leader at 2 m/s from 10.5 m: (17f) binds at i = 3.
  Observation obs = Cruise(2, 3, 20.0, 10.5, 60.0, 20.0);
  obs.av_v_mps[1] = 22.0;
  obs.last_av_v_hist_mps = {22.0, 22.0, 22.0, 22.0};
  DenseQp dense = DenseNominal(ctx, cfg, obs);
  dense.c.resize(0, 6);
  dense.d.resize(0);
  AddGapRows(ctx, cfg, obs, &dense);
  AddAccBounds(ctx, 3, &dense);
  int active = 0;
  const VectorXd expected = SolveByActiveSets(dense, &active);
  ASSERT_GE(active, 1);
  const VectorXd unconstrained = dense.h.ldlt().solve(-dense.g);
  ASSERT_GT((unconstrained - expected).norm(), 1e-3);  // the gap changes the answer

  PlatoonMpc mpc(ctx, cfg);
  const Solved s = StepOnce(&mpc, obs);
  ASSERT_EQ(s.diag.status, SolveStatus::kOptimal) << s.diag.message;
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(mpc.last_plan()->accel_mps2[k], expected[k], 1e-5) << k;
}

INSTANTIATE_TEST_SUITE_P(Formulations, OptimumTest,
                         ::testing::Values(QpFormulation::kFull, QpFormulation::kCondensed),
                         [](const auto& info) { return std::string(ToString(info.param)); });

TEST(PlatoonMpc, HvPredictionFollowsArxAndGpTerms) {
  // (17c)-(17e) against a direct evaluation along the plan's last-AV speeds.
  const ControllerContext ctx = Context(2);
  const MpcConfig cfg = Config(8);
  Observation obs = Cruise(2, 8, 15.0, 15.0, 25.0, 17.0);
  obs.hv_v_hist_mps = {15.0, 14.8, 14.5, 14.1};
  obs.last_av_v_hist_mps = {15.0, 15.2, 15.1, 15.0};
  HvCorrection hv;
  hv.mean_offset_mps = {0.1, 0.2, 0.3, 0.2, 0.1, 0.0, -0.1, -0.2};
  hv.variance_m2ps2 = {0.5, 0.4, 0.3, 0.3, 0.2, 0.2, 0.1, 0.1};
  hv.quantile = 1.645;
  PlatoonMpc mpc(ctx, cfg);
  const Solved s = StepOnce(&mpc, obs, hv);
  ASSERT_EQ(s.diag.status, SolveStatus::kOptimal);
  const MpcPlan& plan = *mpc.last_plan();
  const ArxCoefficients arx = ArxCoefficients::Paper();
  // Speeds at k+i, i = -3..N: history first, then the plan.
  std::vector<double> vh = {obs.hv_v_hist_mps[3], obs.hv_v_hist_mps[2], obs.hv_v_hist_mps[1], obs.hv_v_mps};
  std::vector<double> vu = {obs.last_av_v_hist_mps[3], obs.last_av_v_hist_mps[2], obs.last_av_v_hist_mps[1],
                            obs.av_v_mps[1]};
  for (int i = 0; i < 8; ++i) vu.push_back(plan.v_mps[8 + i]);
  double mu = obs.hv_p_m, sigma = 0.0;
  for (int i = 0; i < 8; ++i) {
    if (i >= 1) {
      const size_t now = vh.size();  // index of step i
      History4 y{vh[now - 1], vh[now - 2], vh[now - 3], vh[now - 4]};
      History4 u{vu[now - 1], vu[now - 2], vu[now - 3], vu[now - 4]};
      vh.push_back(ArxPredict(arx, y, u));
      EXPECT_NEAR(plan.hv_v_mps[i], vh.back(), 1e-9) << i;
    }
    mu += 0.1 * vh[3 + i] + 0.1 * hv.mean_offset_mps[i];  // (17d)
    sigma += 0.01 * hv.variance_m2ps2[i];                 // (17e)
    EXPECT_NEAR(plan.hv_p_mean_m[i], mu, 1e-9) << i;
    EXPECT_NEAR(s.diag.plan_hv_std_m[i], std::sqrt(sigma), 1e-12) << i;
    if (i + 1 >= cfg.gap_from_step) {  // (17g) tightened, met with zero slack here
      EXPECT_GE(plan.p_m[8 + i] - plan.hv_p_mean_m[i], 10.0 + 1.645 * std::sqrt(sigma) - 1e-6) << i;
    }
  }
  EXPECT_EQ(s.diag.slack_max_m, 0.0);
}


// ---------------------------------------------------------------------------
// 2. Feasibility and constraint satisfaction on random feasible states.

struct RandomCase {
  int num_avs;
  int horizon;
  QpFormulation form;
};

class RandomStatesTest : public ::testing::TestWithParam<RandomCase> {};

Observation RandomFeasibleState(std::mt19937* rng, int num_avs, int horizon) {
  std::uniform_real_distribution<double> speed(0.0, 35.0), unit(0.0, 1.0);
  Observation obs;
  double p = 0.0;
  for (int n = 0; n < num_avs; ++n) {
    const double v = speed(*rng);
    if (n > 0) {
      // Room for the follower to stop closing: the gap covers the closing speed
      // over the horizon plus a margin, so (17f) can always be kept.
      const double closing = std::max(0.0, v - obs.av_v_mps.back());
      p -= 10.0 + 0.5 + closing * 0.1 * (horizon + 1) + 20.0 * unit(*rng);
    }
    obs.av_p_m.push_back(p);
    obs.av_v_mps.push_back(v);
    obs.av_a_mps2.push_back(8.0 * unit(*rng) - 4.0);
  }
  obs.hv_v_mps = speed(*rng);
  obs.hv_p_m = p - (2.0 + 40.0 * unit(*rng));  // sometimes inside Delta: the slack's job
  for (int j = 0; j < 4; ++j) {
    obs.hv_v_hist_mps[j] = std::max(0.0, obs.hv_v_mps + 2.0 * (unit(*rng) - 0.5) * j);
    obs.last_av_v_hist_mps[j] = std::max(0.0, obs.av_v_mps.back() + 2.0 * (unit(*rng) - 0.5) * j);
  }
  obs.hv_v_hist_mps[0] = obs.hv_v_mps;
  obs.last_av_v_hist_mps[0] = obs.av_v_mps.back();
  for (int i = 0; i < horizon; ++i) obs.v_ref_mps.push_back(speed(*rng));
  return obs;
}

TEST_P(RandomStatesTest, OptimalPlansSatisfyDynamicsBoundsAndGaps) {
  const RandomCase c = GetParam();
  const ControllerContext ctx = Context(c.num_avs);
  MpcConfig cfg = Config(c.horizon, c.form);
  cfg.tol = 1e-7;
  PlatoonMpc mpc(ctx, cfg);
  std::mt19937 rng(1234 + 17 * c.num_avs + c.horizon);
  const VehicleLimits& lim = ctx.limits;
  const double T = ctx.dt_s;
  int optimal = 0;
  const int kStates = 23;  // 9 cases x 23 ~ 200 states
  for (int trial = 0; trial < kStates; ++trial) {
    const Observation obs = RandomFeasibleState(&rng, c.num_avs, c.horizon);
    const Solved s = StepOnce(&mpc, obs);
    ASSERT_EQ(s.cmd.av_a_mps2.size(), static_cast<size_t>(c.num_avs));
    for (double a : s.cmd.av_a_mps2) {
      EXPECT_GE(a, lim.a_min_mps2);
      EXPECT_LE(a, lim.a_max_mps2);
    }
    if (s.diag.status != SolveStatus::kOptimal && s.diag.status != SolveStatus::kSolvedWithSlack) continue;
    // A plan needing AV-HV slack above the tolerance says so.
    EXPECT_EQ(s.diag.status == SolveStatus::kSolvedWithSlack, s.diag.slack_max_m > cfg.slack_tolerance_m);
    ++optimal;
    const MpcPlan& plan = *mpc.last_plan();
    const int N = c.horizon;
    ASSERT_EQ(s.diag.plan_steps, N);
    ASSERT_EQ(s.diag.plan_av_p_m.size(), static_cast<size_t>(c.num_avs * N));
    ASSERT_EQ(s.diag.plan_hv_p_m.size(), static_cast<size_t>(N));
    ASSERT_EQ(s.diag.plan_hv_std_m.size(), static_cast<size_t>(N));
    for (int n = 0; n < c.num_avs; ++n) {
      EXPECT_EQ(s.cmd.av_a_mps2[n], plan.accel_mps2[n * N]);
      double v = obs.av_v_mps[n], p = obs.av_p_m[n];
      for (int i = 1; i <= N; ++i) {  // (9)
        const double a = plan.accel_mps2[n * N + i - 1];
        p += T * v;
        v += T * a;
        EXPECT_NEAR(plan.v_mps[n * N + i - 1], v, 1e-9);
        EXPECT_NEAR(plan.p_m[n * N + i - 1], p, 1e-9);
        EXPECT_EQ(s.diag.plan_av_p_m[n * N + i - 1], plan.p_m[n * N + i - 1]);
        EXPECT_GE(a, lim.a_min_mps2 - 1e-6);
        EXPECT_LE(a, lim.a_max_mps2 + 1e-6);
        EXPECT_GE(v, lim.v_min_mps - 1e-6) << "av " << n << " i " << i;
        EXPECT_LE(v, lim.v_max_mps + 1e-6) << "av " << n << " i " << i;
        if (n > 0 && i >= cfg.gap_from_step) {
          EXPECT_GE(plan.p_m[(n - 1) * N + i - 1] - plan.p_m[n * N + i - 1], ctx.delta_m - 1e-6)
              << "trial " << trial << " av " << n << " i " << i;
        }
      }
    }
    for (int i = 1; i <= N; ++i) {
      EXPECT_GE(plan.hv_gap_shortfall_m[i - 1], 0.0);
      if (i < cfg.gap_from_step) {
        EXPECT_EQ(plan.hv_gap_shortfall_m[i - 1], 0.0);
      }
    }
    EXPECT_GE(s.diag.slack_max_m, 0.0);
  }
  EXPECT_GE(optimal, kStates - 1) << "random feasible states should solve";
}

INSTANTIATE_TEST_SUITE_P(
    Sizes, RandomStatesTest,
    ::testing::Values(RandomCase{1, 1, QpFormulation::kAuto}, RandomCase{2, 1, QpFormulation::kAuto},
                      RandomCase{3, 1, QpFormulation::kAuto}, RandomCase{1, 6, QpFormulation::kAuto},
                      RandomCase{2, 6, QpFormulation::kAuto}, RandomCase{3, 6, QpFormulation::kFull},
                      RandomCase{1, 20, QpFormulation::kCondensed}, RandomCase{2, 20, QpFormulation::kFull},
                      RandomCase{3, 20, QpFormulation::kAuto}),
    [](const auto& info) {
      return "Na" + std::to_string(info.param.num_avs) + "N" + std::to_string(info.param.horizon) +
             ToString(info.param.form);
    });

// ---------------------------------------------------------------------------
// 3. Infeasible situations: a status, the fallback, limits kept, no hard braking
// with the HV close behind.

TEST(PlatoonMpcInfeasible, AvGapImpossibleUsesGapLawWithoutHardBraking) {
  const ControllerContext ctx = Context(2);
  const MpcConfig cfg = Config(6);
  PlatoonMpc mpc(ctx, cfg);
  // The follower is 8 m behind the leader (< Delta) and the HV 6 m behind it, faster.
  Observation obs = Cruise(2, 6, 25.0, 8.0, 6.0, 25.0);
  obs.hv_v_mps = 27.0;
  obs.hv_v_hist_mps = {27.0, 27.0, 27.0, 27.0};
  Solved s;
  ASSERT_NO_THROW(s = StepOnce(&mpc, obs));
  EXPECT_EQ(s.diag.status, SolveStatus::kInfeasible);
  EXPECT_TRUE(s.diag.fallback_used);
  EXPECT_THAT(s.diag.message, ::testing::HasSubstr("AV-AV gap (17f)"));
  EXPECT_THAT(s.diag.message, ::testing::HasSubstr("gap-keeping law"));
  ASSERT_EQ(s.cmd.av_a_mps2.size(), 2u);
  for (double a : s.cmd.av_a_mps2) {
    EXPECT_GE(a, -cfg.fallback_brake_mps2);  // no hard braking in front of the human
    EXPECT_LE(a, ctx.limits.a_max_mps2);
  }
  EXPECT_EQ(s.diag.plan_steps, 0);
}

TEST(PlatoonMpcInfeasible, EmergencyReferenceWithHvBehindIsNotFullBraking) {
  const ControllerContext ctx = Context(2);
  const MpcConfig cfg = Config(6);
  Observation obs = Cruise(2, 6, 30.0, 12.0, 8.0, 0.0);  // the reference drops to 0
  obs.av_p_m[1] = obs.av_p_m[0] - 9.0;                    // and (17f) is already lost
  const std::vector<double> a = GapKeepingCommand(ctx, cfg, obs);
  EXPECT_GE(a[0], -cfg.fallback_brake_mps2);
  EXPECT_GT(a[1], ctx.limits.a_min_mps2);
  // Without the HV close behind (and with the gaps kept), the leader may brake fully.
  obs.av_p_m[1] = obs.av_p_m[0] - 12.0;
  obs.hv_p_m = obs.av_p_m[1] - 200.0;
  EXPECT_EQ(GapKeepingCommand(ctx, cfg, obs)[0], ctx.limits.a_min_mps2);
}

TEST(PlatoonMpcInfeasible, HvInsideGapAndFasterIsSoftened) {
  const ControllerContext ctx = Context(2);
  PlatoonMpc mpc(ctx, Config(6));
  Observation obs = Cruise(2, 6, 20.0, 12.0, 6.0, 20.0);
  obs.hv_v_mps = 24.0;
  obs.hv_v_hist_mps = {24.0, 24.0, 24.0, 24.0};
  const Solved s = StepOnce(&mpc, obs);
  // Solved, but only with AV-HV slack: its own status, not "optimal".
  EXPECT_EQ(s.diag.status, SolveStatus::kSolvedWithSlack) << s.diag.message;
  EXPECT_FALSE(s.diag.fallback_used);
  EXPECT_GT(s.diag.slack_max_m, 0.1);
  // Running from the HV rather than braking in front of it.
  EXPECT_GT(s.cmd.av_a_mps2[1], 0.0);
}

TEST(PlatoonMpcInfeasible, SolverFailureWithoutPlanUsesGapLaw) {
  const ControllerContext ctx = Context(2);
  MpcConfig cfg = Config(6);
  cfg.max_iter = 1;  // a cold start cannot converge in one iteration
  PlatoonMpc mpc(ctx, cfg);
  const Solved s = StepOnce(&mpc, Cruise(2, 6, 20.0, 12.0, 15.0, 22.0));
  EXPECT_EQ(s.diag.status, SolveStatus::kMaxIterations);
  EXPECT_TRUE(s.diag.fallback_used);
  EXPECT_EQ(s.diag.iterations, 1);
  EXPECT_EQ(s.diag.message, "Maximum_Iterations_Exceeded; fallback: gap-keeping law");
  EXPECT_EQ(mpc.last_plan(), nullptr);  // Ipopt's point is not taken as a plan
  const std::vector<double> law = GapKeepingCommand(ctx, cfg, Cruise(2, 6, 20.0, 12.0, 15.0, 22.0));
  EXPECT_EQ(s.cmd.av_a_mps2, law);
}

TEST(PlatoonMpcInfeasible, FailureAfterAPlanAppliesTheShiftedPlan) {
  const ControllerContext ctx = Context(2);
  PlatoonMpc mpc(ctx, Config(6));
  const Observation obs = Cruise(2, 6, 20.0, 12.0, 15.0, 22.0);
  ASSERT_EQ(StepOnce(&mpc, obs).diag.status, SolveStatus::kOptimal);
  const std::vector<double> plan = mpc.last_plan()->accel_mps2;
  // The plan was followed, but the next observation lacks reference samples:
  // reported, and the plan's second accelerations are applied.
  Observation next = obs;
  for (int n = 0; n < 2; ++n) {
    next.av_p_m[n] += 0.1 * obs.av_v_mps[n];
    next.av_v_mps[n] += 0.1 * plan[n * 6];
  }
  next.hv_p_m += 0.1 * obs.hv_v_mps;
  next.v_ref_mps.resize(2);
  const Solved s = StepOnce(&mpc, next);
  EXPECT_EQ(s.diag.status, SolveStatus::kFailed);
  EXPECT_TRUE(s.diag.fallback_used);
  EXPECT_EQ(s.diag.message,
            "observation has 2 reference samples, expected 6; fallback: previous plan shifted by 1 steps");
  EXPECT_EQ(s.cmd.av_a_mps2[0], plan[1]);
  EXPECT_EQ(s.cmd.av_a_mps2[1], plan[7]);
  EXPECT_EQ(mpc.plan_age_steps(), 1);
}

// Whatever throws inside a step (here: a GP variance that is not a number, which must
// not read as "no uncertainty"), the fallback is applied, not left unwritten.
TEST(PlatoonMpcInfeasible, AnExceptionAppliesTheFallback) {
  const ControllerContext ctx = Context(2);
  PlatoonMpc mpc(ctx, Config(6));
  const Observation obs = Cruise(2, 6, 20.0, 12.0, 15.0, 22.0);
  ASSERT_EQ(StepOnce(&mpc, obs).diag.status, SolveStatus::kOptimal);
  const std::vector<double> plan = mpc.last_plan()->accel_mps2;
  Observation next = obs;
  for (int n = 0; n < 2; ++n) {
    next.av_p_m[n] += 0.1 * obs.av_v_mps[n];
    next.av_v_mps[n] += 0.1 * plan[n * 6];
  }
  next.hv_p_m += 0.1 * obs.hv_v_mps;
  HvCorrection hv;
  hv.variance_m2ps2.assign(6, 0.1);
  hv.variance_m2ps2[2] = std::nan("");
  const Solved s = StepOnce(&mpc, next, hv);
  EXPECT_EQ(s.diag.status, SolveStatus::kFailed);
  EXPECT_TRUE(s.diag.fallback_used);
  EXPECT_EQ(s.diag.message,
            "mpc exception: the HV prediction is not finite: GP variance at step 3 is nan; fallback: previous plan "
            "shifted by 1 steps");
  EXPECT_EQ(s.cmd.av_a_mps2[0], plan[1]);
  EXPECT_EQ(s.cmd.av_a_mps2[1], plan[7]);
}

TEST(PlatoonMpcInfeasible, MalformedObservationDoesNotThrow) {
  PlatoonMpc mpc(Context(2), Config(6));
  Observation obs = Cruise(1, 6, 20.0, 12.0, 15.0, 20.0);  // one AV for a two-AV controller
  Solved s;
  ASSERT_NO_THROW(s = StepOnce(&mpc, obs));
  EXPECT_EQ(s.diag.status, SolveStatus::kFailed);
  EXPECT_TRUE(s.diag.fallback_used);
  EXPECT_EQ(s.cmd.av_a_mps2, std::vector<double>(2, 0.0));
  EXPECT_THAT(s.diag.message, ::testing::HasSubstr("expected 2"));
}


// ---------------------------------------------------------------------------
// 4. Warm start: same solution as a cold start, not more iterations.

TEST(PlatoonMpcWarmStart, SameSolutionFewerIterationsOnShiftedProblem) {
  const ControllerContext ctx = Context(2);
  MpcConfig warm_cfg = Config(10);
  MpcConfig cold_cfg = warm_cfg;
  cold_cfg.warm_start = false;
  PlatoonMpc warm(ctx, warm_cfg), cold(ctx, cold_cfg);
  // A closed loop on the prediction model itself, the HV following its ARX, with
  // a constant reference: every problem is the previous one shifted.
  Observation obs = Cruise(2, 10, 20.0, 12.0, 12.0, 25.0);
  const ArxCoefficients arx = ArxCoefficients::Paper();
  History4 yh = obs.hv_v_hist_mps, uh = obs.last_av_v_hist_mps;  // v_k .. v_{k-3}
  int warm_iters = 0, cold_iters = 0;
  for (int k = 0; k < 40; ++k) {
    obs.hv_v_hist_mps = yh;
    obs.last_av_v_hist_mps = uh;
    const Solved w = StepOnce(&warm, obs), c = StepOnce(&cold, obs);
    ASSERT_EQ(w.diag.status, SolveStatus::kOptimal) << k << " " << w.diag.message;
    ASSERT_EQ(c.diag.status, SolveStatus::kOptimal) << k << " " << c.diag.message;
    for (int j = 0; j < 20; ++j) {
      ASSERT_NEAR(warm.last_plan()->accel_mps2[j], cold.last_plan()->accel_mps2[j], 1e-5) << k << " " << j;
    }
    if (k > 0) {
      EXPECT_LE(w.diag.iterations, c.diag.iterations) << k;
      warm_iters += w.diag.iterations;
      cold_iters += c.diag.iterations;
    }
    // (2) and (10b) for the HV, (9) for the AVs.
    const double hv_next = ArxPredict(arx, yh, uh);
    obs.hv_p_m += 0.1 * obs.hv_v_mps;
    obs.hv_v_mps = hv_next;
    PushHistory(&yh, hv_next);
    for (int n = 0; n < 2; ++n) {
      obs.av_p_m[n] += 0.1 * obs.av_v_mps[n];
      obs.av_v_mps[n] += 0.1 * w.cmd.av_a_mps2[n];
      obs.av_a_mps2[n] = w.cmd.av_a_mps2[n];
    }
    PushHistory(&uh, obs.av_v_mps[1]);
  }
  EXPECT_LT(warm_iters, cold_iters);
}


}  // namespace
}  // namespace mixsim
