#include "controllers/mpc/feasibility.h"

#include <algorithm>
#include <cstdio>

namespace mixsim {
namespace {

// Below Ipopt's tolerance a constraint counts as met; only clearly infeasible
// problems skip the solve.
constexpr double kMargin = 1e-6;

}  // namespace

bool CertainlyInfeasible(const ControllerContext& ctx, const MpcConfig& cfg, const Observation& obs,
                         std::string* why) {
  const VehicleLimits& lim = ctx.limits;
  const double T = ctx.dt_s;
  char buf[160];
  for (int n = 0; n < ctx.num_avs; ++n) {  // (17h) at i = 1
    const double v = obs.av_v_mps[n];
    if (v + T * lim.a_max_mps2 < lim.v_min_mps - kMargin || v + T * lim.a_min_mps2 > lim.v_max_mps + kMargin) {
      std::snprintf(buf, sizeof buf, "speed limits (17h) unreachable for AV %d at %.3f m/s", n + 1, v);
      *why = buf;
      return true;
    }
  }
  for (int n = 1; n < ctx.num_avs; ++n) {  // (17f) per pair
    double vf = obs.av_v_mps[n - 1], vr = obs.av_v_mps[n];
    double gap = obs.av_p_m[n - 1] - obs.av_p_m[n];
    for (int i = 1; i <= cfg.horizon_steps; ++i) {
      gap += T * (vf - vr);  // (9b)
      vf = std::min(lim.v_max_mps, vf + T * lim.a_max_mps2);
      vr = std::max(lim.v_min_mps, vr + T * lim.a_min_mps2);
      if (i >= cfg.gap_from_step && gap < ctx.delta_m - kMargin) {
        std::snprintf(buf, sizeof buf, "AV-AV gap (17f) between AV %d and AV %d is at most %.3f m at step %d",
                      n, n + 1, gap, i);
        *why = buf;
        return true;
      }
    }
  }
  return false;
}

}  // namespace mixsim
