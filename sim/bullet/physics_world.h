// A btDiscreteDynamicsWorld with a flat ground plane and btRaycastVehicle cars, each
// driven by its own Drivetrain. Pedals in, positions and contacts out; one call of
// Step() is one fixed physics step (platform notes: stepSimulation(dt, 0) so Bullet
// never substeps on its own; bodies never sleep).
#pragma once

#include <memory>
#include <vector>

#include "sim/bullet/drivetrain.h"
#include "sim/world_spec.h"

namespace mixsim {

class PhysicsWorld {
 public:
  PhysicsWorld(const RoadSpec& road, double physics_dt_s);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Places a car with its front bumper at x = front_x_m, at rest on its suspension,
  // moving forward at v0_mps. Returns its index (in the order of calls).
  int AddVehicle(const VehicleParams& p, double front_x_m, double v0_mps);
  void SetPedals(int i, double throttle, double brake);
  void Step();

  double FrontX(int i) const;    // front bumper along the road, m
  double Speed(int i) const;     // forward speed of the chassis, m/s
  double Height(int i) const;    // centre of gravity above the road, m
  const Drivetrain& drivetrain(int i) const;
  const VehicleParams& params(int i) const;
  double throttle(int i) const;
  double brake(int i) const;
  // Whether the chassis bodies of a and b touched in the last step.
  bool Touching(int a, int b) const;
  double grade_rad() const { return grade_rad_; }
  double dt_s() const { return dt_s_; }
  static constexpr double kGravity = 9.81;
  static constexpr double kAirDensity = 1.2;

 private:
  struct Bodies;
  struct Car;
  void Rebase();

  double dt_s_;
  double grade_rad_;
  double mu_scale_;
  double offset_m_ = 0.0;  // world x of Bullet's origin (keeps float coordinates small)
  std::unique_ptr<Bodies> b_;
  std::vector<std::unique_ptr<Car>> cars_;
  std::vector<std::vector<bool>> touching_;
};

}  // namespace mixsim
