#include "models/gp_train.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <numbers>
#include <stdexcept>

namespace mixsim {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("gp_train: " + what);
}

double StdDev(const Eigen::VectorXd& x) {
  if (x.size() < 2) return 0.0;
  const double mean = x.mean();
  return std::sqrt((x.array() - mean).square().sum() / static_cast<double>(x.size() - 1));
}

std::string ResultName(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stopval reached";
    case nlopt::FTOL_REACHED:
      return "ftol reached";
    case nlopt::XTOL_REACHED:
      return "xtol reached";
    case nlopt::MAXEVAL_REACHED:
      return "max evaluations";
    case nlopt::MAXTIME_REACHED:
      return "max time";
    default:
      return "failure";
  }
}

// NLopt maximises f(x) with the gradient in grad; any evaluation may be the last one
// (NLopt throws on round-off trouble), so the best point seen (by its unscaled log
// likelihood) is kept here.
struct Tracker {
  std::vector<double> best_x;
  double best_f = -std::numeric_limits<double>::infinity();
  int evaluations = 0;
  void Record(const double* x, unsigned n, double f) {
    ++evaluations;
    if (std::isfinite(f) && f > best_f) {
      best_f = f;
      best_x.assign(x, x + n);
    }
  }
};

// Runs one L-BFGS from x0 and returns a status; the result is in tracker.
template <typename Objective>
std::string RunLbfgs(Objective* obj, std::vector<double> x0, const std::vector<double>& lo,
                     const std::vector<double>& hi, int max_evaluations, double ftol_rel) {
  nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(x0.size()));
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_max_objective(
      [](unsigned n, const double* x, double* grad, void* data) {
        return static_cast<Objective*>(data)->Evaluate(n, x, grad);
      },
      obj);
  opt.set_maxeval(max_evaluations);
  opt.set_ftol_rel(ftol_rel);
  double f = 0.0;
  try {
    return ResultName(opt.optimize(x0, f));
  } catch (const nlopt::roundoff_limited&) {
    return "roundoff limited";
  } catch (const std::exception& e) {
    return std::string("stopped: ") + e.what();
  }
}

// Maximises (1/n) log p: dividing by n keeps the ftol test and L-BFGS's scaling
// independent of the training-set size.
struct ExactObjective {
  const Eigen::MatrixXd* inputs;
  const Eigen::VectorXd* targets;
  Tracker tracker;
  double Evaluate(unsigned n, const double* x, double* grad) {
    const Eigen::VectorXd log_hyp = Eigen::Map<const Eigen::VectorXd>(x, n);
    const GpLikelihood lml = ExactLogMarginalLikelihood(GpHyperparameters::FromLog(log_hyp),
                                                        *inputs, *targets, grad != nullptr);
    const double scale = 1.0 / static_cast<double>(targets->size());
    if (grad != nullptr) Eigen::Map<Eigen::VectorXd>(grad, n) = scale * lml.grad_log_hyp;
    tracker.Record(x, n, lml.value);
    return scale * lml.value;
  }
};

struct FitcObjective {
  const Eigen::MatrixXd* inputs;
  const Eigen::VectorXd* targets;
  const GpHyperparameters* hyp;
  FitcOptions fitc;
  Eigen::Index m = 0;
  Tracker tracker;
  double Evaluate(unsigned n, const double* x, double* grad) {
    const Eigen::MatrixXd z = Eigen::Map<const Eigen::MatrixXd>(x, m, hyp->dim());
    const GpLikelihood lml =
        FitcLogMarginalLikelihood(*hyp, *inputs, *targets, z, grad != nullptr, fitc);
    const double scale = 1.0 / static_cast<double>(targets->size());
    if (grad != nullptr) {
      Eigen::Map<Eigen::MatrixXd>(grad, m, hyp->dim()) = scale * lml.grad_inducing;
    }
    tracker.Record(x, n, lml.value);
    return scale * lml.value;
  }
};

}  // namespace

double UniformUnit(std::mt19937_64* rng) { return static_cast<double>((*rng)() >> 11) * 0x1.0p-53; }

