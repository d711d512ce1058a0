// The human-driver interface the simulator drives the HV with. The ARX driver of
// eq. (2) is the first implementation; the learned ARX+GP driver (eq. 10) plugs
// in through the same interface.
#pragma once

#include <memory>

#include "models/arx.h"

namespace mixsim {

class DriverModel {
 public:
  virtual ~DriverModel() = default;
  // Starts from rest-or-cruise history: every past sample equals the initial speeds.
  virtual void Reset(double hv_v0_mps, double last_av_v0_mps) = 0;
  // Advances one sample: given the last AV's speed at step k, returns the HV's
  // speed at step k+1 (its own history holds v^H_k .. v^H_{k-3}).
  virtual double Step(double last_av_v_mps) = 0;
  // The HV's real speed at step k, for a plant whose car does not do exactly what its
  // driver wants (the physics plant); called before Step(). Only inputs that the
  // identification protocol measured take it: the GP's v~^H_k in eq. (10a), fitted on
  // logged speeds (models/hitl_data.h). The ARX of eq. (2) was identified running on
  // its own outputs, so it ignores it. The kinematic plant never calls it.
  virtual void PerceiveOwnSpeed(double /*hv_v_mps*/) {}
};

// The ARX of eq. (2) run on its own past outputs. The returned speed is clamped at
// >= 0 (a car does not reverse because its driver brakes), but the history keeps the
// linear model's own values: the Padé-delay ARX dips slightly below zero right after a
// step, and feeding the clamped value back would change its dynamics (the unit-step
// overshoot grows from 25 % to 61 %; tests/models/arx_test.cc).
class ArxDriver final : public DriverModel {
 public:
  explicit ArxDriver(const ArxCoefficients& arx) : arx_(arx) {}
  void Reset(double hv_v0_mps, double last_av_v0_mps) override;
  double Step(double last_av_v_mps) override;

 private:
  ArxCoefficients arx_;
  History4 y_{};  // v^H_k .. v^H_{k-3}
  History4 u_{};  // v^{N_a}_{k-1} .. v^{N_a}_{k-4}
};

}  // namespace mixsim
