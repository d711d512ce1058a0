// Training-test fixtures: a synthetic HITL log whose human is an idm driver, and
// small (fast) training options.
#pragma once

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "models/closed_loop.h"
#include "models/hitl_data.h"
#include "models/idm/idm_driver.h"
#include "models/idm/training.h"

namespace mixsim::test_support {

// A log whose human is an idm driver with `truth`, behind a leader that starts,
// cruises and brakes.
inline HitlRun SyntheticRun(const IdmParams& truth, const std::string& name, double cruise_mps) {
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

// Few evaluations, one OU theta, small ensembles.
inline IdmTrainOptions SmallOptions(std::uint64_t seed) {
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

}  // namespace mixsim::test_support
