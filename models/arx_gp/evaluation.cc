#include "models/arx_gp/evaluation.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "models/arx_gp/arx_gp_driver.h"

namespace mixsim {

HvEvaluation EvaluateHvModel(const HvModel& model, const HitlRun& run, GpKind kind,
                             int first_sample) {
  const std::vector<double> u = run.LastAvSpeed(), y = run.HvSpeed();
  const std::size_t n = u.size();
  HvEvaluation e;
  e.arx_mps = ArxOpenLoop(model.arx(), u);
  e.measured_mps = y;
  e.t_s.resize(n);
  e.corrected_mps.resize(n);
  e.latent_std_mps.assign(n, 0.0);
  e.driver_mps.resize(n);
  GpWorkspace ws = model.MakeWorkspace(kind);
  for (std::size_t k = 0; k < n; ++k) {
    e.t_s[k] = run.rows[k].t_s;
    e.corrected_mps[k] = e.arx_mps[k];
    if (k >= 1) {  // (3b) with the measured a_{k-1}, as in training
      const GpPrediction p = model.Correction(kind, y[k - 1], u[k - 1], &ws);
      e.corrected_mps[k] += p.mean;
      e.latent_std_mps[k] = std::sqrt(p.latent_var);
    }
  }
  // Non-owning: the driver lives only inside this call.
  const ArxGpDriver driver(std::shared_ptr<const HvModel>(std::shared_ptr<const HvModel>(), &model),
                           GpDriverOptions{kind, GpDriverMode::kMean, 1, false});
  if (n > 0) {
    // Free-running: the driver sees its own previous output as its speed (eq. 10a).
    DriverState state;
    DriverInput in;
    in.v_mps = y[0];
    in.front_v_mps = u[0];
    driver.Reset(in, &state);
    e.driver_mps[0] = y[0];
    for (std::size_t k = 0; k + 1 < n; ++k) {
      in.v_mps = e.driver_mps[k];
      in.front_v_mps = u[k];
      e.driver_mps[k + 1] = driver.Step(in, &state).v_end_mps;
    }
  }
  double s_arx = 0.0, s_cor = 0.0, s_drv = 0.0;
  for (std::size_t k = static_cast<std::size_t>(std::max(0, first_sample)); k < n; ++k) {
    s_arx += std::pow(e.arx_mps[k] - y[k], 2);  // (8)
    s_cor += std::pow(e.corrected_mps[k] - y[k], 2);
    s_drv += std::pow(e.driver_mps[k] - y[k], 2);
    ++e.samples;
  }
  if (e.samples > 0) {
    e.rmse_arx_mps = std::sqrt(s_arx / e.samples);
    e.rmse_corrected_mps = std::sqrt(s_cor / e.samples);
    e.rmse_driver_mps = std::sqrt(s_drv / e.samples);
  }
  return e;
}

}  // namespace mixsim
