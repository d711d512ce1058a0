// A road centreline for the physics plant: straight and constant-curvature segments
// in the horizontal plane, an elevation profile (monotone cubic through the given
// points) and raised-cosine bumps. Pure geometry, no Bullet: the mesh (sim/bullet/
// track_mesh.h), the steering and the arc-length positions all read it.
//
// s is the arc length of the horizontal projection (grades of a few percent make the
// 3-D length longer by < 0.1 %). The track is placed so that the centre of its
// bounding box is the world origin, which keeps Bullet's float coordinates small.
#pragma once

#include <vector>

#include "sim/reference.h"

namespace mixsim {

struct TrackSegment {
  double length_m = 0.0;
  double curvature_1pm = 0.0;  // 1 / radius, > 0 turns left, 0 is straight
};

struct TrackBump {
  double s_m = 0.0;       // centre of the bump along the track
  double length_m = 0.0;  // base length; the profile is h (1 + cos(2 pi (s - s_m) / length)) / 2
  double height_m = 0.0;  // > 0 a bump, < 0 a dip
};

struct TrackElevationPoint {
  double s_m = 0.0, z_m = 0.0;
};

struct TrackSpec {
  double start_s_m = 0.0;     // arc length at the first segment's start
  double half_width_m = 3.6;  // half the paved width; vehicles drive on the centreline
  std::vector<TrackSegment> segments;
  std::vector<TrackElevationPoint> elevation;  // s strictly increasing; empty = flat
  std::vector<TrackBump> bumps;
  double LengthM() const;
};

struct TrackPose {
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  double heading_rad = 0.0;  // direction of travel, counter-clockwise from +x
  double grade_rad = 0.0;    // atan(dz/ds), > 0 uphill
  double curvature_1pm = 0.0;
};

class Track {
 public:
  explicit Track(const TrackSpec& spec);

  double start_s() const { return start_s_; }
  double end_s() const { return end_s_; }
  double half_width_m() const { return half_width_m_; }
  // The centreline at arc length s (clamped to the track).
  TrackPose At(double s_m) const;
  double HeightM(double s_m) const;
  double GradeRad(double s_m) const;
  // The arc length and the signed lateral offset (> 0 left of the centreline) of the
  // horizontal point (x, y), found by walking segments from the one holding s_guess.
  // Exact for each segment; assumes the point is within a radius of the centreline.
  void Project(double x_m, double y_m, double s_guess_m, double* s_m, double* lateral_m) const;

 private:
  struct Piece {
    double s0, length, kappa, x0, y0, h0;
  };
  int PieceAt(double s_m) const;

  double start_s_, end_s_, half_width_m_;
  std::vector<Piece> pieces_;
  ReferenceProfile elevation_;  // z(s); a profile of (s, z) pairs, reused from reference.h
  bool has_elevation_ = false;
  std::vector<TrackBump> bumps_;
};

}  // namespace mixsim
