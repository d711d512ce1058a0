#include "models/idm/population_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "models/gp_train.h"
#include "models/idm/training.h"
#include "tests/models/idm/training_fixtures.h"

namespace mixsim {
namespace {

// AR(1) with coefficient rho: tau = (1 + rho) / (1 - rho) (Sokal 1997, the exponential case).
TEST(IdmPopulationFit, AutocorrelationTimeOfAnAr1Process) {
  std::mt19937_64 rng(3);
  for (const double rho : {0.0, 0.5, 0.9}) {
    std::vector<double> x(200000);
    double v = 0.0;
    for (double& xi : x) xi = v = rho * v + StandardNormal(&rng);
    const double want = (1.0 + rho) / (1.0 - rho);
    EXPECT_NEAR(IntegratedAutocorrelationTime(x), want, 0.08 * want) << rho;
  }
  EXPECT_EQ(IntegratedAutocorrelationTime({1.0, 1.0, 1.0, 1.0}), 1.0);  // no variance
}

std::vector<PopulationDriverFit> Summaries(const std::vector<double>& y, double within_var) {
  std::vector<PopulationDriverFit> d;
  for (std::size_t i = 0; i < y.size(); ++i) {
    PopulationDriverFit f;
    f.driver = "D" + std::to_string(i);
    f.estimate_log = {y[i]};
    f.estimate_cov_log = {{within_var}};
    f.effective_samples = 10.0;
    d.push_back(f);
  }
  return d;
}

// Without priors and with equal within-driver variances s^2 the restricted likelihood
// has a closed form: sigma^2 + s^2 = sum (y - mean)^2 / (D - 1), mu = the mean and
// se^2 = (sigma^2 + s^2) / D.
TEST(IdmPopulationFit, StageTwoIsRemlInTheBalancedCase) {
  const std::vector<double> y = {0.1, 0.5, -0.2, 0.3};
  PopulationFitOptions o;
  o.prior_sd_log_mode = 0.0;
  o.mean_log_prior_sd = 0.0;
  IdmParams pooled;
  const IdmPopulation pop = PopulationFromSummaries({"time_gap_s"}, Summaries(y, 0.01), pooled, o);
  double mean = 0.0, q = 0.0;
  for (double v : y) mean += v / 4.0;
  for (double v : y) q += (v - mean) * (v - mean);
  const double total = q / 3.0;
  ASSERT_EQ(pop.keys.size(), 1u);
  EXPECT_NEAR(pop.keys[0].mean_log, mean, 1e-9);
  EXPECT_NEAR(pop.keys[0].sd_log, std::sqrt(total - 0.01), 1e-5);
  EXPECT_NEAR(pop.keys[0].mean_log_se, std::sqrt(total / 4.0), 1e-5);
  EXPECT_EQ(pop.keys[0].min, 0.3);
  EXPECT_EQ(pop.keys[0].max, 3.0);
  EXPECT_EQ(pop.fit.effective_samples.at("D2"), 10.0);
}

// With the Gamma(2, scale s) prior the mode solves, for v = sigma^2 + s_w^2,
//   -(D - 1) sigma / v + q sigma / v^2 + 1 / sigma - 1 / s = 0;
// found here by bisection, independently of the optimiser.
TEST(IdmPopulationFit, StageTwoWithThePriorOnTheSpread) {
  const std::vector<double> y = {0.1, 0.5, -0.2};
  const double w = 0.02, s = 0.25;
  PopulationFitOptions o;
  o.prior_sd_log_mode = s;
  o.mean_log_prior_sd = 0.0;
  const IdmPopulation pop = PopulationFromSummaries({"s0_m"}, Summaries(y, w), IdmParams{}, o);
  double mean = 0.0, q = 0.0;
  for (double v : y) mean += v / 3.0;
  for (double v : y) q += (v - mean) * (v - mean);
  auto slope = [&](double sg) {
    const double v = sg * sg + w;
    return -2.0 * sg / v + q * sg / (v * v) + 1.0 / sg - 1.0 / s;
  };
  double lo = 1e-3, hi = 5.0;
  for (int i = 0; i < 200; ++i) (slope(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  EXPECT_NEAR(pop.keys[0].sd_log, 0.5 * (lo + hi), 1e-5);
  EXPECT_NEAR(pop.keys[0].mean_log, mean, 1e-9);
  // The prior on the mean pulls it towards ln pooled: its posterior mean given sigma.
  o.mean_log_prior_sd = 0.5;
  IdmParams pooled;
  pooled.s0_m = 2.0;
  const IdmPopulation anchored = PopulationFromSummaries({"s0_m"}, Summaries(y, w), pooled, o);
  const double v = anchored.keys[0].sd_log * anchored.keys[0].sd_log + w;
  const double prec = 3.0 / v + 1.0 / 0.25;
  EXPECT_NEAR(anchored.keys[0].mean_log, (3.0 * mean / v + std::log(2.0) / 0.25) / prec, 1e-9);
  EXPECT_NEAR(anchored.keys[0].mean_log_se, std::sqrt(1.0 / prec), 1e-9);
}

// Two drivers of different time gaps: their profiles lie between their own fits and
// the population centre, closer to the centre under a tighter prior on the spread.
TEST(IdmPopulationFit, ProfilesShrinkTowardsThePopulation) {
  IdmParams slow, fast;
  slow.time_gap_s = 2.0;
  fast.time_gap_s = 0.8;
  const std::vector<HitlRun> runs = {test_support::SyntheticRun(slow, "scenario1_driverAA.csv", 12.0),
                                     test_support::SyntheticRun(fast, "scenario2_driverBB.csv", 15.0)};
  IdmTrainOptions o = test_support::SmallOptions(5);
  o.calibrate_ou = false;
  o.population.keys = {"time_gap_s"};
  auto spread = [&](double prior_mode) {
    o.population.prior_sd_log_mode = prior_mode;
    const HumanModel m = TrainIdmModel(runs, o);
    EXPECT_EQ(m.population.keys.size(), 1u);
    return std::abs(std::log(m.profiles.at("AA").time_gap_s / m.profiles.at("BB").time_gap_s));
  };
  const double own = std::log(2.0 / 0.8), loose = spread(2.0), tight = spread(0.01);
  EXPECT_GT(loose, 0.5 * own);
  EXPECT_LT(loose, own + 0.05);
  EXPECT_LT(tight, 0.5 * loose);
}

// A driver alone recovers its own key from a log it generated.
TEST(IdmPopulationFit, DriverAloneRecoversItsTimeGap) {
  IdmParams truth;
  truth.time_gap_s = 1.6;
  const std::vector<HitlRun> runs = {test_support::SyntheticRun(truth, "scenario1_driverAA.csv", 14.0)};
  IdmTrainOptions o = test_support::SmallOptions(2);
  o.population.keys = {"time_gap_s"};
  IdmParams shared = truth;
  shared.time_gap_s = 1.0;
  const PopulationDriverFit f = FitDriverAlone("AA", runs, shared, o);
  EXPECT_NEAR(std::exp(f.alone_log.at(0)), 1.6, 0.02);
  EXPECT_GT(f.effective_samples, 0.0);
  EXPECT_GT(f.estimate_cov_log.at(0).at(0), 0.0);
}

}  // namespace
}  // namespace mixsim
