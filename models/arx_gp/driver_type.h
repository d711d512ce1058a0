// The `arx_gp` entry of the driver factory table (models/driver_factory.h).
#pragma once

#include <memory>
#include <string>

#include "models/arx_gp/arx_gp_driver.h"
#include "models/arx_gp/arx_gp_model.h"
#include "models/driver_factory.h"

namespace mixsim {

// World keys: model (a mixsim-hv-model file, required; relative to the world file),
// gp (exact | fitc | none, default exact), mode (mean | sample, default mean). The
// model file holds its own ARX coefficients. Sample mode draws from the world's seed.
struct ArxGpDriverConfig final : DriverConfig {
  std::string model_path;
  std::shared_ptr<const HvModel> model;  // loaded once, shared read-only
  GpKind gp = GpKind::kExact;
  GpDriverMode mode = GpDriverMode::kMean;
};

DriverType ArxGpDriverType();

}  // namespace mixsim
