// A small fixed run for the render tests: two AVs and the HV, 2 s at 10 Hz, with a
// plan (AVs' planned positions, the HV's mean and a growing σ) at every step.
#pragma once

#include "render/run_log.h"

namespace mixsim::render {

inline RunLog TestRun() {
  RunLog log;
  log.vehicles = {"av1", "av2", "hv"};
  log.controller = "gp_mpc";
  log.world_name = "test";
  log.delta_m = 10.0;
  for (int k = 0; k <= 20; ++k) {
    LogRow r;
    r.t_s = 0.1 * k;
    r.v_ref_mps = 20.0;
    const double v = 20.0 - 0.5 * r.t_s;
    r.p_m = {100.0 + v * r.t_s, 86.0 + v * r.t_s, 71.0 + (v + 0.5) * r.t_s};
    r.v_mps = {v, v, v + 0.5};
    r.a_mps2 = {-0.5, -0.5, -0.5};
    r.gap_m = {r.p_m[0] - r.p_m[1], r.p_m[1] - r.p_m[2]};
    std::vector<PlanTrack> plan(3);
    for (int i = 1; i <= 6; ++i) {
      for (int veh = 0; veh < 3; ++veh) {
        plan[veh].p_m.push_back(r.p_m[veh] + 0.1 * i * r.v_mps[veh]);
        plan[veh].std_m.push_back(veh == 2 ? 0.4 * i : 0.0);
      }
    }
    log.rows.push_back(r);
    log.plans.push_back(plan);
    log.controller_time_s.push_back(k < 20 ? 1.25e-3 : std::nan(""));
  }
  return log;
}

}  // namespace mixsim::render
