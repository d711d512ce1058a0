#include "models/residual_gp/noise_scale.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mixsim {

NoiseScalePosterior::NoiseScalePosterior(double sigma_mps2, double rho) : sigma_(sigma_mps2), rho_(rho) {
  if (!(sigma_mps2 > 0.0) || !(rho > 0.0 && rho <= 1.0)) {
    throw std::invalid_argument("NoiseScalePosterior: expected sigma > 0 and rho in (0, 1]");
  }
  for (int i = 0; i < kScales; ++i) log_s_grid_.push_back(std::log(1.0 / 8.0) + std::log(2.0) / 8.0 * i);
  for (int j = 0; j < kWhites; ++j) w_grid_.push_back(0.01 * std::pow(2.0, 0.5 * j));
  for (int i = 0; i < kScales; ++i) {
    const double ls = log_s_grid_[i] / kLogScalePriorStd;
    for (int j = 0; j < kWhites; ++j) log_prior_.push_back(-0.5 * ls * ls);
  }
  weight_.resize(log_prior_.size());
  f_.resize(log_prior_.size());
  Reset();
}

void NoiseScalePosterior::Reset() {
  started_ = false;
  for (int i = 0; i < kScales; ++i) {
    const double s = std::exp(log_s_grid_[i]);
    for (int j = 0; j < kWhites; ++j) {
      Filter& f = f_[i * kWhites + j];
      f = Filter{};
      f.eta_var = s * s * sigma_ * sigma_;
      f.white_var = w_grid_[j] * w_grid_[j];
    }
  }
  Summarise();
}

void NoiseScalePosterior::Update(Filter* f, int row, double y, double var) {
  const double s = f->P[row][row] + var;
  const double nu = y - f->z[row];
  f->log_lik += -0.5 * (std::log(s) + nu * nu / s);
  std::array<double, 3> k{};
  for (int i = 0; i < 3; ++i) k[i] = f->P[i][row] / s;
  for (int i = 0; i < 3; ++i) f->z[i] += k[i] * nu;
  const std::array<double, 3> prow = f->P[row];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) f->P[i][j] -= k[i] * prow[j];
  }
}

void NoiseScalePosterior::Measure(double p_m, double v_mps, double sigma_p_m, double sigma_v_mps) {
  if (!started_) {
    for (Filter& f : f_) {
      f.z = {p_m, v_mps, 0.0};
      f.P = {};
      f.P[0][0] = sigma_p_m * sigma_p_m;
      f.P[1][1] = sigma_v_mps * sigma_v_mps;
      f.P[2][2] = f.eta_var;
    }
    started_ = true;
    return;
  }
  for (Filter& f : f_) {
    Update(&f, 0, p_m, sigma_p_m * sigma_p_m);
    Update(&f, 1, v_mps, sigma_v_mps * sigma_v_mps);
  }
  Summarise();
}

void NoiseScalePosterior::Advance(double T, double a_known_mps2, double a_var_m2ps4, bool stopped) {
  if (!started_) return;
  const double keep = 1.0 - rho_ * rho_;
  for (Filter& f : f_) {
    // P <- F P F' + Q with F = [1 T 0; 0 1 T; 0 0 rho] (the speed row 0 when stopped),
    // written out: A = F P, then A F'.
    const auto& P = f.P;
    std::array<std::array<double, 3>, 3> a{};
    for (int j = 0; j < 3; ++j) {
      a[0][j] = P[0][j] + T * P[1][j];
      a[1][j] = stopped ? 0.0 : P[1][j] + T * P[2][j];
      a[2][j] = rho_ * P[2][j];
    }
    for (int i = 0; i < 3; ++i) {
      f.P[i][0] = a[i][0] + T * a[i][1];
      f.P[i][1] = stopped ? 0.0 : a[i][1] + T * a[i][2];
      f.P[i][2] = rho_ * a[i][2];
    }
    f.P[1][1] += T * T * (a_var_m2ps4 + (stopped ? 0.0 : f.white_var));
    f.P[2][2] += keep * f.eta_var;
    const double v = f.z[1];
    f.z[0] += T * v;
    f.z[1] = stopped ? 0.0 : v + T * (a_known_mps2 + f.z[2]);
    f.z[2] *= rho_;
  }
}

void NoiseScalePosterior::Summarise() {
  const int n = static_cast<int>(f_.size());
  double top = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) top = std::max(top, log_prior_[k] + f_[k].log_lik);
  double total = 0.0;
  for (int k = 0; k < n; ++k) total += weight_[k] = std::exp(log_prior_[k] + f_[k].log_lik - top);
  s2_ = w2_ = log_s_ = w_mean_ = 0.0;
  for (int k = 0; k < n; ++k) {
    const double w = weight_[k] / total;
    const int i = k / kWhites, j = k % kWhites;
    s2_ += w * std::exp(2.0 * log_s_grid_[i]);
    log_s_ += w * log_s_grid_[i];
    w2_ += w * w_grid_[j] * w_grid_[j];
    w_mean_ += w * w_grid_[j];
  }
}

}  // namespace mixsim
