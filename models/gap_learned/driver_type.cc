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

// For a controller's prediction (models/driver_factory.h): the OU part off and a sampled
// profile's config already holding the pooled parameters, as for idm; the correction's
// mean stays, it is part of the mean behaviour.
std::unique_ptr<const DriverModel> MakeMean(const DriverConfig& config, std::uint64_t seed) {
  const auto& c = static_cast<const GapLearnedDriverConfig&>(config);
  IdmDriverOptions o = c.nominal.options;
  o.sample = false;
  o.seed = seed;
  return std::make_unique<const GapLearnedDriver>(o, c.model->correction);
}

// The model's uncertainty about a human: the OU disturbance calibrated on the logs.
AccelDisturbance Disturbance(const DriverConfig& config) {
  const auto& c = static_cast<const GapLearnedDriverConfig&>(config);
  return AccelDisturbance{c.nominal.options.ou.theta_s, c.nominal.options.ou.sigma_mps2};
}

}  // namespace

DriverType GapLearnedDriverType() { return {"gap_learned", &Read, &Make, &MakeMean, &Disturbance}; }

}  // namespace mixsim
