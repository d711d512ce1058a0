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
                       const std::vector<double>& accel_mps2, int horizon, int offset, double tol) {
  const int na = ctx.num_avs;
  const int steps = horizon - offset;
  if (steps <= 0 || static_cast<int>(accel_mps2.size()) != na * horizon) return false;
  std::vector<double> v = obs.av_v_mps, p = obs.av_p_m;
  const VehicleLimits& lim = ctx.limits;
  for (int i = 1; i <= steps; ++i) {
    for (int av = 0; av < na; ++av) {  // (9)
      p[av] += ctx.dt_s * v[av];
      v[av] += ctx.dt_s * accel_mps2[av * horizon + offset + i - 1];
      if (v[av] < lim.v_min_mps - tol || v[av] > lim.v_max_mps + tol) return false;
    }
    // The leader's limit, or full braking towards it when the plant left it above.
    if (static_cast<int>(obs.v_limit_mps.size()) >= i &&
        v[0] > std::max(obs.v_limit_mps[i - 1], obs.av_v_mps[0] + ctx.dt_s * lim.a_min_mps2 * i) + tol) {
      return false;
    }
    if (i < cfg.gap_from_step) continue;
    for (int av = 1; av < na; ++av) {  // (17f)
      if (p[av - 1] - p[av] < ctx.delta_m - tol) return false;
    }
  }
  return true;
}

std::vector<double> ShiftedPlanThenBraking(const ControllerContext& ctx, const Observation& obs,
                                           const std::vector<double>& accel_mps2, int horizon, int offset) {
  const int na = ctx.num_avs;
  const VehicleLimits& lim = ctx.limits;
  std::vector<double> out(static_cast<size_t>(na) * horizon, 0.0);
  for (int av = 0; av < na; ++av) {
    double v = obs.av_v_mps[av];
    for (int i = 0; i < horizon; ++i) {
      const int m = offset + i;
      double a = m < horizon ? accel_mps2[av * horizon + m] : std::max(lim.a_min_mps2, (lim.v_min_mps - v) / ctx.dt_s);
      if (m >= horizon) a = std::min(a, 0.0);
      out[av * horizon + i] = a;
      v += ctx.dt_s * a;
    }
  }
  return out;
}

std::vector<double> GapKeepingCommand(const ControllerContext& ctx, const MpcConfig& cfg,
                                      const Observation& obs) {
  const int na = ctx.num_avs, last = na - 1;
  const std::vector<double>& v = obs.av_v_mps;
  const std::vector<double>& p = obs.av_p_m;
  std::vector<double> a(na), lo(na), hi(na), floor(na);
  for (int n = 0; n < na; ++n) {
    lo[n] = ClampToLimits(ctx.limits, ctx.dt_s, v[n], -kQpInf);
    hi[n] = ClampToLimits(ctx.limits, ctx.dt_s, v[n], kQpInf);
    floor[n] = lo[n];
  }
  // How much harder than the vehicle in front a vehicle must brake. Closing at c
  // with d = gap - Delta left, c^2 / (2 d) stops the closing in time; d is taken
  // as at least one step of closing, so that inside Delta the demand stays finite
  // (c / 2T) instead of jumping to full braking for a tiny c. Inside Delta a
  // proportional term opens the gap again.
  auto needed = [&ctx](double closing, double gap) {
    const double short_m = std::max(0.0, ctx.delta_m - gap);
    double need = short_m > 0.0 ? kGapGain * short_m : -kQpInf;
    if (closing > 0.0) {
      const double room = std::max(gap - ctx.delta_m, closing * ctx.dt_s);
      need = std::max(need, 0.0) + closing * closing / (2.0 * room);
    }
    return need;
  };

  // Nominal: the leader tracks the reference, softly with the HV close behind;
  // followers copy the acceleration in front (the platoon shares its commands) and
  // correct towards a constant time gap.
  const double hv_gap = p[last] - obs.hv_p_m;
  const bool hv_close = hv_gap < ctx.delta_m + kHvCloseHeadway_s * std::max(0.0, obs.hv_v_mps);
  const double v_ref = obs.v_ref_mps.empty() ? v[0] : obs.v_ref_mps[0];
  if (!obs.v_limit_mps.empty()) {  // the leader's hard limit (an emergency) comes first
    hi[0] = std::max(lo[0], std::min(hi[0], (obs.v_limit_mps[0] - v[0]) / ctx.dt_s));
  }
  a[0] = kRefGain * (v_ref - v[0]);
  if (hv_close) a[0] = std::max(a[0], -cfg.fallback_brake_mps2);
  a[0] = std::clamp(a[0], lo[0], hi[0]);
  for (int n = 1; n < na; ++n) {
    const double desired = ctx.delta_m + cfg.fallback_time_gap_s * v[n];
    a[n] = a[n - 1] + kGapGain * (p[n - 1] - p[n] - desired) + kSpeedGain * (v[n - 1] - v[n]);
    a[n] = std::clamp(a[n], lo[n], hi[n]);
  }
  // A closing HV (assumed to hold its speed) sets a floor under the last AV.
  const double push = needed(obs.hv_v_mps - v[last], hv_gap);
  if (push > floor[last]) {
    floor[last] = std::min(hi[last], push);
    a[last] = std::max(a[last], floor[last]);
  }
  // AV-AV gaps: a follower above its floor brakes; a follower on its floor makes
  // the one in front speed up (and puts that one on a floor in turn); what still
  // remains makes the follower brake anyway, because (17f) is the hard constraint.
  for (int n = 1; n < na; ++n) {
    const double need = needed(v[n] - v[n - 1], p[n - 1] - p[n]);
    if (a[n - 1] - a[n] < need) a[n] = std::max(floor[n], a[n - 1] - need);
  }
  for (int n = last; n >= 1; --n) {
    const double need = needed(v[n] - v[n - 1], p[n - 1] - p[n]);
    if (a[n - 1] - a[n] < need) {
      a[n - 1] = std::min(hi[n - 1], a[n] + need);
      floor[n - 1] = std::max(floor[n - 1], a[n - 1]);
    }
  }
  for (int n = 1; n < na; ++n) {
    const double need = needed(v[n] - v[n - 1], p[n - 1] - p[n]);
    if (a[n - 1] - a[n] < need) a[n] = std::max(lo[n], a[n - 1] - need);
  }
  return a;
}

}  // namespace mixsim
