#include "models/gp.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mixsim {
namespace {

// A variance that rounding left a hair below zero is zero; a NaN stays NaN, so a caller
// sees a fault (an input that is not finite) instead of no uncertainty at all.
double NonNegative(double var) { return var < 0.0 ? 0.0 : var; }


void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("gp: " + what);
}

void ValidateHyp(const GpHyperparameters& hyp) {
  Require(hyp.dim() >= 1, "expected at least one length scale");
  for (int d = 0; d < hyp.dim(); ++d) {
    Require(std::isfinite(hyp.length_scale[d]) && hyp.length_scale[d] > 0.0,
            "length scales must be finite and > 0");
  }
  Require(std::isfinite(hyp.signal_std) && hyp.signal_std > 0.0, "signal_std must be > 0");
  Require(std::isfinite(hyp.noise_std) && hyp.noise_std > 0.0, "noise_std must be > 0");
}

void ValidateData(const GpHyperparameters& hyp, const Eigen::MatrixXd& inputs,
                  const Eigen::VectorXd& targets) {
  ValidateHyp(hyp);
  Require(inputs.rows() >= 1, "expected at least one training point");
  Require(inputs.cols() == hyp.dim(), "inputs have " + std::to_string(inputs.cols()) +
                                          " columns but there are " + std::to_string(hyp.dim()) +
                                          " length scales");
  Require(targets.size() == inputs.rows(), "inputs and targets differ in length");
  Require(inputs.allFinite() && targets.allFinite(), "training data must be finite");
}

// Points as columns, each coordinate divided by its length scale, so that the kernel
// needs only a squared Euclidean distance.
Eigen::MatrixXd Scaled(const GpHyperparameters& hyp, const Eigen::MatrixXd& rows) {
  return (rows.array().rowwise() / hyp.length_scale.transpose().array()).matrix().transpose();
}

double SqDist(const double* a, const double* b, int dim) {
  double r2 = 0.0;
  for (int d = 0; d < dim; ++d) {
    const double t = a[d] - b[d];
    r2 += t * t;
  }
  return r2;
}

// (5) between the columns of two scaled point sets.
Eigen::MatrixXd KernelMatrix(const Eigen::MatrixXd& as, const Eigen::MatrixXd& bs, double sf2) {
  const int dim = static_cast<int>(as.rows());
  Eigen::MatrixXd k(as.cols(), bs.cols());
  for (Eigen::Index j = 0; j < bs.cols(); ++j) {
    for (Eigen::Index i = 0; i < as.cols(); ++i) {
      k(i, j) = sf2 * std::exp(-0.5 * SqDist(as.col(i).data(), bs.col(j).data(), dim));
    }
  }
  return k;
}

// Cholesky of `a` + jitter * I. Tries `jitter` first (0 allowed), then grows it tenfold
// from `first_retry` up to `max_jitter`. Returns the jitter used.
double CholeskyWithJitter(const Eigen::MatrixXd& a, double jitter, double first_retry,
                          double max_jitter, Eigen::LLT<Eigen::MatrixXd>* llt) {
  for (;;) {
    Eigen::MatrixXd aj = a;
    aj.diagonal().array() += jitter;
    llt->compute(aj);
    if (llt->info() == Eigen::Success) return jitter;
    jitter = jitter > 0.0 ? 10.0 * jitter : first_retry;
    if (jitter > max_jitter) {
      throw std::runtime_error("gp: covariance matrix is not positive definite even with " +
                               std::to_string(max_jitter) + " jitter");
    }
  }
}

void CheckQuery(std::span<const double> x, int dim) {
  if (static_cast<int>(x.size()) != dim) {
    throw std::invalid_argument("gp: query has " + std::to_string(x.size()) +
                                " coordinates, expected " + std::to_string(dim));
  }
}

// A workspace of the wrong size (default-constructed, or from another GP) is resized
// here once; after that first call prediction never allocates.
void SizeWorkspace(GpWorkspace* ws, Eigen::Index n, Eigen::Index dim) {
  if (ws->k.size() != n) ws->k.resize(n);
  if (ws->xs.size() != dim) ws->xs.resize(dim);
}

constexpr double kLog2Pi = 1.8378770664093454836;  // log(2 pi)

}  // namespace

Eigen::VectorXd GpHyperparameters::ToLog() const {
  Eigen::VectorXd p(dim() + 2);
  p.head(dim()) = length_scale.array().log().matrix();
  p[dim()] = std::log(signal_std);
  p[dim() + 1] = std::log(noise_std);
  return p;
}

