#include "models/gap_learned/driver_type.h"

#include <gtest/gtest.h>

#include <string>

#include "models/closed_loop.h"
#include "models/gap_learned/gap_learned_driver.h"
#include "tests/models/driver_spec_yaml.h"

namespace mixsim {
namespace {

DriverSpec Read(const std::string& yaml) { return test_support::ReadDriverYaml(yaml); }
std::string ErrorOf(const std::string& yaml) { return test_support::DriverYamlError(yaml); }

TEST(GapLearnedDriverType, ReadsTheShippedModelFileAndItsProfiles) {
  const DriverSpec d = Read("{type: gap_learned, model: ../models/human_hitl_gap_learned.yaml, profile: ZH}");
  const auto& c = dynamic_cast<const GapLearnedDriverConfig&>(*d.config);
  EXPECT_EQ(c.nominal.options.params.time_gap_s, c.model->nominal.profiles.at("ZH").time_gap_s);
  const auto driver = MakeDriver(d, 1);
  const auto& g = dynamic_cast<const GapLearnedDriver&>(*driver);
  EXPECT_EQ(g.correction().weights_mps2(), c.model->correction.weights_mps2());
  EXPECT_EQ(ErrorOf("{type: gap_learned}"),
            "w.yaml:1:1: hv.driver.model: missing key; expected a gap_learned model file (mixsim train --type "
            "gap_learned)");
  EXPECT_EQ(ErrorOf("{type: gap_learned, model: ../models/human_hitl_gap_learned.yaml, profile: XX}"),
            "w.yaml:1:76: hv.driver.profile: expected pooled, sample, RZ, YN or ZH, got 'XX'");
}

// Every sampled human (100 seeds, profile and OU drawn) stays within the vehicle's limits.
TEST(GapLearnedDriverType, SampledHumansStayWithinTheVehicleLimits) {
  const DriverSpec d =
      Read("{type: gap_learned, model: ../models/human_hitl_gap_learned.yaml, profile: sample, mode: sample}");
  const HitlRun run = LoadHitlRun(std::string(MIXSIM_SOURCE_DIR) + "/data/hitl/scenario1_driverYN.csv");
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const ClosedLoopTrajectory tr = RolloutOnRun(*MakeDriver(d, seed), run);
    for (std::size_t k = 0; k < tr.a_mps2.size(); ++k) {
      ASSERT_GE(tr.a_mps2[k], -8.0 - 1e-9) << seed << " " << k;
      ASSERT_LE(tr.a_mps2[k], 4.0 + 1e-9) << seed << " " << k;
      ASSERT_GE(tr.v_mps[k], 0.0);
    }
  }
}

}  // namespace
}  // namespace mixsim
