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
  const double start = IdmClosedLoopLoss(IdmParams{25.0, 1.2, 5.0, 1.0, 8.0, 0.5, 0.064, 1.0}, runs, SmallOptions(3));
  EXPECT_LT(a.provenance.pooled_loss, 0.1 * start);
  EXPECT_GT(a.ou.sigma_mps2, 0.0);
  // The held keys are not fitted; the population varies the default keys.
  EXPECT_EQ(a.pooled.b_comf_mps2, 8.0);
  EXPECT_EQ(a.pooled.lag_s, 0.064);
  EXPECT_EQ(a.provenance.fixed_keys, (std::vector<std::string>{"b_comf_mps2", "lag_s"}));
  ASSERT_EQ(a.population.keys.size(), 3u);
  EXPECT_EQ(a.provenance.profile_keys, (std::vector<std::string>{"time_gap_s", "s0_m", "a_max_mps2"}));
  EXPECT_EQ(a.profiles.at("AA").b_comf_mps2, 8.0);
}

}  // namespace
}  // namespace mixsim
