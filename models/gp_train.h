// Training of the GP residual model as Sec. IV-B does it: the exact GP's
// hyperparameters by maximising its log marginal likelihood (NLopt L-BFGS with
// analytic gradients, several restarts), then FITC inducing inputs initialised by
// k-means and optimised on the FITC likelihood with the hyperparameters inherited
// from the exact GP. Everything is deterministic given the seed.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "models/gp.h"

namespace mixsim {

// Explicit distributions on std::mt19937_64's raw bits: the std:: distributions are
// not specified bit for bit and differ between standard libraries.
double UniformUnit(std::mt19937_64* rng);     // [0, 1), 53 random bits
double StandardNormal(std::mt19937_64* rng);  // Box-Muller, one draw per two uniforms

// Box of the log-hyperparameters, relative to the data's own scale so the same
// defaults suit inputs in m/s and synthetic tests: l_d in [min, max] x std(input d),
// sigma_f and sigma_n in [min, max] x std(targets).
struct GpTrainBounds {
  double length_scale_min_rel = 1e-2;
  double length_scale_max_rel = 1e2;
  double signal_std_min_rel = 1e-2;
  double signal_std_max_rel = 1e2;
  // The floor keeps K + sigma_n^2 I well conditioned (cond <= n / 1e-6 relative).
  double noise_std_min_rel = 1e-3;
  double noise_std_max_rel = 1.0;
};

struct ExactTrainOptions {
  int restarts = 5;  // restart 0 starts at the data-scale guess, the others at random
  std::uint64_t seed = 1;
  // Random starts are uniform in log space within this many decades of the guess.
  double start_spread_decades = 1.0;
  int max_evaluations = 200;  // per restart
  double ftol_rel = 1e-9;
  GpTrainBounds bounds;
};

struct TrainRestart {
  Eigen::VectorXd start_log;  // log-hyperparameters the restart began from
  Eigen::VectorXd end_log;
  double log_marginal_likelihood = 0.0;
  int evaluations = 0;
  std::string
      status;  // NLopt's result ("ftol reached", "max evaluations", "roundoff limited", ...)
};

struct ExactTrainResult {
  GpHyperparameters hyp;  // the best restart's
  double log_marginal_likelihood = 0.0;
  int evaluations = 0;  // over all restarts
  std::vector<TrainRestart> restarts;
};

// Inputs n x D, targets n. Throws std::invalid_argument on bad shapes or an input
// dimension (or the targets) without spread.
ExactTrainResult TrainExactGp(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& targets,
                              const ExactTrainOptions& options = {});

// k-means with deterministic k-means++ seeding (Arthur & Vassilvitskii 2007) on the
// rows of `points` (n x D), distances measured after dividing each column by `scale`
// (pass the kernel's length scales to cluster in the kernel's own metric). Lloyd
// iterations until the assignment stops changing. Returns k x D centres in the
// original units. Throws std::invalid_argument if k < 1 or k > n.
Eigen::MatrixXd KMeans(const Eigen::MatrixXd& points, int k, const Eigen::VectorXd& scale,
                       std::uint64_t seed, int max_iterations = 100);

struct FitcTrainOptions {
  int inducing_points = 20;  // Sec. IV-B
  std::uint64_t seed = 1;
  int kmeans_iterations = 100;
  int max_evaluations = 300;
  double ftol_rel = 1e-10;
  // Inducing inputs stay inside the training inputs' bounding box widened by this
  // fraction of its size on each side.
  double box_margin_rel = 0.1;
  FitcOptions fitc;
};

struct FitcTrainResult {
  Eigen::MatrixXd inducing;          // m x D, optimised
  Eigen::MatrixXd initial_inducing;  // m x D, the k-means centres
  double log_marginal_likelihood_initial = 0.0;
  double log_marginal_likelihood = 0.0;
  int evaluations = 0;
  std::string status;
};

// Optimises only Z; `hyp` is kept fixed (inherited from the exact GP).
FitcTrainResult TrainFitcInducing(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& targets,
                                  const GpHyperparameters& hyp,
                                  const FitcTrainOptions& options = {});

}  // namespace mixsim
