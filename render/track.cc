#include "render/track.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mixsim::render {

TrackPose PoseAt(const std::vector<TrackSample>& track, double s_m) {
  // The segment [i, i + 1] holding s; s outside the samples clamps to an end.
  const auto it = std::upper_bound(track.begin(), track.end(), s_m,
                                   [](double s, const TrackSample& t) { return s < t.s_m; });
  const size_t i = std::clamp<size_t>(static_cast<size_t>(it - track.begin()), 1, track.size() - 1) - 1;
  const TrackSample &a = track[i], &b = track[i + 1];
  const double ds = b.s_m - a.s_m;
  const double w = std::clamp((s_m - a.s_m) / ds, 0.0, 1.0);
  const double turn = std::remainder(b.heading_rad - a.heading_rad, 2.0 * std::numbers::pi);
  TrackPose p;
  p.x_m = a.x_m + w * (b.x_m - a.x_m);
  p.y_m = a.y_m + w * (b.y_m - a.y_m);
  p.z_m = a.z_m + w * (b.z_m - a.z_m);
  p.heading_rad = a.heading_rad + w * turn;
  p.half_width_m = a.half_width_m + w * (b.half_width_m - a.half_width_m);
  p.grade = (b.z_m - a.z_m) / ds;
  return p;
}

}  // namespace mixsim::render
