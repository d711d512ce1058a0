#include "models/residual_gp/online_residual.h"

#include <cmath>
#include <stdexcept>

namespace mixsim {
namespace {

constexpr double kStoppedMps = 0.05;        // below this the human counts as stopped
constexpr double kDepartureStdMps2 = 0.5;  // see Advance

}  // namespace

OnlineResidual::OnlineResidual(std::shared_ptr<const ResidualGp> gp, double dt_s) : gp_(std::move(gp)), dt_(dt_s) {
  if (!gp_ || !(dt_s > 0.0)) throw std::invalid_argument("OnlineResidual: needs a model and dt > 0");
  const ResidualGpParams& q = gp_->params();
  rho_ = std::exp(-dt_ / q.ou_theta_s);
  if (q.ou_std_mps2 > 0.0) scale_.emplace(q.ou_std_mps2, rho_);
  Reset();
}

void OnlineResidual::SetEtaStep() {
  const double s2 = scale_ ? scale_->scale_second_moment() : 1.0;
  eta_step_std_ = std::sqrt((1.0 - rho_ * rho_) * s2) * gp_->params().ou_std_mps2;
  const double eps = gp_->params().white_std_mps2;
  white_var_ = eps * eps + (scale_ ? scale_->white_var_m2ps4() : 0.0);
}

void OnlineResidual::Reset() {
  const int n = kU + gp_->num_inducing();
  z_ = Eigen::VectorXd::Zero(n);
  p_ = Eigen::MatrixXd::Zero(n, n);
  a_ = Eigen::VectorXd::Zero(gp_->num_inducing());
  pv_ = Eigen::VectorXd::Zero(n);
  started_ = false;
  if (scale_) scale_->Reset();
  SetEtaStep();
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
    const double s2 = scale_ ? scale_->scale_second_moment() : 1.0;
    p_(kEta, kEta) = s2 * q.ou_std_mps2 * q.ou_std_mps2;
    if (m > 0) p_.bottomRightCorner(m, m) = gp_->k_zz();
    if (scale_) scale_->Measure(p_m, v_mps, sigma_p_m, sigma_v_mps);
    started_ = true;
    return;
  }
  Update(kP, p_m, sigma_p_m * sigma_p_m);
  Update(kV, v_mps, sigma_v_mps * sigma_v_mps);
  if (scale_) {
    scale_->Measure(p_m, v_mps, sigma_p_m, sigma_v_mps);
    SetEtaStep();
  }
}

void OnlineResidual::Advance(double a_model_mps2, const ResidualInput& x) {
  const int n = size(), m = gp_->num_inducing();
  const double T = dt_;
  const ResidualGpParams& q = gp_->params();
  const double lambda = gp_->Weights(x, a_.data());
  const double f_mean = m > 0 ? a_.dot(z_.tail(m)) : 0.0;
  const double v_next = z_[kV] + T * (a_model_mps2 + f_mean + z_[kEta]);
  const bool stopped = z_[kV] < kStoppedMps && v_next <= kStoppedMps;
  if (scale_) {
    // eta's scale is scored with f as this filter knows it: its mean, and its variance as noise.
    const double f_var = m > 0 ? a_.dot(p_.bottomRightCorner(m, m) * a_) : 0.0;
    scale_->Advance(T, a_model_mps2 + f_mean,
                    stopped ? kDepartureStdMps2 * kDepartureStdMps2 : f_var + lambda + q.white_std_mps2 * q.white_std_mps2,
                    stopped);
  }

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
  // A stopped car stays stopped unless it departs; when it departs is this human's, not the
  // model's, so its speed keeps an uncertainty of a departure's acceleration.
  p_(kV, kV) += T * T * (stopped ? kDepartureStdMps2 * kDepartureStdMps2 : lambda + white_var_);
}

}  // namespace mixsim
