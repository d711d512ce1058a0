// A curved, hilly road as a run logs it (track.csv): centreline samples by arc length
// s, the coordinate the vehicles' logged positions use, and the pose at any s.
#pragma once

#include <vector>

namespace mixsim::render {

// One centreline sample: world x, y (y to the left of x), road height z, direction of
// travel (counter-clockwise from +x) and half the paved width.
struct TrackSample {
  double s_m = 0.0, x_m = 0.0, y_m = 0.0, z_m = 0.0, heading_rad = 0.0, half_width_m = 0.0;
};

// The centreline at arc length s: position and height interpolated linearly between
// the samples either side, heading through the shorter turn (so it is continuous across
// ±π and may leave [-π, π]), and the grade dz/ds of that segment. Outside the samples
// the first or last sample's pose (s is clamped). `track` needs two samples or more,
// sorted by strictly increasing s.
struct TrackPose {
  double x_m = 0.0, y_m = 0.0, z_m = 0.0, heading_rad = 0.0, half_width_m = 0.0, grade = 0.0;
};
TrackPose PoseAt(const std::vector<TrackSample>& track, double s_m);

}  // namespace mixsim::render
