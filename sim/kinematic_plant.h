#pragma once

#include <memory>

#include "models/driver_model.h"
#include "sim/plant.h"

namespace mixsim {

// AVs by eq. (9), the HV by its driver model and eq. (10b). Accelerations are
// saturated to [a_min, a_max]; speeds never go below 0 (a braking car stops, it
// does not reverse), and the acceleration that is logged is the one realised.
class KinematicPlant final : public Plant {
 public:
  KinematicPlant(const WorldSpec& world, std::unique_ptr<DriverModel> driver);
  void Reset(SimState* state) override;
  void Advance(const Command& cmd, SimState* state, Command* applied) override;

 private:
  const WorldSpec& world_;
  std::unique_ptr<DriverModel> driver_;
};

}  // namespace mixsim
