#include "models/idm/population_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlopt.hpp>
#include <stdexcept>

#include "common/format.h"
#include "models/closed_loop.h"
#include "models/idm/idm_params_io.h"
#include "models/idm/model_file.h"
#include "models/idm/training.h"

namespace mixsim {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct DriverProblem {
  const std::vector<HitlRun>* runs = nullptr;
  const IdmTrainOptions* options = nullptr;
  IdmParams shared;
  const std::vector<std::string>* keys = nullptr;
  double kappa = 1.0;
  VectorXd mu, inv_var;  // the prior N(mu, diag(1 / inv_var)); inv_var empty: none
  int* rollouts = nullptr;
};

IdmParams ParamsAt(const DriverProblem& p, const double* z) {
  IdmParams x = p.shared;
  for (std::size_t i = 0; i < p.keys->size(); ++i) *IdmParamRef(&x, (*p.keys)[i]) = std::exp(z[i]);
  return x;
}

// kappa L(z): the driver's negative log quasi-likelihood.
double NegLogLik(const DriverProblem& p, const double* z) {
  ++*p.rollouts;
  const double l = p.kappa * IdmClosedLoopLoss(ParamsAt(p, z), *p.runs, *p.options);
  return std::isfinite(l) ? l : 1e30;
}

double Penalised(const std::vector<double>& z, std::vector<double>& /*grad*/, void* data) {
  const auto* p = static_cast<const DriverProblem*>(data);
  double f = NegLogLik(*p, z.data());
  for (Eigen::Index i = 0; i < p->inv_var.size(); ++i) {
    const double d = z[static_cast<std::size_t>(i)] - p->mu(i);
    f += 0.5 * p->inv_var(i) * d * d;
  }
  return f;
}

void Bounds(const std::vector<std::string>& keys, std::vector<double>* lo, std::vector<double>* hi) {
  lo->clear();
  hi->clear();
  for (const std::string& k : keys) {
    double a = 0.0, b = 0.0;
    IdmPhysicalBounds(k, &a, &b);
    lo->push_back(std::log(a));
    hi->push_back(std::log(b));
  }
}

// argmin of Penalised from z (in place): CRS2 then BOBYQA (global) or BOBYQA alone.
void Minimise(DriverProblem* p, bool global, std::vector<double>* z) {
  const std::size_t d = z->size();
  std::vector<double> lo, hi;
  Bounds(*p->keys, &lo, &hi);
  for (std::size_t i = 0; i < d; ++i) (*z)[i] = std::clamp((*z)[i], lo[i], hi[i]);
  double f = 0.0;
  const IdmTrainOptions& o = *p->options;
  if (global) {
    nlopt::srand(o.seed);
    nlopt::opt g(nlopt::GN_CRS2_LM, static_cast<unsigned>(d));
    g.set_lower_bounds(lo);
    g.set_upper_bounds(hi);
    g.set_min_objective(Penalised, p);
    g.set_maxeval(o.global_max_eval * std::max(1, static_cast<int>(d) / 6));
    g.set_ftol_rel(1e-9);
    g.set_population(static_cast<unsigned>(std::max(10 * (static_cast<int>(d) + 1), 60)));
    try {
      g.optimize(*z, f);
    } catch (const std::exception&) {  // a roundoff stop keeps the best point so far
    }
  }
  nlopt::opt l(nlopt::LN_BOBYQA, static_cast<unsigned>(d));
  l.set_lower_bounds(lo);
  l.set_upper_bounds(hi);
  l.set_min_objective(Penalised, p);
  l.set_maxeval(o.local_max_eval);
  l.set_xtol_rel(1e-7);
  try {
    l.optimize(*z, f);
  } catch (const std::exception&) {
  }
}

// Gradient and curvature of kappa L at z by central differences of step h; the
// curvature made positive definite (eigenvalues floored at 1e-6 of the largest, or 1e-6),
// so a direction the runs do not inform gets a large but finite variance.
MatrixXd FloorEigenvalues(const MatrixXd& a) {
  Eigen::SelfAdjointEigenSolver<MatrixXd> es(a);
  VectorXd ev = es.eigenvalues();
  const double floor = std::max(1e-6, 1e-6 * ev.maxCoeff());
  for (Eigen::Index i = 0; i < ev.size(); ++i) ev(i) = std::max(ev(i), floor);
  return es.eigenvectors() * ev.asDiagonal() * es.eigenvectors().transpose();
}

void Curvature(const DriverProblem& p, const std::vector<double>& z, double h, VectorXd* g, MatrixXd* hess,
               bool floor = true) {
  const int d = static_cast<int>(z.size());
  auto f = [&](int i, double si, int j, double sj) {
    std::vector<double> x = z;
    if (i >= 0) x[static_cast<std::size_t>(i)] += si * h;
    if (j >= 0) x[static_cast<std::size_t>(j)] += sj * h;
    return NegLogLik(p, x.data());
  };
  const double f0 = f(-1, 0, -1, 0);
  g->resize(d);
  hess->resize(d, d);
  for (int i = 0; i < d; ++i) {
    const double fp = f(i, 1, -1, 0), fm = f(i, -1, -1, 0);
    (*g)(i) = (fp - fm) / (2 * h);
    (*hess)(i, i) = (fp - 2 * f0 + fm) / (h * h);
    for (int j = 0; j < i; ++j) {
      const double v = (f(i, 1, j, 1) - f(i, 1, j, -1) - f(i, -1, j, 1) + f(i, -1, j, -1)) / (4 * h * h);
      (*hess)(i, j) = (*hess)(j, i) = v;
    }
  }
  if (floor) *hess = FloorEigenvalues(*hess);
}

std::vector<std::vector<double>> Rows(const MatrixXd& m) {
  std::vector<std::vector<double>> r(static_cast<std::size_t>(m.rows()),
                                     std::vector<double>(static_cast<std::size_t>(m.cols())));
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) r[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = m(i, j);
  }
  return r;
}

