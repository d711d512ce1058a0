// A btDiscreteDynamicsWorld with btRaycastVehicle cars, each driven by its own
// Drivetrain, on either an infinite straight plane (with a constant grade) or a track
// (sim/track.h) built as a tiled triangle mesh, along which pure pursuit steers them.
// Pedals in; arc-length positions, lateral offsets and contacts out. One call of
// Step() is one fixed physics step (platform notes: stepSimulation(dt, 0) so Bullet
// never substeps on its own; bodies never sleep).
#pragma once

#include <memory>
#include <vector>

#include "sim/bullet/drivetrain.h"
#include "sim/bullet/pure_pursuit.h"
#include "sim/track.h"
#include "sim/world_spec.h"

namespace mixsim {

class TrackMesh;

class PhysicsWorld {
 public:
  PhysicsWorld(const RoadSpec& road, double physics_dt_s);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Places a car with its front bumper at arc length front_s_m, at rest on its
  // suspension, moving forward at v0_mps. Returns its index (in the order of calls).
  int AddVehicle(const VehicleParams& p, double front_s_m, double v0_mps);
  void SetPedals(int i, double throttle, double brake);
  void Step();

  double FrontS(int i) const;    // front bumper along the road (arc length), m
  double LateralM(int i) const;  // front bumper's offset from the centreline, > 0 left
  double Speed(int i) const;     // forward speed of the chassis, m/s
  double Height(int i) const;    // centre of gravity above the road under it, m
  double GradeRad(int i) const;  // road grade under the centre of gravity
  double SteerRad(int i) const;  // front-wheel angle, > 0 left
  int WheelsInContact(int i) const;
  const Track* track() const { return track_.get(); }
  const Drivetrain& drivetrain(int i) const;
  const VehicleParams& params(int i) const;
  double throttle(int i) const;
  double brake(int i) const;
  // Whether the chassis bodies of a and b touched in the last step.
  bool Touching(int a, int b) const;
  double dt_s() const { return dt_s_; }
  static constexpr double kGravity = 9.81;
  static constexpr double kAirDensity = 1.2;

 private:
  struct Bodies;
  struct Car;
  void Rebase();
  void Locate(Car* c) const;

  double dt_s_;
  double grade_rad_;  // the plane's grade (0 on a track: its grade is in the mesh)
  double mu_scale_;
  std::unique_ptr<Track> track_;  // null: the infinite straight plane
  PurePursuitParams steering_;
  double offset_m_ = 0.0;  // world x of Bullet's origin (keeps float coordinates small)
  std::unique_ptr<Bodies> b_;
  std::unique_ptr<TrackMesh> mesh_;
  std::vector<std::unique_ptr<Car>> cars_;
  std::vector<std::vector<bool>> touching_;
};

}  // namespace mixsim
