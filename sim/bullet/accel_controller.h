// Low-level longitudinal control: an acceleration target becomes throttle or brake
// by feed-forward (equivalent mass times target plus the road load the drivetrain
// computes) and a PI loop on the acceleration error, saturated to the pedals with
// conditional-integration anti-windup. Runs at the physics rate. The controller holds
// only its parameters; its PI state is in SimState::low_level.
#pragma once

#include "sim/bullet/drivetrain.h"
#include "sim/sim_state.h"

namespace mixsim {

struct Pedals {
  double throttle = 0.0, brake = 0.0;
};

class AccelController {
 public:
  // Gains per unit mass: kp in (m/s^2)/(m/s^2), ki in 1/s acting on the integrated
  // acceleration error (a speed error).
  AccelController(const VehicleParams& p, double kp, double ki);
  // The state at rest-or-cruise speed `v_mps`.
  static AccelControllerState Start(double v_mps);
  // `grade_rad`: the road grade under the car (> 0 uphill), for the feed-forward.
  Pedals Step(double a_target_mps2, double v_mps, double grade_rad, double dt_s,
              const Drivetrain& d, AccelControllerState* state) const;

 private:
  VehicleParams p_;
  double kp_, ki_;
};

}  // namespace mixsim
