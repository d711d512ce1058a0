#include "models/gp_train.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>
#include <stdexcept>

namespace mixsim {
namespace {

// The C++ standard fixes mt19937_64's 10000th output of a default-seeded engine.
TEST(UniformUnit, UsesTheTop53BitsOfTheEngine) {
  std::mt19937_64 rng;
  rng.discard(9999);
  EXPECT_EQ(UniformUnit(&rng), static_cast<double>(9981545732273789042ull >> 11) * 0x1.0p-53);
}

TEST(StandardNormal, HasUnitMomentsAndIsReproducible) {
  std::mt19937_64 a(3), b(3);
  double sum = 0.0, sum2 = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = StandardNormal(&a);
    ASSERT_EQ(z, StandardNormal(&b));
    sum += z;
    sum2 += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
}

// n points uniform on [0, 10]^2 and a draw f ~ GP(0, k) plus N(0, sigma_n^2) noise.
struct Synthetic {
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
};
Synthetic DrawFromGp(const GpHyperparameters& h, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Synthetic s;
  s.x.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    s.x(i, 0) = 10.0 * UniformUnit(&rng);
    s.x(i, 1) = 10.0 * UniformUnit(&rng);
  }
  Eigen::MatrixXd k(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector2d a = s.x.row(i).transpose(), b = s.x.row(j).transpose();
      k(i, j) = h.Kernel(AsSpan(a), AsSpan(b));
    }
  k.diagonal().array() += 1e-9 * h.signal_std * h.signal_std;
  const Eigen::MatrixXd l = k.llt().matrixL();
  Eigen::VectorXd z(n), e(n);
  for (int i = 0; i < n; ++i) z[i] = StandardNormal(&rng);
  for (int i = 0; i < n; ++i) e[i] = StandardNormal(&rng);
  s.y = l * z + h.noise_std * e;
  return s;
}

GpHyperparameters Truth() {
  GpHyperparameters h;
  h.length_scale = Eigen::Vector2d(1.5, 3.0);
  h.signal_std = 1.2;
  h.noise_std = 0.15;
  return h;
}

// Maximum likelihood on 400 points recovers the generating hyperparameters within 30 %.
TEST(TrainExactGp, RecoversKnownHyperparameters) {
  const GpHyperparameters truth = Truth();
  const Synthetic s = DrawFromGp(truth, 400, 21);
  ExactTrainOptions opt;
  opt.restarts = 4;
  opt.seed = 7;
  const ExactTrainResult r = TrainExactGp(s.x, s.y, opt);
  ASSERT_EQ(r.restarts.size(), 4u);
  EXPECT_NEAR(r.hyp.length_scale[0] / truth.length_scale[0], 1.0, 0.3);
  EXPECT_NEAR(r.hyp.length_scale[1] / truth.length_scale[1], 1.0, 0.3);
  EXPECT_NEAR(r.hyp.signal_std / truth.signal_std, 1.0, 0.3);
  EXPECT_NEAR(r.hyp.noise_std / truth.noise_std, 1.0, 0.3);
  // The optimum beats the truth (it is the maximum) and every restart's reported value.
  EXPECT_GE(r.log_marginal_likelihood, ExactLogMarginalLikelihood(truth, s.x, s.y, false).value);
  for (const TrainRestart& rs : r.restarts)
    EXPECT_LE(rs.log_marginal_likelihood, r.log_marginal_likelihood);
  EXPECT_NEAR(r.log_marginal_likelihood, ExactLogMarginalLikelihood(r.hyp, s.x, s.y, false).value,
              1e-9);
}

TEST(TrainExactGp, IsDeterministicForASeed) {
  const Synthetic s = DrawFromGp(Truth(), 120, 4);
  ExactTrainOptions opt;
  opt.restarts = 3;
  opt.seed = 11;
  const ExactTrainResult a = TrainExactGp(s.x, s.y, opt), b = TrainExactGp(s.x, s.y, opt);
  EXPECT_EQ(a.hyp.ToLog(), b.hyp.ToLog());
  EXPECT_EQ(a.evaluations, b.evaluations);
  opt.seed = 12;
  const ExactTrainResult c = TrainExactGp(s.x, s.y, opt);
  EXPECT_NE(a.restarts[1].start_log, c.restarts[1].start_log);
}

TEST(TrainExactGp, RejectsConstantInputs) {
  Eigen::MatrixXd x = Eigen::MatrixXd::Ones(10, 2);
  x.col(0).setLinSpaced(0.0, 1.0);
  const Eigen::VectorXd y = x.col(0);
  try {
    TrainExactGp(x, y);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "gp_train: input column 1 is constant");
  }
}

