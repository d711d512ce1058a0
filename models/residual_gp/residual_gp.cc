#include "models/residual_gp/residual_gp.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>

namespace mixsim {

ResidualInput MakeResidualInput(double gap_m, double v_mps, double lead_v_mps) {
  return {gap_m, v_mps, v_mps - lead_v_mps};
}

ResidualGp::ResidualGp(ResidualGpParams params) : p_(std::move(params)) {
  for (const double l : p_.length_scale) {
    if (!(l > 0.0 && std::isfinite(l))) throw std::invalid_argument("ResidualGp: length scales must be > 0");
  }
  if (!(p_.signal_std_mps2 > 0.0 && p_.ou_std_mps2 >= 0.0 && p_.ou_theta_s > 0.0 && p_.white_std_mps2 > 0.0)) {
    throw std::invalid_argument("ResidualGp: expected sigma_f > 0, sigma_eta >= 0, theta > 0, sigma_eps > 0");
  }
  const int m = num_inducing();
  if (m > kMaxInducing) throw std::invalid_argument("ResidualGp: more inducing inputs than kMaxInducing");
  kzz_.resize(m, m);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) kzz_(i, j) = Kernel(p_.inducing[i], p_.inducing[j]);
  }
  // A relative jitter of 1e-8 of sigma_f^2 keeps the inverse finite for close inducing
  // inputs and moves no prediction by more than that share of the prior variance.
  kzz_.diagonal().array() += 1e-8 * p_.signal_std_mps2 * p_.signal_std_mps2;
  if (m > 0) {
    const Eigen::LLT<Eigen::MatrixXd> llt(kzz_);
    if (llt.info() != Eigen::Success) throw std::invalid_argument("ResidualGp: K_ZZ is not positive definite");
    kzz_inv_ = llt.solve(Eigen::MatrixXd::Identity(m, m));
  }
}

double ResidualGp::Kernel(const ResidualInput& a, const ResidualInput& b) const {
  double q = 0.0;
  for (int d = 0; d < kResidualInputs; ++d) {
    const double z = (a[d] - b[d]) / p_.length_scale[d];
    q += z * z;
  }
  return p_.signal_std_mps2 * p_.signal_std_mps2 * std::exp(-0.5 * q);  // eq. (5)
}

double ResidualGp::Weights(const ResidualInput& x, double* a, double* da) const {
  const int m = num_inducing();
  const double sf2 = p_.signal_std_mps2 * p_.signal_std_mps2;
  if (m == 0) return sf2;
  // k_Z(x) and its gradient, then a = K_ZZ^-1 k_Z (and the same for the gradient).
  // Stack buffers: this runs every control step, inside the MPC's prediction.
  std::array<double, kMaxInducing> kbuf;
  std::array<double, kResidualInputs * kMaxInducing> dkbuf;
  Eigen::Map<Eigen::VectorXd> k(kbuf.data(), m);
  for (int i = 0; i < m; ++i) {
    k[i] = Kernel(x, p_.inducing[i]);
    for (int d = 0; d < kResidualInputs; ++d) {
      const double l = p_.length_scale[d];
      dkbuf[d * m + i] = -k[i] * (x[d] - p_.inducing[i][d]) / (l * l);
    }
  }
  Eigen::Map<Eigen::VectorXd> av(a, m);
  av.noalias() = kzz_inv_ * k;
  if (da != nullptr) {
    for (int d = 0; d < kResidualInputs; ++d) {
      Eigen::Map<Eigen::VectorXd>(da + d * m, m).noalias() =
          kzz_inv_ * Eigen::Map<const Eigen::VectorXd>(dkbuf.data() + d * m, m);
    }
  }
  const double lambda = sf2 - k.dot(av);
  return lambda < 0.0 ? 0.0 : lambda;
}

}  // namespace mixsim