// n_eff and phi of a driver's runs under `shared` (the pooled fit).
void QuasiLikelihoodScale(const std::vector<HitlRun>& runs, const IdmParams& shared, const IdmTrainOptions& o,
                          double window_c, double* n_eff, double* phi, long* samples) {
  IdmDriverOptions d;
  d.params = shared;
  d.limits = o.limits;
  const IdmDriver driver(d);
  *n_eff = 0.0;
  *samples = 0;
  for (const HitlRun& run : runs) {
    const ClosedLoopTrajectory tr = RolloutOnRun(driver, run, o.protocol);
    std::vector<double> ev(run.rows.size()), eg(run.rows.size());
    for (std::size_t k = 0; k < run.rows.size(); ++k) {
      const HitlRow& r = run.rows[k];
      ev[k] = tr.v_mps[k] - r.hv_v_mps;
      eg[k] = std::log(std::max(r.av2_p_m - tr.p_m[k], 1.0) / (r.av2_p_m - r.hv_p_m));
    }
    const double tau =
        std::max(IntegratedAutocorrelationTime(ev, window_c), IntegratedAutocorrelationTime(eg, window_c));
    *n_eff += static_cast<double>(run.rows.size()) / tau;
    *samples += static_cast<long>(run.rows.size());
  }
  *phi = std::max(IdmClosedLoopLoss(shared, runs, o), 1e-9);  // a noise-free synthetic log fits exactly
}

// The marginal likelihood of the pseudo-observations (y_d, S_d) at ln sigma, mu
// integrated out under its prior N(m0, omega^2 I) (omega 0: flat, i.e. REML), times the
// prior on sigma; and mu's posterior.
struct MarginalData {
  std::vector<VectorXd> y;
  std::vector<MatrixXd> s;
  VectorXd m0;
  double mean_prior_sd = 0.0;  // omega
  double sd_prior_mode = 0.0;  // s of Gamma(2, scale s); 0: none
};

struct MarginalResult {
  double value = 0.0;
  VectorXd mu;
  MatrixXd mu_cov;
};

