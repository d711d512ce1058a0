// controllers/mpc/qp.cc: shifting an iterate by one step.
#include "tests/controllers/mpc/fixtures.h"

namespace mixsim {
namespace {

using namespace mpc_test;  // NOLINT(build/namespaces): test fixtures only

TEST(QpShift, MovesEachSeriesOneStep) {
  PlatoonQp qp(Context(2), Config(3));
  QpIterate it;
  it.x.resize(qp.structure().num_vars);
  for (size_t j = 0; j < it.x.size(); ++j) it.x[j] = static_cast<double>(j);
  it.z_lower = it.z_upper = it.x;
  it.lambda.assign(qp.structure().num_cons, 0.0);
  ShiftIterate(qp.structure(), &it);
  EXPECT_EQ(it.x[qp.accel_var(1, 0)], qp.accel_var(1, 1));
  EXPECT_EQ(it.x[qp.accel_var(1, 2)], qp.accel_var(1, 2));  // the last step is kept
  EXPECT_EQ(it.x[qp.pos(0, 1)], qp.pos(0, 2));
  EXPECT_EQ(it.x[qp.slack(2)], qp.slack(3));
  EXPECT_EQ(it.z_lower[qp.hv_pos(3)], qp.hv_pos(3));
}


}  // namespace
}  // namespace mixsim
