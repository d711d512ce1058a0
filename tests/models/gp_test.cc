#include "models/gp.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstddef>
#include <random>
#include <stdexcept>

#include "models/gp_train.h"

// Counts heap allocations while g_count_mallocs is set: glibc lets the executable's
// malloc interpose, and Eigen and operator new both end in malloc. AddressSanitizer
// replaces malloc itself, so the counting test is compiled out under it.
#if !defined(__SANITIZE_ADDRESS__)
#define MIXSIM_COUNT_MALLOC 1
extern "C" void* __libc_malloc(std::size_t size);
namespace {
bool g_count_mallocs = false;
long g_mallocs = 0;
}  // namespace
extern "C" void* malloc(std::size_t size) {
  if (g_count_mallocs) ++g_mallocs;
  return __libc_malloc(size);
}
#endif

namespace mixsim {
namespace {

GpHyperparameters Hyp(double l1, double l2, double sf, double sn) {
  GpHyperparameters h;
  h.length_scale = Eigen::Vector2d(l1, l2);
  h.signal_std = sf;
  h.noise_std = sn;
  return h;
}

// Eq. (5) written out with L = diag(l^2), independently of the library's scaling trick.
double DenseKernel(const GpHyperparameters& h, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const Eigen::MatrixXd l_inv = h.length_scale.cwiseAbs2().cwiseInverse().asDiagonal();
  const Eigen::VectorXd r = a - b;
  return h.signal_std * h.signal_std * std::exp(-0.5 * r.dot(l_inv * r));
}

Eigen::MatrixXd DenseK(const GpHyperparameters& h, const Eigen::MatrixXd& a,
                       const Eigen::MatrixXd& b) {
  Eigen::MatrixXd k(a.rows(), b.rows());
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < b.rows(); ++j)
      k(i, j) = DenseKernel(h, a.row(i).transpose(), b.row(j).transpose());
  return k;
}

// Points on a jittered grid, so that K_mm with Z = X stays well conditioned.
Eigen::MatrixXd GridPoints(int per_side, double spacing, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Eigen::MatrixXd x(per_side * per_side, 2);
  for (int i = 0; i < per_side; ++i)
    for (int j = 0; j < per_side; ++j) {
      x(i * per_side + j, 0) = spacing * (i + 0.3 * UniformUnit(&rng));
      x(i * per_side + j, 1) = 10.0 + spacing * (j + 0.3 * UniformUnit(&rng));
    }
  return x;
}

Eigen::VectorXd Targets(const Eigen::MatrixXd& x) {
  Eigen::VectorXd y(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    y[i] = std::sin(x(i, 0)) + 0.3 * std::cos(0.7 * x(i, 1));
  return y;
}

// Eigen sizes its matrix-product blocks from the cache sizes: they must be its fixed
// defaults, not what cpuid says of this CPU, or a product's rounding follows the CPU
// (EIGEN_NO_CPUID, cmake/MixsimDeps.cmake; docs/reliability.md, "Reproducibility").
TEST(Eigen, BlocksProductsWithFixedCacheSizesNotTheCpus) {
  EXPECT_EQ(Eigen::l1CacheSize(), 32 * 1024);
  EXPECT_EQ(Eigen::l2CacheSize(), 256 * 1024);
  EXPECT_EQ(Eigen::l3CacheSize(), 2 * 1024 * 1024);
}

TEST(GpHyperparameters, KernelAndLogRoundTrip) {
  const GpHyperparameters h = Hyp(1.5, 0.5, 2.0, 0.1);
  const Eigen::Vector2d a(1.0, 2.0), b(0.2, 2.3);
  EXPECT_NEAR(h.Kernel(AsSpan(a), AsSpan(b)), DenseKernel(h, a, b), 1e-15);
  const GpHyperparameters back = GpHyperparameters::FromLog(h.ToLog());
  EXPECT_NEAR(back.length_scale[1], 0.5, 1e-15);
  EXPECT_NEAR(back.signal_std, 2.0, 1e-15);
  EXPECT_NEAR(back.noise_std, 0.1, 1e-15);
}

TEST(ExactGp, MatchesDenseInverseFormula) {
  const GpHyperparameters h = Hyp(1.3, 0.8, 1.7, 0.2);
  const Eigen::MatrixXd x = GridPoints(4, 1.0, 7);
  const Eigen::VectorXd y = Targets(x);
  const ExactGp gp(h, x, y);
  const Eigen::MatrixXd inv =
      (DenseK(h, x, x) + h.noise_std * h.noise_std * Eigen::MatrixXd::Identity(x.rows(), x.rows()))
          .inverse();
  GpWorkspace ws = gp.MakeWorkspace();
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(0.5, 11.0), Eigen::Vector2d(2.2, 12.9),
                                   Eigen::Vector2d(-3.0, 5.0), Eigen::Vector2d(x(5, 0), x(5, 1))}) {
    const Eigen::VectorXd ks = DenseK(h, q.transpose(), x).transpose();
    const double mean = ks.dot(inv * y);                                // (7a)
    const double var = h.signal_std * h.signal_std - ks.dot(inv * ks);  // (7b)
    const GpPrediction p = gp.Predict(AsSpan(q), &ws);
    EXPECT_NEAR(p.mean, mean, 1e-10) << q.transpose();
    EXPECT_NEAR(p.latent_var, var, 1e-10) << q.transpose();
    EXPECT_NEAR(gp.PredictMean(AsSpan(q), &ws), mean, 1e-10);
  }
  // Far from the data the posterior is the prior.
  const GpPrediction far = gp.Predict(AsSpan(Eigen::Vector2d(100.0, -100.0)));
  EXPECT_NEAR(far.mean, 0.0, 1e-12);
  EXPECT_NEAR(far.latent_var, h.signal_std * h.signal_std, 1e-12);
  EXPECT_DOUBLE_EQ(gp.noise_var(), 0.04);
}

