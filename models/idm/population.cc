#include "models/idm/population.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "common/normal_quantile.h"
#include "models/gp_train.h"
#include "models/idm/idm_params_io.h"

namespace mixsim {
namespace {

double Phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// A standard normal truncated to [a, b] from one uniform u in [0, 1), by inversion. In
// the upper tail the reflected interval is used, so that Phi is evaluated where it has
// relative precision.
double TruncatedStandardNormal(double a, double b, double u) {
  if (a > 0.0) return -TruncatedStandardNormal(-b, -a, u);
  const double pa = Phi(a), pb = Phi(b);
  const double p = pa + u * (pb - pa);
  if (!(p > 0.0)) return a;
  if (!(p < 1.0)) return b;
  return std::clamp(NormalQuantile(p), a, b);
}

}  // namespace

void IdmPhysicalBounds(std::string_view key, double* min, double* max) {
  struct B {
    const char* key;
    double lo, hi;
  };
  static constexpr B kBounds[] = {{"v0_mps", 10.0, 45.0},   {"time_gap_s", 0.3, 3.0},  {"s0_m", 0.5, 10.0},
                                  {"a_max_mps2", 0.3, 4.0}, {"b_comf_mps2", 0.5, 8.0}, {"reaction_s", 0.1, 1.5},
                                  {"lag_s", 0.02, 2.0},     {"departure_s", 0.1, 3.0}};
  for (const B& b : kBounds) {
    if (key == b.key) {
      *min = b.lo;
      *max = b.hi;
      return;
    }
  }
  throw std::invalid_argument("IdmPhysicalBounds: unknown IDM key '" + std::string(key) + "'");
}

double PopulationKey::PredictiveSdLog() const { return std::sqrt(sd_log * sd_log + mean_log_se * mean_log_se); }

const PopulationKey* IdmPopulation::Find(const std::string& key) const {
  for (const PopulationKey& k : keys) {
    if (k.key == key) return &k;
  }
  return nullptr;
}

void DrawBounds(const PopulationKey& k, const DriverAccelLimits& limits, double* lo, double* hi) {
  *lo = k.min;
  *hi = k.max;
  if (k.key == "a_max_mps2") *hi = std::min(*hi, limits.a_max_mps2);
  if (k.key == "b_comf_mps2") *hi = std::min(*hi, -limits.a_min_mps2);
}

IdmParams DrawIdmParams(const IdmPopulation& population, const IdmParams& shared, const DriverAccelLimits& limits,
                        std::mt19937_64* rng) {
  IdmParams p = shared;
  for (const PopulationKey& k : population.keys) {
    const double u = UniformUnit(rng);  // drawn for every key, so one key's bounds never shift another's draw
    double lo = 0.0, hi = 0.0;
    DrawBounds(k, limits, &lo, &hi);
    double x = hi;
    const double s = k.PredictiveSdLog();
    if (lo < hi && s > 0.0) {
      const double z = TruncatedStandardNormal((std::log(lo) - k.mean_log) / s, (std::log(hi) - k.mean_log) / s, u);
      x = std::clamp(std::exp(k.mean_log + s * z), lo, hi);
    } else if (lo < hi) {
      x = std::clamp(std::exp(k.mean_log), lo, hi);
    }
    *IdmParamRef(&p, k.key) = x;
  }
  return p;
}

double PopulationDistanceSquared(const IdmPopulation& population, const IdmParams& x,
                                 const std::vector<std::vector<double>>& extra) {
  const int m = static_cast<int>(population.keys.size());
  if (!extra.empty() && static_cast<int>(extra.size()) != m) {
    throw std::invalid_argument("PopulationDistanceSquared: extra covariance of the wrong size");
  }
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd r(m);
  for (int i = 0; i < m; ++i) {
    const PopulationKey& k = population.keys[static_cast<std::size_t>(i)];
    const double s = k.PredictiveSdLog();
    c(i, i) = s * s;
    r(i) = std::log(IdmParamValue(x, k.key)) - k.mean_log;
    for (int j = 0; !extra.empty() && j < m; ++j)
      c(i, j) += extra[static_cast<std::size_t>(i)].at(static_cast<std::size_t>(j));
  }
  return r.dot(c.ldlt().solve(r));
}

double ChiSquaredQuantile95(int dof) {
  static constexpr std::array<double, 8> kQ = {3.841458820694124,  5.991464547107979,  7.814727903251178,
                                               9.487729036781154,  11.070497693516351, 12.591587243743977,
                                               14.067140449340169, 15.507313055865453};
  if (dof < 1 || dof > 8) throw std::invalid_argument("ChiSquaredQuantile95: dof outside 1-8");
  return kQ[static_cast<std::size_t>(dof - 1)];
}

}  // namespace mixsim