double StandardNormal(std::mt19937_64* rng) {
  // u1 in (0, 1] so the logarithm is finite.
  const double u1 = static_cast<double>(((*rng)() >> 11) + 1) * 0x1.0p-53;
  const double u2 = UniformUnit(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

ExactTrainResult TrainExactGp(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& targets,
                              const ExactTrainOptions& options) {
  const int dim = static_cast<int>(inputs.cols());
  Require(dim >= 1 && inputs.rows() >= 2, "expected at least two training points");
  Require(targets.size() == inputs.rows(), "inputs and targets differ in length");
  Require(options.restarts >= 1, "restarts must be >= 1");
  const GpTrainBounds& b = options.bounds;
  const double y_std = StdDev(targets);
  Require(y_std > 0.0, "the targets are constant");

  // Guess: l_d = std of input d, sigma_f = std(g), sigma_n = sigma_f / 10.
  const int np = dim + 2;
  std::vector<double> guess(np), lo(np), hi(np);
  for (int d = 0; d < dim; ++d) {
    const double s = StdDev(inputs.col(d));
    Require(s > 0.0, "input column " + std::to_string(d) + " is constant");
    guess[d] = std::log(s);
    lo[d] = std::log(b.length_scale_min_rel * s);
    hi[d] = std::log(b.length_scale_max_rel * s);
  }
  guess[dim] = std::log(y_std);
  lo[dim] = std::log(b.signal_std_min_rel * y_std);
  hi[dim] = std::log(b.signal_std_max_rel * y_std);
  guess[dim + 1] = std::log(0.1 * y_std);
  lo[dim + 1] = std::log(b.noise_std_min_rel * y_std);
  hi[dim + 1] = std::log(b.noise_std_max_rel * y_std);

  std::mt19937_64 rng(options.seed);
  ExactTrainResult result;
  result.log_marginal_likelihood = -std::numeric_limits<double>::infinity();
  const double spread = options.start_spread_decades * std::numbers::ln10;
  for (int r = 0; r < options.restarts; ++r) {
    std::vector<double> x0 = guess;
    // Draws are made for every restart (also r = 0) so restart r's start does not
    // depend on how many restarts are requested.
    for (int i = 0; i < np; ++i) {
      const double offset = (2.0 * UniformUnit(&rng) - 1.0) * spread;
      if (r > 0) x0[i] += offset;
      x0[i] = std::clamp(x0[i], lo[i], hi[i]);
    }
    ExactObjective obj{&inputs, &targets, {}};
    TrainRestart rep;
    rep.start_log = Eigen::Map<Eigen::VectorXd>(x0.data(), np);
    rep.status = RunLbfgs(&obj, x0, lo, hi, options.max_evaluations, options.ftol_rel);
    rep.evaluations = obj.tracker.evaluations;
    result.evaluations += rep.evaluations;
    if (obj.tracker.best_x.empty()) {
      rep.end_log = rep.start_log;
      rep.log_marginal_likelihood = -std::numeric_limits<double>::infinity();
    } else {
      rep.end_log = Eigen::Map<Eigen::VectorXd>(obj.tracker.best_x.data(), np);
      rep.log_marginal_likelihood = obj.tracker.best_f;
    }
    if (rep.log_marginal_likelihood > result.log_marginal_likelihood) {
      result.log_marginal_likelihood = rep.log_marginal_likelihood;
      result.hyp = GpHyperparameters::FromLog(rep.end_log);
    }
    result.restarts.push_back(std::move(rep));
  }
  Require(std::isfinite(result.log_marginal_likelihood), "every restart failed");
  return result;
}

Eigen::MatrixXd KMeans(const Eigen::MatrixXd& points, int k, const Eigen::VectorXd& scale,
                       std::uint64_t seed, int max_iterations) {
  const Eigen::Index n = points.rows();
  const Eigen::Index dim = points.cols();
  Require(k >= 1 && k <= n, "k-means needs 1 <= k <= n, got k = " + std::to_string(k) +
                                " for n = " + std::to_string(n));
  Require(scale.size() == dim && (scale.array() > 0.0).all(), "k-means scale must be > 0");
  const Eigen::MatrixXd x = (points.array().rowwise() / scale.transpose().array()).matrix();
  std::mt19937_64 rng(seed);
  Eigen::MatrixXd c(k, dim);

  // k-means++: the first centre uniformly, each next one with probability ~ D(x)^2.
  Eigen::VectorXd d2 = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  Eigen::Index pick =
      std::min<Eigen::Index>(n - 1, static_cast<Eigen::Index>(UniformUnit(&rng) * n));
  for (int j = 0; j < k; ++j) {
    c.row(j) = x.row(pick);
    for (Eigen::Index i = 0; i < n; ++i)
      d2[i] = std::min(d2[i], (x.row(i) - c.row(j)).squaredNorm());
    if (j + 1 == k) break;
    const double total = d2.sum();
    if (total <= 0.0) {
      // Fewer distinct points than centres: repeat points in order.
      pick = (pick + 1) % n;
      continue;
    }
    const double target = UniformUnit(&rng) * total;
    double cum = 0.0;
    pick = n - 1;
    for (Eigen::Index i = 0; i < n; ++i) {
      cum += d2[i];
      if (cum > target && d2[i] > 0.0) {
        pick = i;
        break;
      }
    }
  }

  // Lloyd iterations; ties go to the lower centre index, an emptied centre moves to the
  // point farthest from its own centre.
  std::vector<int> assign(n, -1);
  for (int it = 0; it < max_iterations; ++it) {
    bool changed = false;
    Eigen::VectorXd dist(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      int best = 0;
      double best_d = std::numeric_limits<double>::infinity();
      for (int j = 0; j < k; ++j) {
        const double dd = (x.row(i) - c.row(j)).squaredNorm();
        if (dd < best_d) {
          best_d = dd;
          best = j;
        }
      }
      dist[i] = best_d;
      if (assign[i] != best) changed = true;
      assign[i] = best;
    }
    if (!changed) break;
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(k, dim);
    std::vector<int> count(k, 0);
    for (Eigen::Index i = 0; i < n; ++i) {
      sum.row(assign[i]) += x.row(i);
      ++count[assign[i]];
    }
    for (int j = 0; j < k; ++j) {
      if (count[j] > 0) {
        c.row(j) = sum.row(j) / count[j];
      } else {
        Eigen::Index far = 0;
        dist.maxCoeff(&far);
        c.row(j) = x.row(far);
        dist[far] = 0.0;
      }
    }
  }
  return (c.array().rowwise() * scale.transpose().array()).matrix();
}

FitcTrainResult TrainFitcInducing(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& targets,
                                  const GpHyperparameters& hyp, const FitcTrainOptions& options) {
  Require(inputs.cols() == hyp.dim(), "inputs do not match the hyperparameters' dimension");
  const Eigen::Index m = options.inducing_points;
  FitcTrainResult result;
  result.initial_inducing = KMeans(inputs, options.inducing_points, hyp.length_scale, options.seed,
                                   options.kmeans_iterations);

  const Eigen::Index dim = inputs.cols();
  std::vector<double> lo(m * dim), hi(m * dim);
  for (Eigen::Index d = 0; d < dim; ++d) {
    const double mn = inputs.col(d).minCoeff(), mx = inputs.col(d).maxCoeff();
    const double margin = options.box_margin_rel * (mx - mn);
    for (Eigen::Index j = 0; j < m; ++j) {
      lo[d * m + j] = mn - margin;  // column-major, as the m x D map in FitcObjective
      hi[d * m + j] = mx + margin;
    }
  }
  std::vector<double> x0(result.initial_inducing.data(), result.initial_inducing.data() + m * dim);
  FitcObjective obj{&inputs, &targets, &hyp, options.fitc, m, {}};
  result.log_marginal_likelihood_initial =
      FitcLogMarginalLikelihood(hyp, inputs, targets, result.initial_inducing, false, options.fitc)
          .value;
  result.status = RunLbfgs(&obj, x0, lo, hi, options.max_evaluations, options.ftol_rel);
  result.evaluations = obj.tracker.evaluations;
  if (obj.tracker.best_x.empty() || obj.tracker.best_f < result.log_marginal_likelihood_initial) {
    result.inducing = result.initial_inducing;
    result.log_marginal_likelihood = result.log_marginal_likelihood_initial;
  } else {
    result.inducing = Eigen::Map<Eigen::MatrixXd>(obj.tracker.best_x.data(), m, dim);
    result.log_marginal_likelihood = obj.tracker.best_f;
  }
  return result;
}

}  // namespace mixsim
