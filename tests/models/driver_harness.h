// Drives a DriverModel step by step with its own DriverState, as the simulation does,
// for tests that feed it a leading speed by hand.
#pragma once

#include <optional>

#include "models/driver_model.h"

namespace mixsim {

class DriverHarness {
 public:
  explicit DriverHarness(const DriverModel& model) : model_(model) {}
  void Reset(double v0_mps, double front_v0_mps) {
    in_ = DriverInput{};
    in_.v_mps = v0_mps;
    in_.front_v_mps = front_v0_mps;
    model_.Reset(in_, &state_);
    last_mps_ = v0_mps;
  }
  // The driver's speed at t_{k+1}. Its own speed at t_k is its previous output (the
  // kinematic plant) unless `perceived_mps` says otherwise (a car that lags its driver).
  double Step(double front_v_mps, std::optional<double> perceived_mps = std::nullopt) {
    in_.front_v_mps = front_v_mps;
    in_.v_mps = perceived_mps ? *perceived_mps : last_mps_;
    last_mps_ = model_.Step(in_, &state_).v_end_mps;
    return last_mps_;
  }

 private:
  const DriverModel& model_;
  DriverState state_;
  DriverInput in_;
  double last_mps_ = 0.0;
};

}  // namespace mixsim
