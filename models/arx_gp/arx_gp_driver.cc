#include "models/arx_gp/arx_gp_driver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "models/arx/arx_driver.h"
#include "models/gp_train.h"

namespace mixsim {

std::optional<GpDriverMode> ParseGpDriverMode(std::string_view name) {
  if (name == "mean") return GpDriverMode::kMean;
  if (name == "sample") return GpDriverMode::kSample;
  return std::nullopt;
}

ArxGpDriver::ArxGpDriver(std::shared_ptr<const HvModel> model, const GpDriverOptions& options)
    : model_(std::move(model)), options_(options) {
  if (!model_) throw std::invalid_argument("ArxGpDriver: no model");
  ws_ = model_->MakeWorkspace(options_.gp);
}

void ArxGpDriver::Reset(const DriverInput& at_start, DriverState* s) const {
  ArxMemory::Reset(at_start.v_mps, at_start.front_v_mps, &s->memory);
  s->rng.seed(options_.seed);
}

DesiredMotion ArxGpDriver::Step(const DriverInput& in, DriverState* s) const {
  // (10a): the GP sees (v~^H_k, v^{N_a}_k) while the ARX advances v^H_{k+1}.
  const double v_arx = ArxMemory::Advance(model_->arx(), in.front_v_mps, &s->memory);
  double g = 0.0;
  if (options_.gp != GpKind::kNone) {
    if (options_.mode == GpDriverMode::kMean && options_.gp == GpKind::kExact) {
      g = model_->CorrectionMean(options_.gp, in.v_mps, in.front_v_mps, &ws_);
    } else {
      const GpPrediction p = model_->Correction(options_.gp, in.v_mps, in.front_v_mps, &ws_);
      g = p.mean;
      if (options_.mode == GpDriverMode::kSample) {
        const double var =
            p.latent_var + (options_.sample_includes_noise ? model_->exact().noise_var() : 0.0);
        g += std::sqrt(var) * StandardNormal(&s->rng);
      }
    }
  }
  DesiredMotion d;
  d.v_start_mps = s->memory[ArxMemory::kOut];
  d.v_end_mps = std::max(0.0, v_arx + g);
  d.a_mps2 = (d.v_end_mps - d.v_start_mps) / in.dt_s;
  s->memory[ArxMemory::kOut] = d.v_end_mps;
  return d;
}

}  // namespace mixsim
