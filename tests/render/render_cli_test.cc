// The rendering commands as a user runs them, and the rule that rendering never
// changes a logged number.
#include <gtest/gtest.h>

#include "tests/app/mixsim_process.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "render/png_image.h"

namespace {

namespace fs = std::filesystem;

using mixsim::testing::Mixsim;
using mixsim::testing::Result;

const auto& Read = mixsim::testing::ReadFile;

constexpr const char* kAccWorld = R"(dt_s: 0.1
duration_s: 3
platoon:
  avs: [{p0_m: 0, v0_mps: 10}, {p0_m: -15, v0_mps: 10}]
hv: {p0_m: -30, v0_mps: 10}
reference: {type: steps, initial_mps: 10}
controller: {name: acc}
)";

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = mixsim::testing::FreshTestDir("mixsim_render_cli_");
    world_ = (dir_ / "w.yaml").string();
    std::ofstream(world_) << kAccWorld;
  }
  fs::path dir_;
  std::string world_;
};

TEST_F(RenderCli, VideoDoesNotChangeTheLogs) {
  ASSERT_EQ(Mixsim("run " + world_ + " --quiet --out " + (dir_ / "plain").string()).code, 0);
  const Result r = Mixsim("run " + world_ + " --quiet --out " + (dir_ / "video").string() +
                          " --video clip.mp4 --fps 10 --size 160x96");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(Read(dir_ / "video" / "trajectory.csv"), Read(dir_ / "plain" / "trajectory.csv"));
  EXPECT_FALSE(Read(dir_ / "plain" / "trajectory.csv").empty());
  EXPECT_GT(fs::file_size(dir_ / "video" / "clip.mp4"), 0u);
  EXPECT_FALSE(fs::exists(dir_ / "plain" / "clip.mp4"));
  // The clip, rendered after the run, is in the manifest with the rest.
  const std::string manifest = Read(dir_ / "video" / "manifest.json");
  EXPECT_NE(manifest.find("\"name\": \"clip.mp4\""), std::string::npos) << manifest;
  EXPECT_EQ(Read(dir_ / "plain" / "manifest.json").find("clip.mp4"), std::string::npos);
}

TEST_F(RenderCli, RenderAndPlotAnExistingRun) {
  const std::string run = (dir_ / "run").string();
  ASSERT_EQ(Mixsim("run " + world_ + " --quiet --out " + run).code, 0);
  const std::string before = Read(dir_ / "run" / "trajectory.csv");
  const Result r = Mixsim("render " + run + " --video " + (dir_ / "side.mp4").string() +
                          " --camera side --size 160x96 --fps 10");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("31 frames (3.1 s at 10 fps)"), std::string::npos) << r.out;
  const Result p = Mixsim("plot " + run);
  ASSERT_EQ(p.code, 0) << p.out;
  EXPECT_EQ(mixsim::render::PngSize((dir_ / "run" / "plots" / "gaps.png").string()), std::make_pair(1000, 560));
  EXPECT_EQ(Read(dir_ / "run" / "trajectory.csv"), before);
}

TEST_F(RenderCli, RenderFollowsATrackAndRejectsABadOne) {
  const std::string run = (dir_ / "run").string();
  ASSERT_EQ(Mixsim("run " + world_ + " --quiet --out " + run).code, 0);
  std::string track = "s_m,x_m,y_m,z_m,heading_rad,half_width_m\n";
  for (int s = -100; s <= 200; ++s) {  // a gentle left bend from s = 0
    const double a = s > 0 ? s / 200.0 : 0.0;
    track += std::to_string(s) + "," + std::to_string(s > 0 ? 200 * std::sin(a) : s) + "," +
             std::to_string(s > 0 ? 200 * (1 - std::cos(a)) : 0.0) + ",0.0," + std::to_string(a) + ",3.75\n";
  }
  std::ofstream(dir_ / "run" / "track.csv") << track;
  const Result r = Mixsim("render " + run + " --video " + (dir_ / "chase.mp4").string() + " --size 160x96 --fps 10");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_GT(fs::file_size(dir_ / "chase.mp4"), 0u);

  std::ofstream(dir_ / "run" / "track.csv") << "s_m,x_m,y_m,z_m,heading_rad,half_width_m\n0,0,0,0,0,3.75\n1,1,0,0\n";
  const Result bad = Mixsim("render " + run + " --video " + (dir_ / "bad.mp4").string() + " --size 160x96");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.out, (dir_ / "run" / "track.csv").string() + ":3:8: expected 6 fields, got 4\n");
  EXPECT_FALSE(fs::exists(dir_ / "bad.mp4"));
}

TEST_F(RenderCli, BadCameraIsAUsageError) {
  const Result r = Mixsim("render " + dir_.string() + " --video x.mp4 --camera top");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--camera"), std::string::npos) << r.out;
}

TEST_F(RenderCli, NotARunDirectoryIsBadInput) {
  const std::string d = (dir_ / "empty").string();
  fs::create_directories(d);
  Result r = Mixsim("render " + d + " --video " + (dir_ / "x.mp4").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, d + ": not a run directory (no trajectory.csv)\n");
  EXPECT_FALSE(fs::exists(dir_ / "x.mp4"));
  r = Mixsim("plot " + d);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, d + ": expected a run directory (trajectory.csv) or a compare directory (comparison.json and "
                       "its runs), got neither\n");
}

TEST_F(RenderCli, CompareWritesASelfContainedReport) {
  const std::string out = (dir_ / "cmp").string();
  const Result r = Mixsim("compare " + world_ + " --quiet --controllers acc --out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string html = Read(dir_ / "cmp" / "report.html");
  EXPECT_NE(html.find("<table>"), std::string::npos);
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
  EXPECT_EQ(html.find("src=\"plots/"), std::string::npos);  // nothing outside the page
  EXPECT_TRUE(fs::exists(dir_ / "cmp" / "plots" / "speeds.png"));
  // Each controller's run is a run directory like `mixsim run`'s, manifest included.
  const std::string manifest = Read(dir_ / "cmp" / "acc" / "manifest.json");
  EXPECT_NE(manifest.find("\"name\": \"trajectory.csv\""), std::string::npos) << manifest;
  EXPECT_EQ(Read(dir_ / "cmp" / "acc" / "trajectory.csv"), [&] {
    EXPECT_EQ(Mixsim("run " + world_ + " --quiet --out " + (dir_ / "run").string()).code, 0);
    return Read(dir_ / "run" / "trajectory.csv");
  }());
}

TEST_F(RenderCli, MalformedRunFilesAreBadInputWithTheirPosition) {
  const std::string run = (dir_ / "run").string();
  ASSERT_EQ(Mixsim("run " + world_ + " --quiet --out " + run).code, 0);
  std::string traj = Read(dir_ / "run" / "trajectory.csv");
  const size_t row2 = traj.find('\n') + 1;
  traj.replace(row2, traj.find(',', row2) - row2, "");  // t_s of the first row left empty
  std::ofstream(dir_ / "run" / "trajectory.csv") << traj;
  const Result r = Mixsim("render " + run + " --video " + (dir_ / "x.mp4").string() + " --size 160x96");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, run + "/trajectory.csv:2:1: t_s: expected a finite number, got ''\n");
  EXPECT_FALSE(fs::exists(dir_ / "x.mp4"));
}

}  // namespace
