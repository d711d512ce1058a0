// The MPC's prediction of the HV with an IDM-family model of the human: the controller's
// own prior (hv_prediction: model, a model file of models/), or the true human's drawn
// profile (hv_prediction: oracle, a labelled diagnostic). Nothing here sees the
// simulated human: the model's copy is fed, every control step, what the MPC measures (the
// gap to the last AV, the human's speed as estimated), and keeps the memory the model's
// rules need (reaction delay, departure, actuation lag: the rules of
// models/idm/idm_driver.h, with which its steps agree bit for bit; a test checks it).
//
// For a solve the copy is rolled forward along the last AV's nominal accelerations u_bar
// (the previous plan, shifted), with the learned residual acceleration's mean added
// (models/residual_gp/: zero without a learner):
//   a_i = clamp(a_model,i + r_bar(x_i)),  v_{i+1} = max(0, v_i + T a_i),  p_{i+1} = p_i + T v_i.
// Its tangent-linear model, derived by hand from those rules (forward-mode
// differentiation, exact for the piecewise-smooth rules), gives
//   - dp^H_i / du_j, the coupling of the AV-HV rows to the plan (platoon_qp.h), and
//   - the response of p^H_i to every uncertain quantity: the state estimate (p, v), the
//     unexplained acceleration eta and its innovations, the GP's inducing values u and its
//     FITC and white noise; with the learner's covariance this gives the position
//     variance Sigma_i, the analogue of (17e) with the human's own feedback (the model
//     reacts to its own speed at once and to its gap after its reaction time).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "controllers/api/controller.h"
#include "models/idm/idm_driver.h"
#include "models/residual_gp/online_residual.h"

namespace mixsim {

struct HvPrediction {
  int steps = 0;                        // N
  std::vector<double> u_nominal_mps2;   // u_bar_j, j = 0..N-1
  std::vector<double> v_mps;            // v_bar^H_i, i = 0..N-1 (i = 0: the estimate)
  std::vector<double> p_m;              // p_bar^H_i, i = 1..N
  std::vector<double> dv_du;            // [i][j], i = 0..N-1: dv^H_i / du_j
  std::vector<double> dp_du;            // [i-1][j], i = 1..N: dp^H_i / du_j
  std::vector<double> p_var_m2;         // Sigma_i, i = 1..N (0 without a learner)
  std::vector<double> p_var_epistemic_m2;  // its part from f (inducing values and FITC), i = 1..N

  // The linearised prediction at the last AV's accelerations u (N values).
  double PositionAt(int i, const double* u) const;  // i = 1..N
  double SpeedAt(int i, const double* u) const;     // i = 0..N-1
};

class HumanPredictor {
 public:
  HumanPredictor(const ControllerContext& ctx, int horizon_steps, std::shared_ptr<const IdmHuman> human);

  void Reset();
  // At t_k: the model's step on what the human perceives now (its gap to the last AV and
  // that AV's speed) at the human's estimated position p_hv_m and speed v_hv_mps (with a
  // perfect sensor, the measurement). Returns the model's acceleration over [t_k, t_{k+1});
  // `x` gets the input it perceived (for the learner).
  double Observe(const Observation& obs, double p_hv_m, double v_hv_mps, ResidualInput* x);
  // From the human's position and speed at t_k (the estimate Observe() was given), along
  // the last AV's nominal accelerations (N values); `learner` null: no residual.
  void Predict(const Observation& obs, double p0_m, double v0_mps, const std::vector<double>& u_nominal_mps2,
               const OnlineResidual* learner, HvPrediction* out);

  const IdmHuman& human() const { return *human_; }

 private:
  struct Sample {
    double t_s, gap_m, lead_v_mps;
  };
  // The model's memory, as IdmDriver keeps it.
  struct Memory {
    double t_s = 0.0;
    double lag_mps2 = 0.0;
    double leader_start_s = 0.0;  // NaN: not yet
    double prev_lead_v_mps = 0.0;
    std::vector<Sample> samples;
  };
  // What one model step did, for the tangent-linear model.
  struct Linearisation {
    int a = 0, b = 0;  // the samples the perception interpolates (a == b: one sample)
    double w = 0.0;    // weight of b
    AccelJet cmd;      // of the command (IDM + correction) at the perception
    bool hold = false;           // departure reaction: command 0, lag reset
    bool model_clamped = false;  // the model's acceleration at a vehicle limit
    bool model_stopped = false;  // the model's own stop rule (a = -v / T)
    AccelJet residual;           // r_bar and its partials in (gap, v, lead v)
    bool total_clamped = false, total_stopped = false;
  };
  // One model step on `m`, as IdmDriver::StepCorrected (mean mode): returns the model's
  // acceleration; fills `lin` (sample indices into m->samples).
  double ModelStep(double v_mps, double lead_v_mps, double gap_m, Memory* m, Linearisation* lin) const;
  // The tangent of the roll: the responses of p^H_1..N and v^H_0..N-1 to an initial
  // (dp0, dv0), a leader perturbation (u_j), and an impulse on the residual at step l.
  void Tangent(double dp0, double dv0, int u_index, int impulse_step, double* dp, double* dv);

  ControllerContext ctx_;
  int n_ = 0;
  std::shared_ptr<const IdmHuman> human_;
  double length_m_ = 4.9;  // of the last AV (the human's gap is to its rear)
  Memory observed_;
  bool started_ = false;
  Linearisation now_;   // of the step Observe() made
  double a_now_ = 0.0;  // its acceleration
  // Scratch of one Predict().
  Memory work_;
  std::vector<Linearisation> lin_;
  std::vector<double> lead_p_, lead_v_, v_, p_;
  std::vector<double> dgap_, dlead_, dp_, dv_, resp_p_, resp_v_;
  std::vector<double> impulse_p_;  // [i-1][l]: dp_i / dr_l
  std::vector<double> a_, da_, loadings_, lambda_, rho_pow_;
  Eigen::VectorXd jac_, pj_;
};

}  // namespace mixsim
