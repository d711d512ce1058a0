// Golden runs: shipped worlds run to the end and compared, column by column, with the
// committed quantities in tests/sim/golden/ within the reproducibility contract's
// tolerances (common/reproducibility.h). They test the code, not the CPU: scripts/
// cpu_check.sh runs them again with the CPU's optional instruction paths switched off.
//
// Regenerate after a reviewed change of results (and say why in the commit):
//   MIXSIM_UPDATE_GOLDEN=1 build/release/bin/golden_test
// A golden trajectory keeps every `every`-th row and the last one, so it stays small.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "common/csv.h"
#include "common/reproducibility.h"
#include "common/run_files.h"
#include "common/text_file.h"
#include "sim/metric_list.h"
#include "sim/run_diff.h"
#include "sim/runner.h"
#include "sim/world_loader.h"

namespace mixsim {
namespace {

struct Golden {
  const char* name;   // tests/sim/golden/<name>.trajectory.csv and .metrics.json
  const char* world;  // relative to the source tree
  std::vector<std::string> overrides;
  int every;          // rows kept in the golden trajectory
};

std::string GoldenPath(const Golden& g, const std::string& what) {
  return std::string(MIXSIM_SOURCE_DIR) + "/tests/sim/golden/" + g.name + "." + what;
}

// The header, every `every`-th row and the last row of a CSV text.
std::string Decimate(const std::string& csv, int every) {
  std::vector<std::string> lines;
  for (std::size_t pos = 0; pos < csv.size();) {
    const std::size_t eol = csv.find('\n', pos);
    lines.push_back(csv.substr(pos, eol - pos + 1));
    pos = eol == std::string::npos ? csv.size() : eol + 1;
  }
  std::string out = lines.front();
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if ((i - 1) % every == 0 || i + 1 == lines.size()) out += lines[i];
  }
  return out;
}

void Write(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  ASSERT_TRUE(f.good()) << path;
}

void Check(const Golden& g) {
  const WorldSpec w = LoadWorld(std::string(MIXSIM_SOURCE_DIR) + "/" + g.world, g.overrides);
  const RunResult r = RunWorld(w, {MIXSIM_PLUGIN_DIR});
  const std::string& trajectory = r.files.at(run_files::kTrajectoryCsv);
  const std::string& metrics = r.files.at(run_files::kMetricsJson);
  if (std::getenv("MIXSIM_UPDATE_GOLDEN")) {
    Write(GoldenPath(g, "trajectory.csv"), Decimate(trajectory, g.every));
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(metrics);
    for (const std::string& k : WallClockMetricKeys()) j.erase(k);
    Write(GoldenPath(g, "metrics.json"), j.dump(2) + "\n");
    GTEST_SKIP() << "wrote " << GoldenPath(g, "*");
  }
  const std::string csv_path = GoldenPath(g, "trajectory.csv");
  const repro::Precision precision = PlantPrecision(w.plant.type);
  const auto d = repro::CompareCsv(CsvTable::Parse(trajectory, run_files::kTrajectoryCsv),
                                   CsvTable::Read(csv_path), /*all_rows=*/false, precision);
  EXPECT_FALSE(d.has_value()) << g.name << ": " << d.value_or("");
  const std::string json_path = GoldenPath(g, "metrics.json");
  const auto m = repro::CompareJson(metrics, run_files::kMetricsJson,
                                    ReadTextFile(json_path, "cannot read the file"), json_path,
                                    WallClockMetricKeys(), precision);
  EXPECT_FALSE(m.has_value()) << g.name << ": " << m.value_or("");
}

// The paper's set-up (ARX+GP human, exact GP, unlimited HV) under the nominal MPC, as it
// reproduces the paper's Tables II and III (docs/reproduction.md).
TEST(Golden, PaperEmergencyBraking) {
  Check({"paper_emergency_braking", "worlds/paper/emergency_braking.yaml", {}, 10});
}
TEST(Golden, PaperWltp) { Check({"paper_wltp", "worlds/paper/wltp.yaml", {}, 10}); }

// The shipped emergency braking under GP-MPC behind a sampled human (the IDM profile
// draw and its OU noise: the random streams).
TEST(Golden, EmergencyBrakingGpMpcSampledHuman) {
  Check({"emergency_braking_gp_mpc_sampled",
         "worlds/emergency_braking.yaml",
         {"controller.name=gp_mpc",
          "hv.driver={type: idm, model: ../models/human_hitl.yaml, profile: sample, mode: sample}", "seed=7"},
         10});
}

// The Bullet plant on the curved, hilly test track (drivetrains, tyres, steering).
TEST(Golden, TestTrackBullet) { Check({"test_track", "worlds/test_track.yaml", {}, 10}); }

}  // namespace
}  // namespace mixsim
