// models/residual_gp/model_file.cc and training.cc: the shipped file reads back to the same
// bytes, a bad value is located, and training holds eta at the prior's closed-loop OU unless
// asked to learn it, recording what it fitted as the logs' label noise.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "common/error.h"
#include "models/human_prior.h"
#include "models/residual_gp/model_file.h"
#include "models/residual_gp/training.h"

namespace mixsim {
namespace {

const std::string kModels = std::string(MIXSIM_SOURCE_DIR) + "/models/";

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ResidualModel, TheShippedFileRoundTrips) {
  const std::string text = ReadAll(kModels + "human_hitl_residual.yaml");
  const ResidualGpModel m = ResidualGpModelFromYaml(text, "human_hitl_residual.yaml");
  EXPECT_EQ(m.params.inducing.size(), 60u);
  EXPECT_GT(m.provenance.label_noise_std_mps2, 0.0);
  // The file's header comment aside, the writer gives back its bytes.
  EXPECT_NE(text.find(ResidualGpModelToYaml(m).substr(ResidualGpModelToYaml(m).find("format:"))), std::string::npos);
}

TEST(ResidualModel, ABadValueIsLocated) {
  std::string text = ReadAll(kModels + "human_hitl_residual.yaml");
  const std::size_t at = text.find("white_std_mps2: ");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find('\n', at) - at, "white_std_mps2: -1");
  try {
    ResidualGpModelFromYaml(text, "r.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "r.yaml:10:17: white_std_mps2: expected a number > 0, got -1");
  }
}

TEST(ResidualModel, TrainingHoldsEtaAtThePriorUnlessAskedToLearnIt) {
  const auto prior = ReadHumanPrior(kModels + "human_hitl.yaml", "pooled");
  const std::vector<HitlRun> runs = {LoadHitlRun(std::string(MIXSIM_SOURCE_DIR) + "/data/hitl/scenario2_driverRZ.csv")};
  ResidualGpTrainOptions o;
  o.subsample = 10;
  o.max_evaluations = 60;
  const ResidualGpModel held = TrainResidualGp(*prior, "human_hitl.yaml", "pooled", runs, o, nullptr);
  EXPECT_EQ(held.params.ou_std_mps2, prior->ou.sigma_mps2);
  EXPECT_EQ(held.params.ou_theta_s, prior->ou.theta_s);
  EXPECT_EQ(held.params.white_std_mps2, o.online_white_std_mps2);
  EXPECT_GT(held.provenance.label_noise_std_mps2, 0.1);  // the logs' differentiation noise
  o.eta_from_prior = false;
  const ResidualGpModel learned = TrainResidualGp(*prior, "human_hitl.yaml", "pooled", runs, o, nullptr);
  EXPECT_NE(learned.params.ou_theta_s, prior->ou.theta_s);
  EXPECT_EQ(learned.provenance.label_noise_std_mps2, 0.0);
}

}  // namespace
}  // namespace mixsim
