#include "models/closed_loop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace mixsim {
namespace {

// Accelerates at 1 m/s^2 whatever it sees, and remembers what it saw.
class ConstantAccel final : public DriverModel {
 public:
  mutable std::vector<DriverInput> seen;
  void Reset(const DriverInput&, DriverState*) const override { seen.clear(); }
  DesiredMotion Step(const DriverInput& in, DriverState*) const override {
    seen.push_back(in);
    return DesiredMotion{in.v_mps, in.v_mps + in.dt_s, 1.0};
  }
};

// Three rows at uneven steps (0.1 s, then 0.2 s); the human stands still.
HitlRun TinyLog() {
  const char* csv =
      "t_s,av1_v_mps,av1_a_mps2,av1_p_m,av2_v_mps,av2_a_mps2,av2_p_m,hv_v_mps,hv_a_mps2,hv_p_m,hv_pedal\n"
      "0,0,0,30,2,20,10,0,0,0,0\n"
      "0.1,0,0,30,2,1,10,0,0,0,0\n"
      "0.3,0,0,30,2,-1,5.05,0,0,0,0\n";
  return ParseHitlRun(csv, "scenario9_driverQQ.csv");
}

TEST(ClosedLoop, IntegratesAtTheLogsTimeStampsAndScoresByHand) {
  const HitlRun run = TinyLog();
  const ConstantAccel d;
  const ClosedLoopTrajectory tr = RolloutOnRun(d, run);
  // v_{k+1} = v_k + a dt_k, p_{k+1} = p_k + v_{k+1} dt_k.
  EXPECT_DOUBLE_EQ(tr.v_mps[1], 0.1);
  EXPECT_DOUBLE_EQ(tr.p_m[1], 0.01);
  EXPECT_NEAR(tr.v_mps[2], 0.3, 1e-15);
  EXPECT_NEAR(tr.p_m[2], 0.07, 1e-15);
  ASSERT_EQ(d.seen.size(), 2u);
  EXPECT_NEAR(d.seen[1].dt_s, 0.2, 1e-15);
  EXPECT_NEAR(d.seen[1].gap_m, 10.0 - 0.01 - 5.0, 1e-12);  // bumper to bumper
  EXPECT_DOUBLE_EQ(d.seen[0].front_a_mps2, 0.0);             // nothing before the start
  EXPECT_DOUBLE_EQ(d.seen[1].front_a_mps2, 1.0);

  const ClosedLoopScores s = ScoreTrajectory(run, tr);
  EXPECT_EQ(s.n, 3);
  EXPECT_NEAR(s.SpeedRmse(), std::sqrt((0.01 + 0.09) / 3.0), 1e-12);
  EXPECT_NEAR(s.GapRmse(), std::sqrt((0.0001 + 0.0049) / 3.0), 1e-12);
  EXPECT_NEAR(s.min_gap_m, 4.98, 1e-12);
  EXPECT_EQ(s.false_collisions, 1);  // 4.98 m < 5 m where the human kept 5.05 m
  EXPECT_DOUBLE_EQ(s.max_abs_accel_mps2, 1.0);
  EXPECT_TRUE(std::isnan(s.Coverage()));
}

TEST(ClosedLoop, AnEnsembleOfOneDeterministicDriverCoversOnlyExactHits) {
  const HitlRun run = TinyLog();
  ClosedLoopScores s;
  ClosedLoopOptions o;
  o.members = 3;
  AddEnsembleCoverage([](std::uint64_t) { return std::unique_ptr<const DriverModel>(new ConstantAccel); }, run, 0,
                      o, &s);
  // Zero spread: only k = 0 (v = 0 = the human's) is inside the band.
  EXPECT_EQ(s.coverage_n, 3);
  EXPECT_EQ(s.coverage_inside, 1);
}

}  // namespace
}  // namespace mixsim
