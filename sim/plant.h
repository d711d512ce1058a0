// A plant advances the vehicles by one control period. The kinematic plant is the
// paper's own model; a physics plant (Bullet) plugs in here later.
#pragma once

#include "controllers/api/controller.h"
#include "sim/sim_state.h"
#include "sim/world_spec.h"

namespace mixsim {

class Plant {
 public:
  virtual ~Plant() = default;
  // Sets the state at t = 0 from the world.
  virtual void Reset(SimState* state) = 0;
  // Applies `cmd` over [t_k, t_{k+1}] and advances `state` to step k+1.
  // Commands are saturated to the vehicle limits; `applied` receives what was used.
  virtual void Advance(const Command& cmd, SimState* state, Command* applied) = 0;
};

}  // namespace mixsim
