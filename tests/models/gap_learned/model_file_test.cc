#include "models/gap_learned/model_file.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/error.h"
#include "models/closed_loop.h"
#include "models/gap_learned/gap_learned_driver.h"
#include "tests/testing/error_of.h"

namespace mixsim {
namespace {

GapLearnedModel Example() {
  GapLearnedModel m;
  m.nominal.pooled = IdmParams{31.03, 1.0 / 3.0, 3.41, 3.957, 8.0, 0.743, 0.064, 1.007};
  m.nominal.profiles["RZ"] = IdmParams{31.03, 0.75, 1.7, 3.734, 8.0, 0.743, 0.064, 1.007};
  m.nominal.provenance.runs.push_back({"scenario2_driverRZ.csv", "RZ", 1795, 1795, false});
  m.nominal.provenance.profile_keys = {"time_gap_s"};
  CorrectionBasis b;
  b.gap_centres_m = {10.0, 30.0};
  b.rel_speed_centres_mps = {0.0};
  b.speed_centres_mps = {15.0};
  m.correction = Correction(b, {0.1 + 0.2, -1.0 / 3.0, 0.7}, {1e-3, 2e-5, 0, 2e-5, 4e-3, 1.0 / 7.0, 0, 1.0 / 7.0, 1.0},
                            0.3);
  m.training = CorrectionProvenance{4, 0.5, 0.05, 100.0, {0.5}, {0.05}, {10.0, 100.0}, {1.5, 1.25}, 1.3};
  return m;
}

std::string ErrorOf(const std::string& yaml) {
  return test_support::ErrorOf([&] { GapLearnedModelFromYaml(yaml, "m.yaml"); });
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

TEST(GapLearnedModelFile, RoundTripsAndDrivesBitForBit) {
  const GapLearnedModel m = Example();
  const std::string yaml = GapLearnedModelToYaml(m);
  const GapLearnedModel back = GapLearnedModelFromYaml(yaml, "m.yaml");
  EXPECT_EQ(GapLearnedModelToYaml(back), yaml);
  EXPECT_EQ(back.correction.weights_mps2(), m.correction.weights_mps2());
  EXPECT_EQ(back.correction.covariance_mps4(), m.correction.covariance_mps4());
  EXPECT_EQ(back.training.inner_loo_loss, m.training.inner_loo_loss);
  EXPECT_EQ(back.nominal.pooled.time_gap_s, 1.0 / 3.0);
  const HitlRun run = LoadHitlRun(std::string(MIXSIM_SOURCE_DIR) + "/data/hitl/scenario1_driverYN.csv");
  IdmDriverOptions o, ob;
  o.params = m.nominal.pooled;
  ob.params = back.nominal.pooled;
  const ClosedLoopTrajectory a = RolloutOnRun(GapLearnedDriver(o, m.correction), run);
  const ClosedLoopTrajectory b = RolloutOnRun(GapLearnedDriver(ob, back.correction), run);
  EXPECT_EQ(a.v_mps, b.v_mps);
  EXPECT_EQ(a.p_m, b.p_m);
}

// The idm sections' population round-trips here too; a version 1 file (no population,
// no provenance.fixed_keys) is still read.
TEST(GapLearnedModelFile, CarriesThePopulationAndReadsVersion1) {
  GapLearnedModel m = Example();
  m.nominal.population.keys.push_back({"time_gap_s", 0.1 + 0.2, 0.27, 0.22, 0.3, 3.0});
  m.nominal.population.fit.method = "empirical Bayes";
  m.nominal.population.fit.effective_samples = {{"RZ", 19.5}};
  m.nominal.provenance.fixed_keys = {"b_comf_mps2"};
  const std::string yaml = GapLearnedModelToYaml(m);
  const GapLearnedModel back = GapLearnedModelFromYaml(yaml, "m.yaml");
  EXPECT_EQ(GapLearnedModelToYaml(back), yaml);
  EXPECT_EQ(back.nominal.population.keys.at(0).mean_log, 0.1 + 0.2);
  std::string v1 = Replace(GapLearnedModelToYaml(Example()), "version: 2", "version: 1");
  v1 = Replace(v1, "population: {}\n", "");
  v1 = Replace(v1, "  fixed_keys: []\n", "");
  const GapLearnedModel old = GapLearnedModelFromYaml(v1, "m.yaml");
  EXPECT_TRUE(old.nominal.population.keys.empty());
  EXPECT_EQ(old.correction.weights_mps2(), Example().correction.weights_mps2());
}

// What training writes when no round beat the zero correction reads back.
TEST(GapLearnedModelFile, AZeroCorrectionRoundTrips) {
  GapLearnedModel m = Example();
  m.correction = Correction::Zero(CorrectionBasis{});
  const GapLearnedModel back = GapLearnedModelFromYaml(GapLearnedModelToYaml(m), "m.yaml");
  EXPECT_EQ(back.correction.weights_mps2(), std::vector<double>(19, 0.0));
  EXPECT_EQ(back.correction.Predict(CorrectionFeatures{20.0, 1.0, 10.0}).var_mps4, 0.0);
}

TEST(GapLearnedModelFile, ErrorsSayWhereAndWhat) {
  const std::string good = GapLearnedModelToYaml(Example());
  EXPECT_EQ(ErrorOf(Replace(good, "format: mixsim-gap-learned-model", "format: mixsim-human-model")),
            "m.yaml:5:9: format: expected 'mixsim-gap-learned-model', got 'mixsim-human-model'");
  EXPECT_EQ(ErrorOf(Replace(good, "version: 2", "version: 3")),
            "m.yaml:6:10: version: expected 1 or 2, got 3 (this build reads mixsim-gap-learned-model versions 1 "
            "and 2)");
  EXPECT_EQ(ErrorOf(Replace(good, "correction:", "corrections:")),
            "m.yaml:25:1: corrections: unknown key 'corrections'; did you mean correction?");
  EXPECT_EQ(ErrorOf(Replace(good, "weights_mps2: [0.30000000000000004, ", "weights_mps2: [")),
            "m.yaml:27:17: correction.weights_mps2: expected a list of 3 numbers, got 2");
  EXPECT_EQ(ErrorOf(Replace(good, "gap_width_m: 8", "gap_width_m: 0")),
            "m.yaml:26:49: correction.basis.gap_width_m: expected a number > 0, got 0");
  EXPECT_EQ(ErrorOf(Replace(good, "speed_width_mps: 7}", "speed_width_mps: 7, colour: red}")),
            "m.yaml:26:151: correction.basis.colour: unknown key; expected one of gap_centres_m, gap_width_m, "
            "rel_speed_centres_mps, rel_speed_width_mps, speed_centres_mps, speed_width_mps, got 'colour'");
  EXPECT_EQ(ErrorOf(Replace(good, "noise_var_mps4: 0.3", "noise_var_mps4: -1")),
            "m.yaml:29:19: correction.noise_var_mps4: expected a number >= 0, got -1");
  EXPECT_EQ(ErrorOf(Replace(good, "inner_loo_loss: [1.5, 1.25]", "inner_loo_loss: [1.5]")),
            "m.yaml:30:173: correction.training.inner_loo_loss: expected 2 values (one per grid point) or none, "
            "got 1");
  EXPECT_EQ(ErrorOf(Replace(good, "  training: {", "  training: {ridges: 3, ")),
            "m.yaml:30:14: correction.training.ridges: unknown key; expected one of iterations, speed_gain_per_s, "
            "gap_gain_per_s2, ridge, speed_gain_grid, gap_gain_grid, ridge_grid, inner_loo_loss, inner_loo_loss_zero, "
            "got 'ridges'; did you mean ridge?");
}

}  // namespace
}  // namespace mixsim
