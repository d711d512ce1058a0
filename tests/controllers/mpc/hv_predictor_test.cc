// controllers/mpc/hv_predictor.cc: the MPC's prediction of the HV with the world's
// driver model, its linearisation in the last AV's accelerations, and its variance.
#include "controllers/mpc/hv_predictor.h"

#include "tests/controllers/mpc/fixtures.h"
#include "tests/models/driver_spec_yaml.h"

namespace mixsim {
namespace {

using namespace mpc_test;  // NOLINT(build/namespaces): test fixtures only

ControllerContext IdmContext() {
  ControllerContext ctx = Context(2);
  ctx.hv.driver = test_support::ReadDriverYaml("{type: idm, model: ../models/human_hitl.yaml, profile: pooled}");
  ctx.av_length_m = {4.9, 4.9};
  return ctx;
}

// The HV 18 m behind the last AV, both at 15 m/s: close enough that the IDM reacts.
Observation Close() {
  Observation obs = Cruise(2, 20, 15.0, 14.0, 18.0, 15.0);
  return obs;
}

HvPrediction PredictFresh(const ControllerContext& ctx, const Observation& obs, const std::vector<double>& u) {
  HvPredictor p(ctx, static_cast<int>(u.size()));
  p.Observe(obs);
  HvPrediction out;
  p.Predict(obs, u, &out);
  return out;
}

TEST(HvPredictor, LinearisationMatchesTheDriverNearTheNominalPlan) {
  const ControllerContext ctx = IdmContext();
  const int n = 20;
  const Observation obs = Close();
  const std::vector<double> u_bar(n, 0.0);
  const HvPrediction lin = PredictFresh(ctx, obs, u_bar);
  // The last AV brakes at 1 m/s^2 from the second step on: the human, 0.74 s later, too.
  std::vector<double> u(n, 0.0);
  for (int j = 1; j < n; ++j) u[j] = -1.0;
  const HvPrediction direct = PredictFresh(ctx, obs, u);
  double moved = 0.0;
  for (int i = 1; i <= n; ++i) {
    EXPECT_NEAR(lin.PositionAt(i, u.data()), direct.p_m[i - 1], 0.02 * std::max(1.0, lin.p_m[i - 1] - direct.p_m[i - 1]))
        << "i = " << i;
    moved = std::max(moved, lin.p_m[i - 1] - direct.p_m[i - 1]);
  }
  EXPECT_GT(moved, 0.05);  // the human did react within the horizon
  for (int i = 0; i < n; ++i) EXPECT_NEAR(lin.SpeedAt(i, u.data()), direct.v_mps[i], 0.02) << "i = " << i;
}

TEST(HvPredictor, NoReactionWithinTheDelayAndNoneToTheCurrentStep) {
  const ControllerContext ctx = IdmContext();
  const int n = 20;
  const HvPrediction h = PredictFresh(ctx, Close(), std::vector<double>(n, 0.0));
  // p^H_i cannot depend on u_j before i = j + 3 (hv_predictor.h), nor before the
  // human's reaction delay (0.743 s: 7 steps) has passed.
  for (int i = 1; i <= n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i <= j + 3 + 6) {
        EXPECT_EQ(h.dp_du[(i - 1) * n + j], 0.0) << "i " << i << " j " << j;
      }
    }
  }
  EXPECT_GT(h.dp_du[(n - 1) * n + 0], 0.0);  // the last AV speeding up lets the human go faster
}

TEST(HvPredictor, VarianceIsTheDoublyIntegratedDisturbance) {
  const ControllerContext ctx = IdmContext();
  const int n = 10;
  const HvPrediction h = PredictFresh(ctx, Close(), std::vector<double>(n, 0.0));
  const AccelDisturbance d = DriverDisturbance(ctx.hv.driver);
  ASSERT_GT(d.sigma_mps2, 0.0);
  const double T = ctx.dt_s;
  EXPECT_EQ(h.p_var_m2[0], 0.0);  // p_1 is decided by the current speed
  EXPECT_NEAR(h.p_var_m2[1], d.sigma_mps2 * d.sigma_mps2 * std::pow(T, 4), 1e-15);
  const double rho = std::exp(-T / d.theta_s);
  // i = 3: weights (2, 1) on eta_0, eta_1.
  EXPECT_NEAR(h.p_var_m2[2], d.sigma_mps2 * d.sigma_mps2 * std::pow(T, 4) * (4 + 1 + 2 * 2 * rho), 1e-15);
  for (int i = 1; i < n; ++i) EXPECT_GT(h.p_var_m2[i], h.p_var_m2[i - 1]);
}

// The default driver (eq. 2 with the paper's coefficients) predicted through the driver
// interface gives the HV positions of the paper's ARX prediction (17c)/(17d).
TEST(HvPredictor, ArxDriverGivesTheArxPrediction) {
  ControllerContext ctx = Context(2);
  const int n = 8;
  Observation obs = Cruise(2, n, 15.0, 14.0, 20.0, 15.0);
  const HvPrediction h = PredictFresh(ctx, obs, std::vector<double>(n, 0.0));
  PlatoonQp qp(ctx, Config(n));
  std::vector<double> x(qp.structure().num_vars, 0.0);
  qp.Rollout(obs, HvCorrection{}, &x);
  for (int i = 1; i <= n; ++i) EXPECT_NEAR(h.p_m[i - 1], x[qp.hv_pos(i)], 1e-9) << "i = " << i;
}

}  // namespace
}  // namespace mixsim
