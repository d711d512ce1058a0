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


}  // namespace mixsim
