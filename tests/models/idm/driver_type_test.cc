#include "models/idm/driver_type.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <set>
#include <string>

#include "tests/models/driver_spec_yaml.h"
#include "models/closed_loop.h"

namespace mixsim {
namespace {

DriverSpec Read(const std::string& yaml) { return test_support::ReadDriverYaml(yaml); }
std::string ErrorOf(const std::string& yaml) { return test_support::DriverYamlError(yaml); }

TEST(IdmDriverType, ReadsInlineParameters) {
  const DriverSpec d = Read("{type: idm, v0_mps: 30, time_gap_s: 1.5, s0_m: 2, reaction_s: 0.5, mode: sample}");
  const auto& c = dynamic_cast<const IdmDriverConfig&>(*d.config);
  EXPECT_EQ(c.options.params.v0_mps, 30.0);
  EXPECT_EQ(c.options.params.time_gap_s, 1.5);
  EXPECT_EQ(c.options.params.lag_s, IdmParams{}.lag_s);  // a default
  EXPECT_TRUE(c.options.sample);
  EXPECT_EQ(c.options.limits.a_min_mps2, -8.0);
}

TEST(IdmDriverType, ReadsTheShippedModelFileAndItsProfiles) {
  const DriverSpec d = Read("{type: idm, model: ../models/human_hitl.yaml, profile: ZH}");
  const auto& c = dynamic_cast<const IdmDriverConfig&>(*d.config);
  EXPECT_EQ(c.options.params.time_gap_s, c.model->profiles.at("ZH").time_gap_s);
  EXPECT_FALSE(c.options.sample);
  EXPECT_EQ(ErrorOf("{type: idm, model: ../models/human_hitl.yaml, profile: XX}"),
            "w.yaml:1:56: hv.driver.profile: expected pooled, sample, RZ, YN or ZH, got 'XX'");
  EXPECT_EQ(ErrorOf("{type: idm, time_gap: 1}").substr(0, 57),
            "w.yaml:1:13: hv.driver.time_gap: unknown key; expected on");
  EXPECT_EQ(ErrorOf("{type: idm, lag_s: 0}"), "w.yaml:1:20: hv.driver.lag_s: expected a number > 0, got 0");
}

// `profile: sample` draws a continuous human per seed (models/idm/population_test.cc
// checks the distribution), the same for the same seed.
TEST(IdmDriverType, SampleProfileDrawsAHumanPerSeedDeterministically) {
  const DriverSpec d = Read("{type: idm, model: ../models/human_hitl.yaml, profile: sample, mode: sample}");
  const auto& c = dynamic_cast<const IdmDriverConfig&>(*d.config);
  std::set<double> drawn;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const IdmDriverOptions a = IdmOptionsFor(c, seed), b = IdmOptionsFor(c, seed);
    EXPECT_EQ(a.params.time_gap_s, b.params.time_gap_s);
    EXPECT_EQ(a.params.s0_m, b.params.s0_m);
    EXPECT_EQ(a.params.v0_mps, c.model->pooled.v0_mps);  // a key that does not vary
    drawn.insert(a.params.time_gap_s);
  }
  EXPECT_EQ(drawn.size(), 30u);
}

// A file without a population (version 1) still gives its pooled and driver profiles,
// but not `sample`.
TEST(IdmDriverType, SampleNeedsAPopulation) {
  HumanModel m = ReadHumanModel(std::string(MIXSIM_SOURCE_DIR) + "/models/human_hitl.yaml");
  m.population = IdmPopulation{};
  m.provenance.fixed_keys.clear();
  std::string v1 = HumanModelToYaml(m);
  v1.replace(v1.find("version: 2"), 10, "version: 1");
  v1.erase(v1.find("population: {}\n"), 15);
  v1.erase(v1.find("  fixed_keys: []\n"), 17);
  const std::string path = ::testing::TempDir() + "/human_v1.yaml";
  std::ofstream(path) << v1;
  const DriverSpec d = Read("{type: idm, model: " + path + ", profile: ZH}");
  EXPECT_EQ(dynamic_cast<const IdmDriverConfig&>(*d.config).options.params.time_gap_s, m.profiles.at("ZH").time_gap_s);
  EXPECT_EQ(ErrorOf("{type: idm, model: " + path + ", profile: sample}"),
            "w.yaml:1:" + std::to_string(31 + path.size()) +
                ": hv.driver.profile: the model file has no population of drivers to sample from; retrain it with "
                "mixsim train (format version 2), or use pooled or a driver's profile");
}

// Every sampled human (100 seeds, profile and OU drawn) stays within the vehicle's limits
// on a bundled run and never reverses.
TEST(IdmDriverType, SampledHumansStayWithinTheVehicleLimits) {
  const DriverSpec d = Read("{type: idm, model: ../models/human_hitl.yaml, profile: sample, mode: sample}");
  const HitlRun run = LoadHitlRun(std::string(MIXSIM_SOURCE_DIR) + "/data/hitl/scenario1_driverYN.csv");
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const auto driver = MakeDriver(d, seed);
    const ClosedLoopTrajectory tr = RolloutOnRun(*driver, run);
    for (std::size_t k = 0; k < tr.a_mps2.size(); ++k) {
      // a = (v_{k+1} - v_k) / dt_k: the limit within the rounding of that difference.
      ASSERT_GE(tr.a_mps2[k], -8.0 - 1e-9) << seed << " " << k;
      ASSERT_LE(tr.a_mps2[k], 4.0 + 1e-9) << seed << " " << k;
      ASSERT_GE(tr.v_mps[k], 0.0);
    }
  }
}

}  // namespace
}  // namespace mixsim
