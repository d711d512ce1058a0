// `mixsim train --type idm`: the idm driver fitted to HITL logs in closed loop
// (docs/hv_model.md). The loss is the rollout's, over every sample of the training
// runs (closed-loop protocol of models/closed_loop.h; g = logged-convention gap):
//   L = MSE_v / 1.8^2 + w_g mean((20 ln(max(g_sim, 1) / g_log))^2) / 11.5^2
//       + 10 mean(max(0, 6 - g_sim)^2)
// (the gap term on a log scale, about metres at a 20 m gap; a soft barrier before the
// 5 m collision gap). NLopt GN_CRS2_LM (global, seeded) then LN_BOBYQA from its best.
// Keys in `fixed` are held, not fitted (b_comf_mps2, lag_s: docs/hv_model.md says why).
// Profiles and population: the hierarchical fit of models/idm/population_fit.h over the
// drivers of the runs (scenario<S>_driver<D>.csv), the population keys varying between
// drivers around the pooled fit's other keys; a driver's profile is its posterior mode.
// Sample mode: for each OU theta, sigma is bisected so that the ensemble's ±2σ band
// covers `coverage_target` of the training speeds; the theta with the narrowest band wins.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "models/closed_loop.h"
#include "models/hitl_data.h"
#include "models/idm/model_file.h"
#include "models/idm/population_fit.h"

namespace mixsim {

struct IdmTrainOptions {
  std::uint64_t seed = 42;
  double gap_weight = 0.5;
  int global_max_eval = 4000;  // times max(1, dimensions / 6)
  int local_max_eval = 3000;
  // Held at these values instead of fitted (docs/hv_model.md, "Keys at a bound"):
  // b_comf_mps2: the loss is flat around its optimum (8.5 m/s^2, 1.3e-5 below the value
  // at the vehicle's braking limit 8, where it is held); lag_s: below the logs' 0.1 s
  // sample period the lag has no effect (the loss is the same to 1e-6 for 0.02-0.08 s),
  // so it is held at the 0.064 s an earlier free fit reached.
  std::map<std::string, double> fixed = {{"b_comf_mps2", 8.0}, {"lag_s", 0.064}};
  // The hierarchical model of the drivers (empty keys: no profiles, no population).
  PopulationFitOptions population;
  DriverAccelLimits limits;
  ClosedLoopOptions protocol;
  bool calibrate_ou = true;
  std::vector<double> ou_thetas_s = {1.0, 2.0, 4.0, 8.0};
  double coverage_target = 0.94;
  int bisection_steps = 11;
  double sigma_max_mps2 = 3.0;
  int calibration_members = 60;  // during the bisection; the final check uses protocol.members
  std::uint64_t calibration_seed = 7;
};

struct IdmTrainReport {
  std::vector<std::string> log;  // one line per step, for the CLI to print
  double pooled_loss = 0.0;
  int evaluations = 0;
};

// The closed-loop loss of `driver` (mean mode) on `runs` (the header's L).
double ClosedLoopLoss(const DriverModel& driver, const std::vector<HitlRun>& runs, const IdmTrainOptions& options);

// The closed-loop loss of `params` on `runs` (the header's L).
double IdmClosedLoopLoss(const IdmParams& params, const std::vector<HitlRun>& runs,
                         const IdmTrainOptions& options);

HumanModel TrainIdmModel(const std::vector<HitlRun>& runs, const IdmTrainOptions& options = {},
                         IdmTrainReport* report = nullptr);

}  // namespace mixsim
