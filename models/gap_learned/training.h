// `mixsim train --type gap_learned`: the idm nominal model (models/idm/training.h:
// pooled fit, driver profiles, OU calibration) plus its correction, fitted on rollout
// error, not one step ahead (docs/hv_model.md), DAgger-style:
//   1. roll the pooled profile (with the current correction, zero at first) out on every
//      training run on the closed-loop protocol (models/closed_loop.h);
//   2. at each visited (simulated) state x_k with v_k > 0 label the correction that would
//      have steered the simulation back toward the log:
//        y_k = c(x_k) + a_log,k + k_v (v_log,k - v_k) + k_p (g_k - g_log,k) - a_k,
//      a_log,k = (v_log,k+1 - v_log,k) / dt_k, a_k the simulated acceleration;
//   3. add (x_k, y_k) to the data of all rounds and refit the Bayesian linear correction
//      (FitCorrection, ridge lambda); repeat `iterations` times. The result is the round
//      (or the zero correction) with the lowest closed-loop loss on `runs`: a refit on
//      aggregated labels can make the rollout worse.
// (k_v, k_p, lambda) are chosen from their grids by an inner leave-one-run-out on the
// training runs (the closed-loop loss L of models/idm/training.h on each inner held-out
// run, the nominal model fitted once on all training runs); a ridge grid that reaches
// large values lets the selection shrink the correction to about zero when it does not
// help. Deterministic.
#pragma once

#include <string>
#include <vector>

#include "models/gap_learned/model_file.h"
#include "models/idm/training.h"

namespace mixsim {

struct GapLearnedTrainOptions {
  IdmTrainOptions idm;  // the nominal model, the loss and the protocol
  CorrectionBasis basis;
  int iterations = 4;
  std::vector<double> speed_gains_per_s = {0.5, 2.0};  // k_v
  std::vector<double> gap_gains_per_s2 = {0.05, 0.2};  // k_p
  std::vector<double> ridges = {1.0, 10.0, 100.0, 1e3, 1e4, 1e5, 1e6};
};

struct GapLearnedTrainReport {
  std::vector<std::string> log;
  int evaluations = 0;  // closed-loop rollouts of the nominal fit's training set
};

// One point of the selection grid.
struct CorrectionFitSettings {
  double speed_gain_per_s = 0.5;
  double gap_gain_per_s2 = 0.05;
  double ridge = 1.0;
};

// The correction fitted on `runs` with `settings` (steps 1-3), run i rolled out around
// nominal[i] (mean mode).
Correction FitCorrectionOnRollouts(const std::vector<IdmDriverOptions>& nominal, const std::vector<HitlRun>& runs,
                                   const GapLearnedTrainOptions& options, const CorrectionFitSettings& settings);

GapLearnedModel TrainGapLearnedModel(const std::vector<HitlRun>& runs, const GapLearnedTrainOptions& options = {},
                                     GapLearnedTrainReport* report = nullptr);

}  // namespace mixsim
