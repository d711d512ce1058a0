// The sweep file reader and its expansion into runs (app/sweep/sweep_spec.h).
#include "app/sweep/sweep_spec.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace mixsim::sweep {
namespace {

namespace fs = std::filesystem;

// A directory with a world file `w.yaml` (its content is not read by ParseSweep).
class SweepSpecTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("sweep_spec_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
    std::ofstream(dir_ / "w.yaml") << "name: w\n";
    std::ofstream(dir_ / "v.yaml") << "name: v\n";
  }
  SweepSpec Parse(const std::string& text) { return ParseSweep(text, "s.yaml", dir_.string()); }
  std::string Error(const std::string& text) {
    try {
      Parse(text);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

TEST_F(SweepSpecTest, CrossesAxesZipsGroupsAndPutsSeedsInnermost) {
  const SweepSpec s = Parse(
      "world: w.yaml\n"
      "set: {duration_s: 5}\n"
      "axes:\n"
      "  - {key: a, values: [1, 2]}\n"
      "  - zip:\n"
      "      - {key: b, values: [x, y]}\n"
      "      - {key: c, range: {from: 0.1, to: 0.2, step: 0.1}}\n"
      "seeds: [7, 9]\n");
  const std::vector<PlannedRun> runs = ExpandSweep(s);
  ASSERT_EQ(runs.size(), 8u);  // 2 (a) x 2 (b, c zipped) x 2 seeds
  EXPECT_EQ(PlanAxes(s), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(runs[0].overrides, (std::vector<std::string>{"duration_s=5", "a=1", "b=x", "c=0.1", "seed=7"}));
  EXPECT_EQ(runs[1].overrides, (std::vector<std::string>{"duration_s=5", "a=1", "b=x", "c=0.1", "seed=9"}));
  EXPECT_EQ(runs[2].overrides, (std::vector<std::string>{"duration_s=5", "a=1", "b=y", "c=0.2", "seed=7"}));
  EXPECT_EQ(runs[7].overrides, (std::vector<std::string>{"duration_s=5", "a=2", "b=y", "c=0.2", "seed=9"}));
  EXPECT_EQ(runs[7].axis_values, (std::vector<std::string>{"2", "y", "0.2"}));
  for (size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].index, static_cast<int>(i));
  EXPECT_EQ(runs[0].label, "world");  // no controllers: the world's own
  EXPECT_EQ(runs[0].controller, "");
}

TEST_F(SweepSpecTest, ControllersCarryTheirOwnSetsAndAxes) {
  const SweepSpec s = Parse(
      "worlds: [w.yaml, v.yaml]\n"
      "seeds: {count: 2, first: 5}\n"
      "controllers:\n"
      "  - nominal_mpc\n"
      "  - name: gp_mpc\n"
      "    set: {controller.params.horizon_steps: 10}\n"
      "    axes: [{key: controller.extra_params.gp_mpc.p_def, values: [0.9, 0.99]}]\n");
  const std::vector<PlannedRun> runs = ExpandSweep(s);
  ASSERT_EQ(runs.size(), 12u);  // 2 worlds x (1 + 2) variants x 2 seeds
  EXPECT_EQ(PlanAxes(s), (std::vector<std::string>{"world", "controller.extra_params.gp_mpc.p_def"}));
  EXPECT_EQ(runs[0].label, "nominal_mpc");
  EXPECT_EQ(runs[0].overrides, (std::vector<std::string>{"seed=5"}));
  EXPECT_EQ(runs[0].axis_values, (std::vector<std::string>{"w", ""}));
  EXPECT_EQ(runs[2].controller, "gp_mpc");
  EXPECT_EQ(runs[2].overrides, (std::vector<std::string>{"controller.params.horizon_steps=10",
                                                         "controller.extra_params.gp_mpc.p_def=0.9", "seed=5"}));
  EXPECT_EQ(runs[6].world, (dir_ / "v.yaml").string());
  EXPECT_EQ(runs[6].axis_values, (std::vector<std::string>{"v", ""}));
}

TEST_F(SweepSpecTest, RangesByCount) {
  const SweepSpec s = Parse("world: w.yaml\nseeds: [1]\naxes: [{key: a, range: {from: 0, to: 1, count: 5}}]\n");
  EXPECT_EQ(s.groups[0].axes[0].values, (std::vector<std::string>{"0", "0.25", "0.5", "0.75", "1"}));
}

TEST_F(SweepSpecTest, BadFilesGetLocatedErrors) {
  EXPECT_EQ(Error("world: w.yaml\nseeds: [1]\nduraton_s: 3\n"),
            "s.yaml:3:1: duraton_s: unknown key; expected one of name, description, world, worlds, set, axes, "
            "seeds, controllers, plugin_dirs, metrics, got 'duraton_s'");
  EXPECT_EQ(Error("world: w.yaml\n"), "s.yaml:1:1: seeds: missing key; expected {count: N} or a list of seeds");
  EXPECT_EQ(Error("world: nope.yaml\nseeds: [1]\n"),
            "s.yaml:1:8: world: expected a world file, got 'nope.yaml' (" + (dir_ / "nope.yaml").string() +
                " does not exist)");
  EXPECT_EQ(Error("world: w.yaml\nseeds: [1, 1]\n"), "s.yaml:2:12: seeds[1]: expected distinct seeds, got 1 twice");
  EXPECT_EQ(Error("world: w.yaml\nseeds: [-3]\n"), "s.yaml:2:9: seeds[0]: expected a non-negative integer seed, got '-3'");
  EXPECT_EQ(Error("world: w.yaml\nseeds: [1]\naxes:\n  - zip:\n      - {key: a, values: [1, 2]}\n"
                  "      - {key: b, values: [1]}\n"),
            "s.yaml:6:9: axes[0].zip[1]: expected as many values as the first zipped axis (2), got 1");
  EXPECT_EQ(Error("world: w.yaml\nseeds: [1]\naxes: [{key: seed, values: [1]}]\n"),
            "s.yaml:3:14: axes[0].key: expected a key other than seed (the sweep's seeds: set it), got 'seed'");
  EXPECT_EQ(Error("world: w.yaml\nseeds: [1]\nset: {a: 1}\naxes: [{key: a, values: [2]}]\n"),
            "s.yaml:4:8: axes: expected each key once among set and axes, got 'a' twice");
  EXPECT_EQ(Error("world: w.yaml\nseeds: [1]\naxes: [{key: a, range: {from: 0, to: 1, step: -1}}]\n"),
            "s.yaml:3:47: axes[0].range.step: expected a step that leads from 0 to 1, got -1");
  EXPECT_EQ(Error("world: w.yaml\nseeds: {count: 1000}\naxes: [{key: a, range: {from: 1, to: 2000, step: 1}}]\n"),
            "s.yaml:1:1: expected at most 1000000 runs (worlds × controllers × axis values × seeds), got 2000000");
  EXPECT_EQ(Error("world: w.yaml\nseeds: [1]\ncontrollers: [a, a]\n"),
            "s.yaml:3:18: controllers[1]: expected distinct labels (add label: to tell two variants apart), got 'a' twice");
  EXPECT_EQ(Error("world: w.yaml\nseeds: [1\n"), "s.yaml:3:1: malformed YAML: end of sequence flow not found");
}

TEST_F(SweepSpecTest, ListsOfFilesDirectoriesAndMetrics) {
  EXPECT_EQ(Error("worlds: []\nseeds: [1]\n"), "s.yaml:1:9: worlds: expected a non-empty list of world files");
  EXPECT_EQ(Error("worlds: [w.yaml, {a: 1}]\nseeds: [1]\n"), "s.yaml:1:18: worlds[1]: expected a world file path");
  EXPECT_EQ(Error("world: w.yaml\nseeds: [1]\nplugin_dirs: x\n"), "s.yaml:3:14: plugin_dirs: expected a list of directories");
  EXPECT_EQ(Error("world: w.yaml\nseeds: [1]\nplugin_dirs: [nope]\n"),
            "s.yaml:3:15: plugin_dirs[0]: expected a directory, got 'nope'");
  EXPECT_EQ(Error("world: w.yaml\nseeds: [1]\nmetrics: []\n"),
            "s.yaml:3:10: metrics: expected a non-empty list of metrics.json entries");
  EXPECT_EQ(Error("world: w.yaml\nseeds: [1]\nmetrics: [collisions, [a]]\n"),
            "s.yaml:3:23: metrics[1]: expected a metric name");
  const SweepSpec s = Parse("worlds: [w.yaml, v.yaml]\nseeds: [1]\nplugin_dirs: [.]\nmetrics: [collisions, steps]\n");
  EXPECT_EQ(s.worlds, (std::vector<std::string>{(dir_ / "w.yaml").string(), (dir_ / "v.yaml").string()}));
  EXPECT_EQ(s.plugin_dirs, (std::vector<std::string>{(fs::absolute(dir_) / ".").lexically_normal().string()}));
  EXPECT_EQ(s.metrics, (std::vector<std::string>{"collisions", "steps"}));
  ASSERT_EQ(s.metric_marks.size(), 2u);
  EXPECT_EQ(s.metric_marks[1].line, 4);
  EXPECT_EQ(s.metric_marks[1].col, 23);
}

}  // namespace
}  // namespace mixsim::sweep
