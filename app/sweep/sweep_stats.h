// The statistics of `mixsim sweep gather`: a sample's mean, standard deviation and 95 %
// confidence interval (Student's t), and a proportion with its Wilson score interval.
#pragma once

#include <cstdint>
#include <vector>

namespace mixsim::sweep {

struct SampleStats {
  std::int64_t n = 0;
  double mean = 0.0, std = 0.0;  // std: the sample standard deviation (n - 1); 0 for n < 2
  double ci_low = 0.0, ci_high = 0.0;  // mean ± t_{0.975, n-1} · std / sqrt(n); the mean for n < 2
  double min = 0.0, max = 0.0;
};
// Non-finite values are left out (a metric that is inf for a run, e.g. a TTC never
// closing); `n` counts the finite ones.
SampleStats Describe(const std::vector<double>& values);

struct Proportion {
  std::int64_t successes = 0, trials = 0;
  double rate = 0.0, low = 0.0, high = 0.0;  // Wilson score interval at 95 %; all 0 without trials
};
Proportion WilsonInterval(std::int64_t successes, std::int64_t trials);

// The p-quantile of Student's t with `dof` degrees of freedom: bisection on the exact
// CDF (a finite series for integer dof) to 1e-12; past 10^5 degrees of freedom the
// normal quantile with its first correction.
double StudentTQuantile(double p, std::int64_t dof);

}  // namespace mixsim::sweep
