#include "sim/kinematic_plant.h"

#include <algorithm>

#include "sim/collisions.h"

namespace mixsim {

double HvSpeedWithinLimits(const HvLimits& lim, double dt_s, double v_mps, double a_prev_mps2,
                           double v_wanted_mps) {
  if (lim.IsUnlimited()) return v_wanted_mps;  // the paper's eq. (10b), bit for bit
  const double a_wanted = (v_wanted_mps - v_mps) / dt_s;
  const double step = lim.jerk_max_mps3 * dt_s;
  // The previous realised acceleration is within [a_min, a_max] (or the milder one of a
  // stop), except after an impact (ResolveContacts): brought back into it, lo <= hi.
  const double a_prev = std::clamp(a_prev_mps2, lim.a_min_mps2, lim.a_max_mps2);
  const double lo = std::max(lim.a_min_mps2, a_prev - step);
  const double hi = std::min(lim.a_max_mps2, a_prev + step);
  const double a = std::clamp(a_wanted, lo, hi);
  // Unclipped, the driver's own speed: v + dt * a would round differently, and a world
  // whose limits never bind keeps its trajectory byte for byte.
  const double v_next = a == a_wanted ? v_wanted_mps : v_mps + dt_s * a;
  return std::max(v_next, 0.0);  // a braking car stops, it does not reverse
}

void KinematicPlant::Reset(SimState* s) {
  const int n = world_.NumAvs();
  s->step = 0;
  s->t_s = 0.0;
  s->av_p_m.resize(n);
  s->av_v_mps.resize(n);
  s->av_a_mps2.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    s->av_p_m[i] = world_.avs[i].p0_m;
    s->av_v_mps[i] = world_.avs[i].v0_mps;
  }
  s->hv_p_m = world_.hv.p0_m;
  s->hv_v_mps = world_.hv.v0_mps;
  s->hv_a_mps2 = 0.0;
  s->hv_v_hist_mps.fill(world_.hv.v0_mps);
  s->last_av_v_hist_mps.fill(world_.avs.back().v0_mps);
  s->telemetry.clear();
  s->pair_contact.clear();
  s->low_level = LowLevelState{};
}

void KinematicPlant::Advance(const Command& cmd, const DesiredMotion& hv, SimState* s,
                             Command* applied) {
  const double T = world_.dt_s;
  const VehicleLimits& lim = world_.limits;
  const int n = world_.NumAvs();
  applied->av_a_mps2.resize(n);
  const std::vector<double> av_v_before = s->av_v_mps;
  const double hv_v_before = s->hv_v_mps;
  for (int i = 0; i < n; ++i) {
    double a = std::clamp(cmd.av_a_mps2[i], lim.a_min_mps2, lim.a_max_mps2);
    applied->av_a_mps2[i] = a;  // the command; a car at rest cannot brake further
    double v_next = s->av_v_mps[i] + T * a;  // (9a)
    if (v_next < 0.0) {
      v_next = 0.0;
      a = -s->av_v_mps[i] / T;
    }
    s->av_p_m[i] += T * s->av_v_mps[i];  // (9b)
    s->av_v_mps[i] = v_next;
    s->av_a_mps2[i] = a;
  }
  const double hv_v_next = HvSpeedWithinLimits(world_.hv_limits, T, s->hv_v_mps, s->hv_a_mps2, hv.v_end_mps);
  s->hv_p_m += T * s->hv_v_mps;  // (10b)
  s->hv_a_mps2 = (hv_v_next - s->hv_v_mps) / T;
  s->hv_v_mps = hv_v_next;
  ResolveContacts(s, av_v_before, hv_v_before);
  PushHistory(&s->hv_v_hist_mps, s->hv_v_mps);
  PushHistory(&s->last_av_v_hist_mps, s->av_v_mps[n - 1]);
  s->step += 1;
  s->t_s = static_cast<double>(s->step) * T;
}

void KinematicPlant::ResolveContacts(SimState* s, const std::vector<double>& av_v_before,
                                     double hv_v_before) const {
  const double T = world_.dt_s;
  const int n = world_.NumAvs();
  for (int i = 0; i < n; ++i) {
    if (!(BumperGapM(world_, *s, i) < 0.0)) continue;
    const bool hv = i + 1 == n;
    double& p_rear = hv ? s->hv_p_m : s->av_p_m[i + 1];
    double& v_rear = hv ? s->hv_v_mps : s->av_v_mps[i + 1];
    double& v_front = s->av_v_mps[i];
    p_rear = s->av_p_m[i] - world_.avs[i].length_m;  // held at the front vehicle's rear
    if (!(v_rear > v_front)) continue;  // already parting: only the position is held
    const double m_front = world_.plant.av.mass_kg;
    const double m_rear = hv ? world_.plant.hv.mass_kg : world_.plant.av.mass_kg;
    const double v = (m_front * v_front + m_rear * v_rear) / (m_front + m_rear);
    v_front = v;
    v_rear = v;
    // The realised accelerations are those of the speeds after the impact.
    s->av_a_mps2[i] = (v_front - av_v_before[i]) / T;
    if (hv) {
      s->hv_a_mps2 = (v_rear - hv_v_before) / T;
    } else {
      s->av_a_mps2[i + 1] = (v_rear - av_v_before[i + 1]) / T;
    }
  }
}

}  // namespace mixsim
