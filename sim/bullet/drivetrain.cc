#include "sim/bullet/drivetrain.h"

#include <algorithm>
#include <cmath>

namespace mixsim {
namespace {
constexpr double kRpmPerRadps = 60.0 / (2.0 * M_PI);
}

double AeroDragN(const VehicleParams& p, double v, double rho) {
  return 0.5 * rho * p.drag_cd * p.frontal_area_m2 * v * std::abs(v);
}

double RollingResistanceN(const VehicleParams& p, double v, double grade_rad, double g) {
  return p.rolling_resistance * p.mass_kg * g * std::cos(grade_rad) * std::tanh(v / 0.1);
}

double RoadLoadN(const VehicleParams& p, double v, double grade_rad, double g, double rho) {
  return AeroDragN(p, v, rho) + RollingResistanceN(p, v, grade_rad, g) +
         p.mass_kg * g * std::sin(grade_rad);
}

double Interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const size_t i = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin());
  const double f = (at - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + f * (y[i] - y[i - 1]);
}

double TyreForceN(const TyreParams& t, double mu, double slip, double fz_n) {
  const double b = t.slip_stiffness / mu;
  const double x = b * slip;
  return mu * fz_n * x / std::sqrt(1.0 + x * x);  // sin(atan(x))
}

Drivetrain::Drivetrain(const VehicleParams& p, double road_mu) : p_(p), mu_(p.tyre.mu * road_mu) {}

bool Drivetrain::Driven(int wheel) const { return p_.powertrain.rear_drive ? wheel >= 2 : wheel < 2; }

double Drivetrain::Ratio(int gear) const {
  return p_.powertrain.gear_ratios[static_cast<size_t>(gear)] * p_.powertrain.final_drive;
}

double Drivetrain::ShaftTorqueNm(double rpm, double throttle) const {
  const PowertrainParams& pt = p_.powertrain;
  if (rpm >= pt.max_rpm) return 0.0;  // rev limiter
  return throttle * Interpolate(pt.torque_map_rpm, pt.torque_map_nm, rpm);
}

int Drivetrain::ScheduledGear(int g, double wheel_omega, double throttle) const {
  const PowertrainParams& pt = p_.powertrain;
  const int top = static_cast<int>(pt.gear_ratios.size()) - 1;
  const double up = pt.upshift_rpm_light + throttle * (pt.upshift_rpm_full - pt.upshift_rpm_light);
  const double down =
      pt.downshift_rpm_light + throttle * (pt.downshift_rpm_full - pt.downshift_rpm_light);
  while (g < top && wheel_omega * Ratio(g) * kRpmPerRadps > up) ++g;
  while (g > 0 && wheel_omega * Ratio(g) * kRpmPerRadps < down) --g;
  return g;
}

void Drivetrain::Reset(double v_mps) {
  omega_.fill(v_mps / p_.wheel_radius_m);
  gear_ = ScheduledGear(0, omega_[0], 0.0);
  since_shift_s_ = p_.powertrain.min_shift_interval_s;
  brake_torque_nm_ = brake_lag_nm_ = 0.0;
  engine_work_j_ = 0.0;
  engine_rpm_ = std::max(p_.powertrain.idle_rpm, omega_[0] * Ratio(gear_) * kRpmPerRadps);
}

double Drivetrain::EquivalentMassKg(double v_mps) const {
  const int g = ScheduledGear(0, v_mps / p_.wheel_radius_m, 1.0);
  const double r = p_.wheel_radius_m;
  const double ratio = Ratio(g);
  return p_.mass_kg + (kWheels * p_.wheel_inertia_kgm2 + p_.powertrain.engine_inertia_kgm2 * ratio * ratio) / (r * r);
}

