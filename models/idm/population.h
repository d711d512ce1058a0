// The population of human drivers of an idm model file (docs/hv_model.md, "A population
// of drivers"): the keys that vary between drivers, each with the population's
// distribution in the transformed space z = ln x,
//   z_new ~ N(mean_log, sd_log^2 + mean_log_se^2), independent between keys,
// truncated to [ln min, ln max] (the physical bounds, tightened by the vehicle's limits
// for a_max_mps2 and b_comf_mps2). sd_log is the between-driver spread; mean_log_se
// the standard error of mean_log, so a new human carries the uncertainty about the
// population's centre too (a posterior-predictive draw for a driver not in the logs).
// The keys that do not vary are the pooled profile's. Fitted by models/idm/population_fit.h.
#pragma once

#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "models/idm/idm_driver.h"

namespace mixsim {

// The physical bounds [min, max] of an IDM key: the box of every fit (pooled, a driver
// alone, a profile) and of a population's draws. A human's desired speed 10-45 m/s, time
// gap 0.3-3 s, standstill gap 0.5-10 m (bumper to bumper), acceleration and comfortable
// braking up to the vehicle's 4 and 8 m/s^2, reaction time 0.1-1.5 s, actuation lag
// 0.02-2 s, departure reaction 0.1-3 s. Throws std::invalid_argument for an unknown key.
void IdmPhysicalBounds(std::string_view key, double* min, double* max);

struct PopulationKey {
  std::string key;              // an IDM key (models/idm/idm_params_io.h)
  double mean_log = 0.0;        // mu: the population mean of ln x
  double sd_log = 0.0;          // sigma: the between-driver standard deviation of ln x
  double mean_log_se = 0.0;     // the standard error of mu
  double min = 0.0, max = 0.0;  // physical bounds of x (0 < min < max)

  // The standard deviation of ln x of a new driver: sqrt(sd_log^2 + mean_log_se^2).
  double PredictiveSdLog() const;
};

// How the population was fitted (the file's provenance of it).
struct PopulationFitInfo {
  std::string method;
  double prior_sd_log_mode = 0.0;                   // sigma ~ Gamma(shape 2, scale this) for every key; 0: no prior
  double mean_log_prior_sd = 0.0;                   // mu ~ N(ln pooled, this^2); 0: flat
  std::map<std::string, double> effective_samples;  // per driver, of the quasi-likelihood
};

struct IdmPopulation {
  std::vector<PopulationKey> keys;  // in the IDM key order; empty: no population
  PopulationFitInfo fit;

  const PopulationKey* Find(const std::string& key) const;
};

// The bounds of `k` a draw is truncated to: [min, max], with a_max_mps2 at most the
// vehicle's a_max and b_comf_mps2 at most -a_min (a human cannot want more than the car does).
void DrawBounds(const PopulationKey& k, const DriverAccelLimits& limits, double* lo, double* hi);

// One human: `shared` with each population key replaced by a draw from its truncated
// predictive distribution, by inversion (one uniform of `rng` per key, in key order:
// exactly truncated, no rejection loop; a bound pair the vehicle closes gives its upper bound).
IdmParams DrawIdmParams(const IdmPopulation& population, const IdmParams& shared, const DriverAccelLimits& limits,
                        std::mt19937_64* rng);

// (x - mu)' C^-1 (x - mu) in the transformed space over the population's keys, with C
// = diag(sd_log^2 + mean_log_se^2) + extra (extra: e.g. the estimation covariance of
// x, in the keys' order; empty for none). Inside the central 95 % region of a
// Gaussian of that covariance when below ChiSquaredQuantile95(keys).
double PopulationDistanceSquared(const IdmPopulation& population, const IdmParams& x,
                                 const std::vector<std::vector<double>>& extra = {});
// The 0.95 quantile of the chi-squared distribution with `dof` degrees of freedom (1-8).
double ChiSquaredQuantile95(int dof);

}  // namespace mixsim
