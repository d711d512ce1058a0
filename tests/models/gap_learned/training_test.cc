#include "models/gap_learned/training.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "models/gap_learned/evaluation.h"
#include "models/gap_learned/gap_learned_driver.h"
#include "tests/models/idm/training_fixtures.h"

namespace mixsim {
namespace {

using test_support::SyntheticRun;

GapLearnedTrainOptions Small(std::uint64_t seed) {
  GapLearnedTrainOptions o;
  o.idm = test_support::SmallOptions(seed);
  o.iterations = 2;
  o.speed_gains_per_s = {2.0};
  o.gap_gains_per_s2 = {0.2};
  o.ridges = {1.0, 1e6};
  return o;
}

std::vector<HitlRun> TwoRuns() {
  IdmParams aa, bb;
  aa.time_gap_s = 1.4;
  bb.time_gap_s = 0.9;
  return {SyntheticRun(aa, "scenario1_driverAA.csv", 12.0), SyntheticRun(bb, "scenario2_driverBB.csv", 16.0)};
}

TEST(GapLearnedTraining, IsDeterministicAndSelectsTheRidgeByInnerLeaveOneOut) {
  const std::vector<HitlRun> runs = TwoRuns();
  const GapLearnedModel a = TrainGapLearnedModel(runs, Small(3));
  const GapLearnedModel b = TrainGapLearnedModel(runs, Small(3));
  EXPECT_EQ(GapLearnedModelToYaml(a), GapLearnedModelToYaml(b));
  EXPECT_EQ(a.nominal.profiles.size(), 2u);
  ASSERT_EQ(a.training.inner_loo_loss.size(), 2u);
  const bool first = a.training.inner_loo_loss[0] <= a.training.inner_loo_loss[1];
  EXPECT_EQ(a.training.ridge, first ? 1.0 : 1e6);
  EXPECT_EQ(a.correction.weights_mps2().size(), 19u);
}

// Trained on one run, the correction sees its own nominal's rollout error and reduces it.
TEST(GapLearnedTraining, TheCorrectionReducesTheRolloutErrorItWasFittedOn) {
  IdmParams truth;
  truth.time_gap_s = 1.6;
  truth.s0_m = 6.0;
  const std::vector<HitlRun> runs = {SyntheticRun(truth, "scenario1_driverAA.csv", 14.0)};
  GapLearnedTrainOptions o = Small(5);
  o.idm.calibrate_ou = false;
  IdmDriverOptions off;  // a nominal that is wrong: the default IDM parameters
  const Correction c = FitCorrectionOnRollouts({off}, runs, o, CorrectionFitSettings{2.0, 0.2, 1.0});
  const double before = ClosedLoopLoss(IdmDriver(off), runs, o.idm);
  const double after = ClosedLoopLoss(GapLearnedDriver(off, c), runs, o.idm);
  EXPECT_LT(after, 0.5 * before);
}

// The evaluation of a gap_learned model without a correction is the idm evaluation.
TEST(GapLearnedEvaluation, WithoutCorrectionScoresAsTheIdmModel) {
  const std::vector<HitlRun> runs = TwoRuns();
  GapLearnedModel m;
  m.nominal = TrainIdmModel(runs, test_support::SmallOptions(3));
  const IdmEvaluationSet idm = EvaluateIdmModel(m.nominal, runs, ProfileChoice::kAuto);
  const IdmEvaluationSet gap = EvaluateGapLearnedModel(m, runs, ProfileChoice::kAuto);
  EXPECT_EQ(gap.model_pooled.sum_sq_speed, idm.model_pooled.sum_sq_speed);
  EXPECT_EQ(gap.model_pooled.sum_sq_gap, idm.model_pooled.sum_sq_gap);
  EXPECT_EQ(gap.model_pooled.coverage_inside, idm.model_pooled.coverage_inside);
  EXPECT_EQ(gap.runs.at(1).profile, "BB");
}

}  // namespace
}  // namespace mixsim