TEST(FitcGp, MatchesDenseFitcFormula) {
  const GpHyperparameters h = Hyp(1.3, 0.8, 1.7, 0.2);
  const Eigen::MatrixXd x = GridPoints(5, 0.7, 3);
  const Eigen::VectorXd y = Targets(x);
  Eigen::MatrixXd z(4, 2);
  z << 0.5, 10.5, 2.5, 11.0, 1.0, 12.5, 2.8, 12.8;
  const FitcGp gp(h, x, y, z, FitcOptions{0.0});
  const Eigen::MatrixXd kmm = DenseK(h, z, z), kmn = DenseK(h, z, x);
  const Eigen::MatrixXd qnn = kmn.transpose() * kmm.inverse() * kmn;
  const double sf2 = h.signal_std * h.signal_std, sn2 = h.noise_std * h.noise_std;
  const Eigen::VectorXd lambda = (sf2 - qnn.diagonal().array() + sn2).matrix();
  const Eigen::MatrixXd sigma = kmm + kmn * lambda.cwiseInverse().asDiagonal() * kmn.transpose();
  const Eigen::VectorXd w = sigma.inverse() * kmn * lambda.cwiseInverse().asDiagonal() * y;
  const Eigen::MatrixXd b = kmm.inverse() - sigma.inverse();
  GpWorkspace ws = gp.MakeWorkspace();
  for (const Eigen::Vector2d& q :
       {Eigen::Vector2d(0.5, 11.0), Eigen::Vector2d(2.2, 12.9), Eigen::Vector2d(-1.0, 9.0)}) {
    const Eigen::VectorXd ks = DenseK(h, q.transpose(), z).transpose();
    const GpPrediction p = gp.Predict(AsSpan(q), &ws);
    EXPECT_NEAR(p.mean, ks.dot(w), 1e-9);
    EXPECT_NEAR(p.latent_var, sf2 - ks.dot(b * ks), 1e-9);
  }
}

// A non-finite input gives a non-finite variance, never a silent zero (no tightening).
TEST(Gp, ANonFiniteInputGivesANonFiniteVarianceNotZero) {
  const GpHyperparameters h = Hyp(1.3, 0.8, 1.7, 0.2);
  const Eigen::MatrixXd x = GridPoints(4, 1.0, 7);
  const Eigen::VectorXd y = Targets(x);
  Eigen::MatrixXd z(2, 2);
  z << 0.5, 10.5, 2.5, 11.0;
  const Eigen::Vector2d q(std::nan(""), 11.0);
  EXPECT_TRUE(std::isnan(ExactGp(h, x, y).Predict(AsSpan(q)).latent_var));
  EXPECT_TRUE(std::isnan(FitcGp(h, x, y, z, FitcOptions{0.0}).Predict(AsSpan(q)).latent_var));
}

