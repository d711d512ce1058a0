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

void AccelController::Reset(double v_mps) {
  v_prev_ = v_mps;
  a_filt_ = 0.0;
  integ_mps_ = 0.0;
}

Pedals AccelController::Step(double a_target, double v, double grade_rad, double dt,
                             const Drivetrain& d) {
  const double a_meas = (v - v_prev_) / dt;
  a_filt_ += (a_meas - a_filt_) * std::min(1.0, dt / kAccelFilterS);
  const double d_integ = a_target * dt - (v - v_prev_);
  v_prev_ = v;
  Pedals out;
  if (a_target <= 0.0 && v < kStandstillMps) {
    integ_mps_ = 0.0;
    out.brake = kHoldBrake;
    return out;
  }
  const double g = PhysicsWorld::kGravity;
  const double ff = d.EquivalentMassKg(v) * a_target +
                    RoadLoadN(p_, v, grade_rad, g, PhysicsWorld::kAirDensity);
  const double force = ff + p_.mass_kg * (kp_ * (a_target - a_filt_) + ki_ * (integ_mps_ + d_integ));
  const double drive_max = d.MaxDriveForceN(v);
  const double brake_max = d.MaxBrakeForceN();
  const bool saturated = force > drive_max || force < -brake_max;
  // Conditional integration: stop integrating while saturated in the error's direction.
  if (!(saturated && ((force > 0) == (d_integ > 0)))) integ_mps_ += d_integ;
  if (force >= 0.0) {
    out.throttle = std::min(1.0, force / drive_max);
  } else {
    out.brake = std::min(1.0, -force / brake_max);
  }
  return out;
}

}  // namespace mixsim