MarginalResult Marginal(const MarginalData& data, const VectorXd& log_sigma) {
  const Eigen::Index m = log_sigma.size();
  const VectorXd var = (2.0 * log_sigma.array()).exp();
  const MatrixXd eye = MatrixXd::Identity(m, m);
  MatrixXd p = MatrixXd::Zero(m, m);
  VectorXd b = VectorXd::Zero(m);
  double value = 0.0, quad = 0.0;
  for (std::size_t d = 0; d < data.y.size(); ++d) {
    MatrixXd c = data.s[d];
    c.diagonal() += var;
    const Eigen::LLT<MatrixXd> llt(c);
    const MatrixXd w = llt.solve(eye);
    value -= MatrixXd(llt.matrixL()).diagonal().array().log().sum();  // -1/2 ln det C_d
    p += w;
    b += w * data.y[d];
    quad += data.y[d].dot(w * data.y[d]);
  }
  if (data.mean_prior_sd > 0.0) {
    const double prec = 1.0 / (data.mean_prior_sd * data.mean_prior_sd);
    p.diagonal().array() += prec;
    b += prec * data.m0;
    quad += prec * data.m0.squaredNorm();
    value -= static_cast<double>(m) * std::log(data.mean_prior_sd);  // -1/2 ln det Omega
  }
  const Eigen::LLT<MatrixXd> llt_p(p);
  MarginalResult r;
  r.mu = llt_p.solve(b);
  r.mu_cov = llt_p.solve(eye);
  value -= MatrixXd(llt_p.matrixL()).diagonal().array().log().sum();  // -1/2 ln det P
  value -= 0.5 * (quad - b.dot(r.mu));
  if (data.sd_prior_mode > 0.0) {  // Gamma(2, scale s): ln p(sigma) = ln sigma - sigma / s + const
    for (Eigen::Index k = 0; k < m; ++k) value += log_sigma(k) - std::exp(log_sigma(k)) / data.sd_prior_mode;
  }
  r.value = value;
  return r;
}

double MarginalObjective(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  const VectorXd ls = Eigen::Map<const VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
  const double v = Marginal(*static_cast<const MarginalData*>(data), ls).value;
  return std::isfinite(v) ? -v : 1e30;
}

VectorXd MaximiseMarginal(const MarginalData& data, const VectorXd& start) {
  const std::size_t m = static_cast<std::size_t>(start.size());
  std::vector<double> x(start.data(), start.data() + start.size());
  const std::vector<double> lo(m, std::log(1e-3)), hi(m, std::log(5.0));
  for (std::size_t i = 0; i < m; ++i) x[i] = std::clamp(x[i], lo[i], hi[i]);
  nlopt::opt l(nlopt::LN_BOBYQA, static_cast<unsigned>(m));
  l.set_lower_bounds(lo);
  l.set_upper_bounds(hi);
  l.set_min_objective(MarginalObjective, const_cast<MarginalData*>(&data));
  l.set_maxeval(4000);
  l.set_xtol_abs(1e-6);
  double f = 0.0;
  try {
    l.optimize(x, f);
  } catch (const std::exception&) {
  }
  return Eigen::Map<const VectorXd>(x.data(), static_cast<Eigen::Index>(m));
}

}  // namespace

double IntegratedAutocorrelationTime(const std::vector<double>& x, double window_c) {
  const std::size_t n = x.size();
  if (n < 3) return 1.0;
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(n);
  auto acov = [&](std::size_t lag) {
    double s = 0.0;
    for (std::size_t k = 0; k + lag < n; ++k) s += (x[k] - mean) * (x[k + lag] - mean);
    return s / static_cast<double>(n);
  };
  const double c0 = acov(0);
  if (!(c0 > 0.0)) return 1.0;
  // Sokal (1997): tau(W) = 1 + 2 sum_{l=1}^{W} rho(l), at the smallest W >= c tau(W).
  double tau = 1.0;
  for (std::size_t w = 1; w < n; ++w) {
    tau += 2.0 * acov(w) / c0;
    if (static_cast<double>(w) >= window_c * tau) break;
  }
  return std::clamp(tau, 1.0, static_cast<double>(n));
}

namespace {

// Fills problems and scales for the drivers; the keys of `keys` in the IDM key order.
DriverProblem MakeProblem(const std::vector<HitlRun>& runs, const IdmParams& shared, const IdmTrainOptions& o,
                          const std::vector<std::string>& keys, const std::string& driver, int* rollouts,
                          PopulationDriverFit* f) {
  f->driver = driver;
  f->runs = static_cast<int>(runs.size());
  QuasiLikelihoodScale(runs, shared, o, o.population.window_c, &f->effective_samples, &f->dispersion, &f->samples);
  DriverProblem p;
  p.runs = &runs;
  p.options = &o;
  p.shared = shared;
  p.keys = &keys;
  p.kappa = f->effective_samples / (2.0 * f->dispersion);
  p.rollouts = rollouts;
  return p;
}

std::vector<std::string> SortedKeys(const std::vector<std::string>& keys) {
  if (keys.empty()) throw std::invalid_argument("the population has no keys");
  std::vector<std::string> sorted;
  for (std::string_view k : kIdmParamKeys) {
    if (std::find(keys.begin(), keys.end(), k) != keys.end()) sorted.emplace_back(k);
  }
  for (const std::string& k : keys) {
    if (!IsIdmParamKey(k)) throw std::invalid_argument("unknown IDM key '" + k + "' in the population keys");
  }
  if (sorted.size() != keys.size()) throw std::invalid_argument("a population key repeats");
  return sorted;
}

}  // namespace

