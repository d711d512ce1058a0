#include "models/gap_learned/training.h"

#include <cstdio>
#include <limits>
#include <stdexcept>

#include "models/gap_learned/gap_learned_driver.h"

namespace mixsim {
namespace {

// The nominal driver with `correction`, recording the features it sees at each step.
class RecordingDriver final : public DriverModel, public AccelerationCorrection {
 public:
  RecordingDriver(const IdmDriverOptions& nominal, const Correction& correction)
      : nominal_(nominal), correction_(correction) {}
  void Reset(const DriverInput& at_start, DriverState* state) const override {
    seen_.clear();
    nominal_.Reset(at_start, state);
  }
  DesiredMotion Step(const DriverInput& in, DriverState* state) const override {
    return nominal_.StepCorrected(in, state, this);
  }
  double MeanMps2(double gap_m, double v_mps, double lead_v_mps) const override {
    seen_.push_back(CorrectionFeatures{gap_m, v_mps - lead_v_mps, v_mps});
    return correction_.Mean(seen_.back());
  }
  const std::vector<CorrectionFeatures>& seen() const { return seen_; }

 private:
  IdmDriver nominal_;
  const Correction& correction_;
  mutable std::vector<CorrectionFeatures> seen_;  // one per Step since Reset
};

IdmDriverOptions MeanOptions(const IdmParams& p, const DriverAccelLimits& limits) {
  IdmDriverOptions o;
  o.params = p;
  o.limits = limits;
  return o;
}

// The closed-loop loss over `runs`, run i driven by nominal[i] plus `c`.
double LossOnRuns(const std::vector<IdmDriverOptions>& nominal, const Correction& c, const std::vector<HitlRun>& runs,
                  const IdmTrainOptions& o) {
  double sum = 0.0, n = 0.0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const double rows = static_cast<double>(runs[i].rows.size());
    sum += rows * ClosedLoopLoss(GapLearnedDriver(nominal[i], c), {runs[i]}, o);
    n += rows;
  }
  return sum / n;
}

}  // namespace

Correction FitCorrectionOnRollouts(const std::vector<IdmDriverOptions>& nominal, const std::vector<HitlRun>& runs,
                                   const GapLearnedTrainOptions& o, const CorrectionFitSettings& f) {
  if (nominal.size() != runs.size()) throw std::invalid_argument("FitCorrectionOnRollouts: one nominal per run");
  Correction c = Correction::Zero(o.basis), best = c;  // the zero correction first
  double best_loss = LossOnRuns(nominal, c, runs, o.idm);
  std::vector<CorrectionFeatures> x;
  std::vector<double> y;
  for (int it = 0; it < o.iterations; ++it) {
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const HitlRun& run = runs[i];
      const RecordingDriver driver(nominal[i], c);
      const ClosedLoopTrajectory tr = RolloutOnRun(driver, run, o.idm.protocol);
      const std::vector<CorrectionFeatures>& seen = driver.seen();
      for (std::size_t k = 0; k + 1 < run.rows.size(); ++k) {
        if (!(tr.v_mps[k] > 0.0)) continue;  // standing: the departure rule, not the correction
        const HitlRow& r = run.rows[k];
        const double dt = run.rows[k + 1].t_s - r.t_s;
        const double a_log = (run.rows[k + 1].hv_v_mps - r.hv_v_mps) / dt;
        const double g_sim = r.av2_p_m - tr.p_m[k], g_log = r.av2_p_m - r.hv_p_m;
        const double target =
            a_log + f.speed_gain_per_s * (r.hv_v_mps - tr.v_mps[k]) + f.gap_gain_per_s2 * (g_sim - g_log);
        x.push_back(seen[k]);
        y.push_back(c.Mean(seen[k]) + target - tr.a_mps2[k]);
      }
    }
    c = FitCorrection(o.basis, x, y, f.ridge);
    const double l = LossOnRuns(nominal, c, runs, o.idm);
    if (l < best_loss) {
      best_loss = l;
      best = c;
    }
  }
  return best;
}

