#include "controllers/gp_mpc/gp_mpc.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/normal_quantile.h"

namespace mixsim {
namespace {


ParamEntry Entry(const std::string& k, const std::string& v) {
  ParamEntry e;
  e.key = k;
  e.values = {v};
  return e;
}

class GpMpcTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ctx_.num_avs = 2;
    ctx_.dt_s = 0.1;
    ctx_.delta_m = 10.0;
    Params p;
    p.entries = {Entry("model", std::string(MIXSIM_SOURCE_DIR) + "/models/hv_hitl.yaml"),
                 Entry("horizon_steps", "10"), Entry("hv_prediction", "arx"),
                 Entry("terminal_safe_stop", "false")};
    controller_ = CreateGpMpc(ctx_, p);
  }
  Observation Cruise(double gap_hv_m, double v_hv) const {
    Observation o;
    o.av_p_m = {30.0, 15.0};
    o.av_v_mps = {15.0, 15.0};
    o.av_a_mps2 = {0.0, 0.0};
    o.hv_p_m = 15.0 - gap_hv_m;
    o.hv_v_mps = v_hv;
    o.hv_v_hist_mps.fill(v_hv);
    o.last_av_v_hist_mps.fill(15.0);
    o.v_ref_mps.assign(10, 12.0);
    return o;
  }
  ControllerContext ctx_;
  std::unique_ptr<Controller> controller_;
};

// (17e) propagates the GP's variance (not its standard deviation, as the paper's code
// did), and (17g) holds along the horizon with the Φ⁻¹(0.95) tightening.
TEST_F(GpMpcTest, PlanSatisfiesTheTightenedConstraintWithPropagatedVariance) {
  auto* gp = dynamic_cast<GpMpc*>(controller_.get());
  ASSERT_NE(gp, nullptr);
  Observation obs = Cruise(25.0, 15.0);
  Command cmd;
  for (int k = 0; k < 5; ++k) {  // a few steps so that later ones use the previous plan
    Diagnostics d;
    controller_->Step(obs, &cmd, &d);
    ASSERT_EQ(d.status, SolveStatus::kOptimal) << d.message;
    ASSERT_EQ(d.plan_steps, 10);
    const HvCorrection& c = gp->last_correction();
    double sigma = 0.0;
    const double z = NormalQuantile(0.95);
    for (int i = 0; i < d.plan_steps; ++i) {
      ASSERT_GT(c.variance_m2ps2[i], 0.0);
      sigma += 0.01 * c.variance_m2ps2[i];  // Σ_{i+1} = Σ_i + T² Σ^d_i
      EXPECT_NEAR(d.plan_hv_std_m[i], std::sqrt(sigma), 1e-9) << "i = " << i;
      if (i + 1 >= 2) {  // gap rows from the second predicted step
        const double gap = d.plan_av_p_m[1 * 10 + i] - d.plan_hv_p_m[i];
        EXPECT_GE(gap, 10.0 + z * std::sqrt(sigma) - 1e-6) << "i = " << i;
      }
    }
    EXPECT_DOUBLE_EQ(d.slack_max_m, 0.0);
    // Advance the observation by the kinematic model, HV at constant speed.
    for (int a = 0; a < 2; ++a) {
      obs.av_p_m[a] += 0.1 * obs.av_v_mps[a];
      obs.av_v_mps[a] += 0.1 * cmd.av_a_mps2[a];
    }
    obs.hv_p_m += 0.1 * obs.hv_v_mps;
    for (int h = 3; h > 0; --h) obs.last_av_v_hist_mps[h] = obs.last_av_v_hist_mps[h - 1];
    obs.last_av_v_hist_mps[0] = obs.av_v_mps[1];
  }
}

TEST_F(GpMpcTest, RejectsBadParameters) {
  Params p;
  p.key_path = "controller.params";
  p.entries = {Entry("model", std::string(MIXSIM_SOURCE_DIR) + "/models/hv_hitl.yaml"),
               Entry("hv_prediction", "arx"), Entry("p_def", "1.5")};
  try {
    CreateGpMpc(ctx_, p);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "controller.params.p_def: expected a number in [0.5, 0.999999], got 1.5");
  }
  Params q;
  q.key_path = "controller.params";
  q.entries = {Entry("hv_prediction", "arx")};
  try {
    CreateGpMpc(ctx_, q);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "controller.params.model: missing key; expected the path of a model file "
                           "written by mixsim train, e.g. ../models/hv_hitl.yaml");
  }
  // With the MPC's own model of the human, the paper's GP file is refused.
  Params r;
  r.key_path = "controller.params";
  r.entries = {Entry("hv_prediction", "model"), Entry("hv_model", std::string(MIXSIM_SOURCE_DIR) + "/models/human_hitl.yaml"),
               Entry("model", std::string(MIXSIM_SOURCE_DIR) + "/models/hv_hitl.yaml")};
  try {
    CreateGpMpc(ctx_, r);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "controller.params.model: only with hv_prediction: arx (the paper's ARX+GP); with "
                           "hv_prediction: model the MPC predicts with hv_model and learns residual_model");
  }
}

}  // namespace
}  // namespace mixsim
