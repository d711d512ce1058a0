// The MPC's prediction of the HV with the world's driver model (hv_prediction: driver).
//
// The controller keeps its own copy of the human's driver (mean behaviour: random part
// off, a sampled profile replaced by the pooled one; models/driver_factory.h) and feeds
// it, every step, what the real human sees (the last AV's speed and acceleration, the
// bumper-to-bumper gap, its own speed), so the copy's memory (reaction delay, lag,
// departure) follows the human's. For a solve it rolls the copy forward along a nominal
// last-AV plan u_bar (the previous plan, shifted) and linearises the result in the last
// AV's accelerations u by finite differences:
//   p^H_i(u) ~ p_bar_i + sum_j dp_du[i][j] (u_j - u_bar_j),   i = 1..N,
// which keeps every solve a convex QP (platoon_qp.h). The position variance is that of
// the driver's acceleration disturbance (an Ornstein-Uhlenbeck process, sigma, theta)
// integrated twice, open loop: Sigma_i = sigma^2 T^4 sum_l sum_m w_l w_m rho^|l-m|,
// w_l = i - 1 - l, rho = exp(-T / theta), the analogue of (17e) for this disturbance.
// Not modelled: the HV's jerk limit (hv.limits.jerk_max_mps3; the plants rate-limit the
// HV's acceleration): while it binds, in the first second of hard braking, the
// prediction has the HV brake up to ~0.1 m sooner than it can.
#pragma once

#include <memory>
#include <vector>

#include "controllers/api/controller.h"
#include "models/driver_model.h"

namespace mixsim {

struct HvPrediction {
  int steps = 0;                        // N
  std::vector<double> u_nominal_mps2;   // u_bar_j, j = 0..N-1
  std::vector<double> v_mps;            // v_bar^H_i, i = 0..N-1 (i = 0: measured)
  std::vector<double> p_m;              // p_bar^H_i, i = 1..N
  std::vector<double> dv_du;            // [i][j], i = 0..N-1: dv^H_i / du_j
  std::vector<double> dp_du;            // [i-1][j], i = 1..N: dp^H_i / du_j
  std::vector<double> p_var_m2;         // Sigma_i, i = 1..N

  // The linearised prediction at the last AV's accelerations u (N values).
  double PositionAt(int i, const double* u) const;  // i = 1..N
  double SpeedAt(int i, const double* u) const;     // i = 0..N-1
};

class HvPredictor {
 public:
  HvPredictor(const ControllerContext& ctx, int horizon_steps);
  ~HvPredictor();

  void Reset();
  // Once per control step, before Predict(): the copy sees what the human sees at t_k.
  void Observe(const Observation& obs);
  // Along the last AV's nominal accelerations (N values), from the state Observe() saw.
  void Predict(const Observation& obs, const std::vector<double>& u_nominal_mps2, HvPrediction* out);

  const std::vector<double>& position_variance_m2() const { return var_m2_; }

 private:
  struct Leader {
    std::vector<double> p_m, v_mps;  // i = 0..N
  };
  // Rolls from step `from` >= 1 (v and p known there, the driver's memory before that
  // step's input in states_[from]) with the leader `lead` and its accelerations u:
  // writes v_i for i = from+1..N-1 and p_i for i = from+1..N; keep_states stores the
  // memory before each step's input in states_.
  void Roll(int from, const Leader& lead, const std::vector<double>& u, std::vector<double>* v,
            std::vector<double>* p, bool keep_states);
  DriverInput InputAt(int i, const Leader& lead, const std::vector<double>& u, double v_hv, double p_hv) const;

  ControllerContext ctx_;
  int n_ = 0;
  std::unique_ptr<const DriverModel> driver_;
  DriverState observed_;  // the copy's memory after Observe()
  bool started_ = false;
  double first_v_mps_ = 0.0;  // v^H_1 from Observe(): the step the human is taking now
  std::vector<DriverState> states_;  // states_[i]: before the input of step i, i = 1..N-2
  std::vector<double> var_m2_;
  // Scratch.
  Leader lead_, lead_eps_;
  std::vector<double> u_eps_, v_eps_, p_eps_;
};

}  // namespace mixsim
