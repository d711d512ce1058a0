#pragma once

#include <memory>
#include <vector>

#include "models/driver_model.h"
#include "sim/bullet/accel_controller.h"
#include "sim/bullet/physics_world.h"
#include "sim/plant.h"

namespace mixsim {

// The vehicles as Bullet rigid bodies with our drivetrains (world.plant, type bullet).
// Each control period is dt_s / physics_dt_s physics steps. AVs track the commanded
// acceleration (saturated to the limits) with AccelController; the HV's driver model
// gives a desired speed at t_{k+1}, which its pedal controller follows through a
// first-order reaction lag. Logged accelerations are realised ones; commands and
// pedals are in SimState::telemetry.
class BulletPlant final : public Plant {
 public:
  BulletPlant(const WorldSpec& world, std::unique_ptr<DriverModel> driver);
  ~BulletPlant() override;
  void Reset(SimState* state) override;
  void Advance(const Command& cmd, SimState* state, Command* applied) override;

 private:
  void Observe(SimState* s) const;

  const WorldSpec& world_;
  std::unique_ptr<DriverModel> driver_;
  std::unique_ptr<PhysicsWorld> physics_;
  std::vector<AccelController> control_;  // av1..avN, hv
  double hv_a_lagged_ = 0.0;
  double hv_v_desired_prev_ = 0.0;  // the driver model's speed at t_k
  int substeps_ = 1;
};

}  // namespace mixsim