TEST(KMeans, FindsSeparatedClustersDeterministically) {
  std::mt19937_64 rng(1);
  const Eigen::Vector2d centres[3] = {{0.0, 0.0}, {10.0, 0.0}, {0.0, 20.0}};
  Eigen::MatrixXd x(300, 2);
  for (int i = 0; i < 300; ++i) {
    x.row(i) = centres[i % 3].transpose();
    x(i, 0) += 0.5 * StandardNormal(&rng);
    x(i, 1) += 0.5 * StandardNormal(&rng);
  }
  const Eigen::MatrixXd c = KMeans(x, 3, Eigen::Vector2d(1.0, 1.0), 5);
  ASSERT_EQ(c.rows(), 3);
  for (const Eigen::Vector2d& t : centres) {
    double best = 1e9;
    for (int j = 0; j < 3; ++j) best = std::min(best, (c.row(j).transpose() - t).norm());
    EXPECT_LT(best, 0.2) << t.transpose();
  }
  EXPECT_EQ(c, KMeans(x, 3, Eigen::Vector2d(1.0, 1.0), 5));
  EXPECT_THROW(KMeans(x.topRows(2), 3, Eigen::Vector2d(1.0, 1.0), 5), std::invalid_argument);
}

// Sec. IV-B: FITC with hyperparameters inherited from the exact GP; optimising Z from the
// k-means start raises the FITC likelihood and brings the FITC mean close to the exact one.
TEST(TrainFitcInducing, ImprovesOnKMeansAndApproachesExactGp) {
  GpHyperparameters h;
  h.length_scale = Eigen::Vector2d(3.0, 5.0);
  h.signal_std = 1.0;
  h.noise_std = 0.1;
  const Synthetic s = DrawFromGp(h, 300, 8);
  FitcTrainOptions opt;
  opt.inducing_points = 12;
  opt.seed = 3;
  const FitcTrainResult r = TrainFitcInducing(s.x, s.y, h, opt);
  ASSERT_EQ(r.inducing.rows(), 12);
  EXPECT_GT(r.log_marginal_likelihood, r.log_marginal_likelihood_initial);
  EXPECT_NEAR(r.log_marginal_likelihood,
              FitcLogMarginalLikelihood(h, s.x, s.y, r.inducing, false).value, 1e-9);
  EXPECT_GE(r.inducing.minCoeff(), -1.0 - 1e-12);  // box: data range widened by 10 %
  EXPECT_LE(r.inducing.maxCoeff(), 11.0 + 1e-12);
  const ExactGp exact(h, s.x, s.y);
  const FitcGp fitc(h, s.x, s.y, r.inducing);
  double se = 0.0;
  for (int i = 0; i < s.x.rows(); ++i) {
    const Eigen::Vector2d q = s.x.row(i).transpose();
    se += std::pow(exact.Predict(AsSpan(q)).mean - fitc.Predict(AsSpan(q)).mean, 2);
  }
  EXPECT_LT(std::sqrt(se / s.x.rows()), 0.1 * h.signal_std);
  const FitcTrainResult again = TrainFitcInducing(s.x, s.y, h, opt);
  EXPECT_EQ(again.inducing, r.inducing);
}

}  // namespace
}  // namespace mixsim
