// The model file of driver type gap_learned (format mixsim-gap-learned-model, version 2;
// version 1 is still read): the idm human model's sections (models/idm/model_file.h:
// vehicle, pooled, profiles, population, stochastic, provenance) and a `correction` map: the RBF basis, the posterior weights
// and covariance, the label noise and how it was trained. Written by
// `mixsim train --type gap_learned`; numbers are shortest round-trip text, so a reread
// model drives bit for bit as the written one.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "models/gap_learned/correction.h"
#include "models/idm/model_file.h"

namespace mixsim {

inline constexpr std::string_view kGapLearnedModelFormat = "mixsim-gap-learned-model";
inline constexpr int kGapLearnedModelVersion = 2;  // 2: the idm sections of version 2 (population)

// How the correction was fitted (models/gap_learned/training.h).
struct CorrectionProvenance {
  int iterations = 0;             // rollout-and-refit rounds
  double speed_gain_per_s = 0.0;  // the selected k_v of the label
  double gap_gain_per_s2 = 0.0;   // the selected k_p of the label
  double ridge = 0.0;             // the selected ridge
  std::vector<double> speed_gain_grid, gap_gain_grid, ridge_grid;
  // Per grid point, row-major over (k_v, k_p, ridge); empty: no selection.
  std::vector<double> inner_loo_loss;
  double inner_loo_loss_zero = 0.0;  // the same folds without a correction
};

struct GapLearnedModel {
  HumanModel nominal;
  Correction correction;
  CorrectionProvenance training;
};

std::string GapLearnedModelToYaml(const GapLearnedModel& model);
// Strict as HumanModelFromYaml: errors are ConfigError "source:line:col: key.path: ...".
GapLearnedModel GapLearnedModelFromYaml(std::string_view yaml, const std::string& source);
GapLearnedModel ReadGapLearnedModel(const std::string& path);

}  // namespace mixsim