double Drivetrain::MaxDriveForceN(double v_mps) const {
  const double w = std::max(0.0, v_mps) / p_.wheel_radius_m;
  const int g = ScheduledGear(0, w, 1.0);
  const double rpm = std::max(p_.powertrain.idle_rpm, w * Ratio(g) * kRpmPerRadps);
  return ShaftTorqueNm(rpm, 1.0) * Ratio(g) * p_.powertrain.efficiency / p_.wheel_radius_m;
}

double Drivetrain::MaxBrakeForceN() const { return p_.brake.max_torque_nm / p_.wheel_radius_m; }

void Drivetrain::Step(double throttle, double brake, double v, const WheelArray& fz, double dt,
                      WheelArray* fx) {
  const PowertrainParams& pt = p_.powertrain;
  const double r = p_.wheel_radius_m;
  throttle = std::clamp(throttle, 0.0, 1.0);
  brake = std::clamp(brake, 0.0, 1.0);

  // Brake actuator: first-order lag towards the pedal's torque, then a rate limit.
  const BrakeParams& bp = p_.brake;
  const double target = brake * bp.max_torque_nm;
  brake_lag_nm_ += (target - brake_lag_nm_) * std::min(1.0, dt / bp.time_constant_s);
  const double max_step = bp.rate_nm_per_s * dt;
  brake_torque_nm_ += std::clamp(brake_lag_nm_ - brake_torque_nm_, -max_step, max_step);

  double driven_omega = 0.0;
  int n_driven = 0;
  for (int i = 0; i < kWheels; ++i) {
    if (Driven(i)) {
      driven_omega += omega_[i];
      ++n_driven;
    }
  }
  driven_omega /= n_driven;
  since_shift_s_ += dt;
  if (since_shift_s_ >= pt.min_shift_interval_s) {
    const int g = ScheduledGear(gear_, driven_omega, throttle);
    if (g != gear_) {
      gear_ = g;
      since_shift_s_ = 0.0;
    }
  }
  const double ratio = Ratio(gear_);
  engine_rpm_ = std::max(pt.idle_rpm, driven_omega * ratio * kRpmPerRadps);
  const double shaft_nm = ShaftTorqueNm(engine_rpm_, throttle);
  if (shaft_nm > 0.0) engine_work_j_ += shaft_nm * (engine_rpm_ / kRpmPerRadps) * dt;
  const double wheel_drive_nm = shaft_nm * ratio * pt.efficiency / n_driven;
  // The engine's inertia, seen through the ratio, is shared by the driven wheels.
  const double j_engine = pt.engine_inertia_kgm2 * ratio * ratio / n_driven;

  const double den = std::max(std::abs(v), p_.tyre.min_slip_speed_mps);
  for (int i = 0; i < kWheels; ++i) {
    const bool front = i < 2;
    const double share = front ? bp.front_share : 1.0 - bp.front_share;
    const double tb = 0.5 * share * brake_torque_nm_;
    const double td = Driven(i) ? wheel_drive_nm : 0.0;
    const double j = p_.wheel_inertia_kgm2 + (Driven(i) ? j_engine : 0.0);
    const double load = std::max(0.0, fz[i]);
    // The tyre is stiff against the wheel's inertia (C r^2 / (J v) ~ 1e3..1e4 1/s), so
    // the spin is stepped with the tyre force linearised implicitly: stable at 1 ms.
    const double slip = (omega_[i] * r - v) / den;
    const double f0 = TyreForceN(p_.tyre, mu_, slip, load);
    const double b = p_.tyre.slip_stiffness / mu_;
    const double x = b * slip;
    const double dfdw = mu_ * load * b / std::pow(1.0 + x * x, 1.5) * r / den;
    double w = omega_[i] + dt * (td - tb - r * f0) / j / (1.0 + dt * r * dfdw / j);
    // Brakes only slow a wheel down to rest; the cars in these worlds never reverse.
    if (w < 0.0) w = 0.0;
    omega_[i] = w;
    (*fx)[i] = TyreForceN(p_.tyre, mu_, (w * r - v) / den, load);
  }
}

}  // namespace mixsim
