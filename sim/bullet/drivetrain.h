// The longitudinal drivetrain Bullet lacks: torque map, gearbox and shift schedule,
// driveline efficiency, wheel spin with inertia, brake actuator (lag + rate limit),
// tyre force from slip, and the road-load forces. No Bullet types: it is stepped with
// plain numbers and unit-tested on its own (tests/sim/drivetrain_test.cc).
#pragma once

#include <array>

#include "sim/bullet/vehicle_params.h"

namespace mixsim {

constexpr int kWheels = 4;  // FL, FR, RL, RR
using WheelArray = std::array<double, kWheels>;

// Aerodynamic drag + rolling resistance + grade, positive against forward motion.
// `grade_rad` > 0 is uphill. Rolling resistance fades in over the first 0.1 m/s so
// the force is smooth through standstill.
double RoadLoadN(const VehicleParams& p, double v_mps, double grade_rad, double g_mps2,
                 double air_density_kgpm3);
double AeroDragN(const VehicleParams& p, double v_mps, double air_density_kgpm3);
double RollingResistanceN(const VehicleParams& p, double v_mps, double grade_rad, double g_mps2);

// Piecewise-linear lookup, clamped at both ends.
double Interpolate(const std::vector<double>& x, const std::vector<double>& y, double at);

// Longitudinal tyre force, magic formula with shape factor C = 1:
// Fx = mu Fz sin(atan(B k)), B = slip_stiffness / mu. With C = 1 the force rises
// monotonically to mu Fz and stays there, so a locked wheel brakes at the friction
// limit (as if ABS held the peak slip; no ABS controller is modelled).
double TyreForceN(const TyreParams& t, double mu, double slip, double fz_n);

class Drivetrain {
 public:
  Drivetrain(const VehicleParams& p, double road_mu);
  // Wheels rolling without slip at `v_mps`, the gear the schedule picks, no brake.
  void Reset(double v_mps);
  // One physics step of length dt_s. Pedals in [0, 1]; `fz_n` the normal load per
  // wheel; `v_mps` the chassis' forward speed. Writes each tyre's forward force.
  void Step(double throttle, double brake, double v_mps, const WheelArray& fz_n, double dt_s,
            WheelArray* fx_n);

  // Sum of the driven wheels' force at full throttle at steady rolling at v_mps, in
  // the gear the schedule holds at full throttle (the feed-forward's denominator).
  double MaxDriveForceN(double v_mps) const;
  // Wheel force at full brake torque (before the tyres saturate).
  double MaxBrakeForceN() const;
  // Mass that the drive force accelerates: chassis + rotating parts seen at the road.
  double EquivalentMassKg(double v_mps) const;

  int gear() const { return gear_ + 1; }  // 1-based for logs
  double engine_rpm() const { return engine_rpm_; }
  double brake_torque_nm() const { return brake_torque_nm_; }
  // The engine's positive shaft work since Reset: the integral of torque x engine speed
  // where the torque drives (engine braking delivers nothing). The figure a fuel map would
  // be read against; docs/worlds.md, "Traffic and energy".
  double engine_work_j() const { return engine_work_j_; }
  double wheel_omega(int i) const { return omega_[i]; }

 private:
  bool Driven(int wheel) const;
  double Ratio(int gear) const;
  int ScheduledGear(int current, double wheel_omega, double throttle) const;
  double ShaftTorqueNm(double rpm, double throttle) const;

  VehicleParams p_;
  double mu_;
  WheelArray omega_{};
  int gear_ = 0;
  double since_shift_s_ = 0.0;
  double engine_rpm_ = 0.0;
  double brake_torque_nm_ = 0.0;
  double brake_lag_nm_ = 0.0;  // the lag's state before the rate limit
  double engine_work_j_ = 0.0;
};

}  // namespace mixsim
