// The learned human-driver model of Sec. II-B/C and IV: the ARX of eq. (2) plus a GP
// correction g(v^H_{k-1}, v^{N_a}_{k-1}) of its residual (eq. 3b, 10a), with the exact GP
// and its FITC approximation. Its file format is in models/arx_gp/model_file.h, the
// driver that runs it in models/arx_gp/arx_gp_driver.h, training and evaluation in
// models/arx_gp/training.h and models/arx_gp/evaluation.h.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "models/arx.h"
#include "models/gp.h"

namespace mixsim {

enum class GpKind { kExact, kFitc, kNone };
std::optional<GpKind> ParseGpKind(std::string_view name);  // "exact" | "fitc" | "none"
const char* GpKindName(GpKind kind);

struct HvModelRun {  // one training run, as it went into the training set
  std::string file;
  int rows_in_file = 0;
  int rows_used = 0;  // after the collision cut
  int pairs = 0;      // residual pairs taken from it
  bool cut_at_collision = false;
};

struct HvModelProvenance {
  std::vector<HvModelRun> runs;
  std::uint64_t seed = 0;
  int first_sample = 4;
  int subsample = 5;
  int offset = 0;
  int restarts = 0;
  int inducing_points = 0;
  double exact_log_marginal_likelihood = 0.0;
  double fitc_log_marginal_likelihood = 0.0;
};

// Constant after construction (the MuJoCo model/data split): GpDriver and the GP-MPC
// share one through std::shared_ptr<const HvModel> and keep their own workspaces.
class HvModel {
 public:
  // inputs n x 2 (v^H_{k-1}, v^{N_a}_{k-1}), targets n, inducing m x 2. Builds the exact
  // GP and FITC; throws std::invalid_argument on bad shapes or hyperparameters.
  HvModel(const ArxCoefficients& arx, const GpHyperparameters& hyp, Eigen::MatrixXd inputs,
          Eigen::VectorXd targets, Eigen::MatrixXd inducing, HvModelProvenance provenance = {},
          const FitcOptions& fitc_options = {});

  const ArxCoefficients& arx() const { return arx_; }
  const GpHyperparameters& hyperparameters() const { return hyp_; }
  const Eigen::MatrixXd& training_inputs() const { return inputs_; }
  const Eigen::VectorXd& training_targets() const { return targets_; }
  const Eigen::MatrixXd& inducing_inputs() const { return inducing_; }
  const HvModelProvenance& provenance() const { return provenance_; }
  const FitcOptions& fitc_options() const { return fitc_options_; }
  const ExactGp& exact() const { return exact_; }
  const FitcGp& fitc() const { return fitc_; }

  // A workspace sized for `kind`'s GP (empty for kNone).
  GpWorkspace MakeWorkspace(GpKind kind) const;
  // g(v^H, v^{N_a}) ~ N(mean, latent_var) of eqs. (6)-(7): `mean` is the correction of
  // (3b)/(10a), `latent_var` the Sigma^d that the GP-MPC propagates in (12d)/(17e) (no
  // sigma_n^2). kNone gives {0, 0}. No allocation with a workspace from MakeWorkspace(kind);
  // ws may be null (then each call allocates one).
  GpPrediction Correction(GpKind kind, double hv_v_mps, double last_av_v_mps,
                          GpWorkspace* ws) const;
  double CorrectionMean(GpKind kind, double hv_v_mps, double last_av_v_mps, GpWorkspace* ws) const;

 private:
  ArxCoefficients arx_;
  GpHyperparameters hyp_;
  Eigen::MatrixXd inputs_;
  Eigen::VectorXd targets_;
  Eigen::MatrixXd inducing_;
  HvModelProvenance provenance_;
  FitcOptions fitc_options_;
  ExactGp exact_;
  FitcGp fitc_;
};

}  // namespace mixsim
