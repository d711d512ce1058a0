#include "models/arx_gp/evaluation.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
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

double SquaredErrors::Rmse() const { return n ? std::sqrt(sum_sq / static_cast<double>(n)) : 0.0; }

double RunScores::Coverage(long inside) const {
  return n ? static_cast<double>(inside) / static_cast<double>(n) : 0.0;
}

void RunScores::Add(const RunScores& o) {
  arx.Add(o.arx);
  onestep_exact.Add(o.onestep_exact);
  onestep_fitc.Add(o.onestep_fitc);
  rollout_exact.Add(o.rollout_exact);
  rollout_fitc.Add(o.rollout_fitc);
  inside_exact += o.inside_exact;
  inside_fitc += o.inside_fitc;
  n += o.n;
}

RunScores ScoreRun(const HvModel& model, const HitlRun& run) {
  RunScores s;
  s.file = run.name;
  const HvEvaluation ex = EvaluateHvModel(model, run, GpKind::kExact);
  const HvEvaluation fi = EvaluateHvModel(model, run, GpKind::kFitc);
  const double noise = model.exact().noise_var();
  const std::size_t first = ex.t_s.size() - static_cast<std::size_t>(ex.samples);
  for (std::size_t k = first; k < ex.t_s.size(); ++k) {
    const double y = ex.measured_mps[k];
    s.arx.Add(ex.arx_mps[k] - y);
    s.onestep_exact.Add(ex.corrected_mps[k] - y);
    s.onestep_fitc.Add(fi.corrected_mps[k] - y);
    s.rollout_exact.Add(ex.driver_mps[k] - y);
    s.rollout_fitc.Add(fi.driver_mps[k] - y);
    const double sd_ex = std::sqrt(ex.latent_std_mps[k] * ex.latent_std_mps[k] + noise);
    const double sd_fi = std::sqrt(fi.latent_std_mps[k] * fi.latent_std_mps[k] + noise);
    if (std::abs(ex.corrected_mps[k] - y) <= 2.0 * sd_ex) ++s.inside_exact;
    if (std::abs(fi.corrected_mps[k] - y) <= 2.0 * sd_fi) ++s.inside_fitc;
    ++s.n;
  }
  return s;
}

double PredictionNsPerPoint(const HvModel& m, GpKind kind) {
  GpWorkspace ws = m.MakeWorkspace(kind);
  const Eigen::MatrixXd& x = m.training_inputs();
  const int reps = kind == GpKind::kFitc ? 200 : 2;
  volatile double sink = 0.0;  // keeps the loop from being optimised away
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < reps; ++r) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      sink = sink + m.Correction(kind, x(i, 0), x(i, 1), &ws).latent_var;
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return 1e9 * s / (static_cast<double>(reps) * static_cast<double>(x.rows()));
}

namespace {

nlohmann::ordered_json ScoresJson(const RunScores& s) {
  return {{"file", s.file},
          {"n", s.n},
          {"rmse_arx", s.arx.Rmse()},
          {"rmse_onestep_exact", s.onestep_exact.Rmse()},
          {"rmse_onestep_fitc", s.onestep_fitc.Rmse()},
          {"rmse_rollout_exact", s.rollout_exact.Rmse()},
          {"rmse_rollout_fitc", s.rollout_fitc.Rmse()},
          {"coverage_2sigma_exact", s.Coverage(s.inside_exact)},
          {"coverage_2sigma_fitc", s.Coverage(s.inside_fitc)}};
}

nlohmann::ordered_json ScoresJson(const std::vector<RunScores>& runs) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const RunScores& s : runs) a.push_back(ScoresJson(s));
  return a;
}

}  // namespace

std::string EvaluationJson(const EvaluationReport& r) {
  nlohmann::ordered_json j;
  j["model"] = r.model;
  j["runs"] = ScoresJson(r.runs);
  j["pooled"] = ScoresJson(r.pooled);
  if (r.has_leave_one_out) {
    j["leave_one_run_out"] = {{"runs", ScoresJson(r.leave_one_out_runs)},
                              {"pooled", ScoresJson(r.leave_one_out_pooled)}};
  }
  j["prediction_ns_per_point"] = {{"fitc", std::round(r.prediction_ns_fitc)},
                                  {"exact", std::round(r.prediction_ns_exact)}};
  return j.dump(2) + "\n";
}

}  // namespace mixsim
