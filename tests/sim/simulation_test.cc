#include "sim/simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "sim/kinematic_plant.h"
#include "sim/metrics.h"
#include "sim/output.h"
#include "sim/runner.h"
#include "sim/world_loader.h"

namespace mixsim {
namespace {

const std::vector<std::string> kPlugins = {MIXSIM_PLUGIN_DIR};

// A controller that replays fixed accelerations, to check the plant against (9).
class Scripted final : public Controller {
 public:
  int PreviewSteps() const override { return 1; }
  void Step(const Observation& obs, Command* cmd, Diagnostics*) override {
    cmd->av_a_mps2 = {obs.step < 10 ? 2.0 : -1.0, 0.5};
  }
};

constexpr const char* kTwoAvs = R"(dt_s: 0.1
duration_s: 3
platoon:
  limits: {v_min_mps: 0, v_max_mps: 30, a_min_mps2: -4, a_max_mps2: 4}
  avs: [{p0_m: 0, v0_mps: 1}, {p0_m: -12, v0_mps: 0}]
hv: {p0_m: -24, v0_mps: 0}
reference: {type: steps, initial_mps: 10}
controller: {name: acc}
)";

TEST(KinematicPlant, AvsFollowEquationNine) {
  const WorldSpec w = ParseWorld(kTwoAvs, "w.yaml", ".");
  KinematicPlant plant(w, std::make_unique<ArxDriver>(w.driver.arx));
  Scripted ctrl;
  Simulation sim(w, &ctrl, &plant);
  // Independent recursion: v+ = v + T a, p+ = p + T v; speed stops at 0.
  double p = 0.0, v = 1.0;
  while (!sim.Done()) {
    const double a = sim.state().step < 10 ? 2.0 : -1.0;
    sim.Step();
    const double v_next = std::max(0.0, v + 0.1 * a);
    p += 0.1 * v;
    v = v_next;
    ASSERT_NEAR(sim.state().av_p_m[0], p, 1e-12);
    ASSERT_NEAR(sim.state().av_v_mps[0], v, 1e-12);
  }
  EXPECT_EQ(sim.state().step, 30);
  EXPECT_NEAR(sim.state().t_s, 3.0, 1e-12);
}

// Speeds never go below zero, and the logged acceleration is the realised one.
TEST(KinematicPlant, BrakingStopsAtZero) {
  const WorldSpec w = ParseWorld(kTwoAvs, "w.yaml", ".");
  KinematicPlant plant(w, std::make_unique<ArxDriver>(w.driver.arx));
  SimState s;
  plant.Reset(&s);
  Command cmd{{-4.0, -4.0}}, applied;
  plant.Advance(cmd, &s, &applied);
  EXPECT_DOUBLE_EQ(s.av_v_mps[0], 0.6);
  EXPECT_DOUBLE_EQ(s.av_v_mps[1], 0.0);
  EXPECT_DOUBLE_EQ(applied.av_a_mps2[1], 0.0);
  cmd.av_a_mps2 = {-9.0, 0.0};  // beyond a_min: saturated, then stopped at 0
  plant.Advance(cmd, &s, &applied);
  EXPECT_DOUBLE_EQ(applied.av_a_mps2[0], -4.0);
  EXPECT_NEAR(s.av_v_mps[0], 0.2, 1e-15);
}

TEST(Metrics, TimingStatsAgainstHandValues) {
  std::vector<double> x;
  for (int i = 1; i <= 100; ++i) x.push_back(i);
  const TimingStats t = ComputeTimingStats(x);
  EXPECT_DOUBLE_EQ(t.mean_s, 50.5);
  EXPECT_DOUBLE_EQ(t.max_s, 100.0);
  EXPECT_DOUBLE_EQ(t.p99_s, 99.0);
  EXPECT_NEAR(t.std_s, std::sqrt((100.0 * 100.0 - 1.0) / 12.0), 1e-12);
}

// The emergency-braking world of the paper with the nominal MPC, end to end.
class EmergencyBraking : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    world_ = new WorldSpec(LoadWorld(std::string(MIXSIM_SOURCE_DIR) + "/worlds/emergency_braking.yaml"));
    result_ = new RunResult(RunWorld(*world_, kPlugins));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete world_;
  }
  // Parses trajectory.csv into columns by header name.
  static std::map<std::string, std::vector<double>> Columns() {
    std::istringstream in(result_->files.at("trajectory.csv"));
    std::string line;
    std::getline(in, line);
    std::vector<std::string> names;
    std::stringstream hs(line);
    for (std::string h; std::getline(hs, h, ',');) names.push_back(h);
    std::map<std::string, std::vector<double>> cols;
    while (std::getline(in, line)) {
      std::stringstream ls(line);
      std::string f;
      for (size_t i = 0; i < names.size() && std::getline(ls, f, ','); ++i) {
        cols[names[i]].push_back(f.empty() ? NAN : std::strtod(f.c_str(), nullptr));
      }
    }
    return cols;
  }
  static WorldSpec* world_;
  static RunResult* result_;
};
WorldSpec* EmergencyBraking::world_ = nullptr;
RunResult* EmergencyBraking::result_ = nullptr;

TEST_F(EmergencyBraking, LeaderReachesEachReferenceBeforeTheNextStep) {
  auto c = Columns();
  const std::vector<std::pair<double, double>> checks = {{39.9, 35}, {79.9, 20}, {99.9, 10},
                                                         {119.9, 2}, {130.0, 0}};
  for (auto [t, v] : checks) {
    const size_t k = static_cast<size_t>(std::llround(t / 0.1));
    EXPECT_NEAR(c["av1_v_mps"][k], v, 0.5) << "t = " << t;
  }
}

TEST_F(EmergencyBraking, AvGapsStayAboveDeltaAndNothingCollides) {
  auto c = Columns();
  const auto& g = c["gap_av1_av2_m"];
  for (size_t k = 0; k < g.size(); ++k) ASSERT_GE(g[k], 10.0 - 1e-3) << "row " << k;
  EXPECT_EQ(result_->metrics.collisions, 0);
  std::printf("[ info ] AV1 distance %.2f m (paper Table II: 2413.70 m), AV-HV min gap %.2f m "
              "(paper 10.07 m), solver failures %d\n",
              result_->metrics.distance_m[0], result_->metrics.min_gap_av_hv_m,
              result_->metrics.solver_failures);
}

TEST_F(EmergencyBraking, TwoRunsAreByteIdentical) {
  const RunResult again = RunWorld(*world_, kPlugins);
  EXPECT_EQ(again.files.at("trajectory.csv"), result_->files.at("trajectory.csv"));
  EXPECT_EQ(again.files.at("manifest.json"), result_->files.at("manifest.json"));
}

}  // namespace
}  // namespace mixsim
