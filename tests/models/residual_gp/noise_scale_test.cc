// models/residual_gp/noise_scale.cc: the posterior over the followed human's noise sizes
// starts at its prior and settles near the sizes of a synthetic human whose eta and fast
// noise are known, smaller or larger than the prior's.
#include "models/residual_gp/noise_scale.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "models/gp_train.h"

namespace mixsim {
namespace {

constexpr double kT = 0.1, kTheta = 2.0, kSigma = 1.0;  // the prior's eta: sigma 1 m/s^2

struct Learned {
  double scale, white_std_mps2;
};

// A human whose acceleration is a known part plus an OU eta of std s_true * kSigma and a
// white noise of std w_true, measured with a radar's noise, followed for `steps` steps.
Learned Follow(double s_true, double w_true, int steps, unsigned seed) {
  const double rho = std::exp(-kT / kTheta);
  NoiseScalePosterior post(kSigma, rho);
  std::mt19937_64 rng(seed);
  double p = 0.0, v = 15.0, eta = 0.0;
  for (int k = 0; k < steps; ++k) {
    post.Measure(p + 0.1 * StandardNormal(&rng), v + 0.05 * StandardNormal(&rng), 0.1, 0.05);
    const double a_known = 0.5 * (15.0 - v) + 0.4 * std::sin(0.02 * k);
    post.Advance(kT, a_known, 1e-4, false);
    const double a = a_known + eta + w_true * StandardNormal(&rng);
    p += kT * v;
    v += kT * a;
    eta = rho * eta + std::sqrt(1.0 - rho * rho) * s_true * kSigma * StandardNormal(&rng);
  }
  return {std::exp(post.log_scale_mean()), post.white_std_mean_mps2()};
}

TEST(NoiseScalePosterior, StartsAtItsPrior) {
  NoiseScalePosterior post(kSigma, std::exp(-kT / kTheta));
  // ln s ~ N(0, 0.5^2): E[s^2] = exp(2 * 0.5^2) = 1.65 and E[ln s] = 0, a little less on a
  // grid that stops at s = 4 (2.8 prior standard deviations up).
  EXPECT_NEAR(post.scale_second_moment(), 1.60, 0.05);
  EXPECT_NEAR(post.log_scale_mean(), 0.0, 0.01);
  const double before = post.log_scale_mean();
  post.Measure(0.0, 15.0, 0.1, 0.05);  // the first measurement only starts the filters
  EXPECT_EQ(post.log_scale_mean(), before);
}

TEST(NoiseScalePosterior, SettlesNearASmallerEta) {
  const Learned l = Follow(0.3, 0.0, 4000, 1);
  EXPECT_GT(l.scale, 0.3 / 1.3);
  EXPECT_LT(l.scale, 0.3 * 1.3);
  EXPECT_LT(l.white_std_mps2, 0.05);
}

TEST(NoiseScalePosterior, SettlesNearALargerEta) {
  const Learned l = Follow(2.0, 0.0, 4000, 2);
  EXPECT_GT(l.scale, 2.0 / 1.3);
  EXPECT_LT(l.scale, 2.0 * 1.3);
}

TEST(NoiseScalePosterior, TellsFastNoiseFromEta) {
  const Learned l = Follow(0.5, 0.3, 4000, 3);
  EXPECT_GT(l.white_std_mps2, 0.3 / 1.5);
  EXPECT_LT(l.white_std_mps2, 0.3 * 1.5);
  EXPECT_GT(l.scale, 0.5 / 1.5);
  EXPECT_LT(l.scale, 0.5 * 1.5);
}

TEST(NoiseScalePosterior, AStoppedHumanTeachesNothing) {
  NoiseScalePosterior post(kSigma, std::exp(-kT / kTheta));
  std::mt19937_64 rng(4);
  for (int k = 0; k < 500; ++k) {
    post.Measure(0.1 * StandardNormal(&rng), 0.05 * StandardNormal(&rng), 0.1, 0.05);
    post.Advance(kT, 0.0, 1e-4, true);
  }
  EXPECT_NEAR(post.log_scale_mean(), 0.0, 0.05);
}

TEST(NoiseScalePosterior, RejectsAZeroPrior) {
  EXPECT_THROW(NoiseScalePosterior(0.0, 0.9), std::invalid_argument);
  EXPECT_THROW(NoiseScalePosterior(1.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace mixsim
