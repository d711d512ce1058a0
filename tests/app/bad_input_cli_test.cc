// The classes of bad input of issue 12 as a user meets them through the executable:
// each gives its one-line message and exit code, and leaves nothing behind but what
// the guarantee says (docs/reliability.md).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/app/mixsim_process.h"

namespace {

namespace fs = std::filesystem;

using mixsim::testing::Mixsim;
using mixsim::testing::ReadFile;
using mixsim::testing::Result;

constexpr const char* kWorld = R"(dt_s: 0.1
duration_s: 5
platoon:
  avs: [{p0_m: 0, v0_mps: 10}, {p0_m: -15, v0_mps: 10}]
hv: {p0_m: -30, v0_mps: 10}
reference: {type: steps, initial_mps: 10}
controller: {name: acc}
)";

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = mixsim::testing::FreshTestDir("mixsim_bad_");
    world_ = (dir_ / "w.yaml").string();
    std::ofstream(world_) << kWorld;
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  // Everything in the test directory but the world.
  std::vector<std::string> Leftovers() const {
    std::vector<std::string> v;
    for (const auto& e : fs::directory_iterator(dir_)) {
      if (e.path().filename() != "w.yaml") v.push_back(e.path().filename().string());
    }
    std::sort(v.begin(), v.end());
    return v;
  }
  fs::path dir_;
  std::string world_;
};

TEST_F(BadInput, OutMustNameANewDirectory) {
  EXPECT_EQ(Mixsim("run " + world_ + " --out ''").out, "--out: expected a directory path, got ''\nRun with --help for more information.\n");
  std::ofstream(Path("afile")) << "x";
  const Result sub = Mixsim("run " + world_ + " --out " + Path("afile/sub"));
  EXPECT_EQ(sub.code, 2);
  EXPECT_EQ(sub.out, Path("afile/sub") + ": cannot create the output directory's parent " + Path("afile") +
                         "; expected a path in a writable directory, got 'Not a directory'\n");
  EXPECT_EQ(Leftovers(), std::vector<std::string>{"afile"});
}

// --force replaces a run directory, never a file or a directory mixsim did not write.
TEST_F(BadInput, ForceReplacesOnlyARunDirectory) {
  std::ofstream(Path("afile")) << "keep me";
  const Result file = Mixsim("run " + world_ + " --quiet --force --out " + Path("afile"));
  EXPECT_EQ(file.code, 2);
  EXPECT_EQ(file.out, Path("afile") + ": --force replaces only a directory; expected a mixsim run directory, got a file\n");
  EXPECT_EQ(ReadFile(Path("afile")), "keep me");
  fs::create_directories(Path("mine"));
  std::ofstream(Path("mine/notes.txt")) << "keep me";
  const Result other = Mixsim("run " + world_ + " --quiet --force --out " + Path("mine"));
  EXPECT_EQ(other.code, 2);
  EXPECT_EQ(other.out, Path("mine") + ": --force replaces only a mixsim run or comparison directory; expected one "
                                      "(with its manifest.json or comparison.json), got a directory without\n");
  EXPECT_TRUE(fs::exists(Path("mine/notes.txt")));
  ASSERT_EQ(Mixsim("run " + world_ + " --quiet --out " + Path("run")).code, 0);
  EXPECT_EQ(Mixsim("run " + world_ + " --quiet --force --out " + Path("run")).code, 0);
}

