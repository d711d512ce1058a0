// The learned human-driver model of Sec. II-B/C and IV: the ARX of eq. (2) plus a GP
// correction g(v^H_{k-1}, v^{N_a}_{k-1}) of its residual (eq. 3b, 10a), with the exact GP
// and its FITC approximation; the versioned YAML model file; the GpDriver that runs it
// in the simulator; and the train / evaluate pipelines behind `mixsim train` and
// `mixsim evaluate`.
//
// Model file (format mixsim-hv-model, version 1): ARX coefficients, kernel
// hyperparameters, the exact GP's training set and the FITC inducing inputs Z. FITC's
// w and B are NOT stored: they are recomputed from Z, the training set and the
// hyperparameters at load (O(n m^2), milliseconds). One source of truth means a file
// cannot hold a w that disagrees with its Z, and a hand-edited Z takes effect; since
// the numbers are written with shortest round-trip precision, a reloaded model predicts
// bit for bit what the saved one did.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "models/arx.h"
#include "models/driver_model.h"
#include "models/gp.h"
#include "models/gp_train.h"
#include "models/hitl_data.h"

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

// ---------------------------------------------------------------- model file

inline constexpr std::string_view kHvModelFormat = "mixsim-hv-model";
inline constexpr int kHvModelVersion = 1;

std::string HvModelToYaml(const HvModel& model);
// Throws ConfigError if the file cannot be written.
void WriteHvModel(const HvModel& model, const std::string& path);
// Strict: wrong format or version, unknown or duplicate keys, wrong shapes, non-numbers
// and non-positive hyperparameters throw ConfigError with "source:line:col: key.path: ...".
HvModel HvModelFromYaml(std::string_view yaml, const std::string& source);
HvModel ReadHvModel(const std::string& path);

// ---------------------------------------------------------------- driver

enum class GpDriverMode { kMean, kSample };
std::optional<GpDriverMode> ParseGpDriverMode(std::string_view name);  // "mean" | "sample"

struct GpDriverOptions {
  GpKind gp = GpKind::kFitc;
  GpDriverMode mode = GpDriverMode::kMean;
  std::uint64_t seed = 1;  // kSample: the stream restarts from it at every Reset()
  // kSample draws g from N(mean, Sigma^d); with this set, from N(mean, Sigma^d + sigma_n^2).
  bool sample_includes_noise = false;
};

// Eq. (10a) as a driver: v^H_{k+1} = ARX(own ARX history, v^{N_a}) + g(v~^H_k, v^{N_a}_k).
// The ARX runs on its own unclamped outputs, exactly as ArxDriver (so gp = none is
// ArxDriver); the GP sees the driver's previous corrected output v~^H_k, which is the
// returned (clamped >= 0) speed because the GP was trained on measured, never negative,
// speeds.
class GpDriver final : public DriverModel {
 public:
  GpDriver(std::shared_ptr<const HvModel> model, const GpDriverOptions& options = {});
  void Reset(double hv_v0_mps, double last_av_v0_mps) override;
  double Step(double last_av_v_mps) override;
  void PerceiveOwnSpeed(double hv_v_mps) override { v_corrected_ = hv_v_mps; }
  // The correction applied in the last Step() (mean and latent variance; in kMean mode
  // with gp = exact the variance is not computed and reads 0).
  const GpPrediction& last_correction() const { return last_; }

 private:
  std::shared_ptr<const HvModel> model_;
  GpDriverOptions options_;
  GpWorkspace ws_;
  std::mt19937_64 rng_;
  History4 y_{};              // ARX's own outputs v^H_k .. v^H_{k-3}
  History4 u_{};              // v^{N_a}_{k-1} .. v^{N_a}_{k-4}
  double v_corrected_ = 0.0;  // v~^H_k
  GpPrediction last_;
};

// ---------------------------------------------------------------- pipelines

struct HvTrainOptions {
  ArxCoefficients arx = ArxCoefficients::Paper();
  ResidualOptions residuals;  // every 5th pair from k = 4
  ExactTrainOptions exact;    // its seed is replaced by `seed`
  FitcTrainOptions fitc;      // its seed is replaced by `seed`; 20 inducing inputs
  std::uint64_t seed = 1;
};

struct HvTrainReport {
  ExactTrainResult exact;
  FitcTrainResult fitc;
  std::vector<std::string> log;  // one line per step, for the CLI to print
};

// Sec. IV-B: residual pairs from every run (HitlRun as loaded, i.e. cut at collisions),
// exact-GP hyperparameters by maximum likelihood, then FITC inducing inputs. The ARX is
// not re-identified: Sec. IV-A fixes it. Cost is dominated by the exact GP's O(n^3) per
// likelihood evaluation (n ~ 1600 pairs for the six bundled runs).
HvModel TrainHvModel(const std::vector<HitlRun>& runs, const HvTrainOptions& options = {},
                     HvTrainReport* report = nullptr);

// Eq. (8) on one run. arx: the open-loop ARX of the data protocol; corrected: ARX_k +
// mu(y_{k-1}, u_{k-1}) with the measured y (eq. 3b, as trained); driver: GpDriver (mean
// mode) free-running on the measured u from the run's first sample.
struct HvEvaluation {
  std::vector<double> t_s, measured_mps, arx_mps, corrected_mps, latent_std_mps, driver_mps;
  double rmse_arx_mps = 0.0;
  double rmse_corrected_mps = 0.0;
  double rmse_driver_mps = 0.0;
  int samples = 0;  // the RMSEs cover k >= first_sample
};
HvEvaluation EvaluateHvModel(const HvModel& model, const HitlRun& run, GpKind kind,
                             int first_sample = 4);

}  // namespace mixsim