GpHyperparameters GpHyperparameters::FromLog(const Eigen::VectorXd& log_params) {
  Require(log_params.size() >= 3, "expected D + 2 >= 3 log-hyperparameters");
  const Eigen::Index dim = log_params.size() - 2;
  GpHyperparameters h;
  h.length_scale = log_params.head(dim).array().exp().matrix();
  h.signal_std = std::exp(log_params[dim]);
  h.noise_std = std::exp(log_params[dim + 1]);
  return h;
}

double GpHyperparameters::Kernel(std::span<const double> a, std::span<const double> b) const {
  CheckQuery(a, dim());
  CheckQuery(b, dim());
  double r2 = 0.0;
  for (int d = 0; d < dim(); ++d) {
    const double t = (a[d] - b[d]) / length_scale[d];
    r2 += t * t;
  }
  return signal_std * signal_std * std::exp(-0.5 * r2);
}

// ---------------------------------------------------------------- exact GP, eq. (7)

ExactGp::ExactGp(const GpHyperparameters& hyp, const Eigen::MatrixXd& inputs,
                 const Eigen::VectorXd& targets)
    : hyp_(hyp) {
  ValidateData(hyp, inputs, targets);
  const double sf2 = hyp.signal_std * hyp.signal_std;
  xs_ = Scaled(hyp, inputs);
  Eigen::MatrixXd ky = KernelMatrix(xs_, xs_, sf2);
  ky.diagonal().array() += noise_var();
  Eigen::LLT<Eigen::MatrixXd> llt;
  jitter_ = CholeskyWithJitter(ky, 0.0, 1e-10 * sf2, 1e-4 * sf2, &llt);
  alpha_ = llt.solve(targets);
  chol_ = llt.matrixL();
}

GpWorkspace ExactGp::MakeWorkspace() const {
  return GpWorkspace{Eigen::VectorXd(size()), Eigen::VectorXd(dim())};
}

void ExactGp::KernelVector(std::span<const double> x, GpWorkspace* ws) const {
  CheckQuery(x, dim());
  SizeWorkspace(ws, size(), dim());
  const int dim = this->dim();
  const double sf2 = hyp_.signal_std * hyp_.signal_std;
  for (int d = 0; d < dim; ++d) ws->xs[d] = x[d] / hyp_.length_scale[d];
  const double* q = ws->xs.data();
  for (int i = 0; i < size(); ++i) {
    ws->k[i] = sf2 * std::exp(-0.5 * SqDist(xs_.col(i).data(), q, dim));
  }
}

double ExactGp::PredictMean(std::span<const double> x, GpWorkspace* ws) const {
  KernelVector(x, ws);
  return ws->k.dot(alpha_);  // (7a)
}

GpPrediction ExactGp::Predict(std::span<const double> x, GpWorkspace* ws) const {
  KernelVector(x, ws);
  GpPrediction p;
  p.mean = ws->k.dot(alpha_);  // (7a)
  // (7b) as k** - |L^-1 k_*|^2; the solve runs in place on the workspace (no allocation).
  chol_.triangularView<Eigen::Lower>().solveInPlace(ws->k);
  p.latent_var = NonNegative(hyp_.signal_std * hyp_.signal_std - ws->k.squaredNorm());
  return p;
}

GpPrediction ExactGp::Predict(std::span<const double> x) const {
  GpWorkspace ws = MakeWorkspace();
  return Predict(x, &ws);
}

// ---------------------------------------------------------------- FITC

