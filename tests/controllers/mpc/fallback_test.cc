// controllers/mpc/fallback.cc: the gap-keeping fallback law.
#include "tests/controllers/mpc/fixtures.h"

namespace mixsim {
namespace {

using namespace mpc_test;  // NOLINT(build/namespaces): test fixtures only

TEST(Fallback, FollowerStopsClosingBeforeDelta) {
  const ControllerContext ctx = Context(2);
  const MpcConfig cfg = Config(6);
  Observation obs = Cruise(2, 6, 20.0, 14.0, 100.0, 20.0);
  obs.av_v_mps[1] = 25.0;  // closing at 5 m/s with 4 m to spare
  double gap = 14.0, v0 = 20.0, v1 = 25.0, p0 = 0.0, p1 = -14.0;
  double min_gap = gap;
  for (int k = 0; k < 100; ++k) {
    obs.av_p_m = {p0, p1};
    obs.av_v_mps = {v0, v1};
    const std::vector<double> a = GapKeepingCommand(ctx, cfg, obs);
    p0 += 0.1 * v0;
    p1 += 0.1 * v1;
    v0 += 0.1 * a[0];
    v1 += 0.1 * a[1];
    min_gap = std::min(min_gap, p0 - p1);
  }
  EXPECT_GE(min_gap, ctx.delta_m - 0.5);  // the law is discrete in time: within half a metre
}


}  // namespace
}  // namespace mixsim
