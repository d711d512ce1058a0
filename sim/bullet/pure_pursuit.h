// Path following for the track: pure pursuit from the rear axle. The steering angle
// puts the rear axle on the circle through a goal point on the centreline a
// speed-dependent distance ahead; on a constant-curvature road that circle is the
// road itself, so a car on the centreline stays on it (tyre slip aside).
#pragma once

#include "sim/track.h"

namespace mixsim {

struct PurePursuitParams {
  double lookahead_time_s = 0.6;  // the goal is this far ahead at the current speed...
  double min_lookahead_m = 5.0;   // ...but never nearer than this
  double max_lookahead_m = 25.0;
  double max_steer_rad = 0.6;
};

// Front-wheel angle (> 0 turns left) for a car whose rear axle is at (x, y), which
// projects to arc length s_rear, heading `heading_rad`, at speed v.
double PurePursuitSteerRad(const Track& track, const PurePursuitParams& pp, double x_m, double y_m,
                           double heading_rad, double s_rear_m, double v_mps, double wheelbase_m);

}  // namespace mixsim
