// Driver specs and the factory table. A world names a driver by `type` and gives that
// type's own keys next to it (docs/worlds.md, hv.driver):
//   driver: {type: arx}                                    eq. (2), the paper's coefficients
//   driver: {type: arx, c: [...4], b: [...4]}              eq. (2), other coefficients
//   driver: {type: arx_gp, model: FILE, gp: exact, mode: mean}   eq. (10a) from a model file
//   driver: {type: idm, model: FILE, profile: pooled, mode: mean}  IDM fitted in closed loop
// Each type is one folder of models/ exposing a DriverType; adding a type is that
// folder plus one entry of the table in models/driver_factory.cc.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "common/params.h"
#include "models/driver_model.h"

namespace mixsim {

// A type's typed configuration; each type derives its own and reads only its keys.
class DriverConfig {
 public:
  virtual ~DriverConfig() = default;
};

struct DriverSpec {
  std::string type;                            // a name of the factory table
  std::shared_ptr<const DriverConfig> config;  // that type's config, read once, shared read-only
};

struct DriverType {
  std::string_view name;
  // Reads the type's keys (every key but `type`); the caller calls Finish(). Throws
  // ConfigError at the offending key.
  std::shared_ptr<const DriverConfig> (*read)(ParamReader* reader);
  // `seed`: the world's, for a driver with a random stream.
  std::unique_ptr<const DriverModel> (*make)(const DriverConfig& config, std::uint64_t seed);
  // Optional, for controllers that predict the human (controllers/mpc/hv_predictor.h):
  // the driver's mean behaviour (its random part off; for a sampled profile, the pooled
  // one, since a controller cannot know which human it follows), and that random part.
  // Null: `make` is already deterministic, and there is no disturbance.
  std::unique_ptr<const DriverModel> (*make_mean)(const DriverConfig& config, std::uint64_t seed) = nullptr;
  AccelDisturbance (*disturbance)(const DriverConfig& config) = nullptr;
};

// The table, in the order docs/worlds.md lists the types.
std::span<const DriverType> DriverTypes();

// Reads `params` (the world's hv.driver map) strictly: `type` is required and one of
// the table's names; the old `model:` key without `type` is rejected with a message
// saying what to write instead.
DriverSpec ReadDriverSpec(const Params& params);
// The driver of a world without hv.driver: `arx` with the paper's coefficients.
DriverSpec DefaultDriverSpec();

std::unique_ptr<const DriverModel> MakeDriver(const DriverSpec& spec, std::uint64_t seed);
// The type's make_mean and disturbance, or make and no disturbance.
std::unique_ptr<const DriverModel> MakeMeanDriver(const DriverSpec& spec, std::uint64_t seed);
AccelDisturbance DriverDisturbance(const DriverSpec& spec);

}  // namespace mixsim
