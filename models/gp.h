// Gaussian-process regression for the ARX residual g(.) of eq. (3b): the exact GP of
// eq. (7) and the FITC sparse approximation (Snelson & Ghahramani 2005) that Sec. IV-B
// uses with 20 inducing inputs, plus their log marginal likelihoods and analytic
// gradients for training (models/gp_train.h). Reference: ../shared/docs/paper.tex.
//
// Conventions: input matrices hold one point per ROW (n x D), as in the model file;
// all log-hyperparameter vectors are ordered (log l_1 .. log l_D, log sigma_f,
// log sigma_n). Predictions return the LATENT variance Sigma^d of eq. (7b) (no noise):
// that is what the GP-MPC propagates in eq. (12d)/(17e). The variance of a new noisy
// observation is latent_var + noise_var().
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>

namespace mixsim {

// Hyperparameters of the squared-exponential ARD kernel of eq. (5),
//   k(a, b) = sigma_f^2 exp(-1/2 (a - b)^T L^{-1} (a - b)),  L = diag(l^2),
// and of the Gaussian observation noise sigma_n^2 (the sigma^2 of eq. 7).
struct GpHyperparameters {
  Eigen::VectorXd length_scale;  // l_d, one per input dimension, > 0
  double signal_std = 1.0;       // sigma_f > 0
  double noise_std = 0.1;        // sigma_n > 0

  int dim() const { return static_cast<int>(length_scale.size()); }
  // (log l_1 .. log l_D, log sigma_f, log sigma_n): the space training works in.
  Eigen::VectorXd ToLog() const;
  static GpHyperparameters FromLog(const Eigen::VectorXd& log_params);
  // eq. (5) for two D-vectors.
  double Kernel(std::span<const double> a, std::span<const double> b) const;
};

// Views a contiguous Eigen vector (fixed or dynamic size) as the span the GP takes.
template <typename Derived>
std::span<const double> AsSpan(const Eigen::PlainObjectBase<Derived>& v) {
  return {v.data(), static_cast<std::size_t>(v.size())};
}

struct GpPrediction {
  double mean = 0.0;        // mu^d, eq. (7a)
  double latent_var = 0.0;  // Sigma^d, eq. (7b): variance of g, without sigma_n^2
};

// Scratch space for allocation-free prediction; make one per thread with
// MakeWorkspace() of the GP it is used with and reuse it (a workspace of the wrong size
// is resized on first use, which allocates once).
struct GpWorkspace {
  Eigen::VectorXd k;   // kernel vector k_* (n for the exact GP, m for FITC)
  Eigen::VectorXd xs;  // the query scaled by 1/l
};

// Exact GP posterior of eq. (7) via the Cholesky factor of K + sigma_n^2 I.
class ExactGp {
 public:
  ExactGp() = default;
  // Throws std::invalid_argument on mismatched shapes or non-positive hyperparameters.
  ExactGp(const GpHyperparameters& hyp, const Eigen::MatrixXd& inputs,
          const Eigen::VectorXd& targets);

  int dim() const { return static_cast<int>(xs_.rows()); }
  int size() const { return static_cast<int>(xs_.cols()); }
  const GpHyperparameters& hyperparameters() const { return hyp_; }
  double noise_var() const { return hyp_.noise_std * hyp_.noise_std; }
  // Diagonal jitter (absolute) that had to be added to K + sigma_n^2 I; normally 0.
  double jitter() const { return jitter_; }

  GpWorkspace MakeWorkspace() const;
  // O(nD) for the mean, O(n^2) for the variance (one triangular solve). No allocation.
  GpPrediction Predict(std::span<const double> x, GpWorkspace* ws) const;
  double PredictMean(std::span<const double> x, GpWorkspace* ws) const;
  // Convenience: allocates a workspace per call.
  GpPrediction Predict(std::span<const double> x) const;

 private:
  void KernelVector(std::span<const double> x, GpWorkspace* ws) const;

