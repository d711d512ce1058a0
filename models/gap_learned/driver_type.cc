#include "models/gap_learned/driver_type.h"

#include "models/gap_learned/gap_learned_driver.h"

namespace mixsim {
namespace {

std::shared_ptr<const DriverConfig> Read(ParamReader* r) {
  auto c = std::make_shared<GapLearnedDriverConfig>();
  r->Require("model", "a gap_learned model file (mixsim train --type gap_learned)");
  c->nominal.model_path = r->Path("model", "");
  c->model = std::make_shared<const GapLearnedModel>(ReadGapLearnedModel(c->nominal.model_path));
  ReadIdmModelKeys(r, std::shared_ptr<const HumanModel>(c->model, &c->model->nominal), &c->nominal);
  return c;
}

std::unique_ptr<const DriverModel> Make(const DriverConfig& config, std::uint64_t seed) {
  const auto& c = static_cast<const GapLearnedDriverConfig&>(config);
  return std::make_unique<const GapLearnedDriver>(IdmOptionsFor(c.nominal, seed), c.model->correction);
}

// The drawn profile with the model's correction, sharing the loaded model.
std::shared_ptr<const IdmHuman> AsIdmHuman(const DriverConfig& config, std::uint64_t seed) {
  const auto& c = static_cast<const GapLearnedDriverConfig&>(config);
  return IdmHumanOf(IdmOptionsFor(c.nominal, seed),
                    std::shared_ptr<const AccelerationCorrection>(c.model, &c.model->correction));
}

}  // namespace

DriverType GapLearnedDriverType() { return {"gap_learned", &Read, &Make, &AsIdmHuman}; }

}  // namespace mixsim
