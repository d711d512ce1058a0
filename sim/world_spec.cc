#include "sim/world_spec.h"

#include <cmath>

namespace mixsim {

std::int64_t WorldSpec::Steps() const { return std::llround(duration_s / dt_s); }

ControllerContext WorldSpec::MakeControllerContext() const {
  ControllerContext ctx;
  ctx.num_avs = NumAvs();
  ctx.dt_s = dt_s;
  ctx.delta_m = delta_m;
  ctx.limits = limits;
  ctx.seed = seed;
  return ctx;
}

}  // namespace mixsim