namespace {

// Stage 1 of a driver: the minimum of its quasi-likelihood alone in the box, and the
// Gaussian that summarises it there (mean y = z - H^-1 g, the quadratic model's
// minimum, which leaves the box when the runs want a key beyond its bound; covariance H^-1).
void Summarise(DriverProblem* p, const std::vector<std::string>& keys, const PopulationFitOptions& po,
               PopulationDriverFit* f) {
  const auto m = static_cast<Eigen::Index>(keys.size());
  std::vector<double> z;
  for (const std::string& k : keys) z.push_back(std::log(IdmParamValue(p->shared, k)));
  p->inv_var.resize(0);
  Minimise(p, po.global_search, &z);
  VectorXd g;
  MatrixXd h;
  Curvature(*p, z, po.fd_step_log, &g, &h);
  const Eigen::LLT<MatrixXd> llt(h);
  const VectorXd y = Eigen::Map<const VectorXd>(z.data(), m) - llt.solve(g);
  f->alone_log = z;
  f->mode_log = z;
  f->estimate_log.assign(y.data(), y.data() + m);
  f->estimate_cov_log = Rows(llt.solve(MatrixXd::Identity(m, m)));
  f->loss = IdmClosedLoopLoss(ParamsAt(*p, z.data()), *p->runs, *p->options);
}

VectorXd ToVector(const std::vector<double>& x) {
  return Eigen::Map<const VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
}

MatrixXd ToMatrix(const std::vector<std::vector<double>>& rows) {
  MatrixXd m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t j = 0; j < rows.size(); ++j)
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j];
  }
  return m;
}

}  // namespace

IdmPopulation PopulationFromSummaries(const std::vector<std::string>& keys_in,
                                      const std::vector<PopulationDriverFit>& drivers, const IdmParams& pooled,
                                      const PopulationFitOptions& po) {
  const std::vector<std::string> keys = SortedKeys(keys_in);
  if (keys != keys_in) throw std::invalid_argument("PopulationFromSummaries: keys not in the IDM key order");
  if (drivers.empty()) throw std::invalid_argument("PopulationFromSummaries: no drivers");
  const auto m = static_cast<Eigen::Index>(keys.size());
  MarginalData data;
  for (const PopulationDriverFit& f : drivers) {
    if (f.estimate_log.size() != keys.size() || f.estimate_cov_log.size() != keys.size()) {
      throw std::invalid_argument("PopulationFromSummaries: a summary of the wrong size");
    }
    data.y.push_back(ToVector(f.estimate_log));
    data.s.push_back(ToMatrix(f.estimate_cov_log));
  }
  data.m0.resize(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    double lo = 0.0, hi = 0.0;
    IdmPhysicalBounds(keys[static_cast<std::size_t>(k)], &lo, &hi);
    data.m0(k) = std::log(std::clamp(IdmParamValue(pooled, keys[static_cast<std::size_t>(k)]), lo, hi));
  }
  data.mean_prior_sd = po.mean_log_prior_sd;
  data.sd_prior_mode = po.prior_sd_log_mode;
  const VectorXd log_sigma =
      MaximiseMarginal(data, VectorXd::Constant(m, std::log(po.prior_sd_log_mode > 0 ? po.prior_sd_log_mode : 0.25)));
  const MarginalResult post = Marginal(data, log_sigma);
  IdmPopulation pop;
  for (Eigen::Index k = 0; k < m; ++k) {
    PopulationKey key;
    key.key = keys[static_cast<std::size_t>(k)];
    key.mean_log = post.mu(k);
    key.sd_log = std::exp(log_sigma(k));
    key.mean_log_se = std::sqrt(post.mu_cov(k, k));
    IdmPhysicalBounds(key.key, &key.min, &key.max);
    pop.keys.push_back(key);
  }
  pop.fit.method =
      "empirical Bayes, two-stage: each driver's closed-loop quasi-likelihood summarised by a Gaussian in "
      "ln x at its minimum; sd_log maximises their marginal likelihood (mean_log integrated out under "
      "N(ln pooled, " +
      FormatShortest(po.mean_log_prior_sd) + "^2)) times a Gamma(2, scale " + FormatShortest(po.prior_sd_log_mode) +
      ") prior; profiles are the posterior modes";
  pop.fit.prior_sd_log_mode = po.prior_sd_log_mode;
  pop.fit.mean_log_prior_sd = po.mean_log_prior_sd;
  for (const PopulationDriverFit& f : drivers) pop.fit.effective_samples[f.driver] = f.effective_samples;
  return pop;
}

