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
#include "models/idm/idm_driver.h"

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
  // Optional, for the oracle diagnostic of a controller (hv_prediction: oracle,
  // controllers/README.md): the human this config drives with `seed`, as an IDM-family
  // predictor models it: its drawn profile (not its random stream). Null: the type is not
  // of the IDM family, and no controller can be its oracle.
  std::shared_ptr<const IdmHuman> (*idm_human)(const DriverConfig& config, std::uint64_t seed) = nullptr;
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
// The type's idm_human, or null.
std::shared_ptr<const IdmHuman> DriverAsIdmHuman(const DriverSpec& spec, std::uint64_t seed);

}  // namespace mixsim
