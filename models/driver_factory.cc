#include "models/driver_factory.h"

#include <array>
#include <stdexcept>
#include <vector>

#include "models/arx/driver_type.h"
#include "models/arx_gp/driver_type.h"
#include "models/gap_learned/driver_type.h"
#include "models/idm/driver_type.h"

namespace mixsim {
namespace {

// The factory table: one entry per folder of models/ that holds a driver type.
const std::array<DriverType, 4> kTypes = {ArxDriverType(), ArxGpDriverType(), IdmDriverType(),
                                          GapLearnedDriverType()};

const DriverType* Find(std::string_view name) {
  for (const DriverType& t : kTypes) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

}  // namespace

std::span<const DriverType> DriverTypes() { return kTypes; }

DriverSpec ReadDriverSpec(const Params& params) {
  ParamReader r(params);
  std::vector<std::string> names;
  for (const DriverType& t : kTypes) names.emplace_back(t.name);
  if (!r.Has("type") && r.Has("model")) {
    // The syntax before the factory table: {model: arx} or {model: <file>}.
    r.Fail("model",
           "a driver is chosen by 'type' now; write {type: arx} for eq. (2) or {type: arx_gp, "
           "model: <file>} for a learned model (docs/worlds.md)");
  }
  r.Require("type", "the driver type (arx, arx_gp, idm or gap_learned)");
  DriverSpec spec;
  spec.type = r.Choice("type", "", names);
  spec.config = Find(spec.type)->read(&r);
  r.Finish();
  return spec;
}

DriverSpec DefaultDriverSpec() {
  Params none;
  none.key_path = "hv.driver";
  ParamReader r(none);
  return DriverSpec{"arx", Find("arx")->read(&r)};
}

namespace {

const DriverType& Checked(const DriverSpec& spec) {
  const DriverType* t = Find(spec.type);
  if (t == nullptr || !spec.config) {
    throw std::invalid_argument("MakeDriver: no driver type '" + spec.type + "' with a config");
  }
  return *t;
}

}  // namespace

std::unique_ptr<const DriverModel> MakeDriver(const DriverSpec& spec, std::uint64_t seed) {
  return Checked(spec).make(*spec.config, seed);
}

std::shared_ptr<const IdmHuman> DriverAsIdmHuman(const DriverSpec& spec, std::uint64_t seed) {
  const DriverType& t = Checked(spec);
  return t.idm_human ? t.idm_human(*spec.config, seed) : nullptr;
}

}  // namespace mixsim
