// The `gap_learned` entry of the driver factory table (models/driver_factory.h).
#pragma once

#include <memory>

#include "models/driver_factory.h"
#include "models/gap_learned/model_file.h"
#include "models/idm/driver_type.h"

namespace mixsim {

// World keys (docs/worlds.md, hv.driver): a model file written by
// `mixsim train --type gap_learned`, with the idm model-file keys:
//   {type: gap_learned, model: FILE, profile: pooled|<driver initials>|sample, mode: mean|sample,
//    vehicle_a_min_mps2, vehicle_a_max_mps2}
struct GapLearnedDriverConfig final : DriverConfig {
  std::shared_ptr<const GapLearnedModel> model;  // loaded once, shared read-only
  IdmDriverConfig nominal;                       // its profile, mode and limits (model: model->nominal)
};

DriverType GapLearnedDriverType();

}  // namespace mixsim
