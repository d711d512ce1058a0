// The closed-loop evaluation protocol of a human-driver model on a HITL log (issue 10,
// docs/hv_model.md): the HV starts from the log's first row; at every logged time
// stamp t_k the driver sees its own simulated speed, the logged last AV (speed,
// acceleration) and the simulated gap, and the HV is integrated as the logging
// simulator did, at the log's own dt_k = t_{k+1} - t_k:
//   v_{k+1} = v_k + a_k dt_k (the driver's DesiredMotion::v_end_mps), p_{k+1} = p_k + v_{k+1} dt_k.
// Any DriverModel runs through it (the paper's ARX as the reference, the idm driver).
//
// Gaps: the driver is given the bumper-to-bumper gap av2_p - p - car_length_m; the
// scores use the logged convention g = av2_p - p (which includes about a car length,
// data/README.md), so gap errors compare like with like and a false collision is a
// simulated g below collision_gap_m (every kept sample precedes any human collision:
// runs are cut there).
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "models/driver_model.h"
#include "models/hitl_data.h"

namespace mixsim {

struct ClosedLoopOptions {
  double car_length_m = 5.0;     // logged gap - this = the driver's bumper-to-bumper gap
  double collision_gap_m = 5.0;  // logged-convention gap of a (false) collision
  // The logged AV acceleration has start-up spikes of 26 m/s^2; the driver sees it clamped.
  double lead_a_min_mps2 = -8.0, lead_a_max_mps2 = 4.0;
  int members = 100;             // stochastic ensemble size
  std::uint64_t seed = 1234;     // member m of run r uses seed (seed + r) * 1000003 + m
};

struct ClosedLoopTrajectory {
  std::vector<double> v_mps, p_m, a_mps2;  // one per logged row; a_k over [t_k, t_{k+1})
};

ClosedLoopTrajectory RolloutOnRun(const DriverModel& driver, const HitlRun& run,
                                  const ClosedLoopOptions& options = {});

// Scores of one run, or pooled over runs sample by sample.
struct ClosedLoopScores {
  std::string file;
  long n = 0;
  double sum_sq_speed = 0.0, sum_sq_gap = 0.0;
  double min_gap_m = std::numeric_limits<double>::infinity();  // logged convention
  int false_collisions = 0;  // episodes of a simulated gap < collision_gap_m
  double max_abs_accel_mps2 = 0.0;
  // Stochastic models: samples whose human speed lies within the ensemble's mean ± 2 sd.
  bool has_coverage = false;
  long coverage_n = 0, coverage_inside = 0;
  double band_half_width_sum_mps = 0.0;

  double SpeedRmse() const;
  double GapRmse() const;
  double Coverage() const;  // NaN without an ensemble
  void Add(const ClosedLoopScores& other);
};

ClosedLoopScores ScoreTrajectory(const HitlRun& run, const ClosedLoopTrajectory& trajectory,
                                 const ClosedLoopOptions& options = {});

// Makes the driver of one ensemble member from its seed.
using DriverMaker = std::function<std::unique_ptr<const DriverModel>(std::uint64_t seed)>;

// The ±2σ coverage of the human speeds by `options.members` rollouts of sampled
// drivers; `run_index` picks the run's seeds. Adds the coverage fields to `scores`.
void AddEnsembleCoverage(const DriverMaker& make, const HitlRun& run, int run_index,
                         const ClosedLoopOptions& options, ClosedLoopScores* scores);

}  // namespace mixsim
