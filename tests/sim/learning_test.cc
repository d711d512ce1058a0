// GP-MPC with a GP residual (residual_model) in closed loop on the shipped emergency-braking
// world, behind the pooled human: what it has not yet learned about the human it follows
// (the epistemic part of its predicted sigma, plan.csv's std_epistemic_m) shrinks while it
// watches the human, grows back where the human drives where the GP extrapolates (at 35
// m/s, 70-90 m behind: beyond the inducing grid's 33 m/s and 50 m), shrinks again once the
// human is back where it can be learned, and the total sigma always holds it.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <string>

#include "sim/runner.h"
#include "sim/world_loader.h"

namespace mixsim {
namespace {

const std::vector<std::string> kPlugins = {MIXSIM_PLUGIN_DIR};

struct Sigma {
  double total_m = 0.0, epistemic_m = 0.0;
};

// The HV's predicted sigma at the end of the horizon, per control step (key: round(10 t)).
std::map<long, Sigma> HvSigmaAtHorizon(const std::string& plan_csv, int horizon) {
  std::map<long, Sigma> out;
  std::istringstream in(plan_csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t_s,vehicle,steps_ahead,p_m,std_m,std_epistemic_m");
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string t, vehicle, steps, p, sd, epistemic;
    std::getline(row, t, ',');
    std::getline(row, vehicle, ',');
    std::getline(row, steps, ',');
    std::getline(row, p, ',');
    std::getline(row, sd, ',');
    std::getline(row, epistemic, ',');
    if (vehicle != "hv" || std::stoi(steps) != horizon) continue;
    out[std::lround(10.0 * std::stod(t))] = {std::stod(sd), std::stod(epistemic)};
  }
  return out;
}

TEST(Learning, EpistemicSigmaShrinksWhileWatchingAndGrowsBackWhereItExtrapolates) {
  const WorldSpec w = LoadWorld(std::string(MIXSIM_SOURCE_DIR) + "/worlds/emergency_braking.yaml",
                                {"controller.name=gp_mpc", "output.write_plan=true",
                                 "controller.extra_params.gp_mpc.residual_model=../models/human_hitl_residual.yaml"});
  const RunResult r = RunWorld(w, kPlugins);
  const std::map<long, Sigma> s = HvSigmaAtHorizon(r.files.at("plan.csv"), 6);
  ASSERT_GT(s.size(), 1000u);
  for (const auto& [k, x] : s) {
    ASSERT_GE(x.epistemic_m, 0.0) << k;
    ASSERT_LE(x.epistemic_m, x.total_m + 1e-12) << k;
  }
  const double first = s.at(0).epistemic_m, watched = s.at(40).epistemic_m;     // t = 0, 4 s
  const double beyond = s.at(300).epistemic_m, back = s.at(780).epistemic_m;      // t = 30, 78 s
  std::printf("epistemic sigma 6 steps ahead: %.3f m at t = 0, %.3f at 4 s, %.3f at 30 s, %.3f at 78 s\n", first,
              watched, beyond, back);
  EXPECT_LT(watched, 0.5 * first);  // watched: it shrank
  EXPECT_GT(beyond, 2.0 * watched);  // where the GP extrapolates: it grew back
  EXPECT_LT(back, 0.6 * beyond);     // back where it learns: it shrank again
}

}  // namespace
}  // namespace mixsim