  GpHyperparameters hyp_;
  Eigen::MatrixXd xs_;     // D x n, training inputs scaled by 1/l
  Eigen::VectorXd alpha_;  // (K + sigma_n^2 I)^{-1} g, eq. (7a)
  Eigen::MatrixXd chol_;   // lower Cholesky factor of K + sigma_n^2 I (+ jitter)
  double jitter_ = 0.0;
};

struct FitcOptions {
  // Jitter added to K_mm, relative to sigma_f^2. It scales with sigma_f^2 so the
  // sigma_f gradient stays exact; raised tenfold (up to 1e-2) if Cholesky still fails.
  double jitter_rel = 1e-8;
};

// FITC sparse GP with inducing inputs Z (m x D), Lambda = diag(K_nn - Q_nn) + sigma_n^2 I:
//   mean = k_*^T w,                        w = (K_mm + K_mn Lambda^-1 K_nm)^-1 K_mn Lambda^-1 g
//   var  = k_** - k_*^T B k_*,             B = K_mm^-1 - (K_mm + K_mn Lambda^-1 K_nm)^-1
// (the FIC predictive of Snelson & Ghahramani, without sigma_n^2). Built from Cholesky
// factors of K_mm and of A = I + V Lambda^-1 V^T (V = L_mm^-1 K_mn), whose eigenvalues
// are >= 1, so the build is stable even when K_mm is badly conditioned.
class FitcGp {
 public:
  FitcGp() = default;
  FitcGp(const GpHyperparameters& hyp, const Eigen::MatrixXd& inputs,
         const Eigen::VectorXd& targets, const Eigen::MatrixXd& inducing,
         const FitcOptions& options = {});

  int dim() const { return static_cast<int>(zs_.rows()); }
  int num_inducing() const { return static_cast<int>(zs_.cols()); }
  const GpHyperparameters& hyperparameters() const { return hyp_; }
  double noise_var() const { return hyp_.noise_std * hyp_.noise_std; }
  double jitter_rel() const { return jitter_rel_; }  // the jitter actually used
  const Eigen::VectorXd& weights() const { return w_; }
  const Eigen::MatrixXd& variance_matrix() const { return b_; }

  GpWorkspace MakeWorkspace() const;
  // O(mD) for the mean, O(m^2) for the variance. No allocation.
  GpPrediction Predict(std::span<const double> x, GpWorkspace* ws) const;
  double PredictMean(std::span<const double> x, GpWorkspace* ws) const;
  GpPrediction Predict(std::span<const double> x) const;

 private:
  void KernelVector(std::span<const double> x, GpWorkspace* ws) const;

  GpHyperparameters hyp_;
  Eigen::MatrixXd zs_;  // D x m, inducing inputs scaled by 1/l
  Eigen::VectorXd w_;   // m
  Eigen::MatrixXd b_;   // m x m, symmetric
  double jitter_rel_ = 0.0;
};

// Log marginal likelihood log p(g | a, theta) and its gradient w.r.t. the
// log-hyperparameters (ordering as GpHyperparameters::ToLog()).
struct GpLikelihood {
  double value = 0.0;
  Eigen::VectorXd grad_log_hyp;   // D + 2; empty unless requested
  Eigen::MatrixXd grad_inducing;  // m x D (FITC only); empty unless requested
};

// Exact GP: -1/2 g^T (K + s^2 I)^-1 g - 1/2 log|K + s^2 I| - n/2 log(2 pi). The
// gradient is 1/2 tr((alpha alpha^T - K_y^-1) dK_y/dtheta) (Rasmussen & Williams eq. 5.9):
// O(n^3) time, two n x n matrices of memory.
GpLikelihood ExactLogMarginalLikelihood(const GpHyperparameters& hyp, const Eigen::MatrixXd& inputs,
                                        const Eigen::VectorXd& targets, bool with_gradient);

// FITC: the same with K_y replaced by Q_nn + Lambda, in O(n m^2); analytic gradients
// w.r.t. the log-hyperparameters and the inducing inputs Z (derivation in gp.cc).
GpLikelihood FitcLogMarginalLikelihood(const GpHyperparameters& hyp, const Eigen::MatrixXd& inputs,
                                       const Eigen::VectorXd& targets,
                                       const Eigen::MatrixXd& inducing, bool with_gradient,
                                       const FitcOptions& options = {});

}  // namespace mixsim