TEST_F(BadInput, VideoPathsAreCheckedBeforeTheRun) {
  const std::string run = "run " + world_ + " --quiet --out " + Path("o") + " --video ";
  EXPECT_EQ(Mixsim(run + "../x.mp4").out,
            "--video ../x.mp4: expected a path inside the run directory (or an absolute path), got one outside it\n");
  EXPECT_EQ(Mixsim(run + "x.avi").out, "--video x.avi: expected a file name ending in .mp4 (the clip is H.264 in MP4), got 'x.avi'\n");
  EXPECT_EQ(Mixsim(run + Path("missing/x.mp4")).out,
            "--video " + Path("missing/x.mp4") + ": expected a clip in an existing directory, got no directory " + Path("missing") + "\n");
  fs::create_directories(Path("d.mp4"));
  EXPECT_EQ(Mixsim(run + Path("d.mp4")).out, "--video " + Path("d.mp4") + ": expected a clip file, got a directory\n");
  EXPECT_EQ(Mixsim("run " + world_ + " --fps 10 --out " + Path("o")).out, "--fps requires --video\nRun with --help for more information.\n");
  EXPECT_EQ(Leftovers(), std::vector<std::string>{"d.mp4"});
}

TEST_F(BadInput, CompareBlamesTheControllersArgument) {
  const Result r = Mixsim("compare " + world_ + " --quiet --controllers acc,foo --out " + Path("c"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out.rfind("--controllers acc,foo: controller.name: controller plugin 'foo': ", 0), 0u) << r.out;
  EXPECT_EQ(Mixsim("compare " + world_ + " --quiet --controllers acc,../x --out " + Path("c")).out,
            "--controllers acc,../x: expected plugin names of lower-case letters, digits and _, got '../x'\n");
  EXPECT_EQ(Leftovers(), std::vector<std::string>{});
}

TEST_F(BadInput, ExtraParamsForAnUnknownControllerIsAnError) {
  std::ofstream(world_, std::ios::app) << "  extra_params: {nominal_mcp: {horizon_steps: 5}}\n";
  std::string text = ReadFile(world_);
  text.replace(text.find("controller: {name: acc}\n"), 24, "controller:\n  name: acc\n");
  std::ofstream(world_) << text;
  const Result r = Mixsim("run " + world_ + " --quiet --out " + Path("o"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, world_ + ":9:31: controller.extra_params.nominal_mcp: unknown controller; expected the name of a "
                            "controller plugin, got 'nominal_mcp' (no mixsim_controller_nominal_mcp.so on the plugin path)\n");
  EXPECT_EQ(Leftovers(), std::vector<std::string>{});
}

// A state gone non-finite or impossible stops the run: exit 3, the log up to then kept.
TEST_F(BadInput, AnInvalidStateStopsTheRunWithItsLog) {
  const Result r = Mixsim("run " + world_ + " --quiet --out " + Path("o") +
                          " --set on_collision=continue --set hv.limits=none"
                          " --set 'hv.driver={type: arx, c: [2, 0, 0, 0], b: [0, 0, 0, 0]}'");
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(r.out, "mixsim: hv: speed at t = 0.8 s: expected a finite speed within ±1000 m/s, got 2560 m/s; the run "
                   "stopped, its log up to then is in " + Path("o") + "/\n");
  const std::string traj = ReadFile(Path("o/trajectory.csv"));
  EXPECT_EQ(traj.substr(traj.rfind('\n', traj.size() - 2) + 1, 19), "0.7000000000000001,");
  EXPECT_NE(ReadFile(Path("o/metrics.json")).find("\"ended_by\": \"invalid_state\""), std::string::npos);
  EXPECT_TRUE(fs::exists(Path("o/manifest.json")));
  EXPECT_EQ(Leftovers(), std::vector<std::string>{"o"});
}

TEST_F(BadInput, PlotNeedsAManifestAndEveryColumn) {
  ASSERT_EQ(Mixsim("run " + world_ + " --quiet --out " + Path("o")).code, 0);
  fs::remove(Path("o/manifest.json"));
  EXPECT_EQ(Mixsim("plot " + Path("o")).out,
            Path("o/manifest.json") + ": expected the run's manifest.json (mixsim run writes it), got no such file\n");
  ASSERT_EQ(Mixsim("run " + world_ + " --quiet --out " + Path("p")).code, 0);
  std::string traj = ReadFile(Path("p/trajectory.csv"));
  traj.replace(traj.find("av1_a_mps2"), 10, "av1_b_mps2");
  std::ofstream(Path("p/trajectory.csv")) << traj;
  const Result r = Mixsim("plot " + Path("p"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, Path("p/trajectory.csv") + ":1:1: missing column 'av1_a_mps2'; expected every column the plots draw\n");
  std::ofstream(Path("p/trajectory.csv"), std::ios::binary) << std::string("\x7f" "ELF\x01\x02\0\0", 8);
  EXPECT_EQ(Mixsim("plot " + Path("p")).code, 2);
  EXPECT_FALSE(fs::exists(Path("p/plots")));
}

TEST_F(BadInput, RenderRejectsDisorderedTimesAndKeepsAnExistingClip) {
  ASSERT_EQ(Mixsim("run " + world_ + " --quiet --out " + Path("o")).code, 0);
  std::ofstream(Path("clip.mp4")) << "old";
  EXPECT_EQ(Mixsim("render " + Path("o") + " --video " + Path("clip.mp4")).out,
            "--video " + Path("clip.mp4") + ": clip exists; expected a new file, got an existing one (pass --force to replace it)\n");
  EXPECT_EQ(ReadFile(Path("clip.mp4")), "old");
  std::string traj = ReadFile(Path("o/trajectory.csv"));
  traj.replace(traj.find("\n0.1,"), 5, "\n0,");
  std::ofstream(Path("o/trajectory.csv")) << traj;
  const Result r = Mixsim("render " + Path("o") + " --video " + Path("new.mp4"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, Path("o/trajectory.csv") + ":3:1: t_s: expected a time after the previous row's (> 0), got 0\n");
  EXPECT_FALSE(fs::exists(Path("new.mp4")));
}

TEST_F(BadInput, EvaluateRejectsShortRunsAndADirectoryAsJson) {
  const std::string model = std::string(MIXSIM_SOURCE_DIR) + "/models/human_hitl.yaml";
  const std::string data = std::string(MIXSIM_SOURCE_DIR) + "/data/hitl/scenario1_driverYN.csv";
  const std::string text = ReadFile(data);
  size_t at = 0;
  for (int line = 0; line < 4; ++line) at = text.find('\n', at) + 1;
  std::ofstream(Path("short.csv")) << text.substr(0, at);
  EXPECT_EQ(Mixsim("evaluate --model " + model + " --runs " + Path("short.csv")).out,
            Path("short.csv") + ": expected a run of at least 20 rows (before any collision), got 3\n");
  fs::create_directories(Path("j"));
  EXPECT_EQ(Mixsim("evaluate --model " + model + " --runs " + data + " --json " + Path("j")).out,
            Path("j") + ": cannot write the evaluation file; expected a file path, got a directory\n");
  EXPECT_EQ(Leftovers(), (std::vector<std::string>{"j", "short.csv"}));
}

// SIGINT and SIGTERM remove the run's temporaries and exit 128 + the signal.
void ExpectInterruptCleansUp(const fs::path& dir, const std::string& world, int signal, int code) {
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string bin = std::string(MIXSIM_BIN_DIR) + "/mixsim", out = (dir / "o").string();
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, STDERR_FILENO);
    execl(bin.c_str(), bin.c_str(), "run", world.c_str(), "--quiet", "--out", out.c_str(), "--set", "duration_s=100000",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Until the run has started: its staging directory .o.tmp-* exists.
  const auto staged = [&] {
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().filename().string().rfind(".o.tmp-", 0) == 0) return true;
    }
    return false;
  };
  for (int i = 0; i < 500 && !staged(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, signal);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), code);
}

TEST_F(BadInput, InterruptsRemoveTheTemporaries) {
  for (const auto& [signal, code] : {std::pair{SIGINT, 130}, std::pair{SIGTERM, 143}}) {
    ExpectInterruptCleansUp(dir_, world_, signal, code);
    EXPECT_EQ(Leftovers(), std::vector<std::string>{}) << signal;
  }
  EXPECT_EQ(Mixsim("run " + world_ + " --quiet --out " + Path("o")).code, 0);
}

}  // namespace
