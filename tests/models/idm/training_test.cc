#include "models/idm/training.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "models/idm/driver_type.h"
#include "tests/models/idm/training_fixtures.h"

namespace mixsim {
namespace {

using test_support::SmallOptions;
using test_support::SyntheticRun;

TEST(IdmTraining, IsDeterministicPerSeedAndFitsItsOwnKind) {
  IdmParams truth;
  truth.time_gap_s = 1.4;
  truth.s0_m = 4.0;
  const std::vector<HitlRun> runs = {SyntheticRun(truth, "scenario1_driverAA.csv", 12.0),
                                     SyntheticRun(truth, "scenario2_driverBB.csv", 18.0)};
  const HumanModel a = TrainIdmModel(runs, SmallOptions(3));
  const HumanModel b = TrainIdmModel(runs, SmallOptions(3));
  EXPECT_EQ(HumanModelToYaml(a), HumanModelToYaml(b));
  EXPECT_EQ(a.profiles.size(), 2u);
  EXPECT_EQ(a.provenance.runs.at(1).driver, "BB");
  // The fit gets close to the truth's loss (0) from the start's.
  const double start = IdmClosedLoopLoss(IdmParams{25.0, 1.2, 5.0, 1.0, 2.0, 0.5, 0.3, 1.0}, runs, SmallOptions(3));
  EXPECT_LT(a.provenance.pooled_loss, 0.1 * start);
  EXPECT_GT(a.ou.sigma_mps2, 0.0);
}

// The ridge pulls a driver's refitted keys towards pooled: a strong one keeps the
// profile at pooled, none lets the driver's own time gap through.
TEST(IdmTraining, ProfileRidgeShrinksTowardsPooled) {
  IdmParams slow, fast;
  slow.time_gap_s = 2.0;
  fast.time_gap_s = 0.8;
  const std::vector<HitlRun> runs = {SyntheticRun(slow, "scenario1_driverAA.csv", 12.0),
                                     SyntheticRun(fast, "scenario2_driverBB.csv", 15.0)};
  IdmTrainOptions o = SmallOptions(5);
  o.calibrate_ou = false;
  o.profile_keys = {"time_gap_s"};
  auto spread = [&](double ridge) {
    o.profile_ridge = ridge;
    const HumanModel m = TrainIdmModel(runs, o);
    return std::abs(m.profiles.at("AA").time_gap_s - m.pooled.time_gap_s) +
           std::abs(m.profiles.at("BB").time_gap_s - m.pooled.time_gap_s);
  };
  const double free_fit = spread(0.0), shrunk = spread(2.0), pinned = spread(1e6);
  EXPECT_GT(free_fit, 0.5);
  EXPECT_LT(shrunk, free_fit);
  EXPECT_LT(pinned, 1e-3);
}

}  // namespace
}  // namespace mixsim