namespace {

// The Laplace approximation of ln p(runs of all drivers | sigma) + ln p(sigma), with the
// drivers' z_d and mu integrated out:
//   G(z, mu) = sum_d [kappa_d L_d(z_d) + |z_d - mu|^2_Sigma / 2] + |mu - m0|^2 / (2 omega^2)
//   ln p ~ -G(z^, mu^) - ln det H / 2 - D ln det Sigma / 2 - m ln omega + ln p(sigma)
// (H the Hessian of G in (z, mu), by its Schur complement in mu: A_d = H_L,d + Sigma^-1,
// S = D Sigma^-1 + I / omega^2 - sum_d Sigma^-1 A_d^-1 Sigma^-1; mu's posterior
// covariance is S^-1). (z^, mu^) by alternating the drivers' modes (warm-started from
// `modes`) and mu's closed form.
struct LaplaceContext {
  std::vector<DriverProblem>* problems = nullptr;
  VectorXd m0;
  const PopulationFitOptions* options = nullptr;
  std::vector<std::vector<double>> modes;  // warm start in, modes out
  VectorXd mu;
  MatrixXd mu_cov;
  int evaluations = 0;
};

double LaplaceLogMarginal(LaplaceContext* c, const VectorXd& log_sigma) {
  const PopulationFitOptions& po = *c->options;
  std::vector<DriverProblem>& problems = *c->problems;
  const Eigen::Index m = log_sigma.size();
  const auto nd = static_cast<double>(problems.size());
  const VectorXd inv_var = (-2.0 * log_sigma.array()).exp();
  const double prec0 = po.mean_log_prior_sd > 0 ? 1.0 / (po.mean_log_prior_sd * po.mean_log_prior_sd) : 0.0;
  ++c->evaluations;
  auto mu_given_modes = [&] {
    VectorXd sum = VectorXd::Zero(m);
    for (const std::vector<double>& z : c->modes) sum += ToVector(z);
    return VectorXd(
        ((inv_var.array() * sum.array() + prec0 * c->m0.array()) / (nd * inv_var.array() + prec0)).matrix());
  };
  c->mu = mu_given_modes();
  for (int round = 0; round < 20; ++round) {
    for (std::size_t d = 0; d < problems.size(); ++d) {
      problems[d].mu = c->mu;
      problems[d].inv_var = inv_var;
      Minimise(&problems[d], false, &c->modes[d]);
    }
    const VectorXd next = mu_given_modes();
    const double change = (next - c->mu).cwiseAbs().maxCoeff();
    c->mu = next;
    if (change < 1e-5) break;
  }
  double g_value = 0.5 * prec0 * (c->mu - c->m0).squaredNorm(), log_det = 0.0;
  MatrixXd schur = MatrixXd(inv_var.asDiagonal()) * nd;
  schur.diagonal().array() += prec0;
  for (std::size_t d = 0; d < problems.size(); ++d) {
    DriverProblem& p = problems[d];
    p.mu = c->mu;
    const VectorXd dz = ToVector(c->modes[d]) - c->mu;
    g_value += NegLogLik(p, c->modes[d].data()) + 0.5 * (inv_var.array() * dz.array().square()).sum();
    VectorXd grad;
    MatrixXd h;
    Curvature(p, c->modes[d], po.fd_step_log, &grad, &h, false);
    h.diagonal() += inv_var;
    const Eigen::LLT<MatrixXd> llt(FloorEigenvalues(h));  // A_d, positive definite at a minimum
    log_det += 2.0 * MatrixXd(llt.matrixL()).diagonal().array().log().sum();
    schur -= inv_var.asDiagonal() * llt.solve(MatrixXd(inv_var.asDiagonal()));
  }
  const Eigen::LLT<MatrixXd> llt_s(FloorEigenvalues(0.5 * (schur + schur.transpose())));
  log_det += 2.0 * MatrixXd(llt_s.matrixL()).diagonal().array().log().sum();
  c->mu_cov = llt_s.solve(MatrixXd::Identity(m, m));
  double value = -g_value - 0.5 * log_det - nd * log_sigma.sum();  // -D ln det Sigma / 2
  if (po.mean_log_prior_sd > 0) value -= static_cast<double>(m) * std::log(po.mean_log_prior_sd);
  if (po.prior_sd_log_mode > 0) value += log_sigma.sum() - log_sigma.array().exp().sum() / po.prior_sd_log_mode;
  return value;
}

double LaplaceObjective(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  const double v = LaplaceLogMarginal(static_cast<LaplaceContext*>(data), ToVector(x));
  return std::isfinite(v) ? -v : 1e30;
}

}  // namespace

