#include "common/reproducibility.h"

#include <gtest/gtest.h>

#include <string>

#include "common/error.h"

namespace mixsim::repro {
namespace {

TEST(Tolerance, FollowsTheUnitSuffix) {
  EXPECT_EQ(Tolerance("hv_p_m"), 1e-6);
  EXPECT_EQ(Tolerance("gap_av1_av2_m"), 1e-6);
  EXPECT_EQ(Tolerance("av1_v_mps"), 1e-6);
  EXPECT_EQ(Tolerance("av1_a_cmd_mps2"), 1e-5);
  EXPECT_EQ(Tolerance("max_jerk_mps3"), 1e-3);
  EXPECT_EQ(Tolerance("slack_integral_m_s"), 1e-6);
  EXPECT_EQ(Tolerance("min_ttc_s"), 1e-6);
  EXPECT_EQ(Tolerance("av1_engine_rpm"), 1e-3);
  EXPECT_EQ(Tolerance("hv_throttle"), 1e-6);
  EXPECT_EQ(Tolerance("speed_amplification_l2"), 1e-6);
  EXPECT_EQ(Tolerance("speed_amplification_linf"), 1e-6);
  EXPECT_EQ(Tolerance("drive_energy_j"), 1.0);
  EXPECT_EQ(Tolerance("braking_events"), 0.0);
  // Counts, statuses and names must be equal.
  EXPECT_EQ(Tolerance("solver_iterations"), 0.0);
  EXPECT_EQ(Tolerance("av1_gear"), 0.0);
  EXPECT_EQ(Tolerance("steps"), 0.0);
  EXPECT_EQ(Tolerance("solver_status"), 0.0);
  // A single-precision plant's numbers: a thousand times as loose; counts still exact.
  EXPECT_EQ(Tolerance("hv_p_m", Precision::kSingle), 1e-3);
  EXPECT_EQ(Tolerance("av1_a_mps2", Precision::kSingle), 1e-2);
  EXPECT_EQ(Tolerance("av1_gear", Precision::kSingle), 0.0);
}

TEST(FieldsAgree, NumbersWithinTheToleranceTextsEqual) {
  EXPECT_TRUE(FieldsAgree("1.0000005", "1", 1e-6));
  EXPECT_FALSE(FieldsAgree("1.000002", "1", 1e-6));
  EXPECT_TRUE(FieldsAgree("optimal", "optimal", 1e-6));
  EXPECT_FALSE(FieldsAgree("optimal", "infeasible", 1e-6));
  EXPECT_FALSE(FieldsAgree("12", "13", 0.0));
  EXPECT_TRUE(FieldsAgree("", "", 1e-6));  // the last row's empty command
  EXPECT_FALSE(FieldsAgree("", "0", 1e-6));
}

const char* kRun =
    "t_s,av1_p_m,solver_status\n"
    "0,0,optimal\n"
    "0.1,1.5,optimal\n"
    "0.2,3.0000004,solved_with_slack\n";

CsvTable Table(const std::string& text, const std::string& name) { return CsvTable::Parse(text, name); }

TEST(CompareCsv, AGoldenSubsetOfRowsAndColumnsWithinTolerance) {
  EXPECT_FALSE(CompareCsv(Table(kRun, "run.csv"), Table("t_s,av1_p_m\n0,0\n0.2,3\n", "g.csv"), false));
  EXPECT_EQ(CompareCsv(Table(kRun, "run.csv"), Table("t_s,av1_p_m\n0,0\n0.2,3.00001\n", "g.csv"), false),
            "run.csv:4:5: av1_p_m at t_s = 0.2: expected 3.00001 within 1e-06 (g.csv:3:5), got 3.0000004 "
            "(off by 9.6e-06)");
  EXPECT_EQ(CompareCsv(Table(kRun, "run.csv"), Table("t_s,solver_status\n0.2,optimal\n", "g.csv"), false),
            "run.csv:4:15: solver_status at t_s = 0.2: expected 'optimal' (g.csv:2:5), got 'solved_with_slack'");
  EXPECT_EQ(CompareCsv(Table(kRun, "run.csv"), Table("t_s,hv_p_m\n0,0\n", "g.csv"), false),
            "run.csv:1:1: expected a column 'hv_p_m' (g.csv:1:5), got none");
  EXPECT_EQ(CompareCsv(Table(kRun, "run.csv"), Table("t_s,av1_p_m\n0.3,4.5\n", "g.csv"), false),
            "run.csv: expected a row with t_s = 0.3 (g.csv:2:1), got none");
}

TEST(CompareCsv, TwoRunsMustHaveTheSameHeaderAndRows) {
  EXPECT_FALSE(CompareCsv(Table(kRun, "a.csv"), Table(kRun, "b.csv"), true));
  EXPECT_EQ(CompareCsv(Table("t_s,av1_p_m\n0,0\n", "a.csv"), Table("t_s,av1_v_mps\n0,0\n", "b.csv"), true),
            "a.csv:1:1: expected the header 't_s,av1_v_mps' (b.csv), got 't_s,av1_p_m'");
  EXPECT_EQ(CompareCsv(Table("t_s,av1_p_m\n0,0\n", "a.csv"), Table("t_s,av1_p_m\n0,0\n0.1,1\n", "b.csv"), true),
            "a.csv: expected 2 rows, the last at t_s = 0.1 (b.csv), got 1, the last at t_s = 0");
}

TEST(CompareJson, NumbersByTheTopKeysUnitTheRestEqual) {
  const std::string a = R"({"min_ttc_s": {"av1_av2": 1.4400004}, "collisions": 0, "ended_by": "duration",
                            "wall_time_s": 0.8})";
  EXPECT_FALSE(CompareJson(a, "m.json", R"({"min_ttc_s": {"av1_av2": 1.44}, "collisions": 0,
                                             "ended_by": "duration", "wall_time_s": 2.5})",
                           "g.json", {"wall_time_s"}));
  EXPECT_EQ(CompareJson(a, "m.json", R"({"min_ttc_s": {"av1_av2": 1.45}, "collisions": 0,
                                          "ended_by": "duration"})",
                        "g.json", {"wall_time_s"}),
            "m.json: min_ttc_s.av1_av2: expected 1.45 within 1e-06 (g.json), got 1.4400004 (off by 0.01)");
  EXPECT_EQ(CompareJson(a, "m.json", R"({"min_ttc_s": {"av1_av2": 1.44}, "collisions": 1,
                                          "ended_by": "duration"})",
                        "g.json", {"wall_time_s"}),
            "m.json: collisions: expected '1' (g.json), got '0'");
  EXPECT_EQ(CompareJson(a, "m.json", R"({"min_ttc_s": {"av1_av2": null}, "collisions": 0,
                                          "ended_by": "duration"})",
                        "g.json", {"wall_time_s"}),
            "m.json: min_ttc_s.av1_av2: expected null (g.json), got 1.4400004");
  EXPECT_EQ(CompareJson(a, "m.json", R"({"collisions": 0, "ended_by": "duration"})", "g.json", {"wall_time_s"}),
            "m.json: expected no key 'min_ttc_s' (g.json), got one");
  // A nested key with a unit sets its own tolerance.
  EXPECT_FALSE(CompareJson(R"({"first_collision": {"t_s": 12.5, "impact_speed_mps": 7.9454595192121}})", "m.json",
                           R"({"first_collision": {"t_s": 12.5, "impact_speed_mps": 7.945459519212147}})", "g.json",
                           {}));
  EXPECT_THROW(CompareJson("{", "m.json", "{}", "g.json", {}), ConfigError);
}

}  // namespace
}  // namespace mixsim::repro
