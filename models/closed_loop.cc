#include "models/closed_loop.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mixsim {

ClosedLoopTrajectory RolloutOnRun(const DriverModel& driver, const HitlRun& run,
                                  const ClosedLoopOptions& o) {
  const std::size_t n = run.rows.size();
  if (n < 2) throw std::invalid_argument("RolloutOnRun: a run needs at least two rows");
  ClosedLoopTrajectory tr;
  tr.v_mps.assign(n, 0.0);
  tr.p_m.assign(n, 0.0);
  tr.a_mps2.assign(n, 0.0);
  tr.v_mps[0] = run.rows[0].hv_v_mps;
  tr.p_m[0] = run.rows[0].hv_p_m;
  auto input = [&](std::size_t k) {
    const HitlRow& r = run.rows[k];
    DriverInput in;
    in.v_mps = tr.v_mps[k];
    in.front_v_mps = r.av2_v_mps;
    in.front_a_mps2 = k == 0 ? 0.0 : std::clamp(r.av2_a_mps2, o.lead_a_min_mps2, o.lead_a_max_mps2);
    in.gap_m = r.av2_p_m - tr.p_m[k] - o.car_length_m;
    in.dt_s = k + 1 < n ? run.rows[k + 1].t_s - r.t_s : 0.1;
    return in;
  };
  DriverState state;
  driver.Reset(input(0), &state);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const DriverInput in = input(k);
    const DesiredMotion d = driver.Step(in, &state);
    tr.v_mps[k + 1] = d.v_end_mps;
    tr.a_mps2[k] = (d.v_end_mps - tr.v_mps[k]) / in.dt_s;
    tr.p_m[k + 1] = tr.p_m[k] + tr.v_mps[k + 1] * in.dt_s;
  }
  tr.a_mps2[n - 1] = tr.a_mps2[n - 2];
  return tr;
}

double ClosedLoopScores::SpeedRmse() const { return n ? std::sqrt(sum_sq_speed / static_cast<double>(n)) : 0.0; }
double ClosedLoopScores::GapRmse() const { return n ? std::sqrt(sum_sq_gap / static_cast<double>(n)) : 0.0; }
double ClosedLoopScores::Coverage() const {
  return has_coverage && coverage_n > 0 ? static_cast<double>(coverage_inside) / static_cast<double>(coverage_n)
                                        : std::nan("");
}

void ClosedLoopScores::Add(const ClosedLoopScores& o) {
  n += o.n;
  sum_sq_speed += o.sum_sq_speed;
  sum_sq_gap += o.sum_sq_gap;
  min_gap_m = std::min(min_gap_m, o.min_gap_m);
  false_collisions += o.false_collisions;
  max_abs_accel_mps2 = std::max(max_abs_accel_mps2, o.max_abs_accel_mps2);
  has_coverage = has_coverage || o.has_coverage;
  coverage_n += o.coverage_n;
  coverage_inside += o.coverage_inside;
  band_half_width_sum_mps += o.band_half_width_sum_mps;
}

ClosedLoopScores ScoreTrajectory(const HitlRun& run, const ClosedLoopTrajectory& tr, const ClosedLoopOptions& o) {
  ClosedLoopScores s;
  s.file = run.name;
  bool below = false;
  for (std::size_t k = 0; k < run.rows.size(); ++k) {
    const HitlRow& r = run.rows[k];
    const double ev = tr.v_mps[k] - r.hv_v_mps;
    const double g_sim = r.av2_p_m - tr.p_m[k];
    const double eg = g_sim - (r.av2_p_m - r.hv_p_m);
    s.sum_sq_speed += ev * ev;
    s.sum_sq_gap += eg * eg;
    ++s.n;
    s.min_gap_m = std::min(s.min_gap_m, g_sim);
    s.max_abs_accel_mps2 = std::max(s.max_abs_accel_mps2, std::abs(tr.a_mps2[k]));
    const bool c = g_sim < o.collision_gap_m;
    if (c && !below) ++s.false_collisions;
    below = c;
  }
  return s;
}

void AddEnsembleCoverage(const DriverMaker& make, const HitlRun& run, int run_index, const ClosedLoopOptions& o,
                         ClosedLoopScores* s) {
  const std::size_t n = run.rows.size();
  std::vector<double> m1(n, 0.0), m2(n, 0.0);
  for (int m = 0; m < o.members; ++m) {
    const std::uint64_t seed = (o.seed + static_cast<std::uint64_t>(run_index)) * 1000003ULL + static_cast<std::uint64_t>(m);
    const std::unique_ptr<const DriverModel> d = make(seed);
    const ClosedLoopTrajectory tr = RolloutOnRun(*d, run, o);
    for (std::size_t k = 0; k < n; ++k) {
      m1[k] += tr.v_mps[k];
      m2[k] += tr.v_mps[k] * tr.v_mps[k];
    }
  }
  s->has_coverage = true;
  const double members = static_cast<double>(o.members);
  for (std::size_t k = 0; k < n; ++k) {
    const double mu = m1[k] / members;
    const double sd = std::sqrt(std::max(0.0, m2[k] / members - mu * mu));
    ++s->coverage_n;
    s->band_half_width_sum_mps += 2.0 * sd;
    if (std::abs(run.rows[k].hv_v_mps - mu) <= 2.0 * sd) ++s->coverage_inside;
  }
}

}  // namespace mixsim
