// controllers/mpc/platoon_qp.cc: the equality rows against a forward rollout.
#include "tests/controllers/mpc/fixtures.h"

namespace mixsim {
namespace {

using namespace mpc_test;  // NOLINT(build/namespaces): test fixtures only

TEST(PlatoonQp, RolloutSatisfiesTheEqualityRows) {
  const int N = 9, na = 3;
  PlatoonQp qp(Context(na), Config(N));
  const Observation obs = Irregular(na, N);
  const HvCorrection hv = SomeCorrection(N);
  QpData d;
  qp.Update(obs, hv, &d);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> acc(-4.0, 4.0);
  std::vector<double> x(qp.structure().num_vars, 0.0);
  for (int j = 0; j < qp.num_free(); ++j) x[j] = acc(rng);
  qp.Rollout(obs, hv, &x);
  const VectorXd ax = qp.structure().jacobian * Eigen::Map<const VectorXd>(x.data(), x.size());
  for (int r = 0; r < qp.num_states(); ++r) {
    EXPECT_EQ(d.c_lower[r], d.c_upper[r]);
    EXPECT_NEAR(ax[r], d.c_lower[r], 1e-10) << "row " << r;
  }
  // The gap rows: (17f) at Delta, (17g) tightened by the variance of (17e).
  const std::vector<double> var = HvPositionVariance(hv, 0.1, N);
  for (int i = qp.gap_from(); i <= N; ++i) {
    EXPECT_EQ(d.c_lower[qp.av_gap_row(1, i)], 10.0);
    EXPECT_NEAR(d.c_lower[qp.hv_gap_row(i)], 10.0 + 1.645 * std::sqrt(var[i - 1]), 1e-12);
    EXPECT_NEAR(ax[qp.hv_gap_row(i)], x[qp.pos(na - 1, i)] - x[qp.hv_pos(i)] + x[qp.slack(i)], 1e-10);
  }
}


}  // namespace
}  // namespace mixsim
