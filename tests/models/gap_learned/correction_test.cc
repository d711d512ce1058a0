#include "models/gap_learned/correction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace mixsim {
namespace {

// One centre per input: phi = [1, exp(-((s - 20)^2 / 200 + dv^2 / 8 + (v - 10)^2 / 50))].
CorrectionBasis OneBump() {
  CorrectionBasis b;
  b.gap_centres_m = {20.0};
  b.gap_width_m = 10.0;
  b.rel_speed_centres_mps = {0.0};
  b.rel_speed_width_mps = 2.0;
  b.speed_centres_mps = {10.0};
  b.speed_width_mps = 5.0;
  return b;
}

TEST(Correction, PredictsMeanAndVarianceAsByHand) {
  const Correction c(OneBump(), {0.5, -1.0}, {0.04, 0.01, 0.01, 0.09}, 0.25);
  // x = (30 m, 2 m/s, 15 m/s): exponent 100/200 + 4/8 + 25/50 = 1.5.
  const double phi = std::exp(-1.5);
  const CorrectionPrediction p = c.Predict(CorrectionFeatures{30.0, 2.0, 15.0});
  EXPECT_NEAR(p.mean_mps2, 0.5 - phi, 1e-15);
  EXPECT_NEAR(p.var_mps4, 0.04 + 2.0 * 0.01 * phi + 0.09 * phi * phi, 1e-15);
  EXPECT_EQ(c.Mean(CorrectionFeatures{30.0, 2.0, 15.0}), p.mean_mps2);
  // The driver's view: gap, own speed, leader speed (dv = v - v_l).
  EXPECT_EQ(c.MeanMps2(30.0, 15.0, 13.0), p.mean_mps2);
  EXPECT_EQ(c.noise_var_mps4(), 0.25);
}

TEST(Correction, ZeroByDefaultAndChecksItsShape) {
  const Correction zero;
  EXPECT_TRUE(zero.IsZero());
  const CorrectionPrediction p = zero.Predict(CorrectionFeatures{10.0, 1.0, 5.0});
  EXPECT_EQ(p.mean_mps2, 0.0);
  EXPECT_EQ(p.var_mps4, 0.0);
  EXPECT_EQ(CorrectionBasis{}.FeatureCount(), 19);
  EXPECT_THROW(Correction(OneBump(), {1.0}, {1.0}, 0.0), std::invalid_argument);
}

// Noise-free labels of a function in the span of the features come back, and the
// posterior variance shrinks with the ridge's prior.
TEST(Correction, FitRecoversAFunctionOfItsFeatures) {
  const Correction truth(OneBump(), {0.3, 2.0}, {0, 0, 0, 0}, 0.0);
  std::vector<CorrectionFeatures> x;
  std::vector<double> y;
  for (int i = 0; i < 200; ++i) {
    const CorrectionFeatures f{5.0 + 0.2 * i, -3.0 + 0.03 * i, 4.0 + 0.07 * i};
    x.push_back(f);
    y.push_back(truth.Mean(f));
  }
  const Correction fit = FitCorrection(OneBump(), x, y, 1e-9);
  EXPECT_NEAR(fit.weights_mps2()[0], 0.3, 1e-6);
  EXPECT_NEAR(fit.weights_mps2()[1], 2.0, 1e-6);
  EXPECT_LT(fit.noise_var_mps4(), 1e-12);
  const Correction shrunk = FitCorrection(OneBump(), x, y, 1e9);
  EXPECT_LT(std::abs(shrunk.weights_mps2()[1]), 1e-6);
  const std::vector<double>& cov = fit.covariance_mps4();
  EXPECT_EQ(cov[1], cov[2]);  // symmetric
  EXPECT_GE(fit.Predict(x[50]).var_mps4, 0.0);
}

}  // namespace
}  // namespace mixsim
