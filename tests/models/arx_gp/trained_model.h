// A small ARX+GP model for the tests of models/arx_gp/, trained once per test binary.
#pragma once

#include <memory>
#include <string>

#include "models/arx_gp/training.h"

namespace mixsim {

// A model trained quickly on one bundled run (every 25th pair, one restart).
inline std::shared_ptr<const HvModel> TrainedModel() {
  static const std::shared_ptr<const HvModel> model = [] {
    const HitlRun run =
        LoadHitlRun(std::string(MIXSIM_SOURCE_DIR) + "/data/hitl/scenario2_driverRZ.csv");
    HvTrainOptions o;
    o.residuals.subsample = 25;
    o.exact.restarts = 1;
    o.fitc.inducing_points = 10;
    o.seed = 4;
    return std::make_shared<const HvModel>(TrainHvModel({run}, o));
  }();
  return model;
}

}  // namespace mixsim
