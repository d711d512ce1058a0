#include "models/idm/idm_driver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "models/gp_train.h"

namespace mixsim {
namespace {

constexpr double kMinGapM = 0.1;         // the IDM's interaction term is finite at contact
constexpr double kStartedMps = 0.1;      // the leader "moves" above this speed
constexpr int kInitialRingSamples = 64;  // 6.4 s at dt = 0.1 s; grows when a finer dt needs more

int Capacity(const std::vector<double>& m) { return (static_cast<int>(m.size()) - IdmDriver::kRing) / 3; }

// The i-th oldest sample's first slot.
std::size_t Slot(const std::vector<double>& m, int i) {
  const int c = Capacity(m);
  return static_cast<std::size_t>(IdmDriver::kRing + 3 * ((static_cast<int>(m[IdmDriver::kHead]) + i) % c));
}

void Push(std::vector<double>* m, double t, double gap, double lead_v) {
  int count = static_cast<int>((*m)[IdmDriver::kCount]);
  if (count == Capacity(*m)) {  // linearise into a ring twice the size
    std::vector<double> grown(IdmDriver::kRing + 6 * static_cast<std::size_t>(std::max(count, 1)), 0.0);
    std::copy(m->begin(), m->begin() + IdmDriver::kRing, grown.begin());
    for (int i = 0; i < count; ++i) std::copy_n(m->begin() + static_cast<long>(Slot(*m, i)), 3, grown.begin() + IdmDriver::kRing + 3 * i);
    grown[IdmDriver::kHead] = 0.0;
    *m = std::move(grown);
  }
  const std::size_t at = Slot(*m, count);
  (*m)[at] = t;
  (*m)[at + 1] = gap;
  (*m)[at + 2] = lead_v;
  (*m)[IdmDriver::kCount] = count + 1;
}

}  // namespace

double IdmAcceleration(const IdmParams& p, double gap_m, double v_mps, double lead_v_mps) {
  const double s = std::max(gap_m, kMinGapM);
  const double s_star =
      p.s0_m + std::max(0.0, v_mps * p.time_gap_s +
                                 v_mps * (v_mps - lead_v_mps) / (2.0 * std::sqrt(p.a_max_mps2 * p.b_comf_mps2)));
  const double r = std::max(v_mps, 0.0) / p.v0_mps;
  const double r2 = r * r;
  const double q = s_star / s;
  return p.a_max_mps2 * (1.0 - r2 * r2 - q * q);
}

AccelJet IdmAccelerationJet(const IdmParams& p, double gap_m, double v_mps, double lead_v_mps) {
  AccelJet j;
  const bool gap_floor = !(gap_m > kMinGapM);
  const double s = gap_floor ? kMinGapM : gap_m;
  const double root_ab2 = 2.0 * std::sqrt(p.a_max_mps2 * p.b_comf_mps2);
  const double z = v_mps * p.time_gap_s + v_mps * (v_mps - lead_v_mps) / root_ab2;
  const bool dynamic = z > 0.0;
  const double s_star = p.s0_m + (dynamic ? z : 0.0);
  const double ds_star_dv = dynamic ? p.time_gap_s + (2.0 * v_mps - lead_v_mps) / root_ab2 : 0.0;
  const double ds_star_dl = dynamic ? -v_mps / root_ab2 : 0.0;
  const double r = std::max(v_mps, 0.0) / p.v0_mps;
  const double dr_dv = v_mps > 0.0 ? 1.0 / p.v0_mps : 0.0;
  const double r2 = r * r;
  const double q = s_star / s;
  j.a_mps2 = p.a_max_mps2 * (1.0 - r2 * r2 - q * q);
  j.d_gap = gap_floor ? 0.0 : 2.0 * p.a_max_mps2 * q * q / s;
  j.d_v = -p.a_max_mps2 * (4.0 * r2 * r * dr_dv + 2.0 * q * ds_star_dv / s);
  j.d_lead_v = -2.0 * p.a_max_mps2 * q * ds_star_dl / s;
  return j;
}

AccelJet AccelerationCorrection::MeanJet(double gap_m, double v_mps, double lead_v_mps) const {
  constexpr double kH = 1e-4;  // m and m/s: far above rounding, far below the features' widths
  AccelJet j;
  j.a_mps2 = MeanMps2(gap_m, v_mps, lead_v_mps);
  j.d_gap = (MeanMps2(gap_m + kH, v_mps, lead_v_mps) - MeanMps2(gap_m - kH, v_mps, lead_v_mps)) / (2 * kH);
  j.d_v = (MeanMps2(gap_m, v_mps + kH, lead_v_mps) - MeanMps2(gap_m, v_mps - kH, lead_v_mps)) / (2 * kH);
  j.d_lead_v = (MeanMps2(gap_m, v_mps, lead_v_mps + kH) - MeanMps2(gap_m, v_mps, lead_v_mps - kH)) / (2 * kH);
  return j;
}

IdmDriver::IdmDriver(const IdmDriverOptions& options) : options_(options) {
  const IdmParams& p = options_.params;
  if (!(p.v0_mps > 0 && p.time_gap_s >= 0 && p.s0_m >= 0 && p.a_max_mps2 > 0 && p.b_comf_mps2 > 0 &&
        p.reaction_s >= 0 && p.lag_s > 0 && p.departure_s >= 0)) {
    throw std::invalid_argument("IdmDriver: parameters out of range");
  }
  if (!(options_.limits.a_min_mps2 < 0 && options_.limits.a_max_mps2 > 0)) {
    throw std::invalid_argument("IdmDriver: expected a_min < 0 < a_max");
  }
  if (options_.sample && !(options_.ou.theta_s > 0 && options_.ou.sigma_mps2 >= 0)) {
    throw std::invalid_argument("IdmDriver: expected theta > 0 and sigma >= 0");
  }
}

void IdmDriver::Reset(const DriverInput& at_start, DriverState* s) const {
  std::vector<double>& m = s->memory;
  m.assign(kRing + 3 * static_cast<std::size_t>(kInitialRingSamples), 0.0);
  m[kLeaderStart] = at_start.front_v_mps > kStartedMps ? 0.0 : std::numeric_limits<double>::quiet_NaN();
  m[kPrevLeadV] = at_start.front_v_mps;
  s->rng.seed(options_.seed);
}

DesiredMotion IdmDriver::Step(const DriverInput& in, DriverState* s) const { return StepCorrected(in, s, nullptr); }

DesiredMotion IdmDriver::StepCorrected(const DriverInput& in, DriverState* s,
                                       const AccelerationCorrection* correction) const {
  std::vector<double>& m = s->memory;
  const IdmParams& p = options_.params;
  const double t = m[kTime];
  const double dt = in.dt_s;
  if (in.front_v_mps > kStartedMps && !(m[kPrevLeadV] > kStartedMps)) m[kLeaderStart] = t;
  m[kPrevLeadV] = in.front_v_mps;
  Push(&m, t, in.gap_m, in.front_v_mps);

  // What the driver perceives of the car ahead: the state reaction_s ago.
  const double tq = t - p.reaction_s;
  const int count = static_cast<int>(m[kCount]);
  int j = -1;  // the newest sample at or before tq
  while (j + 1 < count && m[Slot(m, j + 1)] <= tq) ++j;
  double gap = 0.0, lead_v = 0.0;
  if (j < 0 || j == count - 1) {
    const std::size_t at = Slot(m, j < 0 ? 0 : j);
    gap = m[at + 1];
    lead_v = m[at + 2];
  } else {
    const std::size_t a = Slot(m, j), b = Slot(m, j + 1);
    const double w = (tq - m[a]) / (m[b] - m[a]);
    gap = m[a + 1] + w * (m[b + 1] - m[a + 1]);
    lead_v = m[a + 2] + w * (m[b + 2] - m[a + 2]);
  }
  if (j > 0) {  // older samples are never needed again: time only moves forward
    m[kHead] = static_cast<double>((static_cast<int>(m[kHead]) + j) % Capacity(m));
    m[kCount] = count - j;
  }

  double a_cmd = IdmAcceleration(p, gap, in.v_mps, lead_v);
  if (correction != nullptr) a_cmd += correction->MeanMps2(gap, in.v_mps, lead_v);
  if (options_.sample) {
    const double e = std::exp(-dt / options_.ou.theta_s);
    m[kOu] = m[kOu] * e + std::sqrt(1.0 - e * e) * StandardNormal(&s->rng);
    a_cmd += options_.ou.sigma_mps2 * m[kOu];
  }
  if (in.v_mps <= 0.0 && (std::isnan(m[kLeaderStart]) || t < m[kLeaderStart] + p.departure_s)) {
    a_cmd = 0.0;  // departure reaction: still waiting to go
    m[kLag] = 0.0;
  }
  if (!std::isfinite(a_cmd)) a_cmd = options_.limits.a_min_mps2;
  const double a_act = m[kLag] + (a_cmd - m[kLag]) * std::min(1.0, dt / p.lag_s);
  double a = std::clamp(a_act, options_.limits.a_min_mps2, options_.limits.a_max_mps2);
  double v_end = in.v_mps + a * dt;
  if (v_end < 0.0) {  // a car stops; it does not reverse
    v_end = 0.0;
    a = -in.v_mps / dt;
  }
  m[kLag] = a;
  m[kTime] = t + dt;
  return DesiredMotion{in.v_mps, v_end, a};
}

}  // namespace mixsim
