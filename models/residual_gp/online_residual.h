// The online part of the residual model (residual_gp.h): a Kalman filter over the followed
// human's position p, speed v, current unexplained acceleration eta and the inducing
// values u of f, z = (p, v, eta, u), from the controller's measurements of the human (a
// gap and a speed with known sensor noise; the human's acceleration is never measured).
// Between two control steps
//   p' = p + T v,   v' = v + T (a_model + a(x)^T u + eta),   eta' = rho eta + w,   u' = u,
// with a_model what the controller's model of the human says it does over the step (at the
// input x it perceived), rho = exp(-T / theta), w ~ N(0, (1 - rho^2) sigma_eta^2), and the
// FITC variance lambda(x) and sigma_eps^2 as white noise on the acceleration. This is the
// exact sequential posterior of the FITC model for the one human followed: a fixed budget
// of 3 + M states (M <= kMaxInducing inducing inputs), O((3 + M)^2) per step (the
// measurement update of the dense covariance; the prediction is O((3 + M) M)). The epistemic
// variance a(x)^T P_uu a(x) shrinks where the human has been watched and stays at the
// prior sigma_f^2 where it has not (lambda(x) -> sigma_f^2 far from the inducing inputs).
// A stopped human (measured and predicted speed at 0) tells nothing about its residual: the
// speed row is then decoupled from eta and u, and keeps the uncertainty of a departure the
// model did not foresee (a 0.5 m/s^2 acceleration noise: when this human sets off is its own).
//
// The noise's size is learned too (noise_scale.h): sigma_eta^2 above is the prior's times
// the posterior E[s^2] of this human's scale, and the speed's white noise gets the
// posterior E[w^2] of a fast acceleration noise on top of sigma_eps^2, both updated every
// measurement, so the filter's process noise and what a prediction adds (eta_step_std,
// white_var) follow the human watched.
#pragma once

#include <memory>
#include <optional>

#include <Eigen/Core>

#include "models/residual_gp/noise_scale.h"
#include "models/residual_gp/residual_gp.h"

namespace mixsim {

class OnlineResidual {
 public:
  static constexpr int kP = 0, kV = 1, kEta = 2, kU = 3;  // state layout

  OnlineResidual(std::shared_ptr<const ResidualGp> gp, double dt_s);

  void Reset();
  bool started() const { return started_; }
  // The measurement at t_k: position and speed, with the sensor's standard deviations (> 0).
  // The first call starts the filter from it with the prior of eta and u.
  void Measure(double p_m, double v_mps, double sigma_p_m, double sigma_v_mps);
  // From t_k to t_{k+1}: the model's acceleration over the step at the perceived input x.
  void Advance(double a_model_mps2, const ResidualInput& x);

  const Eigen::VectorXd& mean() const { return z_; }
  const Eigen::MatrixXd& cov() const { return p_; }
  int size() const { return static_cast<int>(z_.size()); }
  const ResidualGp& gp() const { return *gp_; }
  double rho() const { return rho_; }
  // sqrt((1 - rho^2) E[s^2]) sigma_eta: eta's innovation per step, at the learned scale.
  double eta_step_std() const { return eta_step_std_; }
  // The white acceleration variance per step besides f's: sigma_eps^2 + E[w^2].
  double white_var_m2ps4() const { return white_var_; }

 private:
  void Update(int row, double y, double var);

  std::shared_ptr<const ResidualGp> gp_;
  void SetEtaStep();

  double dt_ = 0.1, rho_ = 1.0, eta_step_std_ = 0.0, white_var_ = 0.0;
  std::optional<NoiseScalePosterior> scale_;  // empty when the prior's sigma_eta is 0
  bool started_ = false;
  Eigen::VectorXd z_;
  Eigen::MatrixXd p_;
  Eigen::VectorXd a_, pv_;  // scratch
};

}  // namespace mixsim
