// The residual acceleration of a human against an IDM-family model of them,
//   r(t) = a_human(t) - a_model(t) = f(x(t)) + eta(t),
// as a controller learns it while it follows that human (controllers/gp_mpc/): f is a
// Gaussian process over what the human perceives, x = (gap, own speed, relative speed
// v - v_lead), with the squared-exponential ARD kernel of the paper's eq. (5), made sparse
// by FITC (Snelson & Ghahramani 2005; the paper's eqs. (6)-(7) with inducing inputs): with
// inducing inputs Z and u = f(Z) ~ N(0, K_ZZ),
//   f(x) | u ~ N(a(x)^T u, lambda(x)),  a(x) = K_ZZ^-1 k_Z(x),  lambda(x) = k(x, x) - k_Z(x)^T a(x),
// independent between inputs given u (FITC's approximation). eta is an Ornstein-Uhlenbeck
// process (the part of the human's acceleration no function of x explains: attention,
// intent), and each residual sample carries white noise sigma_eps (how well an acceleration
// is known from speeds). The hyperparameters are learned offline from the HITL logs
// across drivers (training.h), so the prior variance of f holds the spread between
// drivers as well as the misfit of the model; the posterior of u for the one human a
// controller follows is learned online (online_residual.h).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

namespace mixsim {

inline constexpr int kResidualInputs = 3;  // gap, own speed, relative speed
inline constexpr int kMaxInducing = 64;     // the online learner's budget (online_residual.h)
using ResidualInput = std::array<double, kResidualInputs>;

// Builds the input from what a driver perceives (gap_m bumper to bumper, its own speed,
// the leader's speed).
ResidualInput MakeResidualInput(double gap_m, double v_mps, double lead_v_mps);

struct ResidualGpParams {
  ResidualInput length_scale = {10.0, 8.0, 3.0};  // m, m/s, m/s
  double signal_std_mps2 = 0.5;    // sigma_f: of f
  double ou_std_mps2 = 0.5;        // sigma_eta: stationary std of eta
  double ou_theta_s = 2.0;         // its correlation time
  double white_std_mps2 = 0.3;     // sigma_eps
  std::vector<ResidualInput> inducing;  // Z, one input per row
};

class ResidualGp {
 public:
  ResidualGp() = default;  // no f: the residual is eta alone (inducing empty)
  // Throws std::invalid_argument for non-positive scales, more than kMaxInducing inducing
  // inputs or a K_ZZ that is not positive definite.
  explicit ResidualGp(ResidualGpParams params);

  const ResidualGpParams& params() const { return p_; }
  int num_inducing() const { return static_cast<int>(p_.inducing.size()); }
  // K_ZZ (with the jitter that conditioned it).
  const Eigen::MatrixXd& k_zz() const { return kzz_; }
  double Kernel(const ResidualInput& a, const ResidualInput& b) const;

  // a(x) into `a` (num_inducing values); with `da` non-null also da/dx_d, d-major
  // (kResidualInputs x num_inducing). Returns lambda(x), clipped at 0 from below.
  double Weights(const ResidualInput& x, double* a, double* da = nullptr) const;

 private:
  ResidualGpParams p_;
  Eigen::MatrixXd kzz_;
  Eigen::MatrixXd kzz_inv_;
};

}  // namespace mixsim
