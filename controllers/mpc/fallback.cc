#include "controllers/mpc/fallback.h"

#include <algorithm>
#include <cmath>

#include "controllers/mpc/qp.h"

namespace mixsim {
namespace {

// Gains of the acc plugin's constant-time-gap law: tested there, and gentle.
constexpr double kRefGain = 0.5;    // 1/s
constexpr double kGapGain = 0.25;   // 1/s^2
constexpr double kSpeedGain = 0.8;  // 1/s
// The HV counts as close behind within this headway (Delta plus about one second of
// the human's travel, a typical human time gap).
constexpr double kHvCloseHeadway_s = 1.0;

// Acceleration limits, narrowed so that the next speed stays within [v_min, v_max];
// when the speed is already outside them, the acceleration limits win.
double ClampToLimits(const VehicleLimits& lim, double dt_s, double v, double a) {
  double lo = std::max(lim.a_min_mps2, (lim.v_min_mps - v) / dt_s);
  double hi = std::min(lim.a_max_mps2, (lim.v_max_mps - v) / dt_s);
  if (lo > hi) {
    lo = lim.a_min_mps2;
    hi = lim.a_max_mps2;
  }
  return std::clamp(a, lo, hi);
}

}  // namespace

bool PlanStillFeasible(const ControllerContext& ctx, const MpcConfig& cfg, const Observation& obs,
                       const std::vector<double>& acc, int horizon, int offset, double tol) {
  const int na = ctx.num_avs;
  const int steps = horizon - offset;
  if (steps <= 0 || static_cast<int>(acc.size()) != na * horizon) return false;
  std::vector<double> v = obs.av_v_mps, p = obs.av_p_m;
  const VehicleLimits& lim = ctx.limits;
  for (int i = 1; i <= steps; ++i) {
    for (int av = 0; av < na; ++av) {  // (9)
      p[av] += ctx.dt_s * v[av];
      v[av] += ctx.dt_s * acc[av * horizon + offset + i - 1];
      if (v[av] < lim.v_min_mps - tol || v[av] > lim.v_max_mps + tol) return false;
    }
    if (i < cfg.gap_from_step) continue;
    for (int av = 1; av < na; ++av) {  // (17f)
      if (p[av - 1] - p[av] < ctx.delta_m - tol) return false;
    }
  }
  return true;
}

std::vector<double> GapKeepingCommand(const ControllerContext& ctx, const MpcConfig& cfg,
                                      const Observation& obs) {
  const int na = ctx.num_avs;
  const VehicleLimits& lim = ctx.limits;
  const std::vector<double>& v = obs.av_v_mps;
  std::vector<double> a(na, 0.0), lo(na), hi(na);
  for (int n = 0; n < na; ++n) {
    lo[n] = ClampToLimits(lim, ctx.dt_s, v[n], -kQpInf);
    hi[n] = ClampToLimits(lim, ctx.dt_s, v[n], kQpInf);
  }
  const double hv_gap = obs.av_p_m[na - 1] - obs.hv_p_m;
  const bool hv_close = hv_gap < ctx.delta_m + kHvCloseHeadway_s * std::max(0.0, obs.hv_v_mps);

  const double v_ref = obs.v_ref_mps.empty() ? v[0] : obs.v_ref_mps[0];
  a[0] = kRefGain * (v_ref - v[0]);
  if (hv_close) a[0] = std::max(a[0], -cfg.fallback_brake_mps2);
  for (int n = 1; n < na; ++n) {
    const double gap = obs.av_p_m[n - 1] - obs.av_p_m[n];
    const double desired = ctx.delta_m + cfg.fallback_time_gap_s * v[n];
    a[n] = kGapGain * (gap - desired) + kSpeedGain * (v[n - 1] - v[n]);
  }
  for (int n = 0; n < na; ++n) a[n] = std::clamp(a[n], lo[n], hi[n]);

  // Keep the AV-AV gaps >= Delta: an AV closing on the one in front at speed c with
  // d = gap - Delta left stops closing in time if it brakes c^2 / (2 d) harder than
  // the one in front. The follower brakes first; when its limit is not enough the
  // one in front speeds up, which can in turn close its own gap, hence the sweeps.
  for (int sweep = 0; sweep < na; ++sweep) {
    bool changed = false;
    for (int n = na - 1; n >= 1; --n) {
      const double closing = v[n] - v[n - 1];
      if (closing <= 0.0) continue;
      const double room = std::max(obs.av_p_m[n - 1] - obs.av_p_m[n] - ctx.delta_m, 1e-3);
      const double need = closing * closing / (2.0 * room);
      if (a[n - 1] - a[n] >= need - 1e-12) continue;
      a[n] = std::max(lo[n], a[n - 1] - need);
      if (a[n - 1] - a[n] < need) a[n - 1] = std::min(hi[n - 1], a[n] + need);
      changed = true;
    }
    if (!changed) break;
  }
  return a;
}

}  // namespace mixsim