FitcGp::FitcGp(const GpHyperparameters& hyp, const Eigen::MatrixXd& inputs,
               const Eigen::VectorXd& targets, const Eigen::MatrixXd& inducing,
               const FitcOptions& options)
    : hyp_(hyp) {
  ValidateData(hyp, inputs, targets);
  Require(inducing.rows() >= 1 && inducing.cols() == hyp.dim() && inducing.allFinite(),
          "inducing inputs must be a finite m x D matrix with m >= 1");
  const double sf2 = hyp.signal_std * hyp.signal_std;
  const double sn2 = noise_var();
  const Eigen::Index m = inducing.rows();
  zs_ = Scaled(hyp, inducing);
  const Eigen::MatrixXd xs = Scaled(hyp, inputs);

  Eigen::LLT<Eigen::MatrixXd> llt_mm;
  jitter_rel_ = CholeskyWithJitter(KernelMatrix(zs_, zs_, sf2), options.jitter_rel * sf2,
                                   1e-10 * sf2, 1e-2 * sf2, &llt_mm) /
                sf2;
  const Eigen::MatrixXd lm = llt_mm.matrixL();
  const Eigen::MatrixXd v = lm.triangularView<Eigen::Lower>().solve(KernelMatrix(zs_, xs, sf2));
  // Lambda = diag(K_nn - Q_nn) + sigma_n^2 I; k(x, x) = sigma_f^2 for the SE kernel.
  const Eigen::VectorXd lambda =
      (sf2 - v.colwise().squaredNorm().array() + sn2).matrix().transpose();
  const Eigen::MatrixXd vl = v * lambda.cwiseSqrt().cwiseInverse().asDiagonal();
  const Eigen::MatrixXd a = Eigen::MatrixXd::Identity(m, m) + vl * vl.transpose();
  const Eigen::LLT<Eigen::MatrixXd> llt_a(a);
  // K_mm + K_mn Lambda^-1 K_nm = L_m A L_m^T, hence
  //   w = L_m^-T A^-1 V Lambda^-1 g,   B = L_m^-T (I - A^-1) L_m^-1.
  const Eigen::VectorXd t = llt_a.solve(v * targets.cwiseQuotient(lambda));
  w_ = lm.transpose().triangularView<Eigen::Upper>().solve(t);
  const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(m, m);
  const Eigen::MatrixXd c = eye - llt_a.solve(eye);
  const Eigen::MatrixXd lm_inv = lm.triangularView<Eigen::Lower>().solve(eye);
  b_ = lm_inv.transpose() * c * lm_inv;
  b_ = 0.5 * (b_ + b_.transpose()).eval();
}

GpWorkspace FitcGp::MakeWorkspace() const {
  return GpWorkspace{Eigen::VectorXd(num_inducing()), Eigen::VectorXd(dim())};
}

void FitcGp::KernelVector(std::span<const double> x, GpWorkspace* ws) const {
  CheckQuery(x, dim());
  SizeWorkspace(ws, num_inducing(), dim());
  const int dim = this->dim();
  const double sf2 = hyp_.signal_std * hyp_.signal_std;
  for (int d = 0; d < dim; ++d) ws->xs[d] = x[d] / hyp_.length_scale[d];
  const double* q = ws->xs.data();
  for (int j = 0; j < num_inducing(); ++j) {
    ws->k[j] = sf2 * std::exp(-0.5 * SqDist(zs_.col(j).data(), q, dim));
  }
}

double FitcGp::PredictMean(std::span<const double> x, GpWorkspace* ws) const {
  KernelVector(x, ws);
  return ws->k.dot(w_);
}

GpPrediction FitcGp::Predict(std::span<const double> x, GpWorkspace* ws) const {
  KernelVector(x, ws);
  const int m = num_inducing();
  const double* k = ws->k.data();
  GpPrediction p;
  p.mean = ws->k.dot(w_);
  // k^T B k with B symmetric: the diagonal once, the strict lower triangle twice.
  double quad = 0.0;
  for (int j = 0; j < m; ++j) {
    const double* bj = b_.col(j).data();
    double s = 0.5 * bj[j] * k[j];
    for (int i = j + 1; i < m; ++i) s += bj[i] * k[i];
    quad += k[j] * s;
  }
  p.latent_var = NonNegative(hyp_.signal_std * hyp_.signal_std - 2.0 * quad);
  return p;
}

GpPrediction FitcGp::Predict(std::span<const double> x) const {
  GpWorkspace ws = MakeWorkspace();
  return Predict(x, &ws);
}

// ---------------------------------------------------------------- likelihoods

