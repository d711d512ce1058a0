// The residual model file (format mixsim-residual-gp, version 1): the hyperparameters of
// the residual acceleration of models/residual_gp/residual_gp.h, learned offline from the
// HITL logs against one profile of a human model file (training.h), the grid of inducing
// inputs, and the provenance. Written by `mixsim train --type residual_gp`; numbers are
// shortest round-trip text. models/human_hitl_residual.yaml is the shipped one.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "models/residual_gp/residual_gp.h"

namespace mixsim {

inline constexpr std::string_view kResidualGpFormat = "mixsim-residual-gp";
inline constexpr int kResidualGpVersion = 1;

struct ResidualGpProvenance {
  std::string prior_model;    // the human model file the residual was taken against (file name)
  std::string prior_profile = "pooled";
  std::vector<std::string> runs;  // the logs, file names
  int samples = 0;             // residual samples the likelihood saw (all runs)
  int subsample = 1;           // every how many control steps a sample was taken
  double neg_log_likelihood = 0.0;
  // The white noise the likelihood fitted, m/s^2: with eta held at the prior, the logs'
  // own noise of differentiated speeds (0: not recorded), not the human's.
  double label_noise_std_mps2 = 0.0;
  std::string algorithm;
};

struct ResidualGpModel {
  ResidualGpParams params;     // params.inducing: the grid's product, gap-major
  std::vector<double> grid_gap_m, grid_v_mps, grid_rel_speed_mps;
  ResidualGpProvenance provenance;
};

// The grid's points, gap-major (gap, then speed, then relative speed).
std::vector<ResidualInput> GridInputs(const std::vector<double>& gap_m, const std::vector<double>& v_mps,
                                      const std::vector<double>& rel_speed_mps);

std::string ResidualGpModelToYaml(const ResidualGpModel& model);
// Strict, as every model file: "source:line:col: key.path: expected ..., got ...".
ResidualGpModel ResidualGpModelFromYaml(std::string_view yaml, const std::string& source);
ResidualGpModel ReadResidualGpModel(const std::string& path);

}  // namespace mixsim
