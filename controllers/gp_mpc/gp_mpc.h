// gp_mpc: eq. (17) with the learned HV model. Each step the FITC (or exact) GP is
// evaluated once per horizon step along the previous step's predicted HV and last-AV
// speeds (Sec. V-D); its mean shifts the HV position prediction (17d), its latent
// variance is propagated (17e) and tightens the AV-HV gap (17g) by Φ⁻¹(p_def)·sqrt(Σ).
// With those terms fixed per step the problem stays the nominal MPC's convex QP, so
// both share controllers/mpc/.
#pragma once

#include <memory>

#include "controllers/api/controller.h"
#include "controllers/mpc/platoon_mpc.h"
#include "models/arx_gp/arx_gp_model.h"

namespace mixsim {

struct GpMpcConfig {
  std::string model_path;   // required: a model file from `mixsim train`
  GpKind gp = GpKind::kFitc;
  double p_def = 0.95;      // satisfaction probability of the chance constraint (13)
};

class GpMpc final : public Controller {
 public:
  // `model` null: hv_prediction: model or oracle (the MPC's learner gives the variance).
  GpMpc(const ControllerContext& ctx, const MpcConfig& mpc, const GpMpcConfig& cfg,
        std::shared_ptr<const HvModel> model);
  int PreviewSteps() const override { return mpc_.horizon_steps(); }
  void Step(const Observation& obs, Command* cmd, Diagnostics* diag) override;
  void Reset() override;

  // The correction used by the last Step(), for tests.
  const HvCorrection& last_correction() const { return hv_; }

 private:
  // (v^H, v^{N_a}) at time k + j, j >= 0: measured for j = 0, else from the last
  // accepted plan (held at its last step beyond its end, or at the measurement
  // without a plan).
  void InputsAt(const Observation& obs, int j, double* v_hv, double* v_av) const;

  ControllerContext ctx_;
  GpMpcConfig cfg_;
  std::shared_ptr<const HvModel> model_;
  GpWorkspace ws_;
  PlatoonMpc mpc_;
  HvCorrection hv_;
};

std::unique_ptr<Controller> CreateGpMpc(const ControllerContext& ctx, const Params& params);

// Without a residual_model file: the residual is the model's own OU disturbance (the
// unexplained acceleration eta, learned online from what the MPC measures; no f).
std::shared_ptr<const ResidualGp> UnexplainedAccelerationOnly(const IdmHuman& human);

}  // namespace mixsim