PopulationFitResult FitIdmPopulation(const std::map<std::string, std::vector<HitlRun>>& runs_by_driver,
                                     const IdmParams& pooled, const IdmTrainOptions& o) {
  const PopulationFitOptions& po = o.population;
  if (runs_by_driver.empty()) throw std::invalid_argument("FitIdmPopulation: no drivers");
  const std::vector<std::string> keys = SortedKeys(po.keys);
  const auto m = static_cast<Eigen::Index>(keys.size());
  PopulationFitResult res;
  std::vector<DriverProblem> problems;
  res.drivers.reserve(runs_by_driver.size());
  for (const auto& [driver, runs] : runs_by_driver) {
    res.drivers.emplace_back();
    PopulationDriverFit& f = res.drivers.back();
    problems.push_back(MakeProblem(runs, pooled, o, keys, driver, &res.rollouts, &f));
    Summarise(&problems.back(), keys, po, &f);
  }
  res.population = PopulationFromSummaries(keys, res.drivers, pooled, po);
  IdmPopulation& pop = res.population;
  VectorXd mu(m), log_sigma(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    mu(k) = pop.keys[static_cast<std::size_t>(k)].mean_log;
    log_sigma(k) = std::log(pop.keys[static_cast<std::size_t>(k)].sd_log);
  }

  // The two-stage estimate starts the Laplace fit; the drivers' modes at it are found
  // globally (the prior can make a second mode the better one), then followed.
  LaplaceContext lc;
  lc.problems = &problems;
  lc.options = &po;
  lc.m0.resize(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    double lo = 0.0, hi = 0.0;
    IdmPhysicalBounds(keys[static_cast<std::size_t>(k)], &lo, &hi);
    lc.m0(k) = std::log(std::clamp(IdmParamValue(pooled, keys[static_cast<std::size_t>(k)]), lo, hi));
  }
  for (std::size_t d = 0; d < problems.size(); ++d) {
    DriverProblem& p = problems[d];
    p.mu = mu;
    p.inv_var = (-2.0 * log_sigma.array()).exp();
    std::vector<double> z = res.drivers[d].alone_log;
    Minimise(&p, po.global_search, &z);
    lc.modes.push_back(z);
  }
  std::vector<double> x(log_sigma.data(), log_sigma.data() + m);
  {
    const std::vector<double> lo(static_cast<std::size_t>(m), std::log(1e-3)),
        hi(static_cast<std::size_t>(m), std::log(5.0));
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lo[i], hi[i]);
    nlopt::opt l(nlopt::LN_BOBYQA, static_cast<unsigned>(m));
    l.set_lower_bounds(lo);
    l.set_upper_bounds(hi);
    l.set_min_objective(LaplaceObjective, &lc);
    l.set_maxeval(po.laplace_max_eval);
    l.set_xtol_abs(1e-3);
    double f = 0.0;
    try {
      l.optimize(x, f);
    } catch (const std::exception&) {
    }
  }
  log_sigma = ToVector(x);
  const double value = LaplaceLogMarginal(&lc, log_sigma);  // the modes, mu and its covariance at the optimum
  {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "population: Laplace log marginal likelihood %.4f after %d evaluations (two-stage start; %d "
                  "rollouts of a driver's runs in all)",
                  value, lc.evaluations, res.rollouts);
    res.log.push_back(buf);
  }
  for (Eigen::Index k = 0; k < m; ++k) {
    PopulationKey& key = pop.keys[static_cast<std::size_t>(k)];
    key.mean_log = lc.mu(k);
    key.sd_log = std::exp(log_sigma(k));
    key.mean_log_se = std::sqrt(lc.mu_cov(k, k));
  }
  pop.fit.method =
      "empirical Bayes: the Laplace approximation of the marginal quasi-likelihood of the drivers' runs "
      "(drivers' keys and mean_log integrated out, mean_log ~ N(ln pooled, " +
      FormatShortest(po.mean_log_prior_sd) + "^2)), maximised in sd_log times a Gamma(2, scale " +
      FormatShortest(po.prior_sd_log_mode) + ") prior; profiles are the posterior modes";

  for (std::size_t d = 0; d < problems.size(); ++d) {
    PopulationDriverFit& f = res.drivers[d];
    f.mode_log = lc.modes[d];
    res.profiles[f.driver] = ParamsAt(problems[d], f.mode_log.data());
    std::string line = "driver " + f.driver + " (" + std::to_string(f.runs) + " runs): n_eff " +
                       FormatFixed(f.effective_samples, 1) + " of " + std::to_string(f.samples) + " samples, phi " +
                       FormatFixed(f.dispersion, 4) + ";";
    for (Eigen::Index k = 0; k < m; ++k) {
      const auto i = static_cast<std::size_t>(k);
      char buf[200];
      std::snprintf(buf, sizeof buf, " %s %.4g alone (sd_log %.3f) -> %.4g;", keys[i].c_str(), std::exp(f.alone_log[i]),
                    std::sqrt(f.estimate_cov_log[i][i]), std::exp(f.mode_log[i]));
      line += buf;
    }
    res.log.push_back(line);
  }
  std::string line = "population:";
  for (const PopulationKey& k : pop.keys) {
    char buf[200];
    std::snprintf(buf, sizeof buf, " %s median %.4g, sd_log %.3f, se(mean_log) %.3f;", k.key.c_str(),
                  std::exp(k.mean_log), k.sd_log, k.mean_log_se);
    line += buf;
  }
  res.log.push_back(line);
  return res;
}

