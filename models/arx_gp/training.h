// `mixsim train`: the ARX+GP model of Sec. IV-B from human-in-the-loop runs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "models/arx_gp/arx_gp_model.h"
#include "models/gp_train.h"
#include "models/hitl_data.h"

namespace mixsim {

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

}  // namespace mixsim
