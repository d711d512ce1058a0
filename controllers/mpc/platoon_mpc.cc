#include "controllers/mpc/platoon_mpc.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>

#include "common/format.h"
#include "controllers/mpc/fallback.h"
#include "controllers/mpc/feasibility.h"

namespace mixsim {
namespace {

const ControllerContext& Checked(const ControllerContext& ctx) {
  if (ctx.num_avs < 1) throw std::invalid_argument("platoon mpc: needs at least one AV");
  if (!(ctx.dt_s > 0.0)) throw std::invalid_argument("platoon mpc: dt_s must be > 0");
  return ctx;
}

QpSolverOptions SolverOptions(const MpcConfig& cfg) {
  QpSolverOptions o;
  o.tol = cfg.tol;
  o.max_iter = cfg.max_iter;
  return o;
}

// A prediction of the human that is not a number (a GP fed a non-finite input, a model
// gone wrong) must not become "no uncertainty": it is a fault of this step.
void RequireFinite(const HvCorrection& hv, int n) {
  auto check = [n](const std::vector<double>& v, const char* what) {
    for (int i = 0; i < static_cast<int>(v.size()) && i < n; ++i) {
      if (!std::isfinite(v[i])) {
        throw std::domain_error(std::string("the HV prediction is not finite: ") + what + " at step " +
                                std::to_string(i + 1) + " is " + FormatShortest(v[i]));
      }
    }
  };
  check(hv.mean_offset_mps, "GP mean");
  check(hv.variance_m2ps2, "GP variance");
  check(hv.driver.p_m, "position");
  check(hv.driver.p_var_m2, "position variance");
  check(hv.driver.dp_du, "sensitivity");
}

}  // namespace

PlatoonMpc::PlatoonMpc(const ControllerContext& ctx, const MpcConfig& cfg)
    : ctx_(Checked(ctx)), cfg_(cfg), qp_(ctx, cfg) {
  const QpStructure* solved = &qp_.structure();
  if (cfg.ResolvedFormulation() == QpFormulation::kCondensed) {
    condensed_ = std::make_unique<CondensedQp>(qp_.structure(), qp_.num_free());
    solved = &condensed_->structure();
  }
  solver_ = std::make_unique<IpoptQpSolver>(*solved, SolverOptions(cfg));
  if (cfg.hv_prediction != HvPredictionKind::kArx) {
    if (!cfg.hv_model) throw std::invalid_argument("platoon mpc: hv_prediction model or oracle needs a human model");
    predictor_ = std::make_unique<HumanPredictor>(ctx, cfg.horizon_steps, cfg.hv_model);
    if (cfg.residual) learner_ = std::make_unique<OnlineResidual>(cfg.residual, ctx.dt_s);
  }
  x_full_.assign(qp_.structure().num_vars, 0.0);
}

void PlatoonMpc::Reset() {
  // A new solver, so that nothing Ipopt keeps between solves carries over.
  solver_ = std::make_unique<IpoptQpSolver>(solver_structure(), SolverOptions(cfg_));
  full_data_ = QpData{};
  condensed_data_ = QpData{};
  iterate_ = QpIterate{};
  start_ = QpIterate{};
  shifted_ = QpIterate{};
  result_ = QpResult{};
  x_full_.assign(qp_.structure().num_vars, 0.0);
  plan_ = MpcPlan{};
  has_plan_ = false;
  plan_age_ = 0;
  if (predictor_) predictor_->Reset();
  if (learner_) learner_->Reset();
  observed_before_ = false;
  driver_hv_ = HvCorrection{};
}

std::vector<double> PlatoonMpc::NominalLastAvAccel() const {
  const int n = cfg_.horizon_steps;
  std::vector<double> u(n, 0.0);
  if (!has_plan_) return u;
  const double* a = &plan_.accel_mps2[(ctx_.num_avs - 1) * n];
  for (int j = 0; j < n; ++j) u[j] = a[std::min(j + plan_age_ + 1, n - 1)];
  return u;
}

bool PlatoonMpc::ObservationUsable(const Observation& obs, std::string* why) const {
  const size_t na = static_cast<size_t>(ctx_.num_avs);
  if (obs.av_p_m.size() != na || obs.av_v_mps.size() != na) {
    *why = "observation has " + std::to_string(obs.av_p_m.size()) + " AV positions and " +
           std::to_string(obs.av_v_mps.size()) + " speeds, expected " + std::to_string(na);
    return false;
  }
  if (obs.v_ref_mps.size() < static_cast<size_t>(cfg_.horizon_steps)) {
    *why = "observation has " + std::to_string(obs.v_ref_mps.size()) +
           " reference samples, expected " + std::to_string(cfg_.horizon_steps);
    return false;
  }
  return true;
}

void PlatoonMpc::Step(const Observation& obs, const HvCorrection& hv, Command* cmd,
                      Diagnostics* diag) {
  *diag = Diagnostics{};
  cmd->av_a_mps2.assign(ctx_.num_avs, 0.0);
  try {
    std::string why;
    const bool usable = ObservationUsable(obs, &why);
    // Every step the model's copy sees what the human sees, so it keeps up, and the
    // learner takes the new measurement.
    double p_hv = obs.hv_p_m, v_hv = obs.hv_v_mps;
    if (predictor_ && obs.av_p_m.size() == static_cast<size_t>(ctx_.num_avs) &&
        obs.av_v_mps.size() == obs.av_p_m.size()) {
      if (learner_) {
        if (observed_before_) learner_->Advance(a_model_prev_, x_prev_);
        // A perfect sensor still leaves rounding: a floor keeps the filter's gains finite.
        learner_->Measure(obs.hv_p_m, obs.hv_v_mps, std::max(ctx_.hv_sensor.gap_std_m, 1e-3),
                          std::max(ctx_.hv_sensor.speed_std_mps, 1e-3));
        p_hv = learner_->mean()[OnlineResidual::kP];
        v_hv = learner_->mean()[OnlineResidual::kV];
      }
      v_hv = std::max(0.0, v_hv);
      a_model_prev_ = predictor_->Observe(obs, p_hv, v_hv, &x_prev_);
      observed_before_ = true;
    }
    if (!usable) {
      // Without one position and speed per AV no law can act: zeros, and say why.
      diag->status = SolveStatus::kFailed;
      diag->fallback_used = true;
      diag->message = why;
      if (obs.av_p_m.size() == cmd->av_a_mps2.size() && obs.av_v_mps.size() == cmd->av_a_mps2.size()) {
        ApplyFallback(obs, cmd, diag);
      }
      return;
    }
    const HvCorrection* used = &hv;
    if (predictor_) {
      driver_hv_.quantile = hv.quantile;
      predictor_->Predict(obs, p_hv, v_hv, NominalLastAvAccel(), learner_.get(), &driver_hv_.driver);
      used = &driver_hv_;
    }
    RequireFinite(*used, cfg_.horizon_steps);
    StepUnchecked(obs, *used, cmd, diag);
    for (double& a : cmd->av_a_mps2) a = std::clamp(a, ctx_.limits.a_min_mps2, ctx_.limits.a_max_mps2);
  } catch (const std::exception& e) {
    // Whatever threw, the step still gets a command from the fallback (or, should that
    // throw too, coasting), never what was half written.
    diag->status = SolveStatus::kFailed;
    diag->message = std::string("mpc exception: ") + e.what();
    cmd->av_a_mps2.assign(ctx_.num_avs, 0.0);
    try {
      ApplyFallback(obs, cmd, diag);
    } catch (const std::exception& again) {
      cmd->av_a_mps2.assign(ctx_.num_avs, 0.0);
      diag->fallback_used = true;
      diag->message += std::string("; fallback failed too (") + again.what() + "): coasting";
    }
    for (double& a : cmd->av_a_mps2) a = std::clamp(a, ctx_.limits.a_min_mps2, ctx_.limits.a_max_mps2);
  }
}

void PlatoonMpc::StepUnchecked(const Observation& obs, const HvCorrection& hv, Command* cmd,
                               Diagnostics* diag) {
  const int nz = qp_.num_free();
  std::string why;
  if (CertainlyInfeasible(ctx_, cfg_, obs, &why)) {
    diag->status = SolveStatus::kInfeasible;
    diag->message = why;
    ApplyFallback(obs, cmd, diag);
    return;
  }
  // The braking terminal set is linearised, on the leader's side, at the speeds the
  // recursive-feasibility candidate (the last plan shifted, then braking) has at step N.
  // The same candidate's positions are where a spacing policy assumes the AVs in front.
  const std::vector<double>* terminal = nullptr;
  const std::vector<double>* assumed = nullptr;
  if (has_plan_ && (qp_.terminal_braking() || cfg_.spacing != SpacingPolicy::kNone)) {
    const int n = cfg_.horizon_steps;
    const std::vector<double> a = ShiftedPlanThenBraking(ctx_, obs, plan_.accel_mps2, n, plan_age_ + 1);
    terminal_speeds_ = obs.av_v_mps;
    assumed_p_m_.assign(static_cast<std::size_t>(ctx_.num_avs) * n, 0.0);
    for (int av = 0; av < ctx_.num_avs; ++av) {
      double p = obs.av_p_m[av];
      for (int i = 0; i < n; ++i) {  // (9): p_{i+1} = p_i + T v_i, v_{i+1} = v_i + T acc_i
        p += ctx_.dt_s * terminal_speeds_[av];
        terminal_speeds_[av] += ctx_.dt_s * a[av * n + i];
        assumed_p_m_[av * n + i] = p;
      }
    }
    if (qp_.terminal_braking()) terminal = &terminal_speeds_;
    assumed = &assumed_p_m_;
  }
  const bool relaxed = qp_.Update(obs, hv, &full_data_, terminal, assumed);
  const QpData* data = &full_data_;
  if (condensed_) {
    condensed_->Update(full_data_, &condensed_data_);
    data = &condensed_data_;
  }

  // Two start points from the last accepted solve: held as it was, and shifted by
  // the steps since. Shifting is right when the plan is being followed; with a
  // short horizon the optimal plan is often nearly the same from step to step
  // (it keeps postponing the same manoeuvre), and then the held one is the closer.
  // The one with the better merit on this step's QP is used.
  // A plan older than the horizon has nothing left to shift, and its multipliers
  // describe another situation: a cold start then needs fewer iterations.
  QpIterate* start = &start_;
  if (cfg_.warm_start && !iterate_.empty() && plan_age_ < cfg_.horizon_steps) {
    start_ = iterate_;
    RepairStart(obs, hv, &start_.x);
    shifted_ = iterate_;
    for (int k = 0; k <= plan_age_; ++k) ShiftIterate(solver_structure(), &shifted_);
    RepairStart(obs, hv, &shifted_.x);
    const double w = cfg_.slack_weight;
    if (QpMerit(solver_structure(), *data, shifted_.x, w) < QpMerit(solver_structure(), *data, start_.x, w)) {
      start = &shifted_;
    }
  } else {
    start_ = QpIterate{};  // primal only: a cold start
    start_.x.assign(solver_structure().num_vars, 0.0);
    RepairStart(obs, hv, &start_.x);
  }

  solver_->Solve(*data, start, &result_);
  diag->status = result_.status;
  diag->iterations = result_.iterations;
  diag->message = result_.message;

  if (!IsSuccess(result_.status)) {
    ApplyFallback(obs, cmd, diag);
    return;
  }
  std::copy(result_.iterate.x.begin(), result_.iterate.x.begin() + nz, x_full_.begin());
  AcceptSolution(obs, hv);
  std::swap(iterate_, result_.iterate);

  const int n = cfg_.horizon_steps;
  for (int av = 0; av < ctx_.num_avs; ++av) cmd->av_a_mps2[av] = plan_.accel_mps2[av * n];
  diag->plan_steps = n;
  diag->plan_av_p_m = plan_.p_m;
  diag->plan_hv_p_m = plan_.hv_p_mean_m;
  diag->plan_hv_std_m.resize(n);
  for (int i = 0; i < n; ++i) diag->plan_hv_std_m[i] = std::sqrt(plan_.hv_p_var_m2[i]);
  diag->plan_hv_epistemic_std_m.clear();
  for (const double var : plan_.hv_p_var_epistemic_m2) diag->plan_hv_epistemic_std_m.push_back(std::sqrt(var));
  diag->slack_max_m = *std::max_element(plan_.hv_gap_shortfall_m.begin(), plan_.hv_gap_shortfall_m.end());
  // A plan that could not keep the AV-HV gap is a compromise, not an optimum of (17).
  if (diag->slack_max_m > cfg_.slack_tolerance_m) diag->status = SolveStatus::kSolvedWithSlack;
  // A plan that could not hold Delta (the measured state left it out of reach) says so.
  if (relaxed) {
    diag->status = SolveStatus::kSolvedRelaxed;
    diag->message = "AV-AV rows relaxed: the measured state leaves Delta out of reach";
  }
}

void PlatoonMpc::RepairStart(const Observation& obs, const HvCorrection& hv, std::vector<double>* start) {
  const int n = cfg_.horizon_steps, na = ctx_.num_avs, nz = qp_.num_free();
  const VehicleLimits& lim = ctx_.limits;
  const double T = ctx_.dt_s;
  std::vector<double>& x = x_full_;
  std::copy(start->begin(), start->begin() + nz, x.begin());
  for (int av = 0; av < na; ++av) {
    double v = obs.av_v_mps[av];
    for (int i = 0; i < n; ++i) {
      double& a = x[qp_.accel_var(av, i)];
      a = std::clamp(a, lim.a_min_mps2, lim.a_max_mps2);
      double v_max = lim.v_max_mps;
      if (av == 0 && static_cast<int>(obs.v_limit_mps.size()) > i) {
        v_max = std::min(v_max, std::max(obs.v_limit_mps[i], obs.av_v_mps[0] + T * lim.a_min_mps2 * (i + 1)));
      }
      if (v + T * a > v_max) a = std::max(lim.a_min_mps2, (v_max - v) / T);
      if (v + T * a < lim.v_min_mps) a = std::min(lim.a_max_mps2, (lim.v_min_mps - v) / T);
      v += T * a;
    }
  }
  // (17f): the shifted plan's new last step can close a gap below Delta (the old
  // plan did not constrain what follows its horizon). p_i depends on acc_{i-2} with
  // weight T^2, so braking the follower there restores the gap at i and leaves the
  // earlier steps alone; front to back, because a follower braking closes the gap
  // behind it.
  for (int i = std::max(qp_.gap_from(), 2); i <= n && na > 1; ++i) {
    qp_.Rollout(obs, hv, &x);
    for (int av = 1; av < na; ++av) {
      const double gap = x[qp_.pos(av - 1, i)] - x[qp_.pos(av, i)];
      const double want = ctx_.delta_m + cfg_.gap_margin_m;
      if (gap >= want) continue;
      double& a = x[qp_.accel_var(av, i - 2)];
      const double v_before = i - 2 == 0 ? obs.av_v_mps[av] : x[qp_.vel(av, i - 2)];
      const double lowest = std::max(lim.a_min_mps2, (lim.v_min_mps - v_before) / T);
      const double a_new = std::min(a, std::max(lowest, a - (want - gap) / (T * T)));
      for (int j = i; j <= n; ++j) x[qp_.pos(av, j)] -= (a - a_new) * T * T * (j - i + 1);
      a = a_new;
    }
  }
  qp_.Rollout(obs, hv, &x);
  const std::vector<double> var = qp_.HvVariance(hv);
  for (int i = qp_.gap_from(); i <= n; ++i) {
    const double gap = x[qp_.pos(na - 1, i)] - qp_.HvPositionAt(x, hv, i);
    double& s = x[qp_.slack(i)];
    s = std::max(s, qp_.HvGapBound(hv, var, i) - gap);
  }
  std::copy(x.begin(), condensed_ ? x.begin() + nz : x.end(), start->begin());
}

void PlatoonMpc::AcceptSolution(const Observation& obs, const HvCorrection& hv) {
  const int n = cfg_.horizon_steps, na = ctx_.num_avs;
  const VehicleLimits& lim = ctx_.limits;
  std::vector<double>& x = x_full_;
  // Ipopt may sit a hair outside a bound (bound_relax_factor); clamp, then
  // recompute the states so the plan satisfies (9) exactly.
  for (int av = 0; av < na; ++av) {
    for (int i = 0; i < n; ++i) x[qp_.accel_var(av, i)] = std::clamp(x[qp_.accel_var(av, i)], lim.a_min_mps2, lim.a_max_mps2);
  }
  qp_.Rollout(obs, hv, &x);

  MpcPlan& p = plan_;
  p.num_avs = na;
  p.steps = n;
  p.accel_mps2.resize(na * n);
  p.v_mps.resize(na * n);
  p.p_m.resize(na * n);
  for (int av = 0; av < na; ++av) {
    for (int i = 0; i < n; ++i) {
      p.accel_mps2[av * n + i] = x[qp_.accel_var(av, i)];
      p.v_mps[av * n + i] = x[qp_.vel(av, i + 1)];
      p.p_m[av * n + i] = x[qp_.pos(av, i + 1)];
    }
  }
  p.hv_v_mps.resize(n);
  p.hv_p_mean_m.resize(n);
  for (int i = 0; i < n; ++i) p.hv_v_mps[i] = qp_.HvSpeedAt(x, obs, hv, i);
  for (int i = 1; i <= n; ++i) p.hv_p_mean_m[i - 1] = qp_.HvPositionAt(x, hv, i);
  p.hv_p_var_m2 = qp_.HvVariance(hv);
  p.hv_p_var_epistemic_m2 = qp_.predicts_with_driver() ? hv.driver.p_var_epistemic_m2 : std::vector<double>{};
  p.hv_p_var_epistemic_m2.resize(p.hv_p_var_epistemic_m2.empty() ? 0 : n, 0.0);
  p.hv_gap_shortfall_m.assign(n, 0.0);
  for (int i = qp_.gap_from(); i <= n; ++i) {
    // The slack the plan needs, from the rolled-out states rather than Ipopt's s_i,
    // which an interior point leaves slightly positive.
    const double gap = x[qp_.pos(na - 1, i)] - p.hv_p_mean_m[i - 1];
    p.hv_gap_shortfall_m[i - 1] = std::max(0.0, qp_.HvGapBound(hv, p.hv_p_var_m2, i) - gap);
  }
  has_plan_ = true;
  plan_age_ = 0;
}

void PlatoonMpc::ApplyFallback(const Observation& obs, Command* cmd, Diagnostics* diag) {
  diag->fallback_used = true;
  const int n = cfg_.horizon_steps;
  if (has_plan_) ++plan_age_;
  std::string note;
  bool from_plan = false;
  if (has_plan_ && qp_.has_terminal_rows() && plan_age_ < n) {
    // The plan's next step, applied while the plan continued by full braking keeps every
    // hard constraint (README); once the plan is used up the gap-keeping law, which
    // watches the human, takes over rather than braking the platoon to a stop.
    const std::vector<double> a = ShiftedPlanThenBraking(ctx_, obs, plan_.accel_mps2, n, plan_age_);
    if (PlanStillFeasible(ctx_, cfg_, obs, a, n, 0)) {
      for (int av = 0; av < ctx_.num_avs; ++av) cmd->av_a_mps2[av] = a[av * n];
      note = "fallback: previous plan shifted by " + std::to_string(plan_age_) + " steps";
      from_plan = true;
    }
  } else if (has_plan_ && PlanStillFeasible(ctx_, cfg_, obs, plan_.accel_mps2, n, plan_age_)) {
    for (int av = 0; av < ctx_.num_avs; ++av) cmd->av_a_mps2[av] = plan_.accel_mps2[av * n + plan_age_];
    note = "fallback: previous plan shifted by " + std::to_string(plan_age_) + " steps";
    from_plan = true;
  }
  if (!from_plan) {
    cmd->av_a_mps2 = GapKeepingCommand(ctx_, cfg_, obs);
    note = "fallback: gap-keeping law";
  }
  diag->message = diag->message.empty() ? note : diag->message + "; " + note;
}

}  // namespace mixsim
