// controllers/mpc/condensed_qp.cc: the condensed problem against the full-space one.
#include "tests/controllers/mpc/fixtures.h"

namespace mixsim {
namespace {

using namespace mpc_test;  // NOLINT(build/namespaces): test fixtures only

TEST(CondensedQp, ObjectiveEqualsFullObjectiveUpToAConstant) {
  const int N = 7, na = 2;
  const ControllerContext ctx = Context(na);
  MpcConfig cfg = Config(N);
  cfg.q_da = 1.0;
  cfg.q_dv = 2.0;
  PlatoonQp qp(ctx, cfg);
  CondensedQp cq(qp.structure(), qp.num_free());
  const Observation obs = Irregular(na, N);
  const HvCorrection hv = SomeCorrection(N);
  QpData full, cond;
  qp.Update(obs, hv, &full);
  cq.Update(full, &cond);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> accel_mps2(-4.0, 4.0);
  double offset = 0.0;
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> x(qp.structure().num_vars, 0.0);
    for (int j = 0; j < qp.num_free(); ++j) x[j] = accel_mps2(rng);
    qp.Rollout(obs, hv, &x);
    const std::vector<double> z(x.begin(), x.begin() + qp.num_free());
    // QpMerit with no violation weight is the objective.
    const double diff = QpMerit(qp.structure(), full, x, 0.0) - QpMerit(cq.structure(), cond, z, 0.0);
    if (trial == 0) offset = diff;
    EXPECT_NEAR(diff, offset, 1e-7 * std::max(1.0, std::abs(offset)));
    // Rows: the condensed inequality rows equal the full ones at the rolled-out point.
    const VectorXd axf = qp.structure().jacobian * Eigen::Map<const VectorXd>(x.data(), x.size());
    const VectorXd axc = cq.structure().jacobian * Eigen::Map<const VectorXd>(z.data(), z.size());
    for (int r = 0; r < qp.structure().num_cons - qp.num_states(); ++r) {
      const int rf = qp.num_states() + r;
      EXPECT_NEAR(axf[rf] - full.c_lower[rf], axc[r] - cond.c_lower[r], 1e-9) << r;
    }
  }
}

TEST(CondensedQp, SameOptimumAsFullSpace) {
  const ControllerContext ctx = Context(3);
  Observation obs = Cruise(3, 10, 25.0, 10.5, 10.2, 20.0);
  obs.av_v_mps = {24.0, 25.0, 26.0};
  obs.hv_v_mps = 27.0;
  obs.hv_v_hist_mps = {27.0, 27.0, 27.0, 27.0};
  PlatoonMpc full(ctx, Config(10, QpFormulation::kFull));
  PlatoonMpc condensed(ctx, Config(10, QpFormulation::kCondensed));
  const Solved a = StepOnce(&full, obs), b = StepOnce(&condensed, obs);
  ASSERT_TRUE(IsSuccess(a.diag.status)) << a.diag.message;
  ASSERT_TRUE(IsSuccess(b.diag.status)) << b.diag.message;
  for (int k = 0; k < 30; ++k) EXPECT_NEAR(full.last_plan()->accel_mps2[k], condensed.last_plan()->accel_mps2[k], 1e-5);
  EXPECT_NEAR(a.diag.slack_max_m, b.diag.slack_max_m, 1e-5);
  EXPECT_GT(a.diag.slack_max_m, 0.0);  // the HV starts inside Delta + its closing: the slack is used
}


}  // namespace
}  // namespace mixsim
