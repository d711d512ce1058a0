// The studies behind the idm model's population (docs/hv_model.md, "A population of
// drivers"), on the product's own training code (models/idm/training.h,
// population_fit.h): not a test and not part of mixsim; every table of that section
// that `mixsim evaluate` does not print comes from here.
//
//   build/release/bin/idm_population_study profile data/hitl/*.csv       # loss along b_comf_mps2 (KEY=...)
//   build/release/bin/idm_population_study keys data/hitl/*.csv          # which keys vary
//   build/release/bin/idm_population_study prior data/hitl/*.csv         # the prior's effect
//   build/release/bin/idm_population_study loo-drivers data/hitl/*.csv   # leave one driver out
//
// Environment: KEYS=time_gap_s,s0_m,... (the population keys; default the trainer's),
// PRIOR=s (the prior mode; default the trainer's), KEY and GRID (profile's key and values).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "models/hitl_data.h"
#include "models/idm/idm_params_io.h"
#include "models/idm/population_fit.h"
#include "models/idm/training.h"

namespace mixsim {
namespace {

std::vector<std::string> Split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

IdmTrainOptions Options() {
  IdmTrainOptions o;
  o.calibrate_ou = false;
  if (const char* k = std::getenv("KEYS")) o.population.keys = Split(k);
  if (const char* p = std::getenv("PRIOR")) o.population.prior_sd_log_mode = std::atof(p);
  return o;
}

std::map<std::string, std::vector<HitlRun>> ByDriver(const std::vector<HitlRun>& runs) {
  std::map<std::string, std::vector<HitlRun>> by;
  for (const HitlRun& r : runs) by[DriverOfRunName(r.name)].push_back(r);
  return by;
}

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The pooled fit with KEY (default b_comf_mps2) held at each value of GRID, the other
// keys fitted as in training (b_comf_mps2 at 8 unless KEY is b): the loss's profile along KEY.
int Profile(const std::vector<HitlRun>& runs) {
  const char* key_env = std::getenv("KEY");
  const std::string key = key_env ? key_env : "b_comf_mps2";
  const char* grid = std::getenv("GRID");
  std::vector<double> xs;
  for (const std::string& x : Split(grid ? grid : "1,2,4,6,7,8,8.5,9,10,12,16,32,100,10000"))
    xs.push_back(std::atof(x.c_str()));
  IdmTrainOptions o = Options();
  o.population.keys.clear();
  const HumanModel base = TrainIdmModel(runs, o);
  std::printf(
      "| %s | pooled loss | loss - shipped fit's | v0 | T | s0 | a | b | reaction_s | lag_s | departure_s |\n"
      "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
      key.c_str());
  for (const double x : xs) {
    IdmTrainOptions ko = o;
    ko.fixed[key] = x;
    const HumanModel m = TrainIdmModel(runs, ko);
    const IdmParams& p = m.pooled;
    std::printf("| %g | %.6f | %+.6f | %.2f | %.3f | %.2f | %.3f | %.2f | %.3f | %.3f | %.3f |\n", x,
                m.provenance.pooled_loss, m.provenance.pooled_loss - base.provenance.pooled_loss, p.v0_mps,
                p.time_gap_s, p.s0_m, p.a_max_mps2, p.b_comf_mps2, p.reaction_s, p.lag_s, p.departure_s);
    std::fflush(stdout);
  }
  return 0;
}

void PrintPopulation(const PopulationFitResult& r) {
  std::printf("| key | median | sd_log | se(mean_log) |");
  for (const PopulationDriverFit& d : r.drivers)
    std::printf(" %s: alone (sd_log) | %s: profile |", d.driver.c_str(), d.driver.c_str());
  std::printf(" between / within |\n|---|---:|---:|---:|");
  for (std::size_t i = 0; i < r.drivers.size(); ++i) std::printf("---:|---:|");
  std::printf("---:|\n");
  for (std::size_t k = 0; k < r.population.keys.size(); ++k) {
    const PopulationKey& key = r.population.keys[k];
    std::printf("| %s | %.4g | %.3f | %.3f |", key.key.c_str(), std::exp(key.mean_log), key.sd_log, key.mean_log_se);
    double within = 0.0;
    for (const PopulationDriverFit& d : r.drivers) {
      const double sd = std::sqrt(d.estimate_cov_log[k][k]);
      within += sd * sd / static_cast<double>(r.drivers.size());
      std::printf(" %.4g (%.3f) | %.4g |", std::exp(d.alone_log[k]), sd, std::exp(d.mode_log[k]));
    }
    // The share of the spread of the drivers' own estimates that is between drivers.
    std::printf(" %.2f |\n", key.sd_log * key.sd_log / (key.sd_log * key.sd_log + within));
  }
  std::printf("\n");
  for (const PopulationDriverFit& d : r.drivers) {
    std::printf("driver %s: %d runs, %ld samples, n_eff %.1f, phi %.4f, loss alone %.5f\n", d.driver.c_str(), d.runs,
                d.samples, d.effective_samples, d.dispersion, d.loss);
  }
  std::printf("%d rollouts of a driver's runs\n\n", r.rollouts);
}

// The hierarchical fit over the keys of KEYS (or each candidate set) on all runs.
int Keys(const std::vector<HitlRun>& runs) {
  IdmTrainOptions o = Options();
  o.population.keys.clear();
  const IdmParams pooled = TrainIdmModel(runs, o).pooled;
  std::vector<std::vector<std::string>> sets;
  if (const char* k = std::getenv("KEYS")) {
    sets.push_back(Split(k));
  } else {
    sets = {{"time_gap_s", "s0_m", "a_max_mps2"},
            {"time_gap_s", "s0_m", "a_max_mps2", "reaction_s"},
            {"time_gap_s", "s0_m", "a_max_mps2", "b_comf_mps2"},
            {"time_gap_s", "s0_m", "a_max_mps2", "b_comf_mps2", "reaction_s"}};
  }
  for (const std::vector<std::string>& keys : sets) {
    IdmTrainOptions ko = Options();
    ko.population.keys = keys;
    ko.fixed.clear();  // b_comf_mps2 may vary here; the pooled fit keeps it at 8
    const auto t0 = std::chrono::steady_clock::now();
    const PopulationFitResult r = FitIdmPopulation(ByDriver(runs), pooled, ko);
    std::string names;
    for (const std::string& k : keys) names += (names.empty() ? "" : ", ") + k;
    std::printf("### keys: %s (%.1f s)\n\n", names.c_str(), Seconds(t0));
    PrintPopulation(r);
  }
  return 0;
}

// The population of KEYS (default: the five candidates) under priors of several modes (0: none).
int Prior(const std::vector<HitlRun>& runs) {
  IdmTrainOptions o = Options();
  o.population.keys.clear();
  const IdmParams pooled = TrainIdmModel(runs, o).pooled;
  const char* env = std::getenv("KEYS");
  const std::vector<std::string> keys =
      env ? Split(env) : std::vector<std::string>{"time_gap_s", "s0_m", "a_max_mps2", "b_comf_mps2", "reaction_s"};
  std::printf("| prior mode s |");
  for (const std::string& k : keys) std::printf(" %s: median | sd_log | se |", k.c_str());
  std::printf("\n|---:|");
  for (std::size_t i = 0; i < keys.size(); ++i) std::printf("---:|---:|---:|");
  std::printf("\n");
  for (const double s : {0.0, 0.1, 0.25, 0.5, 1.0}) {
    IdmTrainOptions po = Options();
    po.population.keys = keys;
    po.fixed.clear();
    po.population.prior_sd_log_mode = s;
    const PopulationFitResult r = FitIdmPopulation(ByDriver(runs), pooled, po);
    std::printf("| %s |", s > 0 ? std::to_string(s).substr(0, 4).c_str() : "none");
    for (const PopulationKey& k : r.population.keys) {
      std::printf(" %.4g | %.3f | %.3f |", std::exp(k.mean_log), k.sd_log, k.mean_log_se);
    }
    std::printf("\n");
    std::fflush(stdout);
  }
  return 0;
}

int LooDrivers(const std::vector<HitlRun>& runs) {
  const IdmTrainOptions o = Options();
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<LeaveOneDriverOutRow> rows = LeaveOneDriverOut(runs, o);
  std::printf(
      "Leave one driver out (%.1f s): the population fitted on the other drivers' runs; the held-out driver's "
      "keys fitted on its own runs alone (the fold's pooled values for the rest).\n\n",
      Seconds(t0));
  std::printf(
      "| held out | key | fold median | fold sd_log | fold se | predictive sd_log | held-out fit | z | held-out "
      "sd_log |\n|---|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const LeaveOneDriverOutRow& r : rows) {
    for (std::size_t k = 0; k < r.population.keys.size(); ++k) {
      const PopulationKey& key = r.population.keys[k];
      const double x = r.held_out.mode_log[k];
      std::printf("| %s | %s | %.4g | %.3f | %.3f | %.3f | %.4g | %+.2f | %.3f |\n", r.driver.c_str(), key.key.c_str(),
                  std::exp(key.mean_log), key.sd_log, key.mean_log_se, key.PredictiveSdLog(), std::exp(x),
                  (x - key.mean_log) / key.PredictiveSdLog(), std::sqrt(r.held_out.estimate_cov_log[k][k]));
    }
  }
  std::printf(
      "\n| held out | runs | n_eff | d^2 (population) | d^2 (+ the estimate's covariance) | chi^2_%zu(0.95) | "
      "inside |\n|---|---:|---:|---:|---:|---:|---|\n",
      rows.empty() ? 0 : rows[0].population.keys.size());
  for (const LeaveOneDriverOutRow& r : rows) {
    std::printf("| %s | %d | %.1f | %.2f | %.2f | %.3f | %s / %s |\n", r.driver.c_str(), r.held_out.runs,
                r.held_out.effective_samples, r.distance_squared, r.distance_squared_with_estimate, r.chi_squared_95,
                r.distance_squared <= r.chi_squared_95 ? "yes" : "no",
                r.distance_squared_with_estimate <= r.chi_squared_95 ? "yes" : "no");
  }
  return 0;
}

}  // namespace
}  // namespace mixsim

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s profile|keys|prior|loo-drivers RUN.csv...\n", argv[0]);
    return 2;
  }
  try {
    std::vector<mixsim::HitlRun> runs;
    for (int i = 2; i < argc; ++i) runs.push_back(mixsim::LoadHitlRun(argv[i]));
    const std::string what = argv[1];
    if (what == "profile") return mixsim::Profile(runs);
    if (what == "keys") return mixsim::Keys(runs);
    if (what == "prior") return mixsim::Prior(runs);
    if (what == "loo-drivers") return mixsim::LooDrivers(runs);
    std::fprintf(stderr, "unknown study '%s'\n", what.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