PopulationDriverFit FitDriverAlone(const std::string& driver, const std::vector<HitlRun>& runs, const IdmParams& shared,
                                   const IdmTrainOptions& o) {
  const std::vector<std::string> keys = SortedKeys(o.population.keys);
  int rollouts = 0;
  PopulationDriverFit f;
  DriverProblem p = MakeProblem(runs, shared, o, keys, driver, &rollouts, &f);
  Summarise(&p, keys, o.population, &f);
  return f;
}

std::vector<LeaveOneDriverOutRow> LeaveOneDriverOut(const std::vector<HitlRun>& runs, const IdmTrainOptions& options) {
  std::map<std::string, std::vector<HitlRun>> by_driver;
  for (const HitlRun& r : runs) by_driver[DriverOfRunName(r.name)].push_back(r);
  if (by_driver.count("")) throw std::invalid_argument("LeaveOneDriverOut: a run names no driver");
  IdmTrainOptions o = options;
  o.calibrate_ou = false;
  std::vector<LeaveOneDriverOutRow> rows;
  for (const auto& [driver, held] : by_driver) {
    std::vector<HitlRun> rest;
    for (const HitlRun& r : runs) {
      if (DriverOfRunName(r.name) != driver) rest.push_back(r);
    }
    const HumanModel fold = TrainIdmModel(rest, o);
    LeaveOneDriverOutRow row;
    row.driver = driver;
    row.population = fold.population;
    row.fold_pooled = fold.pooled;
    row.held_out = FitDriverAlone(driver, held, fold.pooled, o);
    IdmParams x = fold.pooled;
    const std::vector<std::string> keys = SortedKeys(o.population.keys);
    for (std::size_t i = 0; i < keys.size(); ++i) *IdmParamRef(&x, keys[i]) = std::exp(row.held_out.alone_log[i]);
    row.distance_squared = PopulationDistanceSquared(fold.population, x);
    row.distance_squared_with_estimate = PopulationDistanceSquared(fold.population, x, row.held_out.estimate_cov_log);
    row.chi_squared_95 = ChiSquaredQuantile95(static_cast<int>(keys.size()));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace mixsim
