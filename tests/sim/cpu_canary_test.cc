// A deliberately CPU-dependent test, the self-test of scripts/cpu_check.sh: it pins the
// exact bytes of a closed-loop trajectory (the paper's ARX+GP world, through libm) and of
// an llvmpipe frame (the curved track's side view), as the pinned-hash tests this project
// once had did. The first run records them in $MIXSIM_CANARY_FILE; later runs must match
// them byte for byte. Natively it passes twice on any machine; run again under
// scripts/generic-cpu.sh it must fail, which is how cpu_check.sh knows its generic run
// executes other code and would catch a test that holds on one CPU only. Not in ctest.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "common/sha256.h"
#include "common/run_files.h"
#include "render/scene_renderer.h"
#include "sim/runner.h"
#include "sim/world_loader.h"
#include "tests/render/test_track.h"

namespace mixsim {
namespace {

std::map<std::string, std::string> Digests() {
  std::map<std::string, std::string> d;
  const WorldSpec w = LoadWorld(std::string(MIXSIM_SOURCE_DIR) + "/worlds/paper/emergency_braking.yaml", {});
  d["trajectory"] = Sha256Hex(RunWorld(w, {MIXSIM_PLUGIN_DIR}).files.at(run_files::kTrajectoryCsv));
  render::SceneRenderer r(320, 180, render::Camera::kSide);
  const std::vector<std::uint8_t> rgba = r.Render(render::FrameAt(render::CurvedTestRun(), 1.05));
  d["frame"] = Sha256Hex(std::string(rgba.begin(), rgba.end()));
  return d;
}

TEST(CpuCanary, SameBytesAsTheFirstRun) {
  const char* file = std::getenv("MIXSIM_CANARY_FILE");
  ASSERT_NE(file, nullptr) << "set MIXSIM_CANARY_FILE (scripts/cpu_check.sh does)";
  const std::map<std::string, std::string> now = Digests();
  std::ifstream in(file);
  if (!in) {
    std::ofstream out(file);
    for (const auto& [k, v] : now) out << k << " " << v << "\n";
    std::printf("recorded %s\n", file);
    return;
  }
  std::map<std::string, std::string> pinned;
  for (std::string k, v; in >> k >> v;) pinned[k] = v;
  for (const auto& [k, v] : now) EXPECT_EQ(v, pinned[k]) << k << " differs from the pinned bytes";
}

}  // namespace
}  // namespace mixsim
