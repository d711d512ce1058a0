#include "sim/bullet/accel_controller.h"

#include <algorithm>

#include "sim/bullet/physics_world.h"

namespace mixsim {
namespace {
constexpr double kAccelFilterS = 0.02;  // the measured acceleration is a 1 ms difference
constexpr double kStandstillMps = 0.05;
constexpr double kHoldBrake = 0.3;      // pedal held at rest: holds the car on a 10 % grade
}  // namespace

AccelController::AccelController(const VehicleParams& p, double kp, double ki)
    : p_(p), kp_(kp), ki_(ki) {}

AccelControllerState AccelController::Start(double v_mps) {
  AccelControllerState s;
  s.v_prev_mps = v_mps;
  return s;
}

Pedals AccelController::Step(double a_target, double v, double grade_rad, double dt,
                             const Drivetrain& d, AccelControllerState* s) const {
  const double a_meas = (v - s->v_prev_mps) / dt;
  s->a_filtered_mps2 += (a_meas - s->a_filtered_mps2) * std::min(1.0, dt / kAccelFilterS);
  const double d_integ = a_target * dt - (v - s->v_prev_mps);
  s->v_prev_mps = v;
  Pedals out;
  if (a_target <= 0.0 && v < kStandstillMps) {
    s->integral_mps = 0.0;
    out.brake = kHoldBrake;
    return out;
  }
  const double g = PhysicsWorld::kGravity;
  const double ff = d.EquivalentMassKg(v) * a_target +
                    RoadLoadN(p_, v, grade_rad, g, PhysicsWorld::kAirDensity);
  const double force = ff + p_.mass_kg * (kp_ * (a_target - s->a_filtered_mps2) +
                                           ki_ * (s->integral_mps + d_integ));
  const double drive_max = d.MaxDriveForceN(v);
  const double brake_max = d.MaxBrakeForceN();
  const bool saturated = force > drive_max || force < -brake_max;
  // Conditional integration: stop integrating while saturated in the error's direction.
  if (!(saturated && ((force > 0) == (d_integ > 0)))) s->integral_mps += d_integ;
  if (force >= 0.0) {
    out.throttle = std::min(1.0, force / drive_max);
  } else {
    out.brake = std::min(1.0, -force / brake_max);
  }
  return out;
}

}  // namespace mixsim