// With Z = X, Q_nn = K_nn and Lambda = sigma_n^2 I: FITC is the exact GP.
TEST(FitcGp, EqualsExactGpWhenInducingSetIsTrainingSet) {
  const GpHyperparameters h = Hyp(1.1, 0.9, 1.4, 0.3);
  const Eigen::MatrixXd x = GridPoints(4, 1.2, 11);
  const Eigen::VectorXd y = Targets(x);
  const ExactGp exact(h, x, y);
  const FitcGp fitc(h, x, y, x, FitcOptions{0.0});
  EXPECT_EQ(fitc.jitter_rel(), 0.0);
  std::mt19937_64 rng(5);
  for (int t = 0; t < 50; ++t) {
    const Eigen::Vector2d q(-1.0 + 6.0 * UniformUnit(&rng), 9.0 + 6.0 * UniformUnit(&rng));
    const GpPrediction pe = exact.Predict(AsSpan(q)), pf = fitc.Predict(AsSpan(q));
    ASSERT_NEAR(pe.mean, pf.mean, 1e-8) << q.transpose();
    ASSERT_NEAR(pe.latent_var, pf.latent_var, 1e-8) << q.transpose();
  }
}

TEST(ExactGp, RejectsBadShapesAndHyperparameters) {
  const Eigen::MatrixXd x = GridPoints(2, 1.0, 1);
  const Eigen::VectorXd y = Targets(x);
  GpHyperparameters h = Hyp(1.0, 1.0, 1.0, 0.1);
  EXPECT_THROW(ExactGp(h, x, y.head(3)), std::invalid_argument);
  EXPECT_THROW(ExactGp(h, x.leftCols(1), y), std::invalid_argument);
  h.noise_std = 0.0;
  EXPECT_THROW(ExactGp(h, x, y), std::invalid_argument);
  const ExactGp gp(Hyp(1.0, 1.0, 1.0, 0.1), x, y);
  EXPECT_THROW(gp.Predict(AsSpan(Eigen::Vector3d(1, 2, 3))), std::invalid_argument);
}

TEST(ExactLogMarginalLikelihood, ValueMatchesDenseFormula) {
  const GpHyperparameters h = Hyp(1.3, 0.8, 1.7, 0.2);
  const Eigen::MatrixXd x = GridPoints(4, 1.0, 7);
  const Eigen::VectorXd y = Targets(x);
  const Eigen::MatrixXd ky =
      DenseK(h, x, x) + h.noise_std * h.noise_std * Eigen::MatrixXd::Identity(x.rows(), x.rows());
  const double dense = -0.5 * y.dot(ky.inverse() * y) - 0.5 * std::log(ky.determinant()) -
                       0.5 * x.rows() * std::log(2.0 * M_PI);
  EXPECT_NEAR(ExactLogMarginalLikelihood(h, x, y, false).value, dense, 1e-9);
}

TEST(FitcLogMarginalLikelihood, ValueMatchesDenseFormula) {
  const GpHyperparameters h = Hyp(1.3, 0.8, 1.7, 0.2);
  const Eigen::MatrixXd x = GridPoints(5, 0.7, 3);
  const Eigen::VectorXd y = Targets(x);
  Eigen::MatrixXd z(3, 2);
  z << 0.5, 10.5, 2.5, 11.0, 1.0, 12.5;
  const Eigen::MatrixXd kmn = DenseK(h, z, x);
  const Eigen::MatrixXd qnn = kmn.transpose() * DenseK(h, z, z).inverse() * kmn;
  const double sf2 = h.signal_std * h.signal_std, sn2 = h.noise_std * h.noise_std;
  Eigen::MatrixXd c = qnn;
  c.diagonal() = Eigen::VectorXd::Constant(x.rows(), sf2 + sn2);  // Q + diag(K - Q) + sn2 I
  const double dense = -0.5 * y.dot(c.inverse() * y) - 0.5 * std::log(c.determinant()) -
                       0.5 * x.rows() * std::log(2.0 * M_PI);
  EXPECT_NEAR(FitcLogMarginalLikelihood(h, x, y, z, false, FitcOptions{0.0}).value, dense, 1e-9);
}

