// The hierarchical (population) model of the idm drivers, fitted on the HITL logs by
// empirical Bayes (docs/hv_model.md, "A population of drivers"):
//   z_d = ln x_d[K] ~ N(mu, diag(sigma^2))      driver d's varying keys K
//   mu_k ~ N(ln pooled_k, omega^2)               weakly informative, centred at the one-human fit
//   sigma_k ~ Gamma(shape 2, scale s)            weakly informative, boundary-avoiding
//   -ln p(runs of d | z_d) = kappa_d L_d(z_d),  kappa_d = n_eff,d / (2 phi_d)
// L_d is training's closed-loop loss on d's runs (models/idm/training.h) with the keys not
// in K at the pooled fit, read as a Gaussian quasi-likelihood (McCullagh & Nelder 1989,
// ch. 9): the dispersion phi_d = L_d(pooled) and the effective sample size n_eff,d = sum
// over d's runs of n_r / tau_r, tau_r the integrated autocorrelation time of the pooled
// model's closed-loop residuals on run r (Sokal's window; the larger of the speed's and
// the log gap's), because the residuals of a rollout are correlated over seconds.
// Fit: (1) each driver alone: the minimum z_d of kappa_d L_d in the box of
// IdmPhysicalBounds, summarised by a Gaussian N(y_d, S_d) (S_d the inverse curvature by
// central differences; y_d = z_d - S_d g_d, = z_d unless a bound stops it); (2) a
// two-stage start: sigma maximising the marginal likelihood of y_d ~ N(mu, Sigma + S_d)
// (mu integrated out) times its prior, a random-effects meta-analysis (Gelman et al.
// 2013, Bayesian Data Analysis, ch. 5); (3) sigma maximising the Laplace approximation
// of the marginal quasi-likelihood of all runs, the z_d and mu integrated out (Tierney &
// Kadane 1986; as for nonlinear mixed-effects models, Pinheiro & Bates 2000, ch. 7),
// times its prior. A driver's profile is its z_d at the Laplace point (the posterior
// mode given sigma); mean_log and mean_log_se are mu's posterior mean and sd there.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "models/hitl_data.h"
#include "models/idm/idm_driver.h"
#include "models/idm/population.h"

namespace mixsim {

struct IdmTrainOptions;

struct PopulationFitOptions {
  // The keys that vary between drivers (docs/hv_model.md says why these).
  std::vector<std::string> keys = {"time_gap_s", "s0_m", "a_max_mps2"};
  // The mode s of the Gamma(2, scale s) prior on each sd_log (its mean 2 s, 95 % in
  // [0.24 s, 5.6 s]); 0: no prior (REML alone).
  double prior_sd_log_mode = 0.25;
  // The sd omega of the prior N(ln pooled, omega^2) on each mean_log: weakly informative
  // (a factor e per sd), it keeps the centre of a key the runs barely inform (s0_m: no
  // run stops after its start) at the one-human fit instead of adrift; 0: flat (REML).
  double mean_log_prior_sd = 1.0;
  double fd_step_log = 0.05;   // central-difference step in ln x for the curvature
  double window_c = 5.0;       // Sokal's automatic window: the smallest W >= c tau(W)
  bool global_search = true;   // CRS2 before BOBYQA in a driver's fit alone and its first mode
  int laplace_max_eval = 200;  // evaluations of the Laplace marginal (each: the drivers' modes)
};

// One driver's part of the fit.
struct PopulationDriverFit {
  std::string driver;
  int runs = 0;
  long samples = 0;
  double effective_samples = 0.0;                     // n_eff,d
  double dispersion = 0.0;                            // phi_d
  double loss = 0.0;                                  // L_d at alone_log
  std::vector<double> alone_log;                      // z_d: the minimum of the driver's runs alone, per key
  std::vector<double> estimate_log;                   // y_d: the mean of their Gaussian summary
  std::vector<std::vector<double>> estimate_cov_log;  // S_d
  std::vector<double> mode_log;  // the driver's profile (posterior mode); alone_log in FitDriverAlone
};

struct PopulationFitResult {
  IdmPopulation population;
  std::map<std::string, IdmParams> profiles;  // the modes, the other keys pooled
  std::vector<PopulationDriverFit> drivers;
  std::vector<std::string> log;  // one line per driver, then the population
  int rollouts = 0;              // closed-loop rollouts of a driver's runs
};

// The integrated autocorrelation time (in samples, >= 1) of a series, with Sokal's window c.
double IntegratedAutocorrelationTime(const std::vector<double>& x, double window_c = 5.0);

// Stage 2 alone: the population of `keys` (in the IDM key order) from the drivers'
// summaries (estimate_log, estimate_cov_log; effective_samples for the record), the
// prior on mean_log centred at `pooled` (clamped into the physical bounds).
IdmPopulation PopulationFromSummaries(const std::vector<std::string>& keys,
                                      const std::vector<PopulationDriverFit>& drivers, const IdmParams& pooled,
                                      const PopulationFitOptions& options);

// The hierarchical fit over `runs_by_driver` (at least one driver), the keys not in
// options.population.keys at `pooled`. Deterministic for options.seed.
PopulationFitResult FitIdmPopulation(const std::map<std::string, std::vector<HitlRun>>& runs_by_driver,
                                     const IdmParams& pooled, const IdmTrainOptions& options);

// Stage 1 of one driver: fitted on its own runs alone (no prior), the other keys at `shared`.
PopulationDriverFit FitDriverAlone(const std::string& driver, const std::vector<HitlRun>& runs, const IdmParams& shared,
                                   const IdmTrainOptions& options);

// Leave-one-driver-out: for each driver, the population trained (TrainIdmModel, without
// the OU calibration) on the other drivers' runs, and the held-out driver's own
// parameters (FitDriverAlone with the fold's pooled keys: alone_log), with their squared
// distances from the fold's predictive population (PopulationDistanceSquared) without
// and with the held-out estimate's own covariance.
struct LeaveOneDriverOutRow {
  std::string driver;
  IdmPopulation population;  // the fold's
  IdmParams fold_pooled;
  PopulationDriverFit held_out;
  double distance_squared = 0.0;                // to N(mu, sigma^2 + se^2)
  double distance_squared_with_estimate = 0.0;  // to N(mu, sigma^2 + se^2 + S)
  double chi_squared_95 = 0.0;                  // the region's radius squared
};
std::vector<LeaveOneDriverOutRow> LeaveOneDriverOut(const std::vector<HitlRun>& runs, const IdmTrainOptions& options);

}  // namespace mixsim
