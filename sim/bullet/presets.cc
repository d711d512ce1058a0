// Approximate public specifications. Where a figure is not published (inertias,
// centre-of-gravity height, brake torque, tyre slip stiffness) it is estimated from
// the usual ratios for the body type, and marked "est.".
#include <stdexcept>

#include "sim/bullet/vehicle_params.h"

namespace mixsim {
namespace {

// 2015 Lincoln MKZ Hybrid (the paper's UW Moose platform). Sources: Lincoln 2015 MKZ
// specifications (lincoln.com media site, 2015 model year): curb weight 3,752 lb
// (1,702 kg; +60 kg driver/equipment here), wheelbase 112.2 in (2.850 m), length
// 194.1 in (4.930 m), width 73.4 in, track 62.2 in (1.580 m), P245/45R18 tyres
// (r = 0.34 m); powertrain 2.0 L Atkinson I4 + motor, 188 hp (140 kW) net system
// power, eCVT (Ford HF35 power-split, final drive 3.07). Cd 0.30 (est., MKZ body).
// The power-split eCVT is modelled as one fixed ratio: a shaft torque map that is
// flat (the motor's low-speed torque) and then power-limited at 140 kW, which is how
// a power-split hybrid behaves at full pedal; there are no gears to shift.
VehicleParams LincolnMkzHybrid() {
  VehicleParams v;
  v.preset = "lincoln_mkz_hybrid";
  v.mass_kg = 1760.0;
  v.inertia_x_kgm2 = 560.0;   // est.
  v.inertia_y_kgm2 = 2850.0;  // est. (~ m * (0.4 L)^2)
  v.inertia_z_kgm2 = 3100.0;  // est.
  v.cg_height_m = 0.53;       // est. sedan
  v.cg_to_front_axle_m = 1.14;  // est. 60/40 front-heavy FWD
  v.wheelbase_m = 2.850;
  v.track_m = 1.580;
  v.length_m = 4.930;
  v.width_m = 1.864;
  v.front_overhang_m = 0.98;  // est. from length and wheelbase
  v.wheel_radius_m = 0.339;
  v.wheel_inertia_kgm2 = 1.1;  // est.
  v.drag_cd = 0.30;
  v.frontal_area_m2 = 2.30;    // est. 0.85 * width * height (1.476 m)
  v.rolling_resistance = 0.009;  // low-rolling-resistance hybrid tyres, est.
  PowertrainParams& p = v.powertrain;
  // Combined engine + motor torque at the eCVT output, flat at 700 N m (est., gives the
  // published ~9 s 0-60 mph) up to 140 kW: 140e3 / 700 = 200 rad/s = 1910 rpm; T = P / w above.
  p.torque_map_rpm = {0, 1910, 2500, 3500, 4500, 6000, 8000};
  p.torque_map_nm = {700, 700, 534.8, 382.0, 297.1, 222.8, 167.1};
  p.gear_ratios = {3.07};  // the whole eCVT + final drive as one ratio
  p.final_drive = 1.0;
  p.efficiency = 0.90;
  p.idle_rpm = 0.0;  // an electric drive has torque from standstill
  p.max_rpm = 8000.0;
  p.engine_inertia_kgm2 = 0.05;
  p.rear_drive = false;
  v.brake.max_torque_nm = 14000.0;  // est.: enough to lock all wheels on dry asphalt
  return v;
}

// Jeep Grand Cherokee (WK2, 2014+ 3.6 L V6, 4x2). Sources: FCA US media
// specifications (jeep.com / fcanorthamerica.com, 2015 Grand Cherokee): curb weight
// ~4,500 lb (2,041 kg; +60 kg driver here), wheelbase 114.8 in (2.915 m), length
// 189.8 in (4.821 m), width 76.5 in, track 64.1 in (1.628 m); Pentastar 3.6 L V6
// 290 hp (216 kW) @ 6,400 rpm, 260 lb-ft (353 N m) @ 4,800 rpm; ZF-licensed 845RE
// 8-speed automatic 4.71/3.14/2.10/1.67/1.29/1.00/0.84/0.67, axle 3.45;
// P265/60R18 tyres (r = 0.38 m); Cd 0.37 (published for the WK2).
VehicleParams JeepGrandCherokee() {
  VehicleParams v;
  v.preset = "jeep_grand_cherokee";
  v.mass_kg = 2100.0;
  v.inertia_x_kgm2 = 800.0;   // est.
  v.inertia_y_kgm2 = 3400.0;  // est.
  v.inertia_z_kgm2 = 3700.0;  // est.
  v.cg_height_m = 0.70;       // est. SUV
  v.cg_to_front_axle_m = 1.40;  // est. ~52/48
  v.wheelbase_m = 2.915;
  v.track_m = 1.628;
  v.length_m = 4.821;
  v.width_m = 1.943;
  v.front_overhang_m = 0.90;  // est.
  v.wheel_radius_m = 0.380;
  v.wheel_inertia_kgm2 = 1.6;  // est.
  v.drag_cd = 0.37;
  v.frontal_area_m2 = 2.85;    // est. 0.85 * width * height (1.722 m)
  v.rolling_resistance = 0.011;
  PowertrainParams& p = v.powertrain;
  p.torque_map_rpm = {700, 1500, 2500, 3500, 4800, 5500, 6400, 6800};
  p.torque_map_nm = {220, 280, 320, 340, 353, 345, 322, 290};  // 322 N m @ 6400 = 216 kW
  p.gear_ratios = {4.71, 3.14, 2.10, 1.67, 1.29, 1.00, 0.84, 0.67};
  p.final_drive = 3.45;
  p.efficiency = 0.85;  // automatic with locked converter, est.
  p.idle_rpm = 700.0;
  p.max_rpm = 6800.0;
  p.engine_inertia_kgm2 = 0.20;  // est.
  p.rear_drive = true;
  v.brake.max_torque_nm = 18000.0;  // est.
  return v;
}

}  // namespace

const std::vector<std::string>& VehiclePresetNames() {
  static const std::vector<std::string> names = {"lincoln_mkz_hybrid", "jeep_grand_cherokee"};
  return names;
}

VehicleParams VehiclePreset(const std::string& name) {
  if (name == "lincoln_mkz_hybrid") return LincolnMkzHybrid();
  if (name == "jeep_grand_cherokee") return JeepGrandCherokee();
  throw std::invalid_argument("unknown vehicle preset '" + name + "'");
}

}  // namespace mixsim
