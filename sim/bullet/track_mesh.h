// The track's road surface as static Bullet triangle meshes, one per tile of
// kTileLengthM, each with its vertices relative to its own origin so the float
// coordinates stay small. A grass shoulder extends the mesh beyond the paved width,
// so a car that drifts off the asphalt still has ground under its wheels.
#pragma once

#include <memory>
#include <vector>

#include "sim/track.h"

class btDiscreteDynamicsWorld;

namespace mixsim {

class TrackMesh {
 public:
  static constexpr double kTileLengthM = 50.0;
  static constexpr double kSampleStepM = 0.25;  // along s: resolves bumps of >= 1 m
  static constexpr double kShoulderM = 2.0;     // mesh beyond the paved half width
  // Across the road the mesh is cut every kColumnM or less: long thin triangles have
  // large bounding boxes on a bend, and every wheel ray would test dozens of them.
  static constexpr double kColumnM = 1.0;

  // Adds the tiles to `world` with collision group and mask `group`.
  TrackMesh(const Track& track, btDiscreteDynamicsWorld* world, int group);
  ~TrackMesh();
  TrackMesh(const TrackMesh&) = delete;
  TrackMesh& operator=(const TrackMesh&) = delete;
  int num_tiles() const { return static_cast<int>(tiles_.size()); }
  int num_triangles() const { return num_triangles_; }

 private:
  struct Tile;
  btDiscreteDynamicsWorld* world_;
  std::vector<std::unique_ptr<Tile>> tiles_;
  int num_triangles_ = 0;
};

}  // namespace mixsim
