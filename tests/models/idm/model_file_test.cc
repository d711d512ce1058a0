#include "models/idm/model_file.h"

#include <gtest/gtest.h>

#include <string>

#include "common/error.h"

namespace mixsim {
namespace {

HumanModel Example() {
  HumanModel m;
  m.pooled = IdmParams{31.03, 1.0 / 3.0, 0.1 + 0.2, 3.957, 8.0, 0.743, 0.064, 1.007};
  m.profiles["RZ"] = IdmParams{31.03, 0.773, 0.458, 3.634, 8.0, 0.743, 0.064, 1.007};
  m.profiles["ZH"] = IdmParams{31.03, 1.519, 0.0, 4.0, 8.0, 0.743, 0.064, 1.007};
  m.ou = OuParams{4.0, 1.4250000000000003};
  m.provenance.runs.push_back({"scenario2_driverRZ.csv", "RZ", 1795, 1795, false});
  m.provenance.algorithm = "NLopt GN_CRS2_LM then LN_BOBYQA";
  m.provenance.loss = "closed loop";
  m.provenance.pooled_loss = 1.0461700000000001;
  m.provenance.profile_keys = {"time_gap_s", "s0_m", "a_max_mps2"};
  m.provenance.train_coverage_2sigma = 0.941;
  return m;
}

std::string ErrorOf(const std::string& yaml) {
  try {
    HumanModelFromYaml(yaml, "m.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

TEST(HumanModelFile, RoundTripsBitForBit) {
  const HumanModel m = Example();
  const std::string yaml = HumanModelToYaml(m);
  const HumanModel back = HumanModelFromYaml(yaml, "m.yaml");
  EXPECT_EQ(HumanModelToYaml(back), yaml);
  EXPECT_EQ(back.pooled.time_gap_s, 1.0 / 3.0);
  EXPECT_EQ(back.pooled.s0_m, 0.1 + 0.2);
  EXPECT_EQ(back.ou.sigma_mps2, 1.4250000000000003);
  EXPECT_EQ(back.profiles.size(), 2u);
  EXPECT_EQ(back.profiles.at("ZH").time_gap_s, 1.519);
  EXPECT_EQ(back.provenance.runs.at(0).driver, "RZ");
  EXPECT_EQ(back.provenance.profile_keys, m.provenance.profile_keys);
  EXPECT_EQ(back.limits.a_min_mps2, -8.0);
}

TEST(HumanModelFile, ErrorsSayWhereAndWhat) {
  const std::string good = HumanModelToYaml(Example());
  EXPECT_EQ(ErrorOf(Replace(good, "format: mixsim-human-model", "format: mixsim-hv-model")),
            "m.yaml:5:9: format: expected 'mixsim-human-model', got 'mixsim-hv-model'");
  EXPECT_EQ(ErrorOf(Replace(good, "version: 1", "version: 2")),
            "m.yaml:6:10: version: expected 1, got 2 (this build reads mixsim-human-model version 1)");
  EXPECT_EQ(ErrorOf(Replace(good, "lag_s: 0.064", "lag_s: -1")),
            "m.yaml:8:145: pooled.lag_s: expected a number > 0, got -1");
  EXPECT_EQ(ErrorOf(Replace(good, "  RZ: {v0_mps: 31.03, ", "  RZ: {v0_mps: 31.03, colour: red, ")),
            "m.yaml:10:23: profiles.RZ.colour: unknown key; expected one of v0_mps, time_gap_s, s0_m, "
            "a_max_mps2, b_comf_mps2, reaction_s, lag_s, departure_s, got 'colour'");
  EXPECT_EQ(ErrorOf(Replace(good, "  ZH: {v0_mps: 31.03, ", "  ZH: {")),
            "m.yaml:11:7: profiles.ZH.v0_mps: missing key; expected the desired speed in m/s");
  EXPECT_EQ(ErrorOf(Replace(good, "stochastic:", "stochastics:")),
            "m.yaml:12:1: stochastics: unknown key 'stochastics'; did you mean stochastic?");
  EXPECT_EQ(ErrorOf(Replace(good, "ou_theta_s: 4", "ou_theta_s: four")),
            "m.yaml:12:26: stochastic.ou_theta_s: expected a number > 0, got 'four'");
  // A profile without a name (the human_model fuzzer's finding: YAML::InvalidNode escaped).
  EXPECT_EQ(ErrorOf(Replace(good, "  ZH: {", "  : {")), "m.yaml:11:3: profiles: expected a key name, got nothing");
}

TEST(HumanModelFile, NamesTheDriverOfARun) {
  EXPECT_EQ(DriverOfRunName("data/hitl/scenario2_driverRZ.csv"), "RZ");
  EXPECT_EQ(DriverOfRunName("scenario1_driverYN"), "YN");
  EXPECT_EQ(DriverOfRunName("my_log.csv"), "");
}

}  // namespace
}  // namespace mixsim
