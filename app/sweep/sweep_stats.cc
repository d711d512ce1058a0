#include "app/sweep/sweep_stats.h"

#include <algorithm>
#include <cmath>

#include "common/normal_quantile.h"

namespace mixsim::sweep {

namespace {

// P(|T| <= t) for Student's t with an integer ν, by the finite series of Abramowitz &
// Stegun 26.7.3 / 26.7.4 in θ = atan(t / sqrt(ν)).
double TwoSidedT(double t, std::int64_t dof) {
  const double th = std::atan(t / std::sqrt(static_cast<double>(dof)));
  const double c = std::cos(th), sn = std::sin(th), c2 = c * c;
  if (dof % 2 == 1) {
    double sum = 0.0, term = c;  // cos θ, (2/3) cos³ θ, (2·4)/(3·5) cos⁵ θ, ...
    for (std::int64_t k = 3; k <= dof; k += 2) {
      sum += term;
      term *= c2 * static_cast<double>(k - 1) / static_cast<double>(k);
    }
    return 2.0 / M_PI * (th + (dof > 1 ? sn * sum : 0.0));
  }
  double sum = 0.0, term = 1.0;  // 1, (1/2) cos² θ, (1·3)/(2·4) cos⁴ θ, ...
  for (std::int64_t k = 2; k <= dof; k += 2) {
    sum += term;
    term *= c2 * static_cast<double>(k - 1) / static_cast<double>(k);
  }
  return sn * sum;
}

}  // namespace

double StudentTQuantile(double p, std::int64_t dof) {
  if (dof <= 0 || !(p > 0.0 && p < 1.0)) return NAN;
  if (p < 0.5) return -StudentTQuantile(1.0 - p, dof);
  if (p == 0.5) return 0.0;
  const double z = NormalQuantile(p), n = static_cast<double>(dof);
  if (dof > 100000) return z + (z * z * z + z) / (4 * n);  // the series' first correction
  // Bisection on the exact CDF, between the normal quantile (below t) and a bracket above.
  const double target = 2.0 * p - 1.0;
  double lo = z, hi = std::max(2.0 * z, 1.0);
  while (TwoSidedT(hi, dof) < target) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (TwoSidedT(mid, dof) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

SampleStats Describe(const std::vector<double>& values) {
  SampleStats s;
  double sum = 0.0;
  s.min = INFINITY;
  s.max = -INFINITY;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    ++s.n;
    sum += v;
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
  }
  if (s.n == 0) {
    s.min = s.max = s.mean = s.ci_low = s.ci_high = NAN;
    return s;
  }
  s.mean = sum / static_cast<double>(s.n);
  if (s.n < 2) {
    s.ci_low = s.ci_high = s.mean;
    return s;
  }
  double ss = 0.0;
  for (double v : values) {
    if (std::isfinite(v)) ss += (v - s.mean) * (v - s.mean);
  }
  s.std = std::sqrt(ss / static_cast<double>(s.n - 1));
  const double half = StudentTQuantile(0.975, s.n - 1) * s.std / std::sqrt(static_cast<double>(s.n));
  s.ci_low = s.mean - half;
  s.ci_high = s.mean + half;
  return s;
}

Proportion WilsonInterval(std::int64_t successes, std::int64_t trials) {
  Proportion p;
  p.successes = successes;
  p.trials = trials;
  if (trials <= 0) return p;
  const double n = static_cast<double>(trials), z = NormalQuantile(0.975), z2 = z * z;
  p.rate = static_cast<double>(successes) / n;
  const double centre = (p.rate + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p.rate * (1 - p.rate) / n + z2 / (4 * n * n));
  p.low = std::max(0.0, centre - half);
  p.high = std::min(1.0, centre + half);
  return p;
}

}  // namespace mixsim::sweep
