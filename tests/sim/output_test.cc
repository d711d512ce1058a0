#include "sim/output.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/csv.h"
#include "common/sha256.h"
#include "sim/runner.h"
#include "sim/world_loader.h"

namespace mixsim {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kPlugins = {MIXSIM_PLUGIN_DIR};

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

WorldSpec World(const std::string& text, const std::vector<std::string>& sets = {}) {
  const fs::path p = fs::path(::testing::TempDir()) / "output_test_world.yaml";
  std::ofstream(p) << text;
  return LoadWorld(p.string(), sets);
}

// Everyone slows from 0.5 m/s towards a standstill.
constexpr const char* kStopWorld = R"(dt_s: 0.1
duration_s: 2
platoon:
  avs: [{p0_m: 0, v0_mps: 0.5}, {p0_m: -15, v0_mps: 0.5}]
hv: {p0_m: -30, v0_mps: 0.5, driver: {type: arx}}
reference: {type: steps, initial_mps: 0}
controller: {name: acc}
)";

// Row k: positions and speeds at t_k; a_mps2 = (v_{k+1} - v_k) / dt, a_cmd_mps2 the
// command over the same interval; both empty on the final row (docs/worlds.md).
void ExpectTheColumnRule(const WorldSpec& w) {
  const RunResult r = RunWorld(w, kPlugins);
  const CsvTable t = CsvTable::Parse(r.files.at("trajectory.csv"), "trajectory.csv");
  ASSERT_EQ(t.num_rows(), static_cast<size_t>(w.Steps()) + 1);
  const size_t last = t.num_rows() - 1;
  for (const std::string veh : {"av1", "av2", "hv"}) {
    const int v = t.Require(veh + "_v_mps", ""), a = t.Require(veh + "_a_mps2", ""),
              cmd = t.Require(veh + "_a_cmd_mps2", "");
    for (size_t k = 0; k < last; ++k) {
      const double realised = (t.Number(k + 1, v) - t.Number(k, v)) / w.dt_s;
      EXPECT_NEAR(t.Number(k, a), realised, 1e-9) << veh << " row " << k;
      t.Number(k, cmd);  // present on every row but the last
    }
    EXPECT_EQ(t.Text(last, a), "") << veh;
    EXPECT_EQ(t.Text(last, cmd), "") << veh;
  }
}

TEST(TrajectoryLogger, AccelerationsAreRealisedOverTheRowsInterval) {
  ExpectTheColumnRule(World(kStopWorld));
}

TEST(TrajectoryLogger, AccelerationsAreRealisedOnThePhysicsPlantToo) {
  WorldSpec w = World(kStopWorld, {"plant.type=bullet"});
  ExpectTheColumnRule(w);
  const RunResult r = RunWorld(w, kPlugins);
  const CsvTable t = CsvTable::Parse(r.files.at("trajectory.csv"), "trajectory.csv");
  EXPECT_GE(t.Find("av1_throttle"), 0);
  EXPECT_LT(t.Find("av1_a_achieved_mps2"), 0);  // the old column for the previous period is gone
}

TEST(MetricsJson, FiniteNumbersRoundTripAndNonFiniteAreNull) {
  const WorldSpec w = World(kStopWorld);
  RunMetrics m = RunWorld(w, kPlugins).metrics;
  m.wall_time_s = 0.1 + 0.2;
  m.min_gap_av_av_m = std::numeric_limits<double>::infinity();
  const nlohmann::json j = nlohmann::json::parse(MetricsJson(w, m));
  EXPECT_EQ(j.at("wall_time_s").get<double>(), 0.1 + 0.2);
  EXPECT_EQ(j.at("distance_m").at("av2").get<double>(), m.distance_m[1]);
  EXPECT_TRUE(j.at("min_gap_av_av_m").is_null());
  EXPECT_EQ(j.at("collisions").dump(), "0");  // a count is an integer
  EXPECT_EQ(j.at("controller_time_s").at("p99").get<double>(), m.controller_time.p99_s);
  EXPECT_FALSE(j.contains("max_lateral_m"));  // physics plants only
}

class OutputDirectoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(::testing::TempDir()) /
            ("output_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  fs::path root_;
};

TEST_F(OutputDirectoryTest, ManifestListsExactlyTheDirectorysFilesWithTheirHashes) {
  const WorldSpec w = World(kStopWorld);
  const RunResult r = RunWorld(w, kPlugins);
  const fs::path dir = root_ / "run";
  {
    OutputDirectory out(dir.string(), false);
    for (const auto& [name, content] : r.files) out.Write(name, content);
    // A file written into the staging directory by someone else (as the clip is).
    std::ofstream(fs::path(out.staging_dir()) / "clip.mp4", std::ios::binary) << "not really a video";
    out.Write("sub/extra.txt", "x");
    out.SetManifest(r.manifest);
    out.Commit();
  }
  const run_files::Manifest m = run_files::ParseManifest(Read(dir / "manifest.json"));
  std::vector<std::string> on_disk;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) on_disk.push_back(e.path().lexically_relative(dir).generic_string());
  }
  std::sort(on_disk.begin(), on_disk.end());
  on_disk.erase(std::find(on_disk.begin(), on_disk.end(), "manifest.json"));
  std::vector<std::string> listed;
  for (const run_files::ManifestFile& f : m.files) {
    listed.push_back(f.name);
    const std::string content = Read(dir / f.name);
    EXPECT_EQ(f.sha256, Sha256Hex(content)) << f.name;
    EXPECT_EQ(f.bytes, content.size()) << f.name;
  }
  EXPECT_EQ(listed, on_disk);
  EXPECT_EQ(listed, (std::vector<std::string>{"clip.mp4", "metrics.json", "sub/extra.txt", "timing.csv",
                                              "trajectory.csv"}));
  EXPECT_EQ(m.controller_name, "acc");
  EXPECT_EQ(m.delta_m, w.delta_m);
}

TEST_F(OutputDirectoryTest, UncommittedLeavesNothing) {
  {
    OutputDirectory out((root_ / "run").string(), false);
    out.Write("a.txt", "a");
  }
  EXPECT_TRUE(fs::is_empty(root_));
}

}  // namespace
}  // namespace mixsim
