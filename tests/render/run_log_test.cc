#include "render/run_log.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"

namespace mixsim::render {
namespace {

std::string ErrorOf(const std::map<std::string, std::string>& files) {
  try {
    ParseRunLog(files);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

const std::string kHeader = "t_s,v_ref_mps,av1_p_m,av1_v_mps,av1_a_mps2,av1_a_cmd_mps2,hv_p_m,hv_v_mps,hv_a_mps2,"
                            "hv_a_cmd_mps2,gap_av1_hv_m,solver_status,solver_iterations,fallback,slack_max_m\n";

TEST(RunLog, ReadsATrajectoryWithItsEmptyFinalAccelerations) {
  const RunLog log = ParseRunLog({{"trajectory.csv", kHeader +
                                                         "0,10,0,10,0.5,0.5,-12,10,0,0,12,optimal,3,0,0\n"
                                                         "0.1,10,1,10.05,,,-11,10,,,12,,,,\n"}});
  EXPECT_EQ(log.vehicles, (std::vector<std::string>{"av1", "hv"}));
  ASSERT_EQ(log.rows.size(), 2u);
  EXPECT_EQ(log.rows[0].a_mps2[0], 0.5);
  EXPECT_TRUE(std::isnan(log.rows[1].a_mps2[0]));
  EXPECT_EQ(log.rows[1].v_mps[0], 10.05);
  EXPECT_EQ(log.rows[1].gap_m[0], 12);
}

TEST(RunLog, MalformedTrajectoriesAreLocated) {
  EXPECT_EQ(ErrorOf({{"trajectory.csv", "t_s,v_ref_mps,av1_p_m,hv_p_m,hv_v_mps\n0,10,0,-12,10\n"}}),
            "trajectory.csv:1:1: missing column 'av1_v_mps'; expected a header with t_s, v_ref_mps and "
            "<veh>_p_m, <veh>_v_mps per vehicle");
  EXPECT_EQ(ErrorOf({{"trajectory.csv", kHeader + "0,10,0,,0.5,0.5,-12,10,0,0,12,optimal,3,0,0\n"
                                                  "0.1,10,1,10,,,-11,10,,,12,,,,\n"}}),
            "trajectory.csv:2:8: av1_v_mps: expected a finite number, got ''");
  // Only the final row may leave its accelerations empty.
  EXPECT_EQ(ErrorOf({{"trajectory.csv", kHeader + "0,10,0,10,,0.5,-12,10,0,0,12,optimal,3,0,0\n"
                                                  "0.1,10,1,10,,,-11,10,,,12,,,,\n"}}),
            "trajectory.csv:2:11: av1_a_mps2: expected a finite number, got ''");
  EXPECT_EQ(ErrorOf({{"trajectory.csv", kHeader + "0,10,0,10,0.5,0.5,-12\n"}}),
            "trajectory.csv:2:22: expected 15 fields, got 7");
  EXPECT_EQ(ErrorOf({{"trajectory.csv", kHeader}}), "trajectory.csv:2:1: expected rows, got none");
  EXPECT_EQ(ErrorOf({{"trajectory.csv", "t_s,v_ref_mps\n0,1\n"}}),
            "trajectory.csv:1:1: expected a <veh>_p_m column per vehicle, got none");
  EXPECT_EQ(ErrorOf({}), "trajectory.csv: missing from the run");
}

TEST(RunLog, MalformedCompanionFilesAreLocated) {
  const std::string traj = "t_s,v_ref_mps,hv_p_m,hv_v_mps\n0,10,5,10\n0.1,10,6,10\n";
  EXPECT_EQ(ErrorOf({{"trajectory.csv", traj}, {"timing.csv", "t_s,controller_time_s\n0,x\n"}}),
            "timing.csv:2:3: controller_time_s: expected a finite number, got 'x'");
  EXPECT_EQ(ErrorOf({{"trajectory.csv", traj}, {"plan.csv", "t_s,vehicle,p_m\n"}}),
            "plan.csv:1:1: expected the header 't_s,vehicle,steps_ahead,p_m,std_m,std_epistemic_m', got 't_s,vehicle,p_m'");
  EXPECT_EQ(ErrorOf({{"trajectory.csv", traj}, {"manifest.json", "{\"world_name\": 1}"}}),
            "manifest.json: mixsim_version: missing key");
}

}  // namespace
}  // namespace mixsim::render
