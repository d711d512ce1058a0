#include "models/residual_gp/online_residual.h"

#include <cmath>
#include <stdexcept>

namespace mixsim {
namespace {

constexpr double kStoppedMps = 0.05;  // below this the human counts as stopped

}  // namespace

OnlineResidual::OnlineResidual(std::shared_ptr<const ResidualGp> gp, double dt_s) : gp_(std::move(gp)), dt_(dt_s) {
  if (!gp_ || !(dt_s > 0.0)) throw std::invalid_argument("OnlineResidual: needs a model and dt > 0");
  const ResidualGpParams& q = gp_->params();
  rho_ = std::exp(-dt_ / q.ou_theta_s);
  eta_step_std_ = std::sqrt(1.0 - rho_ * rho_) * q.ou_std_mps2;
  Reset();
}

void OnlineResidual::Reset() {
  const int n = kU + gp_->num_inducing();
  z_ = Eigen::VectorXd::Zero(n);
  p_ = Eigen::MatrixXd::Zero(n, n);
  a_ = Eigen::VectorXd::Zero(gp_->num_inducing());
  pv_ = Eigen::VectorXd::Zero(n);
  started_ = false;
}

void OnlineResidual::Update(int row, double y, double var) {
  const double s = p_(row, row) + var;
  pv_ = p_.col(row);
  z_ += pv_ * ((y - z_[row]) / s);
  p_.noalias() -= pv_ * (pv_.transpose() / s);
  p_ = 0.5 * (p_ + p_.transpose());  // keeps P symmetric against rounding
}

void OnlineResidual::Measure(double p_m, double v_mps, double sigma_p_m, double sigma_v_mps) {
  if (!started_) {
    const ResidualGpParams& q = gp_->params();
    const int m = gp_->num_inducing();
    z_.setZero();
    z_[kP] = p_m;
    z_[kV] = v_mps;
    p_.setZero();
    p_(kP, kP) = sigma_p_m * sigma_p_m;
    p_(kV, kV) = sigma_v_mps * sigma_v_mps;
    p_(kEta, kEta) = q.ou_std_mps2 * q.ou_std_mps2;
    if (m > 0) p_.bottomRightCorner(m, m) = gp_->k_zz();
    started_ = true;
    return;
  }
  Update(kP, p_m, sigma_p_m * sigma_p_m);
  Update(kV, v_mps, sigma_v_mps * sigma_v_mps);
}

void OnlineResidual::Advance(double a_model_mps2, const ResidualInput& x) {
  const int n = size(), m = gp_->num_inducing();
  const double T = dt_;
  const ResidualGpParams& q = gp_->params();
  const double lambda = gp_->Weights(x, a_.data());
  const double r_mean = (m > 0 ? a_.dot(z_.tail(m)) : 0.0) + z_[kEta];
  const double v_next = z_[kV] + T * (a_model_mps2 + r_mean);
  const bool stopped = z_[kV] < kStoppedMps && v_next <= kStoppedMps;

  // P <- F P F' with F the identity but for the rows of p, v and eta (structured, O(n M)).
  auto apply_rows = [&](Eigen::MatrixXd* mat) {
    Eigen::MatrixXd& a = *mat;
    const Eigen::RowVectorXd row_v = a.row(kV);
    Eigen::RowVectorXd new_v = row_v + T * a.row(kEta);
    for (int j = 0; j < m; ++j) new_v += T * a_[j] * a.row(kU + j);
    if (stopped) new_v.setZero();
    a.row(kP) += T * row_v;
    a.row(kV) = new_v;
    a.row(kEta) *= rho_;
  };
  apply_rows(&p_);
  p_.transposeInPlace();
  apply_rows(&p_);
  (void)n;

  z_[kP] += T * z_[kV];
  z_[kV] = stopped ? 0.0 : v_next;
  z_[kEta] *= rho_;
  // Process noise: eta's innovation, and on the speed the FITC variance and sigma_eps.
  p_(kEta, kEta) += eta_step_std_ * eta_step_std_;
  if (!stopped) p_(kV, kV) += T * T * (lambda + q.white_std_mps2 * q.white_std_mps2);
  else p_(kV, kV) += 1e-8;  // a stopped car's speed is known
}

}  // namespace mixsim