GapLearnedModel TrainGapLearnedModel(const std::vector<HitlRun>& runs, const GapLearnedTrainOptions& o,
                                     GapLearnedTrainReport* report) {
  if (o.ridges.empty() || o.speed_gains_per_s.empty() || o.gap_gains_per_s2.empty()) {
    throw std::invalid_argument("TrainGapLearnedModel: an empty selection grid");
  }
  GapLearnedTrainReport local;
  GapLearnedTrainReport& rep = report ? *report : local;
  GapLearnedModel m;
  IdmTrainReport idm_report;
  m.nominal = TrainIdmModel(runs, o.idm, &idm_report);
  rep.log = idm_report.log;
  rep.evaluations = idm_report.evaluations;
  // Every run rolled out with the pooled profile (one correction for all profiles).
  const std::vector<IdmDriverOptions> nominal(runs.size(), MeanOptions(m.nominal.pooled, m.nominal.limits));

  CorrectionProvenance& t = m.training;
  t.iterations = o.iterations;
  t.speed_gain_grid = o.speed_gains_per_s;
  t.gap_gain_grid = o.gap_gains_per_s2;
  t.ridge_grid = o.ridges;
  std::vector<CorrectionFitSettings> grid;  // row-major over (k_v, k_p, lambda)
  for (const double kv : o.speed_gains_per_s) {
    for (const double kp : o.gap_gains_per_s2) {
      for (const double ridge : o.ridges) grid.push_back(CorrectionFitSettings{kv, kp, ridge});
    }
  }
  CorrectionFitSettings chosen = grid.front();
  if (runs.size() >= 2 && grid.size() >= 2) {
    // Inner leave-one-run-out: each training run scored by a correction fitted on the others.
    double n_total = 0.0;
    t.inner_loo_loss.assign(grid.size(), 0.0);
    for (std::size_t j = 0; j < runs.size(); ++j) {
      std::vector<HitlRun> rest;
      std::vector<IdmDriverOptions> rest_nominal;
      for (std::size_t i = 0; i < runs.size(); ++i) {
        if (i == j) continue;
        rest.push_back(runs[i]);
        rest_nominal.push_back(nominal[i]);
      }
      const double n = static_cast<double>(runs[j].rows.size());
      n_total += n;
      t.inner_loo_loss_zero += n * ClosedLoopLoss(IdmDriver(nominal[j]), {runs[j]}, o.idm);
      for (std::size_t g = 0; g < grid.size(); ++g) {
        const GapLearnedDriver d(nominal[j], FitCorrectionOnRollouts(rest_nominal, rest, o, grid[g]));
        t.inner_loo_loss[g] += n * ClosedLoopLoss(d, {runs[j]}, o.idm);
      }
    }
    t.inner_loo_loss_zero /= n_total;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t g = 0; g < grid.size(); ++g) {
      t.inner_loo_loss[g] /= n_total;
      if (t.inner_loo_loss[g] < best) {
        best = t.inner_loo_loss[g];
        chosen = grid[g];
      }
    }
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "correction: inner leave-one-run-out loss %.5f at k_v %g /s, k_p %g /s^2, ridge %g (no correction "
                  "%.5f)",
                  best, chosen.speed_gain_per_s, chosen.gap_gain_per_s2, chosen.ridge, t.inner_loo_loss_zero);
    rep.log.push_back(buf);
  }
  t.speed_gain_per_s = chosen.speed_gain_per_s;
  t.gap_gain_per_s2 = chosen.gap_gain_per_s2;
  t.ridge = chosen.ridge;
  m.correction = FitCorrectionOnRollouts(nominal, runs, o, chosen);
  char buf[200];
  std::snprintf(buf, sizeof buf, "correction: ridge %g, %d rounds; pooled-profile training loss %.5f (nominal %.5f)",
                t.ridge, o.iterations, ClosedLoopLoss(GapLearnedDriver(nominal.front(), m.correction), runs, o.idm),
                idm_report.pooled_loss);
  rep.log.push_back(buf);
  return m;
}

}  // namespace mixsim
