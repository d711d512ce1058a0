// Driver type `arx`: the ARX of eq. (2) run on its own past outputs, driven by the
// speed of the vehicle ahead (the last AV). It ignores its own measured speed and the
// gap: the paper identified it on its own outputs, from speeds only.
#pragma once

#include "models/arx.h"
#include "models/driver_model.h"

namespace mixsim {

// The returned speed is clamped at >= 0 (a car does not reverse because its driver
// brakes), but the history keeps the linear model's own values: the Padé-delay ARX dips
// slightly below zero right after a step, and feeding the clamped value back would
// change its dynamics (the unit-step overshoot grows from 25 % to 61 %;
// tests/models/arx/arx_driver_test.cc).
//
// DriverState::memory: [0..3] v^H_k .. v^H_{k-3} (own unclamped outputs),
// [4..7] v^{N_a}_{k-1} .. v^{N_a}_{k-4}, [8] the last returned (clamped) speed.
class ArxDriver final : public DriverModel {
 public:
  explicit ArxDriver(const ArxCoefficients& arx) : arx_(arx) {}
  void Reset(const DriverInput& at_start, DriverState* state) const override;
  DesiredMotion Step(const DriverInput& in, DriverState* state) const override;

 private:
  ArxCoefficients arx_;
};

// The ARX memory layout, shared with the arx_gp driver (which runs the same ARX).
struct ArxMemory {
  static constexpr int kY = 0, kU = 4, kOut = 8, kSize = 9;
  static void Reset(double hv_v0_mps, double front_v0_mps, std::vector<double>* m);
  // Pushes u = v^{N_a}_k, runs eq. (2) for v^H_{k+1}, pushes it; returns it (unclamped).
  static double Advance(const ArxCoefficients& arx, double front_v_mps, std::vector<double>* m);
};

}  // namespace mixsim
