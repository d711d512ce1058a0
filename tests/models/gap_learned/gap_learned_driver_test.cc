#include "models/gap_learned/gap_learned_driver.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "models/closed_loop.h"

namespace mixsim {
namespace {

IdmDriverOptions Nominal(bool sample) {
  IdmDriverOptions o;
  o.sample = sample;
  o.seed = 11;
  return o;
}

// The correction 0.5 m/s^2 everywhere (the constant feature only).
Correction Constant(double a_mps2) {
  CorrectionBasis b;
  const int d = b.FeatureCount();
  std::vector<double> w(static_cast<std::size_t>(d), 0.0), cov(static_cast<std::size_t>(d * d), 0.0);
  w[0] = a_mps2;
  return Correction(b, w, cov, 0.0);
}

// With a zero correction the driver is the idm driver, bit for bit, in both modes.
TEST(GapLearnedDriver, ZeroCorrectionDrivesAsTheIdmDriver) {
  const HitlRun run = LoadHitlRun(std::string(MIXSIM_SOURCE_DIR) + "/data/hitl/scenario2_driverRZ.csv");
  for (const bool sample : {false, true}) {
    const ClosedLoopTrajectory idm = RolloutOnRun(IdmDriver(Nominal(sample)), run);
    const ClosedLoopTrajectory zero = RolloutOnRun(GapLearnedDriver(Nominal(sample), Correction()), run);
    const ClosedLoopTrajectory zero_weights = RolloutOnRun(GapLearnedDriver(Nominal(sample), Constant(0.0)), run);
    EXPECT_EQ(zero.v_mps, idm.v_mps);
    EXPECT_EQ(zero.p_m, idm.p_m);
    EXPECT_EQ(zero_weights.v_mps, idm.v_mps);
  }
}

// The correction adds to the IDM command (here unclipped, the lag shorter than dt).
TEST(GapLearnedDriver, AddsTheCorrectionToTheCommand) {
  DriverInput in;
  in.v_mps = 10.0;
  in.front_v_mps = 10.0;
  in.gap_m = 25.0;
  DriverState a, b;
  const IdmDriver idm(Nominal(false));
  const GapLearnedDriver learned(Nominal(false), Constant(0.5));
  idm.Reset(in, &a);
  learned.Reset(in, &b);
  const double expected = IdmAcceleration(IdmParams{}, 25.0, 10.0, 10.0);
  EXPECT_DOUBLE_EQ(idm.Step(in, &a).a_mps2, expected);
  EXPECT_DOUBLE_EQ(learned.Step(in, &b).a_mps2, expected + 0.5);
  EXPECT_EQ(a.memory.size(), b.memory.size());  // the idm driver's memory layout
}

}  // namespace
}  // namespace mixsim
