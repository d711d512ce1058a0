#include "sim/bullet/pure_pursuit.h"

#include <algorithm>
#include <cmath>

namespace mixsim {

double PurePursuitSteerRad(const Track& track, const PurePursuitParams& pp, double x, double y,
                           double heading, double s_rear, double v, double wheelbase) {
  const double ld = std::clamp(pp.lookahead_time_s * std::abs(v), pp.min_lookahead_m, pp.max_lookahead_m);
  const TrackPose goal = track.At(s_rear + ld);
  const double dx = goal.x_m - x, dy = goal.y_m - y;
  // The goal in the car's frame: forward and left.
  const double fwd = dx * std::cos(heading) + dy * std::sin(heading);
  const double left = -dx * std::sin(heading) + dy * std::cos(heading);
  const double d2 = fwd * fwd + left * left;
  if (d2 < 1e-6) return 0.0;
  // Curvature of the circle through the rear axle, tangent to the heading, and the goal.
  const double kappa = 2.0 * left / d2;
  return std::clamp(std::atan(wheelbase * kappa), -pp.max_steer_rad, pp.max_steer_rad);
}

}  // namespace mixsim
