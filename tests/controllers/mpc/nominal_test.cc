// controllers/mpc/nominal.cc: the nominal MPC through the controller interface.
#include "tests/controllers/mpc/fixtures.h"

namespace mixsim {
namespace {

using namespace mpc_test;  // NOLINT(build/namespaces): test fixtures only

TEST(NominalMpc, StepsThroughTheControllerInterface) {
  const std::unique_ptr<Controller> c =
      CreateNominalMpc(Context(2), MakeParams({{"horizon_steps", {"4"}}}));
  Observation obs = Cruise(2, 4, 10.0, 12.0, 12.0, 12.0);
  Command cmd;
  Diagnostics diag;
  c->Step(obs, &cmd, &diag);
  EXPECT_EQ(diag.status, SolveStatus::kOptimal);
  EXPECT_EQ(diag.plan_steps, 4);
  EXPECT_GT(diag.iterations, 0);
  EXPECT_GT(cmd.av_a_mps2[0], 0.0);  // below the reference: speeds up
}

}  // namespace
}  // namespace mixsim