// Central differences with step 1e-5 in each log-hyperparameter.
TEST(ExactLogMarginalLikelihood, GradientMatchesFiniteDifferences) {
  const GpHyperparameters h = Hyp(1.3, 0.8, 1.7, 0.2);
  const Eigen::MatrixXd x = GridPoints(5, 0.8, 9);
  const Eigen::VectorXd y = Targets(x);
  const GpLikelihood lml = ExactLogMarginalLikelihood(h, x, y, true);
  ASSERT_EQ(lml.grad_log_hyp.size(), 4);
  const Eigen::VectorXd p = h.ToLog();
  const double step = 1e-5;
  for (int i = 0; i < p.size(); ++i) {
    Eigen::VectorXd lo = p, hi = p;
    lo[i] -= step;
    hi[i] += step;
    const double fd =
        (ExactLogMarginalLikelihood(GpHyperparameters::FromLog(hi), x, y, false).value -
         ExactLogMarginalLikelihood(GpHyperparameters::FromLog(lo), x, y, false).value) /
        (2.0 * step);
    EXPECT_NEAR(lml.grad_log_hyp[i], fd, 1e-6 * std::max(1.0, std::abs(fd))) << "parameter " << i;
  }
}

TEST(FitcLogMarginalLikelihood, GradientMatchesFiniteDifferences) {
  const GpHyperparameters h = Hyp(1.3, 0.8, 1.7, 0.2);
  const Eigen::MatrixXd x = GridPoints(6, 0.6, 4);
  const Eigen::VectorXd y = Targets(x);
  Eigen::MatrixXd z(5, 2);
  z << 0.5, 10.5, 2.5, 11.0, 1.0, 12.5, 3.0, 13.0, 1.8, 11.7;
  const FitcOptions opt{1e-8};
  const GpLikelihood lml = FitcLogMarginalLikelihood(h, x, y, z, true, opt);
  ASSERT_EQ(lml.grad_log_hyp.size(), 4);
  ASSERT_EQ(lml.grad_inducing.rows(), 5);
  ASSERT_EQ(lml.grad_inducing.cols(), 2);
  const double step = 1e-5;
  const Eigen::VectorXd p = h.ToLog();
  for (int i = 0; i < p.size(); ++i) {
    Eigen::VectorXd lo = p, hi = p;
    lo[i] -= step;
    hi[i] += step;
    const double fd =
        (FitcLogMarginalLikelihood(GpHyperparameters::FromLog(hi), x, y, z, false, opt).value -
         FitcLogMarginalLikelihood(GpHyperparameters::FromLog(lo), x, y, z, false, opt).value) /
        (2.0 * step);
    EXPECT_NEAR(lml.grad_log_hyp[i], fd, 1e-6 * std::max(1.0, std::abs(fd))) << "parameter " << i;
  }
  for (int j = 0; j < z.rows(); ++j)
    for (int d = 0; d < z.cols(); ++d) {
      Eigen::MatrixXd lo = z, hi = z;
      lo(j, d) -= step;
      hi(j, d) += step;
      const double fd = (FitcLogMarginalLikelihood(h, x, y, hi, false, opt).value -
                         FitcLogMarginalLikelihood(h, x, y, lo, false, opt).value) /
                        (2.0 * step);
      EXPECT_NEAR(lml.grad_inducing(j, d), fd, 1e-6 * std::max(1.0, std::abs(fd)))
          << "z(" << j << ", " << d << ")";
    }
}

#ifdef MIXSIM_COUNT_MALLOC
TEST(GpPredict, DoesNotAllocateWithAWorkspace) {
  const GpHyperparameters h = Hyp(1.1, 0.9, 1.4, 0.3);
  const Eigen::MatrixXd x = GridPoints(6, 1.0, 2);
  const Eigen::VectorXd y = Targets(x);
  const ExactGp exact(h, x, y);
  const FitcGp fitc(h, x, y, x.topRows(7));
  GpWorkspace we = exact.MakeWorkspace(), wf = fitc.MakeWorkspace();
  const double q[2] = {1.0, 12.0};
  g_mallocs = 0;
  g_count_mallocs = true;
  double acc = exact.Predict(q, &we).latent_var + fitc.Predict(q, &wf).latent_var +
               exact.PredictMean(q, &we) + fitc.PredictMean(q, &wf);
  g_count_mallocs = false;
  EXPECT_EQ(g_mallocs, 0);
  g_count_mallocs = true;
  acc += exact.Predict(q).mean;  // the convenience overload allocates: the counter works
  g_count_mallocs = false;
  EXPECT_GT(g_mallocs, 0);
  EXPECT_TRUE(std::isfinite(acc));
}
#endif

}  // namespace
}  // namespace mixsim
