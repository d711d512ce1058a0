#include "models/arx_gp/arx_gp_model.h"

#include <stdexcept>

namespace mixsim {

std::optional<GpKind> ParseGpKind(std::string_view name) {
  if (name == "exact") return GpKind::kExact;
  if (name == "fitc") return GpKind::kFitc;
  if (name == "none") return GpKind::kNone;
  return std::nullopt;
}

const char* GpKindName(GpKind kind) {
  switch (kind) {
    case GpKind::kExact:
      return "exact";
    case GpKind::kFitc:
      return "fitc";
    case GpKind::kNone:
      return "none";
  }
  return "?";
}

// ---------------------------------------------------------------- HvModel

HvModel::HvModel(const ArxCoefficients& arx, const GpHyperparameters& hyp, Eigen::MatrixXd inputs,
                 Eigen::VectorXd targets, Eigen::MatrixXd inducing, HvModelProvenance provenance,
                 const FitcOptions& fitc_options)
    : arx_(arx),
      hyp_(hyp),
      inputs_(std::move(inputs)),
      targets_(std::move(targets)),
      inducing_(std::move(inducing)),
      provenance_(std::move(provenance)),
      fitc_options_(fitc_options) {
  if (hyp_.dim() != 2 || inputs_.cols() != 2 || inducing_.cols() != 2) {
    throw std::invalid_argument(
        "hv_model: the GP input is (v^H_{k-1}, v^{N_a}_{k-1}): expected 2 length scales and "
        "2-column inputs and inducing inputs");
  }
  exact_ = ExactGp(hyp_, inputs_, targets_);
  fitc_ = FitcGp(hyp_, inputs_, targets_, inducing_, fitc_options_);
}

GpWorkspace HvModel::MakeWorkspace(GpKind kind) const {
  switch (kind) {
    case GpKind::kExact:
      return exact_.MakeWorkspace();
    case GpKind::kFitc:
      return fitc_.MakeWorkspace();
    case GpKind::kNone:
      break;
  }
  return {};
}

GpPrediction HvModel::Correction(GpKind kind, double hv_v_mps, double last_av_v_mps,
                                 GpWorkspace* ws) const {
  const double a[2] = {hv_v_mps, last_av_v_mps};  // a = (v^H, v^{N_a}), eq. (4)
  GpWorkspace local;
  if (ws == nullptr) ws = &local;  // allocates; pass a workspace in hot loops
  switch (kind) {
    case GpKind::kExact:
      return exact_.Predict(a, ws);
    case GpKind::kFitc:
      return fitc_.Predict(a, ws);
    case GpKind::kNone:
      break;
  }
  return {};
}

double HvModel::CorrectionMean(GpKind kind, double hv_v_mps, double last_av_v_mps,
                               GpWorkspace* ws) const {
  const double a[2] = {hv_v_mps, last_av_v_mps};
  GpWorkspace local;
  if (ws == nullptr) ws = &local;
  switch (kind) {
    case GpKind::kExact:
      return exact_.PredictMean(a, ws);
    case GpKind::kFitc:
      return fitc_.PredictMean(a, ws);
    case GpKind::kNone:
      break;
  }
  return 0.0;
}

}  // namespace mixsim
