// Everything that changes during a run. The renderer and the logger only read it.
#pragma once

#include <cstdint>
#include <vector>

#include "controllers/api/controller.h"
#include "models/arx.h"

namespace mixsim {

struct SimState {
  std::int64_t step = 0;
  double t_s = 0.0;
  std::vector<double> av_p_m, av_v_mps;
  std::vector<double> av_a_mps2;  // applied over [t_{k-1}, t_k] (0 at the start)
  double hv_p_m = 0.0, hv_v_mps = 0.0;
  double hv_a_mps2 = 0.0;         // over [t_{k-1}, t_k]
  History4 hv_v_hist_mps{};       // v^H_k .. v^H_{k-3}
  History4 last_av_v_hist_mps{};  // v^{N_a}_k .. v^{N_a}_{k-3}
};

// What one control step did: the command it applied from t_k and how it was found.
struct StepRecord {
  std::int64_t step = 0;
  double t_s = 0.0;
  double v_ref_mps = 0.0;        // reference at t_k
  Command command;               // as applied by the plant (after saturation)
  double hv_a_mps2 = 0.0;        // the HV's acceleration over [t_k, t_{k+1}]
  Diagnostics diagnostics;
  double controller_time_s = 0.0;  // wall clock of Controller::Step()
};

}  // namespace mixsim