GpLikelihood ExactLogMarginalLikelihood(const GpHyperparameters& hyp, const Eigen::MatrixXd& inputs,
                                        const Eigen::VectorXd& targets, bool with_gradient) {
  ValidateData(hyp, inputs, targets);
  const int dim = hyp.dim();
  const Eigen::Index n = inputs.rows();
  const double sf2 = hyp.signal_std * hyp.signal_std;
  const double sn2 = hyp.noise_std * hyp.noise_std;
  const Eigen::MatrixXd xs = Scaled(hyp, inputs);
  const Eigen::MatrixXd kf = KernelMatrix(xs, xs, sf2);
  Eigen::MatrixXd ky = kf;
  ky.diagonal().array() += sn2;
  Eigen::LLT<Eigen::MatrixXd> llt;
  // A jitter here (only if sigma_n^2 / sigma_f^2 ~ 1e-16) is left out of the gradient.
  CholeskyWithJitter(ky, 0.0, 1e-10 * sf2, 1e-4 * sf2, &llt);
  const Eigen::VectorXd alpha = llt.solve(targets);

  GpLikelihood out;
  const Eigen::MatrixXd& l = llt.matrixLLT();
  double log_det_half = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) log_det_half += std::log(l(i, i));
  out.value = -0.5 * targets.dot(alpha) - log_det_half - 0.5 * static_cast<double>(n) * kLog2Pi;
  if (!with_gradient) return out;

  // dL/dtheta = 1/2 sum_ij G_ij dK_ij with G = alpha alpha^T - K_y^-1; symmetric, so the
  // loop visits the lower triangle and counts off-diagonal pairs twice.
  const Eigen::MatrixXd ky_inv = llt.solve(Eigen::MatrixXd::Identity(n, n));
  Eigen::VectorXd g_l = Eigen::VectorXd::Zero(dim);
  double g_sf = 0.0, tr_g = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double* xj = xs.col(j).data();
    tr_g += alpha[j] * alpha[j] - ky_inv(j, j);
    for (Eigen::Index i = j; i < n; ++i) {
      const double weight = i == j ? 1.0 : 2.0;
      const double gk = weight * (alpha[i] * alpha[j] - ky_inv(i, j)) * kf(i, j);
      g_sf += gk;
      const double* xi = xs.col(i).data();
      for (int d = 0; d < dim; ++d) {
        const double t = xi[d] - xj[d];
        g_l[d] += 0.5 * gk * t * t;  // dk/dlog l_d = k (x_d - x'_d)^2 / l_d^2
      }
    }
  }
  out.grad_log_hyp.resize(dim + 2);
  out.grad_log_hyp.head(dim) = g_l;
  out.grad_log_hyp[dim] = g_sf;            // dK/dlog sigma_f = 2 K_f, times 1/2
  out.grad_log_hyp[dim + 1] = sn2 * tr_g;  // dK/dlog sigma_n = 2 sigma_n^2 I, times 1/2
  return out;
}

