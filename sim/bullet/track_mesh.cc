#include "sim/bullet/track_mesh.h"

#include <algorithm>
#include <cmath>

#include <btBulletDynamicsCommon.h>

namespace mixsim {

struct TrackMesh::Tile {
  btTriangleMesh mesh;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
  std::unique_ptr<btRigidBody> body;
};

TrackMesh::TrackMesh(const Track& track, btDiscreteDynamicsWorld* world, int group) : world_(world) {
  const double w = track.half_width_m() + kShoulderM;
  const double length = track.end_s() - track.start_s();
  const int rows = static_cast<int>(std::ceil(length / kSampleStepM)) + 1;
  const int rows_per_tile = static_cast<int>(std::lround(kTileLengthM / kSampleStepM));
  for (int first = 0; first < rows - 1; first += rows_per_tile) {
    const int last = std::min(rows - 1, first + rows_per_tile);  // tiles share their edge rows
    auto tile = std::make_unique<Tile>();
    const TrackPose o = track.At(track.start_s() + first * kSampleStepM);
    const int cols = static_cast<int>(std::ceil(2.0 * w / kColumnM));
    std::vector<btVector3> prev(cols + 1), row(cols + 1);
    for (int i = first; i <= last; ++i) {
      // Sample by index so every tile sees the same s values (no accumulation).
      const double s = std::min(track.end_s(), track.start_s() + i * kSampleStepM);
      const TrackPose p = track.At(s);
      const double nx = -std::sin(p.heading_rad), ny = std::cos(p.heading_rad);  // to the left
      for (int j = 0; j <= cols; ++j) {
        const double d = -w + 2.0 * w * j / cols;  // right edge to left edge
        row[j] = btVector3(btScalar(p.x_m + d * nx - o.x_m), btScalar(p.y_m + d * ny - o.y_m),
                           btScalar(p.z_m - o.z_m));
      }
      if (i > first) {
        for (int j = 0; j < cols; ++j) {
          // Counter-clockwise seen from above: the normals point up.
          tile->mesh.addTriangle(prev[j], row[j], row[j + 1]);
          tile->mesh.addTriangle(prev[j], row[j + 1], prev[j + 1]);
          num_triangles_ += 2;
        }
      }
      std::swap(prev, row);
    }
    tile->shape = std::make_unique<btBvhTriangleMeshShape>(&tile->mesh, true);
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(btScalar(o.x_m), btScalar(o.y_m), btScalar(o.z_m)));
    btRigidBody::btRigidBodyConstructionInfo ci(0, nullptr, tile->shape.get());
    ci.m_startWorldTransform = t;
    tile->body = std::make_unique<btRigidBody>(ci);
    world_->addRigidBody(tile->body.get(), group, group);
    tiles_.push_back(std::move(tile));
  }
}

TrackMesh::~TrackMesh() {
  for (auto& t : tiles_) world_->removeRigidBody(t->body.get());
}

}  // namespace mixsim
