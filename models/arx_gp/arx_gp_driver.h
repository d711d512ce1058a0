// Driver type `arx_gp`: the paper's eq. (10a) from a model file (mixsim train).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>

#include "models/arx_gp/arx_gp_model.h"
#include "models/driver_model.h"

namespace mixsim {

enum class GpDriverMode { kMean, kSample };
std::optional<GpDriverMode> ParseGpDriverMode(std::string_view name);  // "mean" | "sample"

struct GpDriverOptions {
  GpKind gp = GpKind::kFitc;
  GpDriverMode mode = GpDriverMode::kMean;
  std::uint64_t seed = 1;  // kSample: the stream restarts from it at every Reset()
  // kSample draws g from N(mean, Sigma^d); with this set, from N(mean, Sigma^d + sigma_n^2).
  bool sample_includes_noise = false;
};

// Eq. (10a) as a driver: v^H_{k+1} = ARX(own ARX history, v^{N_a}_k) + g(v~^H_k, v^{N_a}_k).
// The ARX runs on its own unclamped outputs, exactly as ArxDriver (so gp = none is
// ArxDriver, and it shares ArxDriver's memory layout); the GP sees the driver's own
// speed v~^H_k from DriverInput::v_mps, as it was fitted on measured speeds
// (models/hitl_data.h). On the kinematic plant that speed is the driver's previous
// returned (clamped >= 0) output, so this is eq. (10a) run on its own outputs; on the
// physics plant it is the car's real speed.
//
// DriverState::rng: kSample's stream, reseeded from options.seed at every Reset().
class ArxGpDriver final : public DriverModel {
 public:
  ArxGpDriver(std::shared_ptr<const HvModel> model, const GpDriverOptions& options = {});
  void Reset(const DriverInput& at_start, DriverState* state) const override;
  DesiredMotion Step(const DriverInput& in, DriverState* state) const override;

 private:
  std::shared_ptr<const HvModel> model_;
  GpDriverOptions options_;
  // Scratch for the GP prediction only: it carries nothing from one step to the next.
  mutable GpWorkspace ws_;
};

}  // namespace mixsim
