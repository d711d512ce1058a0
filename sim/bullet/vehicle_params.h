// The physical description of one vehicle for the Bullet plant: chassis, wheels,
// suspension, powertrain, brakes, tyres and resistances. Plain data with SI units in
// the names; presets (presets.cc) fill it from public specifications, and a world
// file may override any chassis value (docs/worlds.md, `plant.av` / `plant.hv`).
#pragma once

#include <string>
#include <vector>

namespace mixsim {

struct PowertrainParams {
  // Full-throttle torque at the engine (or motor) shaft, linear between points.
  std::vector<double> torque_map_rpm;
  std::vector<double> torque_map_nm;
  std::vector<double> gear_ratios;  // first gear first; one entry = fixed-ratio drive
  double final_drive = 1.0;
  double efficiency = 0.9;          // shaft to wheels
  double idle_rpm = 700.0;          // the shaft never turns slower (converter/clutch slip)
  double max_rpm = 6500.0;
  double engine_inertia_kgm2 = 0.2;
  // Shift schedule in shaft rpm, interpolated by throttle (0 -> light, 1 -> full).
  double upshift_rpm_light = 1800.0, upshift_rpm_full = 5500.0;
  double downshift_rpm_light = 1100.0, downshift_rpm_full = 3000.0;
  double min_shift_interval_s = 0.8;  // no hunting between neighbouring gears
  bool rear_drive = false;            // driven axle: front (false) or rear (true)
};

struct BrakeParams {
  double max_torque_nm = 12000.0;      // all four wheels together at full pedal
  double front_share = 0.6;
  double time_constant_s = 0.08;       // first-order hydraulic lag
  double rate_nm_per_s = 60000.0;      // rate limit of the total torque
};

struct TyreParams {
  double mu = 0.9;                // peak friction on the road (the road may scale it)
  double slip_stiffness = 12.0;   // dFx/dslip per unit normal load at zero slip
  double min_slip_speed_mps = 1.0;  // slip denominator floor: keeps low speeds well posed
};

struct VehicleParams {
  std::string preset;
  double mass_kg = 1700.0;
  double inertia_x_kgm2 = 550.0, inertia_y_kgm2 = 2700.0, inertia_z_kgm2 = 2900.0;
  double cg_height_m = 0.55;
  double cg_to_front_axle_m = 1.2;
  double wheelbase_m = 2.8;
  double track_m = 1.6;
  double length_m = 4.9;
  double width_m = 1.85;
  double front_overhang_m = 0.95;  // front axle to front bumper
  double wheel_radius_m = 0.33;
  double wheel_inertia_kgm2 = 1.2;  // per wheel, with brake disc and half shaft
  double drag_cd = 0.3;
  double frontal_area_m2 = 2.3;
  double rolling_resistance = 0.010;
  // Bullet suspension values are per unit chassis mass (platform notes): stiffness
  // 20 gives ~1.1 Hz heave and g/(4*20) = 0.12 m static sag.
  double suspension_stiffness = 20.0;
  double suspension_rest_m = 0.30;
  double damping_compression = 1.6, damping_relaxation = 2.4;
  PowertrainParams powertrain;
  BrakeParams brake;
  TyreParams tyre;

  // Distance from the centre of gravity forward to the front bumper (the simulator's
  // reference point for positions and gaps).
  double CgToFrontBumper() const { return cg_to_front_axle_m + front_overhang_m; }
};

// Names accepted by `plant.av_preset` / `plant.hv_preset`.
const std::vector<std::string>& VehiclePresetNames();
// Throws std::invalid_argument for an unknown name (the loader checks names first).
VehicleParams VehiclePreset(const std::string& name);

}  // namespace mixsim
