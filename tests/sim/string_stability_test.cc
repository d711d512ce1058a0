// The cooperative platoon of worlds/cacc_platoon.yaml in closed loop: six AVs under Ploeg's
// CACC (h = 0.7 s) with 0.15 s of V2V delay pass the leader's speed dip back damped (every
// AV pair's speed amplification <= 1, docs/worlds.md "String stability"); the radar-only
// ACC with a 0.3 s time gap amplifies it, and so does the CACC without its feedforward.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "sim/runner.h"
#include "sim/world_loader.h"

namespace mixsim {
namespace {

const std::vector<std::string> kPlugins = {MIXSIM_PLUGIN_DIR};

struct Amplification {
  double l2 = 0.0, linf = 0.0;  // the largest over the AV-AV pairs
};

Amplification OfAvPairs(const std::vector<std::string>& sets) {
  const WorldSpec w = LoadWorld(std::string(MIXSIM_SOURCE_DIR) + "/worlds/cacc_platoon.yaml", sets);
  const RunResult r = RunWorld(w, kPlugins);
  EXPECT_EQ(r.metrics.collisions, 0);
  const std::vector<double>& l2 = r.metrics.speed_amplification_l2;
  const std::vector<double>& linf = r.metrics.speed_amplification_linf;
  EXPECT_EQ(l2.size(), 6u);  // av1_av2 .. av5_av6, av6_hv
  const auto av = static_cast<std::ptrdiff_t>(w.NumAvs() - 1);
  return {*std::max_element(l2.begin(), l2.begin() + av), *std::max_element(linf.begin(), linf.begin() + av)};
}

TEST(StringStability, PloegCaccWithDelayDampsTheLeadersDisturbance) {
  const Amplification a = OfAvPairs({});
  EXPECT_LE(a.l2, 1.0);
  EXPECT_LE(a.linf, 1.0);
}

TEST(StringStability, ShortGapAccAndCaccWithoutFeedforwardAmplifyIt) {
  const Amplification acc = OfAvPairs({"controller.name=acc"});
  EXPECT_GT(acc.l2, 1.05);
  EXPECT_GT(acc.linf, 1.05);
  // V2V data never fresh enough to use: Ploeg's law without u_{i-1}.
  const Amplification blind = OfAvPairs({"controller.params.max_age_s=0.01"});
  EXPECT_GT(blind.l2, 1.05);
}

TEST(StringStability, PacketLossIsSeededAndLeavesTheStringStable) {
  const Amplification lossy = OfAvPairs({"v2v.loss=0.3"});
  EXPECT_LE(lossy.l2, 1.0);
  const WorldSpec w = LoadWorld(std::string(MIXSIM_SOURCE_DIR) + "/worlds/cacc_platoon.yaml", {"v2v.loss=0.3"});
  const RunResult a = RunWorld(w, kPlugins), b = RunWorld(w, kPlugins);
  EXPECT_EQ(a.files.at("trajectory.csv"), b.files.at("trajectory.csv"));
  const WorldSpec other = LoadWorld(std::string(MIXSIM_SOURCE_DIR) + "/worlds/cacc_platoon.yaml",
                                    {"v2v.loss=0.3", "seed=2"});
  EXPECT_NE(RunWorld(other, kPlugins).files.at("trajectory.csv"), a.files.at("trajectory.csv"));
}

}  // namespace
}  // namespace mixsim
