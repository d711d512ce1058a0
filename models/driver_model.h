// The human-driver interface: what a driver sees at t_k (what a human in the HV sees:
// its own speed, the car ahead and the gap to it) and the motion it wants over the
// next control period. The simulation calls Step() once per control period and hands
// the result to whichever plant runs; the plant's vehicle (and on the physics plant its
// pedal loop) delivers it.
//
// A DriverModel is constant after construction and holds no run state: everything a
// driver remembers (its ARX history, its random stream) lives in a DriverState, which
// is part of SimState. Resetting the state restarts the driver exactly.
#pragma once

#include <random>
#include <vector>

namespace mixsim {

struct DriverInput {
  double v_mps = 0.0;         // own speed at t_k
  double front_v_mps = 0.0;   // the vehicle ahead at t_k
  double front_a_mps2 = 0.0;  // the vehicle ahead over [t_{k-1}, t_k] (0 at the start)
  // Bumper to bumper at t_k: the rear of the vehicle ahead minus the own front,
  // p_front - length_front - p_own (positions are front bumpers; sim/metrics.cc).
  double gap_m = 0.0;
  double dt_s = 0.1;  // the control period
};

// The motion a driver wants over [t_k, t_{k+1}): a speed ramp from v_start_mps at t_k
// to v_end_mps at t_{k+1} with a_mps2 = (v_end_mps - v_start_mps) / dt_s. A plant that
// can follow any speed takes v_end_mps (the kinematic plant, eq. 10b); a plant with a
// low level follows the ramp (the Bullet HV's pedal loop).
struct DesiredMotion {
  double v_start_mps = 0.0;
  double v_end_mps = 0.0;
  double a_mps2 = 0.0;
};

// Everything a driver remembers between steps. `memory` is laid out by the driver
// type (each documents its own), `rng` is the driver's own random stream.
struct DriverState {
  std::vector<double> memory;
  std::mt19937_64 rng;
};

class DriverModel {
 public:
  virtual ~DriverModel() = default;
  // Starts from rest-or-cruise at t = 0: `at_start` is what the driver sees then.
  virtual void Reset(const DriverInput& at_start, DriverState* state) const = 0;
  // One control period: what the driver wants over [t_k, t_{k+1}).
  virtual DesiredMotion Step(const DriverInput& in, DriverState* state) const = 0;
};

}  // namespace mixsim
