#include "models/idm/training.h"

#include <nlopt.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "common/error.h"
#include "common/format.h"

namespace mixsim {
namespace {

// The fitted vector and its bounds (v0, T, s0, a, b, tau, tau_a, t_go).
constexpr int kDim = 8;
constexpr std::array<const char*, kDim> kNames = {"v0_mps", "time_gap_s", "s0_m", "a_max_mps2",
                                                  "b_comf_mps2", "reaction_s", "lag_s", "departure_s"};
constexpr std::array<double, kDim> kStart = {25.0, 1.2, 5.0, 1.0, 2.0, 0.5, 0.3, 1.0};

IdmParams FromVector(const std::array<double, kDim>& x) {
  return IdmParams{x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7]};
}

int IndexOf(const std::string& key) {
  for (int i = 0; i < kDim; ++i) {
    if (key == kNames[static_cast<std::size_t>(i)]) return i;
  }
  throw std::invalid_argument("TrainIdmModel: unknown IDM key '" + key + "'");
}

struct Problem {
  const std::vector<HitlRun>* runs;
  const IdmTrainOptions* options;
  std::array<double, kDim> base;
  std::vector<int> free;
  int evaluations = 0;
};

double Objective(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  auto* pb = static_cast<Problem*>(data);
  std::array<double, kDim> full = pb->base;
  for (std::size_t i = 0; i < pb->free.size(); ++i) full[static_cast<std::size_t>(pb->free[i])] = x[i];
  ++pb->evaluations;
  const double l = IdmClosedLoopLoss(FromVector(full), *pb->runs, *pb->options);
  return std::isfinite(l) ? l : 1e30;
}

// CRS2 from the current point, then BOBYQA from its best; deterministic for the seed.
std::array<double, kDim> Fit(Problem* pb, double* loss) {
  const std::size_t d = pb->free.size();
  std::vector<double> x(d), lo(d), hi(d);
  for (std::size_t i = 0; i < d; ++i) {
    const auto j = static_cast<std::size_t>(pb->free[i]);
    IdmPhysicalBounds(kNames[j], &lo[i], &hi[i]);
    x[i] = std::clamp(pb->base[j], lo[i], hi[i]);
  }
  double f = 0.0;
  const IdmTrainOptions& o = *pb->options;
  nlopt::srand(o.seed);
  {
    nlopt::opt g(nlopt::GN_CRS2_LM, static_cast<unsigned>(d));
    g.set_lower_bounds(lo);
    g.set_upper_bounds(hi);
    g.set_min_objective(Objective, pb);
    g.set_maxeval(o.global_max_eval * std::max(1, static_cast<int>(d) / 6));
    g.set_ftol_rel(1e-9);
    g.set_population(static_cast<unsigned>(std::max(10 * (static_cast<int>(d) + 1), 60)));
    try {
      g.optimize(x, f);
    } catch (const std::exception&) {  // a roundoff stop keeps the best point so far
    }
  }
  {
    nlopt::opt l(nlopt::LN_BOBYQA, static_cast<unsigned>(d));
    l.set_lower_bounds(lo);
    l.set_upper_bounds(hi);
    l.set_min_objective(Objective, pb);
    l.set_maxeval(o.local_max_eval);
    l.set_xtol_rel(1e-7);
    try {
      l.optimize(x, f);
    } catch (const std::exception&) {
    }
  }
  std::array<double, kDim> full = pb->base;
  for (std::size_t i = 0; i < d; ++i) full[static_cast<std::size_t>(pb->free[i])] = x[i];
  *loss = IdmClosedLoopLoss(FromVector(full), *pb->runs, o);
  return full;
}

IdmDriverOptions MeanOptions(const IdmParams& p, const DriverAccelLimits& limits) {
  IdmDriverOptions o;
  o.params = p;
  o.limits = limits;
  return o;
}

// Pooled ±2σ coverage and mean band half-width of an OU ensemble on `runs`.
ClosedLoopScores Ensemble(const IdmParams& p, const std::vector<HitlRun>& runs, const IdmTrainOptions& o,
                          const OuParams& ou, int members) {
  ClosedLoopOptions co = o.protocol;
  co.members = members;
  co.seed = o.calibration_seed;
  IdmDriverOptions d = MeanOptions(p, o.limits);
  d.sample = true;
  d.ou = ou;
  const DriverMaker make = [&d](std::uint64_t seed) {
    IdmDriverOptions m = d;
    m.seed = seed;
    return std::unique_ptr<const DriverModel>(std::make_unique<const IdmDriver>(m));
  };
  ClosedLoopScores total;
  for (std::size_t i = 0; i < runs.size(); ++i) AddEnsembleCoverage(make, runs[i], static_cast<int>(i), co, &total);
  return total;
}

std::string Line(const std::string& what, const IdmParams& p, double loss) {
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "%s: v0 %.2f m/s, T %.3f s, s0 %.2f m, a %.3f m/s^2, b %.2f m/s^2, tau %.3f s, tau_a %.3f s, "
                "t_go %.3f s (loss %.5f)",
                what.c_str(), p.v0_mps, p.time_gap_s, p.s0_m, p.a_max_mps2, p.b_comf_mps2, p.reaction_s, p.lag_s,
                p.departure_s, loss);
  return buf;
}

}  // namespace

double IdmClosedLoopLoss(const IdmParams& params, const std::vector<HitlRun>& runs, const IdmTrainOptions& o) {
  return ClosedLoopLoss(IdmDriver(MeanOptions(params, o.limits)), runs, o);
}

