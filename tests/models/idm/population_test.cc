#include "models/idm/population.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <vector>

#include "models/idm/driver_type.h"
#include "models/idm/idm_params_io.h"
#include "tests/models/driver_spec_yaml.h"

namespace mixsim {
namespace {

// Mean and sd of N(mu, s^2) truncated to [lo, hi] (closed form: Johnson, Kotz &
// Balakrishnan, Continuous Univariate Distributions vol. 1, sec. 10.1).
void TruncatedMoments(double mu, double s, double lo, double hi, double* mean, double* sd) {
  auto phi = [](double x) { return std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi); };
  auto Phi = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
  const double a = (lo - mu) / s, b = (hi - mu) / s, z = Phi(b) - Phi(a);
  const double r = (phi(a) - phi(b)) / z;
  *mean = mu + s * r;
  *sd = s * std::sqrt(1.0 + (a * phi(a) - b * phi(b)) / z - r * r);
}

void Moments(const std::vector<double>& x, double* mean, double* sd) {
  double m = 0.0, q = 0.0;
  for (double v : x) m += v;
  m /= static_cast<double>(x.size());
  for (double v : x) q += (v - m) * (v - m);
  *mean = m;
  *sd = std::sqrt(q / static_cast<double>(x.size() - 1));
}

IdmPopulation Example() {
  IdmPopulation p;
  p.keys.push_back({"time_gap_s", std::log(1.1), 0.3, 0.2, 0.3, 3.0});
  p.keys.push_back({"s0_m", std::log(4.0), 0.25, 0.7, 0.5, 10.0});
  p.keys.push_back({"a_max_mps2", std::log(3.8), 0.13, 0.09, 0.3, 4.0});
  return p;
}

// The empirical mean and sd of ln x over many draws match the truncated predictive
// distribution of each key, within 4 standard errors.
void ExpectDrawsMatch(const IdmPopulation& pop, const DriverAccelLimits& limits, const std::vector<IdmParams>& draws) {
  const double n = static_cast<double>(draws.size());
  for (const PopulationKey& k : pop.keys) {
    std::vector<double> z;
    double lo = 0.0, hi = 0.0;
    DrawBounds(k, limits, &lo, &hi);
    for (const IdmParams& p : draws) {
      const double x = IdmParamValue(p, k.key);
      ASSERT_GE(x, lo) << k.key;
      ASSERT_LE(x, hi) << k.key;
      z.push_back(std::log(x));
    }
    double mean = 0.0, sd = 0.0, want_mean = 0.0, want_sd = 0.0;
    Moments(z, &mean, &sd);
    TruncatedMoments(k.mean_log, k.PredictiveSdLog(), std::log(lo), std::log(hi), &want_mean, &want_sd);
    EXPECT_NEAR(mean, want_mean, 4.0 * want_sd / std::sqrt(n)) << k.key;
    EXPECT_NEAR(sd, want_sd, 4.0 * want_sd / std::sqrt(2.0 * n)) << k.key;
  }
}

TEST(IdmPopulation, DrawsMatchTheTruncatedPredictiveDistribution) {
  const IdmPopulation pop = Example();
  std::mt19937_64 rng(11);
  std::vector<IdmParams> draws;
  for (int i = 0; i < 20000; ++i) draws.push_back(DrawIdmParams(pop, IdmParams{}, DriverAccelLimits{}, &rng));
  ExpectDrawsMatch(pop, DriverAccelLimits{}, draws);
  // The keys that do not vary are the shared ones.
  for (const IdmParams& p : draws) {
    ASSERT_EQ(p.v0_mps, IdmParams{}.v0_mps);
    ASSERT_EQ(p.reaction_s, IdmParams{}.reaction_s);
  }
}

TEST(IdmPopulation, TheVehicleLimitsTightenTheBoundsWithoutShiftingOtherKeys) {
  const IdmPopulation pop = Example();
  DriverAccelLimits weak;
  weak.a_max_mps2 = 3.0;  // below the population's median 3.8
  std::mt19937_64 a(5), b(5);
  std::vector<IdmParams> draws;
  for (int i = 0; i < 20000; ++i) {
    const IdmParams x = DrawIdmParams(pop, IdmParams{}, weak, &a);
    const IdmParams y = DrawIdmParams(pop, IdmParams{}, DriverAccelLimits{}, &b);
    ASSERT_EQ(x.time_gap_s, y.time_gap_s);  // one uniform per key, whatever the bounds
    ASSERT_EQ(x.s0_m, y.s0_m);
    draws.push_back(x);
  }
  ExpectDrawsMatch(pop, weak, draws);
  // A vehicle that closes the interval gives its limit; no spread gives the median.
  weak.a_max_mps2 = 0.2;
  IdmPopulation flat = Example();
  flat.keys[0].sd_log = flat.keys[0].mean_log_se = 0.0;
  std::mt19937_64 c(1);
  const IdmParams x = DrawIdmParams(flat, IdmParams{}, weak, &c);
  EXPECT_EQ(x.a_max_mps2, 0.2);
  EXPECT_EQ(x.time_gap_s, std::exp(std::log(1.1)));
}

TEST(IdmPopulation, DistanceIsTheMahalanobisDistanceInLogSpace) {
  const IdmPopulation pop = Example();
  IdmParams x;
  x.time_gap_s = 0.8;
  x.s0_m = 2.0;
  x.a_max_mps2 = 3.5;
  double want = 0.0;
  for (const PopulationKey& k : pop.keys) {
    const double z = (std::log(IdmParamValue(x, k.key)) - k.mean_log) / k.PredictiveSdLog();
    want += z * z;
  }
  EXPECT_NEAR(PopulationDistanceSquared(pop, x), want, 1e-12 * want);
  // With an extra covariance on the diagonal, each term's variance grows by it.
  const std::vector<std::vector<double>> extra = {{0.01, 0, 0}, {0, 0.04, 0}, {0, 0, 0.0}};
  double want_extra = 0.0;
  for (std::size_t i = 0; i < pop.keys.size(); ++i) {
    const PopulationKey& k = pop.keys[i];
    const double d = std::log(IdmParamValue(x, k.key)) - k.mean_log;
    want_extra += d * d / (k.PredictiveSdLog() * k.PredictiveSdLog() + extra[i][i]);
  }
  EXPECT_NEAR(PopulationDistanceSquared(pop, x, extra), want_extra, 1e-12 * want_extra);
  EXPECT_NEAR(ChiSquaredQuantile95(3), 7.814727903251178, 1e-12);
}

TEST(IdmPopulation, PhysicalBoundsCoverEveryKey) {
  for (std::string_view k : kIdmParamKeys) {
    double lo = 0.0, hi = 0.0;
    IdmPhysicalBounds(k, &lo, &hi);
    EXPECT_GT(lo, 0.0) << k;
    EXPECT_LT(lo, hi) << k;
  }
  double lo = 0.0, hi = 0.0;
  EXPECT_THROW(IdmPhysicalBounds("colour", &lo, &hi), std::invalid_argument);
}

// `profile: sample` on the shipped model: a continuous human per seed, deterministic,
// drawn from the file's population (20000 seeds), the OU stream's seed untouched.
TEST(IdmPopulation, TheShippedModelSamplesItsPopulation) {
  const DriverSpec d = test_support::ReadDriverYaml("{type: idm, model: ../models/human_hitl.yaml, profile: sample}");
  const auto& c = dynamic_cast<const IdmDriverConfig&>(*d.config);
  ASSERT_FALSE(c.model->population.keys.empty());
  std::vector<IdmParams> draws;
  std::set<double> distinct;
  for (std::uint64_t seed = 1; seed <= 20000; ++seed) {
    const IdmDriverOptions o = IdmOptionsFor(c, seed);
    ASSERT_EQ(o.seed, seed);
    draws.push_back(o.params);
    distinct.insert(o.params.time_gap_s);
  }
  EXPECT_EQ(distinct.size(), draws.size());
  ExpectDrawsMatch(c.model->population, c.options.limits, draws);
  const IdmDriverOptions again = IdmOptionsFor(c, 7);
  EXPECT_EQ(IdmParamsFlow(again.params), IdmParamsFlow(draws[6]));
}

}  // namespace
}  // namespace mixsim
