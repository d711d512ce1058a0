// What the MPC applies when a solve does not succeed (Ipopt's point is then not
// trusted: after an infeasible solve it gave gaps down to 5 m, platform notes).
//   1. The previous accepted plan, shifted by the steps since it was made, while it
//      still keeps the AV-AV gaps, speed limits and the leader's hard limit from the
//      measured state: it was planned with the HV in view. With the terminal
//      safe-stopping rows (terminal_safe_stop) the plan is continued by full braking
//      beyond its end, which keeps every hard constraint (controllers/README.md,
//      "Recursive feasibility"); without them, only while it has steps left.
//   2. Otherwise a gap-keeping law: the leader tracks the reference, followers keep
//      a constant time gap and stop closing before the gap reaches Delta. With the
//      HV close behind, the leader brakes at most fallback_brake_mps2, and a closing
//      HV makes the platoon speed up rather than be hit: full braking in front of a
//      human is how rear-end collisions happen.
#pragma once

#include <vector>

#include "controllers/api/controller.h"
#include "controllers/mpc/mpc_config.h"

namespace mixsim {

// True when the accelerations accel_mps2[av * horizon + i], i = offset..horizon-1, applied
// from the measured state keep v_min <= v <= v_max and the AV-AV gaps >= Delta
// from step gap_from_step on, and the leader below obs.v_limit_mps (within `tol`).
bool PlanStillFeasible(const ControllerContext& ctx, const MpcConfig& cfg, const Observation& obs,
                       const std::vector<double>& accel_mps2, int horizon, int offset, double tol = 1e-6);

// The candidate of the recursive-feasibility argument: the plan's accelerations from
// `offset` on, then every AV braking at a_min (less where it would go below v_min),
// `horizon` steps from the measured state; row-major [av][i] like the plan.
std::vector<double> ShiftedPlanThenBraking(const ControllerContext& ctx, const Observation& obs,
                                           const std::vector<double>& accel_mps2, int horizon, int offset);

// The gap-keeping law, within the acceleration limits and the speed limits of the
// next step.
std::vector<double> GapKeepingCommand(const ControllerContext& ctx, const MpcConfig& cfg,
                                      const Observation& obs);

}  // namespace mixsim