// FITC likelihood and gradients. With U = K_mn, K = K_mm (+ jitter), P = K^-1 U,
// C = Q + Lambda, G = beta beta^T - C^-1 (beta = C^-1 g) and g_i = G_ii, the
// differential 1/2 tr(G dC) of the log likelihood works out to
//   tr(M_U dU^T) - 1/2 tr(M_K dK) + 1/2 sum_i g_i (dk_ii + d sigma_n^2),
//   M_U = P G - P diag(g),   M_K = P G P^T - P diag(g) P^T,
// using dQ = dU^T P + P^T dU - P^T dK P. G is never formed: with V = L_K^-1 U and
// A = I + V Lambda^-1 V^T (= L_A L_A^T) one has P C^-1 = L_K^-T A^-1 V Lambda^-1,
// P C^-1 P^T = K^-1 - L_K^-T A^-1 L_K^-1 and
// diag(C^-1)_i = 1/lambda_i - |L_A^-1 v_i|^2 / lambda_i^2, all O(n m^2).
GpLikelihood FitcLogMarginalLikelihood(const GpHyperparameters& hyp, const Eigen::MatrixXd& inputs,
                                       const Eigen::VectorXd& targets,
                                       const Eigen::MatrixXd& inducing, bool with_gradient,
                                       const FitcOptions& options) {
  ValidateData(hyp, inputs, targets);
  Require(inducing.rows() >= 1 && inducing.cols() == hyp.dim() && inducing.allFinite(),
          "inducing inputs must be a finite m x D matrix with m >= 1");
  const int dim = hyp.dim();
  const Eigen::Index n = inputs.rows();
  const Eigen::Index m = inducing.rows();
  const double sf2 = hyp.signal_std * hyp.signal_std;
  const double sn2 = hyp.noise_std * hyp.noise_std;
  const Eigen::MatrixXd xs = Scaled(hyp, inputs);
  const Eigen::MatrixXd zs = Scaled(hyp, inducing);

  const Eigen::MatrixXd kf_mm = KernelMatrix(zs, zs, sf2);
  Eigen::LLT<Eigen::MatrixXd> llt_k;
  const double jitter =
      CholeskyWithJitter(kf_mm, options.jitter_rel * sf2, 1e-10 * sf2, 1e-2 * sf2, &llt_k);
  const Eigen::MatrixXd lk = llt_k.matrixL();
  const Eigen::MatrixXd u = KernelMatrix(zs, xs, sf2);
  const Eigen::MatrixXd v = lk.triangularView<Eigen::Lower>().solve(u);
  const Eigen::VectorXd lambda =
      (sf2 - v.colwise().squaredNorm().array() + sn2).matrix().transpose();
  const Eigen::VectorXd inv_lambda = lambda.cwiseInverse();
  const Eigen::MatrixXd v_il = v * inv_lambda.asDiagonal();  // V Lambda^-1
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(m, m) + v_il * v.transpose();
  a = 0.5 * (a + a.transpose()).eval();
  const Eigen::LLT<Eigen::MatrixXd> llt_a(a);
  const Eigen::MatrixXd& la = llt_a.matrixLLT();

  const Eigen::VectorXd y_il = targets.cwiseProduct(inv_lambda);
  const Eigen::VectorXd s = llt_a.solve(v * y_il);
  const Eigen::VectorXd beta = y_il - (v.transpose() * s).cwiseProduct(inv_lambda);
  double log_det_half =
      0.5 * lambda.array().log().sum();  // 1/2 log|C| = 1/2 log|Lambda| + log|L_A|
  for (Eigen::Index i = 0; i < m; ++i) log_det_half += std::log(la(i, i));

  GpLikelihood out;
  out.value = -0.5 * targets.dot(beta) - log_det_half - 0.5 * static_cast<double>(n) * kLog2Pi;
  if (!with_gradient) return out;

  const auto lk_t = lk.transpose().triangularView<Eigen::Upper>();
  const Eigen::MatrixXd p = lk_t.solve(v);             // K^-1 U
  const Eigen::MatrixXd h = llt_a.matrixL().solve(v);  // L_A^-1 V
  const Eigen::MatrixXd p_cinv = lk_t.solve(llt_a.matrixU().solve(h * inv_lambda.asDiagonal()));
  const Eigen::VectorXd diag_cinv =
      inv_lambda - h.colwise().squaredNorm().transpose().cwiseProduct(inv_lambda.cwiseAbs2());
  const Eigen::VectorXd g = beta.cwiseAbs2() - diag_cinv;
  const Eigen::VectorXd pb = p * beta;
  const Eigen::MatrixXd pg_diag = p * g.asDiagonal();
  const Eigen::MatrixXd m_u = pb * beta.transpose() - p_cinv - pg_diag;
  const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(m, m);
  const Eigen::MatrixXd k_inv = llt_k.solve(eye);
  const Eigen::MatrixXd t = llt_a.matrixL().solve(lk.triangularView<Eigen::Lower>().solve(eye));
  const Eigen::MatrixXd m_k =
      pb * pb.transpose() - (k_inv - t.transpose() * t) - pg_diag * p.transpose();

  Eigen::VectorXd g_l = Eigen::VectorXd::Zero(dim);
  Eigen::MatrixXd g_z = Eigen::MatrixXd::Zero(m, dim);  // in scaled coordinates first
  double mu_u = 0.0, mk_k = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double* xi = xs.col(i).data();
    for (Eigen::Index j = 0; j < m; ++j) {
      const double c = m_u(j, i) * u(j, i);
      mu_u += c;
      const double* zj = zs.col(j).data();
      for (int d = 0; d < dim; ++d) {
        const double t_d = xi[d] - zj[d];
        g_l[d] += c * t_d * t_d;  // dU/dlog l_d = U (x_d - z_d)^2 / l_d^2
        g_z(j, d) += c * t_d;     // dU/dz_d = U (x_d - z_d) / l_d^2
      }
    }
  }
  for (Eigen::Index l = 0; l < m; ++l) {
    const double* zl = zs.col(l).data();
    for (Eigen::Index j = 0; j < m; ++j) {
      const double c = m_k(j, l) * kf_mm(j, l);
      mk_k += m_k(j, l) * (kf_mm(j, l) + (j == l ? jitter : 0.0));
      const double* zj = zs.col(j).data();
      for (int d = 0; d < dim; ++d) {
        const double t_d = zl[d] - zj[d];
        g_l[d] -= 0.5 * c * t_d * t_d;
        g_z(j, d) -= c * t_d;  // row and column j of dK: 2 x (-1/2)
      }
    }
  }
  out.grad_log_hyp.resize(dim + 2);
  out.grad_log_hyp.head(dim) = g_l;
  // d/dlog sigma_f: dU = 2U, dK = 2K (the jitter scales with sigma_f^2 too), dk_ii = 2 sf2.
  out.grad_log_hyp[dim] = 2.0 * mu_u - mk_k + sf2 * g.sum();
  out.grad_log_hyp[dim + 1] = sn2 * g.sum();
  // Back from scaled coordinates: d/dz_d = (1/l_d) d/dzs_d.
  out.grad_inducing = g_z * hyp.length_scale.cwiseInverse().asDiagonal();
  return out;
}

}  // namespace mixsim
