#include "sim/bullet/drivetrain.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mixsim {
namespace {

TEST(TyreForce, LinearAtSmallSlipAndBoundedByFriction) {
  TyreParams t;
  const double fz = 4000.0, mu = 0.9;
  EXPECT_EQ(TyreForceN(t, mu, 0.0, fz), 0.0);
  const double h = 1e-6;
  const double slope = (TyreForceN(t, mu, h, fz) - TyreForceN(t, mu, -h, fz)) / (2 * h);
  EXPECT_NEAR(slope, t.slip_stiffness * fz, 1e-3 * t.slip_stiffness * fz);
  for (double k : {0.1, 0.5, 1.0, 10.0}) {
    EXPECT_LT(TyreForceN(t, mu, k, fz), mu * fz);
    EXPECT_GT(TyreForceN(t, mu, k, fz), TyreForceN(t, mu, k / 2, fz));  // monotone
  }
  EXPECT_NEAR(TyreForceN(t, mu, -1.0, fz), -mu * fz, 0.01 * mu * fz);
}

TEST(RoadLoad, DragRollingAndGradeByHand) {
  const VehicleParams p = VehiclePreset("jeep_grand_cherokee");
  const double v = 30.0, th = std::atan(0.05), g = 9.81, rho = 1.2;
  const double expect = 0.5 * rho * 0.37 * 2.85 * v * v + 0.011 * 2100 * g * std::cos(th) * std::tanh(v / 0.1) +
                        2100 * g * std::sin(th);
  EXPECT_NEAR(RoadLoadN(p, v, th, g, rho), expect, 1e-9 * expect);
}

TEST(Drivetrain, BrakeTorqueLagsAndIsRateLimited) {
  VehicleParams p = VehiclePreset("lincoln_mkz_hybrid");
  p.brake.rate_nm_per_s = 1e9;  // lag alone first
  const WheelArray fz{4000, 4000, 4000, 4000};
  WheelArray fx;
  Drivetrain d(p, 1.0);
  d.Reset(20.0);
  const double dt = 1e-3;
  const int n = static_cast<int>(std::lround(p.brake.time_constant_s / dt));
  for (int i = 0; i < n; ++i) d.Step(0.0, 1.0, 20.0, fz, dt, &fx);
  // Discrete first-order lag after one time constant: 1 - (1 - dt/tau)^n ~ 1 - 1/e.
  const double expect = p.brake.max_torque_nm * (1.0 - std::pow(1.0 - dt / p.brake.time_constant_s, n));
  EXPECT_NEAR(d.brake_torque_nm(), expect, 1e-6 * expect);

  p.brake.rate_nm_per_s = 10000.0;
  Drivetrain r(p, 1.0);
  r.Reset(20.0);
  double prev = 0.0;
  for (int i = 0; i < 500; ++i) {
    r.Step(0.0, 1.0, 20.0, fz, dt, &fx);
    EXPECT_LE(r.brake_torque_nm() - prev, 10000.0 * dt + 1e-9);
    prev = r.brake_torque_nm();
  }
  EXPECT_NEAR(prev, 5000.0, 1e-6);  // 0.5 s at 10 kN m/s, still below the lag's value
}

TEST(Drivetrain, JeepShiftsUpThroughEightGears) {
  const VehicleParams p = VehiclePreset("jeep_grand_cherokee");
  Drivetrain d(p, 1.0);
  d.Reset(0.0);
  EXPECT_EQ(d.gear(), 1);
  const WheelArray fz{5000, 5000, 5000, 5000};
  WheelArray fx;
  int last = 1;
  // Sweep the road speed slowly at part throttle (full throttle spins the rear wheels in
  // first gear, and holds sixth up to 5,500 rpm = 58 m/s); the wheels follow through the tyres.
  for (int i = 0; i < 60000; ++i) {
    const double v = 60.0 * i / 60000.0;
    d.Step(0.3, 0.0, v, fz, 1e-3, &fx);
    EXPECT_GE(d.gear(), last);
    last = d.gear();
    EXPECT_LE(d.engine_rpm(), p.powertrain.max_rpm * 1.01);
  }
  EXPECT_EQ(last, 8);
}

TEST(Drivetrain, MaxDriveForceMatchesTheTorqueMap) {
  const VehicleParams p = VehiclePreset("lincoln_mkz_hybrid");
  Drivetrain d(p, 1.0);
  // Below the power limit: 700 N m x 3.07 x 0.90 / 0.339 m.
  EXPECT_NEAR(d.MaxDriveForceN(10.0), 700.0 * 3.07 * 0.90 / 0.339, 1e-6);
  // Above it the drive is power-limited: F v = 140 kW x efficiency (the map holds P/w).
  EXPECT_NEAR(d.MaxDriveForceN(40.0) * 40.0, 140e3 * 0.90, 0.01 * 140e3);
}

// The engine's work is what reaches the road, through the driveline's efficiency, plus
// the little the tyres' slip and the wheels' spin take: a car driven up to speed on its own
// tyre forces. Coasting with the throttle closed adds nothing.
TEST(Drivetrain, EngineWorkIsTheWorkAtTheRoadOverTheEfficiency) {
  const VehicleParams p = VehiclePreset("lincoln_mkz_hybrid");
  Drivetrain d(p, 1.0);
  d.Reset(0.0);
  const double fz = p.mass_kg * 9.81 / 4.0;
  const WheelArray load{fz, fz, fz, fz};
  WheelArray fx;
  const double dt = 1e-3;
  double v = 0.0, road_work = 0.0;
  for (int k = 0; k < 20000; ++k) {  // 20 s at 40 % throttle
    d.Step(0.4, 0.0, v, load, dt, &fx);
    const double f = fx[0] + fx[1] + fx[2] + fx[3];
    road_work += f * v * dt;
    v += dt * (f - RoadLoadN(p, v, 0.0, 9.81, 1.2)) / p.mass_kg;
  }
  ASSERT_GT(v, 15.0);
  const double at_road = d.engine_work_j() * p.powertrain.efficiency;
  EXPECT_GT(at_road, road_work);
  EXPECT_LT(at_road, 1.05 * road_work);
  const double before = d.engine_work_j();
  for (int k = 0; k < 2000; ++k) {
    d.Step(0.0, 0.0, v, load, dt, &fx);
    v += dt * (fx[0] + fx[1] + fx[2] + fx[3] - RoadLoadN(p, v, 0.0, 9.81, 1.2)) / p.mass_kg;
  }
  EXPECT_EQ(d.engine_work_j(), before);
  d.Reset(0.0);
  EXPECT_EQ(d.engine_work_j(), 0.0);
}

}  // namespace
}  // namespace mixsim
