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
  m.provenance.fixed_keys = {"b_comf_mps2", "lag_s"};
  m.population.keys.push_back({"time_gap_s", std::log(1.07), 0.1 + 0.2, 0.216, 0.3, 3.0});
  m.population.keys.push_back({"s0_m", -1.0 / 3.0, 0.244, 0.731, 0.5, 10.0});
  m.population.fit.method = "empirical Bayes";
  m.population.fit.prior_sd_log_mode = 0.25;
  m.population.fit.mean_log_prior_sd = 1.0;
  m.population.fit.effective_samples = {{"RZ", 19.6}, {"ZH", 1.0 / 7.0}};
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
  EXPECT_EQ(back.provenance.fixed_keys, m.provenance.fixed_keys);
  ASSERT_EQ(back.population.keys.size(), 2u);
  EXPECT_EQ(back.population.keys[0].key, "time_gap_s");
  EXPECT_EQ(back.population.keys[0].mean_log, std::log(1.07));
  EXPECT_EQ(back.population.keys[0].sd_log, 0.1 + 0.2);
  EXPECT_EQ(back.population.keys[1].mean_log, -1.0 / 3.0);
  EXPECT_EQ(back.population.keys[1].max, 10.0);
  EXPECT_EQ(back.population.fit.effective_samples.at("ZH"), 1.0 / 7.0);
  EXPECT_EQ(back.population.fit.mean_log_prior_sd, 1.0);
  // No population: written as an empty map, read back as none.
  HumanModel none = m;
  none.population = IdmPopulation{};
  const std::string none_yaml = HumanModelToYaml(none);
  EXPECT_NE(none_yaml.find("\npopulation: {}\n"), std::string::npos);
  EXPECT_TRUE(HumanModelFromYaml(none_yaml, "m.yaml").population.keys.empty());
  EXPECT_EQ(ErrorOf(Replace(none_yaml, "population: {}", "population: {keys: {}, fit: {}}")),
            "m.yaml:12:20: population.keys: expected at least one IDM key, got none (write population: {} for no "
            "population)");
}

// A version 1 file (no population, no provenance.fixed_keys) is still read.
TEST(HumanModelFile, ReadsVersion1) {
  const std::string v2 = HumanModelToYaml(Example());
  std::string v1 = Replace(v2, "version: 2", "version: 1");
  const std::size_t from = v1.find("population:\n"), to = v1.find("stochastic:");
  v1.erase(from, to - from);
  v1 = Replace(v1, "  fixed_keys: [b_comf_mps2, lag_s]\n", "");
  const HumanModel m = HumanModelFromYaml(v1, "m.yaml");
  EXPECT_TRUE(m.population.keys.empty());
  EXPECT_TRUE(m.provenance.fixed_keys.empty());
  EXPECT_EQ(m.profiles.at("ZH").time_gap_s, 1.519);
  // Version 1 knows no population section.
  EXPECT_EQ(ErrorOf(Replace(v2, "version: 2", "version: 1")).substr(0, 37), "m.yaml:12:1: population: unknown key;");
  // Version 2 requires it.
  const std::size_t at = v2.find("population:\n"), end = v2.find("stochastic:");
  EXPECT_EQ(ErrorOf(std::string(v2).erase(at, end - at)),
            "m.yaml:5:1: population: missing key; expected the 'population' map");
}

TEST(HumanModelFile, ErrorsSayWhereAndWhat) {
  const std::string good = HumanModelToYaml(Example());
  EXPECT_EQ(ErrorOf(Replace(good, "format: mixsim-human-model", "format: mixsim-hv-model")),
            "m.yaml:5:9: format: expected 'mixsim-human-model', got 'mixsim-hv-model'");
  EXPECT_EQ(ErrorOf(Replace(good, "version: 2", "version: 3")),
            "m.yaml:6:10: version: expected 1 or 2, got 3 (this build reads mixsim-human-model versions 1 and 2)");
  EXPECT_EQ(ErrorOf(Replace(good, "lag_s: 0.064", "lag_s: -1")),
            "m.yaml:8:145: pooled.lag_s: expected a number > 0, got -1");
  EXPECT_EQ(ErrorOf(Replace(good, "  RZ: {v0_mps: 31.03, ", "  RZ: {v0_mps: 31.03, colour: red, ")),
            "m.yaml:10:23: profiles.RZ.colour: unknown key; expected one of v0_mps, time_gap_s, s0_m, "
            "a_max_mps2, b_comf_mps2, reaction_s, lag_s, departure_s, got 'colour'");
  EXPECT_EQ(ErrorOf(Replace(good, "  ZH: {v0_mps: 31.03, ", "  ZH: {")),
            "m.yaml:11:7: profiles.ZH.v0_mps: missing key; expected the desired speed in m/s");
  EXPECT_EQ(ErrorOf(Replace(good, "stochastic:", "stochastics:")),
            "m.yaml:17:1: stochastics: unknown key 'stochastics'; did you mean stochastic?");
  EXPECT_EQ(ErrorOf(Replace(good, "ou_theta_s: 4", "ou_theta_s: four")),
            "m.yaml:17:26: stochastic.ou_theta_s: expected a number > 0, got 'four'");
  // The population section.
  EXPECT_EQ(ErrorOf(Replace(good, "    s0_m: {mean_log", "    colour: {mean_log")),
            "m.yaml:15:5: population.keys.colour: unknown key; expected one of v0_mps, time_gap_s, s0_m, "
            "a_max_mps2, b_comf_mps2, reaction_s, lag_s, departure_s, got 'colour'");
  EXPECT_EQ(ErrorOf(Replace(good, "sd_log: 0.30000000000000004", "sd_log: -0.3")),
            "m.yaml:14:57: population.keys.time_gap_s.sd_log: expected a number >= 0, got -0.3");
  EXPECT_EQ(ErrorOf(Replace(good, "min: 0.5, max: 10}", "min: 0.5, max: 0.4}")),
            "m.yaml:15:93: population.keys.s0_m.max: expected a number > 0.5, got 0.4");
  EXPECT_EQ(ErrorOf(Replace(good, "min: 0.3, max: 3}", "min: 0, max: 3}")),
            "m.yaml:14:103: population.keys.time_gap_s.min: expected a number > 0, got 0");
  EXPECT_EQ(ErrorOf(Replace(good, ", mean_log_se: 0.216", "")),
            "m.yaml:14:17: population.keys.time_gap_s.mean_log_se: missing key; expected the standard error of "
            "mean_log");
  EXPECT_EQ(ErrorOf(Replace(good, "  fit: {method", "  fits: {method")),
            "m.yaml:16:3: population.fits: unknown key 'fits'; did you mean fit?");
  EXPECT_EQ(ErrorOf(Replace(good, "ZH: 0.14285714285714285}", "ZH: -1}")),
            "m.yaml:16:117: population.fit.effective_samples.ZH: expected a number >= 0, got -1");
  EXPECT_EQ(ErrorOf(Replace(good, "fixed_keys: [b_comf_mps2, lag_s]", "fixed_keys: [b_comf_mps2, colour]")),
            "m.yaml:24:29: provenance.fixed_keys[1]: expected an IDM key, got 'colour'");
  EXPECT_EQ(ErrorOf(Replace(good, "fixed_keys: [b_comf_mps2, lag_s]", "fixed_keys: b_comf_mps2")),
            "m.yaml:24:15: provenance.fixed_keys: expected a list of key names");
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
