#include "models/arx_gp/driver_type.h"

#include "models/arx_gp/model_file.h"

namespace mixsim {
namespace {

std::shared_ptr<const DriverConfig> Read(ParamReader* r) {
  auto config = std::make_shared<ArxGpDriverConfig>();
  r->Require("model", "the path of a model file written by mixsim train");
  config->model_path = r->Path("model", "");
  config->gp = *ParseGpKind(r->Choice("gp", "exact", {"exact", "fitc", "none"}));
  config->mode = *ParseGpDriverMode(r->Choice("mode", "mean", {"mean", "sample"}));
  config->model = std::make_shared<const HvModel>(ReadHvModel(config->model_path));
  return config;
}

std::unique_ptr<const DriverModel> Make(const DriverConfig& config, std::uint64_t seed) {
  const auto& c = static_cast<const ArxGpDriverConfig&>(config);
  GpDriverOptions o;
  o.gp = c.gp;
  o.mode = c.mode;
  o.seed = seed;
  return std::make_unique<const ArxGpDriver>(c.model, o);
}


}  // namespace

DriverType ArxGpDriverType() { return {"arx_gp", &Read, &Make}; }

}  // namespace mixsim
