#include "sim/world_spec.h"

#include <cmath>
#include <limits>

namespace mixsim {

HvLimits HvLimits::Unlimited() {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  return HvLimits{-kInf, kInf, kInf};
}

bool HvLimits::IsUnlimited() const {
  return std::isinf(a_min_mps2) && std::isinf(a_max_mps2) && std::isinf(jerk_max_mps3);
}

std::int64_t WorldSpec::Steps() const { return std::llround(duration_s / dt_s); }

WorldSpec WorldSpec::WithController(const std::string& name) const {
  WorldSpec w = *this;
  w.controller.name = name;
  const auto it = controller.extra_params.find(name);
  if (controller.no_inherit.count(name)) w.controller.params.entries.clear();
  if (it != controller.extra_params.end()) {
    for (const ParamEntry& e : it->second.entries) {
      bool replaced = false;
      for (ParamEntry& mine : w.controller.params.entries) {
        if (mine.key == e.key) {
          mine = e;
          replaced = true;
        }
      }
      if (!replaced) w.controller.params.entries.push_back(e);
    }
  }
  return w;
}

ControllerContext WorldSpec::MakeControllerContext() const {
  ControllerContext ctx;
  ctx.num_avs = NumAvs();
  ctx.dt_s = dt_s;
  ctx.delta_m = delta_m;
  ctx.limits = limits;
  for (const VehicleSpec& av : avs) ctx.av_length_m.push_back(av.length_m);
  ctx.hv_sensor.gap_std_m = sensing.gap_std_m;
  ctx.hv_sensor.speed_std_mps = sensing.speed_std_mps;
  ctx.seed = seed;
  if (OracleRequested()) ctx.oracle_hv = DriverAsIdmHuman(driver, seed);
  return ctx;
}

std::string ControllerLabel(const WorldSpec& world) {
  return world.controller.name + (world.OracleRequested() ? " [oracle]" : "");
}

bool WorldSpec::OracleRequested() const {
  for (const ParamEntry& e : controller.params.entries) {
    if (e.key == "hv_prediction" && e.kind == ParamKind::kScalar && e.values.size() == 1 && e.values[0] == "oracle") {
      return true;
    }
  }
  return false;
}

}  // namespace mixsim
