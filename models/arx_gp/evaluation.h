// `mixsim evaluate`: how well an ARX+GP model matches human runs (eq. 8).
#pragma once

#include <string>
#include <vector>

#include "models/arx_gp/arx_gp_model.h"
#include "models/hitl_data.h"

namespace mixsim {

// Eq. (8) on one run. arx: the open-loop ARX of the data protocol; corrected: ARX_k +
// mu(y_{k-1}, u_{k-1}) with the measured y (eq. 3b, as trained); driver: GpDriver (mean
// mode) free-running on the measured u from the run's first sample.
struct HvEvaluation {
  std::vector<double> t_s, measured_mps, arx_mps, corrected_mps, latent_std_mps, driver_mps;
  double rmse_arx_mps = 0.0;
  double rmse_corrected_mps = 0.0;
  double rmse_driver_mps = 0.0;
  int samples = 0;  // the RMSEs cover k >= first_sample
};
HvEvaluation EvaluateHvModel(const HvModel& model, const HitlRun& run, GpKind kind,
                             int first_sample = 4);

// Eq. (8) pieces accumulated over samples, so runs can be pooled point by point.
struct SquaredErrors {
  double sum_sq = 0.0;
  long n = 0;
  void Add(double e) {
    sum_sq += e * e;
    ++n;
  }
  void Add(const SquaredErrors& o) {
    sum_sq += o.sum_sq;
    n += o.n;
  }
  double Rmse() const;
};

// The scores `mixsim evaluate` prints and writes, for one run or pooled over runs:
// RMSE of the ARX, of the one-step corrected model and of the free-running driver, with
// the exact GP and with FITC, and the share of measured speeds inside the one-step ±2σ
// band (the GP's latent variance plus its noise variance: a measurement carries the
// noise the GP was trained with).
struct RunScores {
  std::string file;
  long n = 0;
  SquaredErrors arx, onestep_exact, onestep_fitc, rollout_exact, rollout_fitc;
  long inside_exact = 0, inside_fitc = 0;
  double Coverage(long inside) const;
  void Add(const RunScores& other);  // pools `other` into this
};
RunScores ScoreRun(const HvModel& model, const HitlRun& run);

struct EvaluationReport {
  std::string model;  // the model file as given
  std::vector<RunScores> runs;
  RunScores pooled;
  bool has_leave_one_out = false;
  std::vector<RunScores> leave_one_out_runs;
  RunScores leave_one_out_pooled;
  double prediction_ns_fitc = 0.0, prediction_ns_exact = 0.0;
};

// Prediction time per point (mean + variance), averaged over the training inputs.
double PredictionNsPerPoint(const HvModel& model, GpKind kind);

// `evaluate --json`: {"model", "runs": [...], "pooled", "leave_one_run_out": {"runs",
// "pooled"} (when asked), "prediction_ns_per_point": {"fitc", "exact"}}; each score
// object has file, n, rmse_arx, rmse_onestep_exact, rmse_onestep_fitc,
// rmse_rollout_exact, rmse_rollout_fitc, coverage_2sigma_exact, coverage_2sigma_fitc.
std::string EvaluationJson(const EvaluationReport& report);


}  // namespace mixsim
