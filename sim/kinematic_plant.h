#pragma once

#include "sim/plant.h"

namespace mixsim {

// AVs by eq. (9), the HV by eq. (10b) at the speed its driver wants at t_{k+1}.
// Accelerations are saturated to [a_min, a_max]; speeds never go below 0 (a braking
// car stops, it does not reverse), and the acceleration that is logged is the one
// realised. The plant has no state of its own beyond the vehicles.
class KinematicPlant final : public Plant {
 public:
  explicit KinematicPlant(const WorldSpec& world) : world_(world) {}
  void Reset(SimState* state) override;
  void Advance(const Command& cmd, const DesiredMotion& hv, SimState* state,
               Command* applied) override;

 private:
  const WorldSpec& world_;
};

}  // namespace mixsim
