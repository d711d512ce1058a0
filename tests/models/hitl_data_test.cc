#include "models/hitl_data.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/error.h"

namespace mixsim {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::string RunPath(const std::string& name) {
  return std::string(MIXSIM_SOURCE_DIR) + "/data/hitl/" + name + ".csv";
}

std::string Error(const std::string& csv) {
  try {
    ParseHitlRun(csv, "r.csv");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

const char* kHeader =
    "t_s,av1_v_mps,av1_a_mps2,av1_p_m,av2_v_mps,av2_a_mps2,av2_p_m,hv_v_mps,hv_a_mps2,hv_p_m,hv_"
    "pedal\n";

// data/README.md: collisions in exactly these three runs, with the logged values.
struct Expected {
  const char* name;
  bool collision;
  double t_s, gap_m, before_mps, after_mps;
  int kept;
};
class HitlRuns : public ::testing::TestWithParam<Expected> {};

TEST_P(HitlRuns, FindsTheDocumentedCollisionsAndNoOthers) {
  const Expected& x = GetParam();
  const HitlRun run = LoadHitlRun(RunPath(x.name));
  EXPECT_EQ(run.name, std::string(x.name) + ".csv");
  ASSERT_EQ(run.collision.has_value(), x.collision);
  EXPECT_EQ(run.cut, x.collision);
  int collision_warnings = 0;
  for (const std::string& w : run.warnings)
    collision_warnings += w.find("collision at") != std::string::npos;
  EXPECT_EQ(collision_warnings, x.collision ? 1 : 0);
  if (!x.collision) {
    EXPECT_EQ(static_cast<int>(run.rows.size()), run.rows_in_file);
    return;
  }
  const HitlCollision& c = *run.collision;
  EXPECT_NEAR(c.t_s, x.t_s, 1e-9);
  EXPECT_NEAR(c.gap_m, x.gap_m, 1e-9);
  EXPECT_NEAR(c.hv_v_before_mps, x.before_mps, 1e-9);
  EXPECT_NEAR(c.hv_v_after_mps, x.after_mps, 1e-9);
  EXPECT_EQ(static_cast<int>(run.rows.size()), x.kept);
  EXPECT_EQ(c.row, x.kept);
  EXPECT_LT(run.rows.back().t_s, x.t_s);
  EXPECT_EQ(run.rows_in_file, 1795);
}

INSTANTIATE_TEST_SUITE_P(
    Bundled, HitlRuns,
    ::testing::Values(Expected{"scenario1_driverYN", false, 0, 0, 0, 0, 0},
                      Expected{"scenario1_driverZH", true, 92.77, 5.02, 15.33, 6.11, 927},
                      Expected{"scenario2_driverRZ", false, 0, 0, 0, 0, 0},
                      Expected{"scenario2_driverZH", false, 0, 0, 0, 0, 0},
                      Expected{"scenario3_driverRZ", true, 93.40, 4.88, 13.25, 5.40, 933},
                      Expected{"scenario3_driverZH", true, 92.58, 4.89, 21.42, 8.77, 925}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(LoadHitlRun, ReportsTheCutAndTheDefectsAsWarnings) {
  const HitlRun run = LoadHitlRun(RunPath("scenario3_driverRZ"));
  EXPECT_THAT(run.warnings,
              ElementsAre("scenario3_driverRZ.csv: rear-end collision at t = 93.40 s (gap 4.88 m, "
                          "HV speed 13.25 -> 5.40 m/s); run cut there, 933 of 1795 rows kept",
                          "scenario3_driverRZ.csv: av1_a_mps2 beyond +-15 m/s^2 in 4 rows, first "
                          "at line 3 (t = 0.11 s: 26.19), all in the kept rows",
                          "scenario3_driverRZ.csv: hv_a_mps2 beyond +-15 m/s^2 in 1 row, first at "
                          "line 935 (t = 93.40 s: -366.84), none in the kept rows"));
}

TEST(LoadHitlRun, CanKeepTheWholeRun) {
  HitlLoadOptions o;
  o.cut_at_collision = false;
  const HitlRun run = LoadHitlRun(RunPath("scenario1_driverZH"), o);
  ASSERT_TRUE(run.collision.has_value());
  EXPECT_FALSE(run.cut);
  EXPECT_EQ(run.rows.size(), 1795u);
  EXPECT_EQ(
      run.warnings[0],
      "scenario1_driverZH.csv: rear-end collision at t = 92.77 s (gap 5.02 m, HV speed 15.33 "
      "-> 6.11 m/s); whole run kept as asked; the last AV's logged speed is unreliable after it");
}

TEST(LoadHitlRun, MissingFile) { EXPECT_THROW(LoadHitlRun("/nonexistent/run.csv"), ConfigError); }

TEST(ParseHitlRun, RejectsMissingColumnsAndNonNumbers) {
  EXPECT_EQ(Error("t_s,av1_v_mps\n0,1\n"),
            "r.csv:1:1: missing column 'av1_a_mps2'; expected a header with t_s,av1_v_mps,"
            "av1_a_mps2,av1_p_m,av2_v_mps,av2_a_mps2,av2_p_m,hv_v_mps,hv_a_mps2,hv_p_m,hv_pedal");
  EXPECT_EQ(Error(std::string(kHeader) + "0,0,0,0,0,0,10,0,0,0,0.5\n0.1,0,0,0,0,x1,10,0,0,0,0.5\n"),
            "r.csv:3:13: av2_a_mps2: expected a finite number, got 'x1'");
  EXPECT_EQ(Error(std::string(kHeader) + "0,0,0,0,0,0,10,0,0,0,0.5\n0.1,0,0,0,0,0,10,0,0,0\n"),
            "r.csv:3:23: expected 11 fields, got 10");
  EXPECT_EQ(Error(std::string(kHeader) + "0,0,0,0,0,0,10,0,0,0,nan\n"),
            "r.csv:2:22: hv_pedal: expected a finite number, got 'nan'");
  EXPECT_EQ(Error("t_s,t_s\n"), "r.csv:1:5: duplicate column 't_s'");
  EXPECT_EQ(Error(""), "r.csv:1:1: expected a header line, got an empty file");
}

TEST(ParseHitlRun, AcceptsAnyColumnOrderAndWarnsOfOddSteps) {
  const std::string csv =
      "hv_pedal,t_s,av1_v_mps,av1_a_mps2,av1_p_m,av2_v_mps,av2_a_mps2,av2_p_m,hv_v_mps,hv_a_mps2,"
      "hv_p_m,extra\r\n"
      "0.5,0.0,1,0,100,1,0,80,1,0,60,7\r\n"
      "0.5,0.1,1,0,100.1,1,0,80.1,-0.5,0,60.1,7\r\n"
      "0.5,0.4,1,0,100.2,1,0,80.2,1,0,60.2,7\r\n";
  const HitlRun run = ParseHitlRun(csv, "dir/x.csv");
  ASSERT_EQ(run.rows.size(), 3u);
  EXPECT_DOUBLE_EQ(run.rows[1].hv_v_mps, -0.5);
  EXPECT_DOUBLE_EQ(run.rows[2].av2_p_m, 80.2);
  EXPECT_THAT(run.warnings,
              ElementsAre("x.csv:1:98: unknown column 'extra' ignored",
                          "x.csv: time step outside [0.05, 0.15] s in 1 row, first at line 4 (t = "
                          "0.40 s: 0.30)",
                          "x.csv: hv_v_mps negative in 1 row, first at line 3 (t = 0.10 s: -0.50)"));
}

// (2) from zero history, recomputed with plain arrays (index 0 = oldest).
TEST(ArxOpenLoop, MatchesTheDifferenceEquationFromZeroHistory) {
  const ArxCoefficients a = ArxCoefficients::Paper();
  std::vector<double> u(60);
  for (int k = 0; k < 60; ++k) u[k] = 5.0 + 0.1 * k;
  const std::vector<double> got = ArxOpenLoop(a, u);
  std::vector<double> y(64, 0.0), up(64, 0.0);
  for (int k = 0; k < 60; ++k) up[k + 4] = u[k];
  for (int k = 4; k < 64; ++k) {
    for (int i = 1; i <= 4; ++i) y[k] += -a.c[i - 1] * y[k - i] + a.b[i - 1] * up[k - i];
    ASSERT_NEAR(got[k - 4], y[k], 1e-12) << k;
  }
  EXPECT_EQ(got[0], 0.0);
}

TEST(BuildResiduals, PairsAreEveryFifthFromSampleFour) {
  std::string csv = kHeader;
  for (int k = 0; k < 23; ++k) {
    const double v = 0.5 * k;
    csv += std::to_string(0.1 * k) + ",0,0,0," + std::to_string(v) + ",0,1000,"  // u = 0.5 k
           + std::to_string(0.3 * k * k / 10.0) + ",0,0,0.5\n";                  // y
  }
  const HitlRun run = ParseHitlRun(csv, "s.csv");
  const ArxCoefficients a = ArxCoefficients::Paper();
  const ResidualSet s = BuildResiduals(a, run);
  EXPECT_THAT(s.sample, ElementsAre(4, 9, 14, 19));
  const std::vector<double> arx = ArxOpenLoop(a, run.LastAvSpeed());
  const std::vector<double> y = run.HvSpeed(), u = run.LastAvSpeed();
  for (int i = 0; i < 4; ++i) {
    const int k = s.sample[i];
    EXPECT_EQ(s.inputs(i, 0), y[k - 1]);
    EXPECT_EQ(s.inputs(i, 1), u[k - 1]);
    EXPECT_EQ(s.targets[i], y[k] - arx[k]);  // (4)
  }
  const ResidualSet all = BuildResiduals(a, run, {4, 1, 0});
  EXPECT_EQ(all.targets.size(), 19);
  const ResidualSet cat = ConcatResiduals({s, all});
  EXPECT_EQ(cat.targets.size(), 23);
  EXPECT_EQ(cat.inputs.row(4), all.inputs.row(0));
}

}  // namespace
}  // namespace mixsim
