// The receding-horizon controller of eq. (17): builds the step's QP, solves it with
// Ipopt from the shifted previous solution, checks the outcome, and applies either
// the plan's first accelerations or the fallback (fallback.h). nominal_mpc calls it
// with an empty HvCorrection; gp_mpc passes its GP's mean and variance terms.
#pragma once

#include <memory>
#include <vector>

#include "controllers/api/controller.h"
#include "controllers/mpc/condensed_qp.h"
#include "controllers/mpc/human_predictor.h"
#include "controllers/mpc/ipopt_qp_solver.h"
#include "controllers/mpc/mpc_config.h"
#include "controllers/mpc/platoon_qp.h"

namespace mixsim {

// One solve's prediction. Row-major [av][i]; accelerations for i = 0..N-1, states
// for i = 1..N.
struct MpcPlan {
  int num_avs = 0;
  int steps = 0;
  std::vector<double> accel_mps2;
  std::vector<double> v_mps;
  std::vector<double> p_m;
  std::vector<double> hv_v_mps;     // v^H_i, i = 0..N-1 (i = 0 is the measurement)
  std::vector<double> hv_p_mean_m;  // mu_i of (17d), i = 1..N
  std::vector<double> hv_p_var_m2;  // Sigma_i of (17e), i = 1..N
  std::vector<double> hv_p_var_epistemic_m2;  // its part from the learned residual f; empty: none
  std::vector<double> hv_gap_shortfall_m;  // slack of (17g), i = 1..N (0 where not imposed)
};

class PlatoonMpc {
 public:
  // Throws std::invalid_argument for a context it cannot control (no AV, T <= 0).
  PlatoonMpc(const ControllerContext& ctx, const MpcConfig& cfg);

  int horizon_steps() const { return cfg_.horizon_steps; }
  const MpcConfig& config() const { return cfg_; }
  const PlatoonQp& qp() const { return qp_; }

  // Back to the state right after construction: no plan, no warm start.
  void Reset();

  // Never throws: solver trouble is reported in diag and handled by the fallback.
  // With hv_prediction: model or oracle, `hv` gives only the quantile (0: nominal); the
  // MPC's own HumanPredictor (and learner, with cfg.residual) fills the prediction.
  void Step(const Observation& obs, const HvCorrection& hv, Command* cmd, Diagnostics* diag);

  // The last accepted plan and how many steps ago it was made (0: this step);
  // null before the first accepted solve. gp_mpc evaluates its GP along it.
  const MpcPlan* last_plan() const { return has_plan_ ? &plan_ : nullptr; }
  // The online learner of the human (null without cfg.residual), for diagnostics and tests.
  const OnlineResidual* learner() const { return learner_.get(); }
  int plan_age_steps() const { return plan_age_; }

 private:
  void StepUnchecked(const Observation& obs, const HvCorrection& hv, Command* cmd, Diagnostics* diag);
  // Makes a start point satisfy what it cheaply can: speed limits (17h) through its
  // accelerations, the equalities through its states, (17g) through its slacks. A
  // shifted plan violates them whenever the measured state differs from the
  // predicted one, and Ipopt then spends its first iterations on feasibility.
  void RepairStart(const Observation& obs, const HvCorrection& hv, std::vector<double>* start);
  // Builds plan_ from the accelerations in x_full_.
  void AcceptSolution(const Observation& obs, const HvCorrection& hv);
  void ApplyFallback(const Observation& obs, Command* cmd, Diagnostics* diag);
  bool ObservationUsable(const Observation& obs, std::string* why) const;
  // The last AV's accelerations of the previous plan, shifted to this step (its last
  // value held beyond its end; zeros without a plan): where the driver is linearised.
  std::vector<double> NominalLastAvAccel() const;
  const QpStructure& solver_structure() const {
    return condensed_ ? condensed_->structure() : qp_.structure();
  }

  ControllerContext ctx_;
  MpcConfig cfg_;
  PlatoonQp qp_;
  std::unique_ptr<CondensedQp> condensed_;  // null for the full formulation
  std::unique_ptr<IpoptQpSolver> solver_;
  std::unique_ptr<HumanPredictor> predictor_;  // hv_prediction: model or oracle
  std::unique_ptr<OnlineResidual> learner_;    // with cfg.residual: what is learned of this human
  double a_model_prev_ = 0.0;                  // the model's acceleration of the last step
  ResidualInput x_prev_{};                     // at the input it perceived
  bool observed_before_ = false;
  HvCorrection driver_hv_;                     // the prediction for this step

  QpData full_data_, condensed_data_;
  QpIterate iterate_;  // primal-dual point of the last accepted solve
  QpIterate start_, shifted_;  // this step's start candidates
  QpResult result_;
  std::vector<double> x_full_;  // full-space point of the accepted solve
  std::vector<double> terminal_speeds_;  // where the braking terminal set is linearised
  std::vector<double> assumed_p_m_;      // where the spacing terms assume the AVs in front
  MpcPlan plan_;
  bool has_plan_ = false;
  int plan_age_ = 0;
};

}  // namespace mixsim
