// The road and everything placed on it, by arc length s and lateral offset y (+ left):
// the straight road along x (no track.csv) or a logged track's curved, hilly
// centreline. Coordinates are relative to a focus s near the platoon (floats lose
// centimetres at kilometres). Markings, vehicles and plan overlays go through a Road,
// so one piece of code draws them on either.
#pragma once

#include <memory>
#include <vector>

#include "render/scene_mesh.h"
#include "render/track.h"

namespace mixsim::render {

// Vehicle body; a logged position is the vehicle's front bumper.
constexpr float kCarLength = 4.6f, kCarWidth = 1.8f, kCarHeight = 1.3f;
constexpr float kLaneY = -1.75f;        // the right-hand lane's centre (y is left)
constexpr double kViewRange_m = 700.0;  // road drawn this far either side of the focus

class Road {
 public:
  virtual ~Road() = default;
  // The outer side of the edge lines; the asphalt goes on 0.5 m further.
  virtual float EdgeY() const = 0;
  virtual bool Contains(double s) const = 0;
  // A two-lane road with the platoon in the right lane (the straight road), or one
  // lane whose centreline the vehicles follow (a track: sim/track.h): no centre dashes,
  // and vehicles without a logged lateral offset drawn on the centreline.
  virtual bool TwoLanes() const = 0;
  // Grass, asphalt and edge lines within kViewRange_m of the focus.
  virtual void Surface(Mesh* m) const = 0;
  // A rectangle lying z above the road from s0 to s1 along it, y0 to y1 across.
  virtual void Band(Mesh* m, double s0, double s1, float y0, float y1, float z, Rgba c) const = 0;
  // The same from s + from - pad to s + to + pad (the straight road adds the terms in
  // that order, so its frames stay what they were before tracks).
  virtual void Patch(Mesh* m, double s, float from, float to, float pad, float y0, float y1, float z,
                     Rgba c) const = 0;
  // A vehicle with its front bumper at s, centred y across the road.
  virtual void Car(Mesh* m, double s_front, float y, Rgba c) const = 0;
  virtual Vec3 Point(double s, float y, float z) const = 0;
  // Forward and left along the road at s (horizontal), up vertical, origin y across.
  virtual Frame FrameAt(double s, float y) const = 0;
};

std::unique_ptr<Road> StraightRoad(double focus_s);
// `track` (two samples or more, see PoseAt) must outlive the road.
std::unique_ptr<Road> TrackRoad(const std::vector<TrackSample>& track, double focus_s);

// Centre dashes (two-lane roads), a tick every 10 m and a yellow mark every 50 m, at fixed s so they
// stream past. Returns the s of the marks to label (every 100 m).
std::vector<double> RoadMarks(const Road& road, double focus_s, Mesh* m);

}  // namespace mixsim::render
