#include "models/idm/training.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "models/idm/driver_type.h"

namespace mixsim {
namespace {

// A log whose human is an idm driver with `truth`, behind a leader that starts,
// cruises and brakes.
HitlRun SyntheticRun(const IdmParams& truth, const std::string& name, double cruise_mps) {
  std::string csv = "t_s,av1_v_mps,av1_a_mps2,av1_p_m,av2_v_mps,av2_a_mps2,av2_p_m,hv_v_mps,hv_a_mps2,hv_p_m,hv_pedal\n";
  const int n = 400;
  std::vector<double> t(n), lv(n), lp(n);
  for (int k = 0; k < n; ++k) {
    t[k] = 0.1 * k;
    lv[k] = t[k] < 1 ? 0.0 : std::min(cruise_mps, 2.0 * (t[k] - 1.0));
    if (t[k] > 25) lv[k] = std::max(0.0, cruise_mps - 3.0 * (t[k] - 25.0));
    lp[k] = k == 0 ? 30.0 : lp[k - 1] + lv[k] * 0.1;
  }
  // First a run with a dummy human, to roll the true driver against the leader.
  auto write = [&](const std::vector<double>& hv, const std::vector<double>& hp) {
    std::string s = csv;
    for (int k = 0; k < n; ++k) {
      char row[256];
      std::snprintf(row, sizeof row, "%.17g,0,0,60,%.17g,0,%.17g,%.17g,0,%.17g,0\n", t[k], lv[k], lp[k], hv[k], hp[k]);
      s += row;
    }
    return ParseHitlRun(s, name);
  };
  const HitlRun dummy = write(std::vector<double>(n, 0.0), std::vector<double>(n, 0.0));
  IdmDriverOptions o;
  o.params = truth;
  const ClosedLoopTrajectory tr = RolloutOnRun(IdmDriver(o), dummy);
  return write(tr.v_mps, tr.p_m);
}

IdmTrainOptions SmallOptions(std::uint64_t seed) {
  IdmTrainOptions o;
  o.seed = seed;
  o.global_max_eval = 300;
  o.local_max_eval = 200;
  o.ou_thetas_s = {4.0};
  o.bisection_steps = 4;
  o.calibration_members = 8;
  o.protocol.members = 10;
  return o;
}

TEST(IdmTraining, IsDeterministicPerSeedAndFitsItsOwnKind) {
  IdmParams truth;
  truth.time_gap_s = 1.4;
  truth.s0_m = 4.0;
  const std::vector<HitlRun> runs = {SyntheticRun(truth, "scenario1_driverAA.csv", 12.0),
                                     SyntheticRun(truth, "scenario2_driverBB.csv", 18.0)};
  const HumanModel a = TrainIdmModel(runs, SmallOptions(3));
  const HumanModel b = TrainIdmModel(runs, SmallOptions(3));
  EXPECT_EQ(HumanModelToYaml(a), HumanModelToYaml(b));
  EXPECT_EQ(a.profiles.size(), 2u);
  EXPECT_EQ(a.provenance.runs.at(1).driver, "BB");
  // The fit gets close to the truth's loss (0) from the start's.
  const double start = IdmClosedLoopLoss(IdmParams{25.0, 1.2, 5.0, 1.0, 2.0, 0.5, 0.3, 1.0}, runs, SmallOptions(3));
  EXPECT_LT(a.provenance.pooled_loss, 0.1 * start);
  EXPECT_GT(a.ou.sigma_mps2, 0.0);
}

// The ridge pulls a driver's refitted keys towards pooled: a strong one keeps the
// profile at pooled, none lets the driver's own time gap through.
TEST(IdmTraining, ProfileRidgeShrinksTowardsPooled) {
  IdmParams slow, fast;
  slow.time_gap_s = 2.0;
  fast.time_gap_s = 0.8;
  const std::vector<HitlRun> runs = {SyntheticRun(slow, "scenario1_driverAA.csv", 12.0),
                                     SyntheticRun(fast, "scenario2_driverBB.csv", 15.0)};
  IdmTrainOptions o = SmallOptions(5);
  o.calibrate_ou = false;
  o.profile_keys = {"time_gap_s"};
  auto spread = [&](double ridge) {
    o.profile_ridge = ridge;
    const HumanModel m = TrainIdmModel(runs, o);
    return std::abs(m.profiles.at("AA").time_gap_s - m.pooled.time_gap_s) +
           std::abs(m.profiles.at("BB").time_gap_s - m.pooled.time_gap_s);
  };
  const double free_fit = spread(0.0), shrunk = spread(2.0), pinned = spread(1e6);
  EXPECT_GT(free_fit, 0.5);
  EXPECT_LT(shrunk, free_fit);
  EXPECT_LT(pinned, 1e-3);
}

}  // namespace
}  // namespace mixsim
