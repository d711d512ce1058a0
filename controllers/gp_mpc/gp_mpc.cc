#include "controllers/gp_mpc/gp_mpc.h"

#include <algorithm>
#include <cmath>

#include "common/normal_quantile.h"
#include "models/arx_gp/model_file.h"
#include "models/residual_gp/model_file.h"

namespace mixsim {

GpMpc::GpMpc(const ControllerContext& ctx, const MpcConfig& mpc, const GpMpcConfig& cfg,
             std::shared_ptr<const HvModel> model)
    : ctx_(ctx), cfg_(cfg), model_(std::move(model)),
      ws_(model_ ? model_->MakeWorkspace(cfg.gp) : GpWorkspace{}), mpc_(ctx, mpc) {
  const int n = mpc.horizon_steps;
  hv_.mean_offset_mps.assign(n, 0.0);
  hv_.variance_m2ps2.assign(n, 0.0);
  hv_.quantile = NormalQuantile(cfg.p_def);
}

void GpMpc::Reset() {
  mpc_.Reset();
  std::fill(hv_.mean_offset_mps.begin(), hv_.mean_offset_mps.end(), 0.0);
  std::fill(hv_.variance_m2ps2.begin(), hv_.variance_m2ps2.end(), 0.0);
}

void GpMpc::InputsAt(const Observation& obs, int j, double* v_hv, double* v_av) const {
  if (j == 0) {
    *v_hv = obs.hv_v_mps;
    *v_av = obs.last_av_v_hist_mps[0];
    return;
  }
  const MpcPlan* plan = mpc_.last_plan();
  if (!plan) {
    *v_hv = obs.hv_v_mps;
    *v_av = obs.last_av_v_hist_mps[0];
    return;
  }
  // The plan was made at step k - age: its hv_v_mps[i] is v^H at that step + i
  // (i = 0..N-1) and its v_mps[av][i] is the AV's speed at that step + i + 1.
  const int age = mpc_.plan_age_steps() + 1;  // it was accepted before this step
  const int n = plan->steps;
  const int hv_i = std::min(j + age, n - 1);
  const int av_i = std::min(j + age - 1, n - 1);
  *v_hv = plan->hv_v_mps[hv_i];
  *v_av = plan->v_mps[(ctx_.num_avs - 1) * n + av_i];
}

void GpMpc::Step(const Observation& obs, Command* cmd, Diagnostics* diag) {
  if (!model_) {  // hv_prediction: model or oracle: the MPC's learner gives mean and variance
    mpc_.Step(obs, hv_, cmd, diag);
    return;
  }
  const int n = mpc_.horizon_steps();
  // (17d)/(17e) at step i use the GP at i - 1: i = 0 takes the measured k - 1, the
  // others the previous plan shifted to this step (Sec. V-D: one GP evaluation per
  // horizon step, along a trajectory known before the solve).
  for (int i = 0; i < n; ++i) {
    double v_hv = 0.0, v_av = 0.0;
    if (i == 0) {
      v_hv = obs.hv_v_hist_mps[1];
      v_av = obs.last_av_v_hist_mps[1];
    } else {
      InputsAt(obs, i - 1, &v_hv, &v_av);
    }
    const GpPrediction g = model_->Correction(cfg_.gp, std::max(0.0, v_hv), std::max(0.0, v_av), &ws_);
    hv_.mean_offset_mps[i] = g.mean;
    // The paper's code added a standard deviation here; (12d) needs the variance.
    hv_.variance_m2ps2[i] = g.latent_var;
  }
  mpc_.Step(obs, hv_, cmd, diag);
}

std::shared_ptr<const ResidualGp> UnexplainedAccelerationOnly(const IdmHuman& human) {
  ResidualGpParams p;
  p.ou_std_mps2 = human.ou.sigma_mps2;
  p.ou_theta_s = human.ou.theta_s;
  // What no OU process explains; small, so that the model's own OU is the variance. With
  // no inducing inputs f is white noise of variance sigma_f^2 at every input (FITC's
  // lambda(x) = k(x, x)): small too, or it would stand in for eta's fast part.
  p.white_std_mps2 = 0.01;
  p.signal_std_mps2 = 0.01;
  return std::make_shared<const ResidualGp>(p);
}

std::unique_ptr<Controller> CreateGpMpc(const ControllerContext& ctx, const Params& params) {
  ParamReader r(params);
  const bool own_arx = r.Has("arx_c") || r.Has("arx_b");
  MpcConfig mpc = ReadMpcConfig(&r, ctx);
  GpMpcConfig cfg;
  cfg.p_def = r.Double("p_def", cfg.p_def, 0.5, 0.999999);
  if (cfg.p_def <= 0.5) r.Fail("p_def", "expected a probability in (0.5, 1), got 0.5");
  if (mpc.hv_prediction != HvPredictionKind::kArx) {
    // The MPC's model of the human predicts it, and what the MPC learns of this human
    // online gives the variance (human_predictor.h, models/residual_gp/).
    for (const char* key : {"model", "gp"}) {
      if (r.Has(key)) {
        r.Fail(key, std::string("only with hv_prediction: arx (the paper's ARX+GP); with hv_prediction: ") +
                        ToString(mpc.hv_prediction) + " the MPC predicts with hv_model and learns residual_model");
      }
    }
    // The oracle knows the human's profile: it learns eta alone, and a residual_model the
    // world names for its model mode is not read. `none`: eta alone in either mode.
    if (r.Has("residual_model") &&
        (mpc.hv_prediction == HvPredictionKind::kOracle || r.String("residual_model", "") == "none")) {
      r.Use("residual_model");
      mpc.residual = UnexplainedAccelerationOnly(*mpc.hv_model);
    } else if (r.Has("residual_model")) {
      const std::string path = r.Path("residual_model", "");
      mpc.residual = std::make_shared<const ResidualGp>(ReadResidualGpModel(path).params);
    } else {
      mpc.residual = UnexplainedAccelerationOnly(*mpc.hv_model);
    }
    r.Finish();
    try {
      return std::make_unique<GpMpc>(ctx, mpc, cfg, nullptr);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(params.mark, "controller", e.what());
    }
  }
  if (r.Has("residual_model")) r.Fail("residual_model", "only with hv_prediction: model");
  r.Require("model", "the path of a model file written by mixsim train, e.g. ../models/hv_hitl.yaml");
  cfg.model_path = r.Path("model", "");
  cfg.gp = *ParseGpKind(r.Choice("gp", "fitc", {"fitc", "exact"}));
  r.Finish();
  auto model = std::make_shared<const HvModel>(ReadHvModel(cfg.model_path));
  if (!own_arx) {
    // The model's own ARX, so the MPC predicts the driver it was trained around.
    mpc.arx_c = model->arx().c;
    mpc.arx_b = model->arx().b;
  }
  return std::make_unique<GpMpc>(ctx, mpc, cfg, std::move(model));
}

}  // namespace mixsim