double ClosedLoopLoss(const DriverModel& driver, const std::vector<HitlRun>& runs, const IdmTrainOptions& o) {
  double sv = 0.0, sg = 0.0, pen = 0.0;
  long n = 0;
  for (const HitlRun& run : runs) {
    const ClosedLoopTrajectory tr = RolloutOnRun(driver, run, o.protocol);
    for (std::size_t k = 0; k < run.rows.size(); ++k) {
      const HitlRow& r = run.rows[k];
      const double ev = tr.v_mps[k] - r.hv_v_mps;
      const double g_sim = r.av2_p_m - tr.p_m[k], g_log = r.av2_p_m - r.hv_p_m;
      const double eg = 20.0 * std::log(std::max(g_sim, 1.0) / g_log);
      sv += ev * ev;
      sg += eg * eg;
      if (g_sim < 6.0) pen += (6.0 - g_sim) * (6.0 - g_sim);
    }
    n += static_cast<long>(run.rows.size());
  }
  const double nn = static_cast<double>(n);
  return sv / nn / (1.8 * 1.8) + o.gap_weight * sg / nn / (11.5 * 11.5) + 10.0 * pen / nn;
}

HumanModel TrainIdmModel(const std::vector<HitlRun>& runs, const IdmTrainOptions& o, IdmTrainReport* report) {
  if (runs.empty()) throw std::invalid_argument("TrainIdmModel: no runs");
  IdmTrainReport local;
  IdmTrainReport& rep = report ? *report : local;
  HumanModel model;
  model.limits = o.limits;

  std::array<double, kDim> start = kStart;
  for (const auto& [key, value] : o.fixed) start[static_cast<std::size_t>(IndexOf(key))] = value;
  Problem pooled{&runs, &o, start, {}};
  for (int i = 0; i < kDim; ++i) {
    if (!o.fixed.count(kNames[static_cast<std::size_t>(i)])) pooled.free.push_back(i);
  }
  double loss = 0.0;
  model.pooled = FromVector(Fit(&pooled, &loss));
  rep.pooled_loss = loss;
  rep.evaluations += pooled.evaluations;
  rep.log.push_back(Line("pooled (" + std::to_string(runs.size()) + " runs, " +
                             std::to_string(pooled.evaluations) + " rollouts of all runs)",
                         model.pooled, loss));

  std::map<std::string, std::vector<HitlRun>> by_driver;
  for (const HitlRun& r : runs) {
    const std::string d = DriverOfRunName(r.name);
    if (!d.empty()) by_driver[d].push_back(r);
  }
  if (!o.population.keys.empty() && !by_driver.empty()) {
    for (const std::string& k : o.population.keys) {
      if (o.fixed.count(k)) throw std::invalid_argument("TrainIdmModel: population key '" + k + "' is also fixed");
    }
    PopulationFitResult pop = FitIdmPopulation(by_driver, model.pooled, o);
    model.population = std::move(pop.population);
    model.profiles = std::move(pop.profiles);
    rep.log.insert(rep.log.end(), pop.log.begin(), pop.log.end());
    for (const auto& [driver, params] : model.profiles) {
      rep.log.push_back(Line("driver " + driver + " (" + std::to_string(by_driver[driver].size()) + " runs)", params,
                             IdmClosedLoopLoss(params, by_driver[driver], o)));
    }
  }

  if (o.calibrate_ou) {
    double best_width = std::numeric_limits<double>::infinity();
    for (const double theta : o.ou_thetas_s) {
      double lo = 0.0, hi = o.sigma_max_mps2;
      for (int it = 0; it < o.bisection_steps; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (Ensemble(model.pooled, runs, o, OuParams{theta, mid}, o.calibration_members).Coverage() <
            o.coverage_target) {
          lo = mid;
        } else {
          hi = mid;
        }
      }
      const ClosedLoopScores s = Ensemble(model.pooled, runs, o, OuParams{theta, hi}, o.protocol.members);
      const double width = s.band_half_width_sum_mps / static_cast<double>(s.coverage_n);
      char buf[200];
      std::snprintf(buf, sizeof buf, "OU theta %.1f s: sigma %.3f m/s^2, training ±2σ coverage %.3f, band ±%.2f m/s",
                    theta, hi, s.Coverage(), width);
      rep.log.push_back(buf);
      if (width < best_width) {
        best_width = width;
        model.ou = OuParams{theta, hi};
        model.provenance.train_coverage_2sigma = s.Coverage();
      }
    }
  }

  HumanModelProvenance& p = model.provenance;
  p.seed = o.seed;
  p.algorithm = "NLopt GN_CRS2_LM (population max(10(d+1), 60), maxeval " + std::to_string(o.global_max_eval) +
                " max(1, d/6), ftol_rel 1e-9) then LN_BOBYQA (maxeval " + std::to_string(o.local_max_eval) +
                ", xtol_rel 1e-7)";
  p.loss = "MSE_v/1.8^2 + " + FormatShortest(o.gap_weight) +
           " mean((20 ln(max(g_sim,1)/g_log))^2)/11.5^2 + 10 mean(max(0, 6 - g_sim)^2), closed loop";
  p.pooled_loss = rep.pooled_loss;
  for (const PopulationKey& k : model.population.keys) p.profile_keys.push_back(k.key);
  for (const auto& [key, value] : o.fixed) p.fixed_keys.push_back(key);
  p.coverage_target = o.coverage_target;
  p.ensemble_members = o.protocol.members;
  for (const HitlRun& r : runs) {
    p.runs.push_back(HumanModelRun{r.name, DriverOfRunName(r.name), r.rows_in_file,
                                   static_cast<int>(r.rows.size()), r.cut});
  }
  return model;
}

}  // namespace mixsim
