// controllers/mpc/feasibility.cc: the cheap infeasibility pre-check.
#include "tests/controllers/mpc/fixtures.h"

namespace mixsim {
namespace {

using namespace mpc_test;  // NOLINT(build/namespaces): test fixtures only

TEST(Feasibility, DetectsOnlyCertainInfeasibility) {
  const ControllerContext ctx = Context(2);
  const MpcConfig cfg = Config(6);
  std::string why;
  Observation ok = Cruise(2, 6, 20.0, 10.5, 15.0, 20.0);
  ok.av_v_mps[1] = 21.0;  // closing at 1 m/s with 0.5 m to spare: braking keeps it
  EXPECT_FALSE(CertainlyInfeasible(ctx, cfg, ok, &why));
  Observation bad = ok;
  bad.av_v_mps[1] = 30.0;  // closing at 10 m/s: not even full braking keeps 10 m
  EXPECT_TRUE(CertainlyInfeasible(ctx, cfg, bad, &why));
  EXPECT_THAT(why, ::testing::StartsWith("AV-AV gap (17f) between AV 1 and AV 2"));
  Observation fast = ok;
  fast.av_v_mps[0] = 38.0;  // above v_max by more than one step of braking
  EXPECT_TRUE(CertainlyInfeasible(ctx, cfg, fast, &why));
  EXPECT_THAT(why, ::testing::HasSubstr("speed limits (17h)"));
}


}  // namespace
}  // namespace mixsim
