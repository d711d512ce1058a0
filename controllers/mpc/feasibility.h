// A cheap test that finds the hard constraints of (17) impossible before Ipopt is
// asked: Ipopt needs 30-90 iterations (tens of ms) to declare a QP infeasible, and
// the closed loop meets such steps exactly when it has the least time to spare.
#pragma once

#include <string>

#include "controllers/api/controller.h"
#include "controllers/mpc/mpc_config.h"

namespace mixsim {

// True only when no acceleration sequence can satisfy (17h) at step 1, or keep one
// AV-AV gap (17f) >= Delta: for each pair, the largest reachable gap (front at
// a_max, rear at a_min, within the speed limits) is below Delta at some step from
// gap_from_step on. A necessary condition, so false does not promise feasibility
// (pairs share AVs). `why` names the constraint.
bool CertainlyInfeasible(const ControllerContext& ctx, const MpcConfig& cfg, const Observation& obs,
                         std::string* why);

}  // namespace mixsim
