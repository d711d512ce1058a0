// controllers/mpc/mpc_config.cc: strict parameter reading, exact messages.
#include "tests/controllers/mpc/fixtures.h"

namespace mixsim {
namespace {

using namespace mpc_test;  // NOLINT(build/namespaces): test fixtures only

TEST(NominalMpcParams, Defaults) {
  const std::unique_ptr<Controller> c = CreateNominalMpc(Context(2), Params{});
  EXPECT_EQ(c->PreviewSteps(), 6);
  const Params none;
  ParamReader r(none);  // keeps a reference: no temporary
  const MpcConfig cfg = ReadMpcConfig(&r, Context(2));
  EXPECT_EQ(cfg.q_ref, 5.0);
  EXPECT_EQ(cfg.q_follow, 5.0);
  EXPECT_EQ(cfg.r_acc, 10.0);
  EXPECT_EQ(cfg.gap_from_step, 2);
  EXPECT_EQ(cfg.ResolvedFormulation(), QpFormulation::kCondensed);
  EXPECT_EQ(cfg.arx_c, ArxCoefficients::Paper().c);
  EXPECT_EQ(cfg.arx_b, ArxCoefficients::Paper().b);
}

TEST(NominalMpcParams, ReadsEveryKey) {
  const Params p = MakeParams({{"horizon_steps", {"25"}},
                               {"q_ref", {"1.5"}},
                               {"q_follow", {"2"}},
                               {"r_acc", {"3"}},
                               {"q_dv", {"0.5"}},
                               {"q_da", {"0.25"}},
                               {"slack_weight", {"1000"}},
                               {"gap_from_step", {"3"}},
                               {"tol", {"1e-7"}},
                               {"max_iter", {"50"}},
                               {"warm_start", {"false"}},
                               {"formulation", {"full"}},
                               {"arx_c", {"1", "2", "3", "4"}},
                               {"arx_b", {"5", "6", "7", "8"}},
                               {"fallback_time_gap_s", {"0.3"}},
                               {"fallback_brake_mps2", {"1.5"}}});
  ParamReader r(p);
  const MpcConfig c = ReadMpcConfig(&r, Context(2));
  EXPECT_NO_THROW(r.Finish());
  EXPECT_EQ(c.horizon_steps, 25);
  EXPECT_EQ(c.q_ref, 1.5);
  EXPECT_EQ(c.q_follow, 2.0);
  EXPECT_EQ(c.r_acc, 3.0);
  EXPECT_EQ(c.q_dv, 0.5);
  EXPECT_EQ(c.q_da, 0.25);
  EXPECT_EQ(c.slack_weight, 1000.0);
  EXPECT_EQ(c.gap_from_step, 3);
  EXPECT_EQ(c.tol, 1e-7);
  EXPECT_EQ(c.max_iter, 50);
  EXPECT_FALSE(c.warm_start);
  EXPECT_EQ(c.formulation, QpFormulation::kFull);
  EXPECT_EQ(c.arx_c, (std::array<double, 4>{1, 2, 3, 4}));
  EXPECT_EQ(c.arx_b, (std::array<double, 4>{5, 6, 7, 8}));
  EXPECT_EQ(c.fallback_time_gap_s, 0.3);
  EXPECT_EQ(c.fallback_brake_mps2, 1.5);
  EXPECT_EQ(CreateNominalMpc(Context(2), p)->PreviewSteps(), 25);
}

TEST(NominalMpcParams, ExactErrorMessages) {
  EXPECT_EQ(CreateError(MakeParams({{"horizon_steps", {"0"}}})),
            "w.yaml:8:5: controller.params.horizon_steps: expected an integer in [1, 200], got 0");
  EXPECT_EQ(CreateError(MakeParams({{"horizon_steps", {"six"}}})),
            "w.yaml:8:5: controller.params.horizon_steps: expected an integer in [1, 200], got 'six'");
  EXPECT_EQ(CreateError(MakeParams({{"horizon", {"6"}}})),
            "w.yaml:8:3: controller.params.horizon: unknown key; expected one of horizon_steps, q_ref, "
            "q_follow, r_acc, r_acc_last, q_dv, q_da, slack_weight, gap_margin_m, gap_from_step, slack_tolerance_m, "
            "terminal_safe_stop, terminal_set, spacing, spacing_gap_m, spacing_time_gap_s, q_spacing, "
            "hv_prediction, hv_model, hv_model_profile, tol, max_iter, warm_start, formulation, "
            "arx_c, arx_b, fallback_time_gap_s, fallback_brake_mps2, got 'horizon'");
  EXPECT_EQ(CreateError(MakeParams({{"r_acc", {"0"}}})),
            "w.yaml:8:5: controller.params.r_acc: expected a number > 0, got 0");
  EXPECT_EQ(CreateError(MakeParams({{"q_ref", {"-1"}}})),
            "w.yaml:8:5: controller.params.q_ref: expected a number >= 0, got -1");
  EXPECT_EQ(CreateError(MakeParams({{"slack_weight", {"0"}}})),
            "w.yaml:8:5: controller.params.slack_weight: expected a number > 0, got 0");
  EXPECT_EQ(CreateError(MakeParams({{"gap_from_step", {"0"}}})),
            "w.yaml:8:5: controller.params.gap_from_step: expected an integer in [1, 200], got 0");
  EXPECT_EQ(CreateError(MakeParams({{"max_iter", {"0"}}})),
            "w.yaml:8:5: controller.params.max_iter: expected an integer in [1, 100000], got 0");
  EXPECT_EQ(CreateError(MakeParams({{"arx_c", {"1", "2", "3"}}})),
            "w.yaml:8:5: controller.params.arx_c: expected a list of 4 numbers, got 3");
  EXPECT_EQ(CreateError(MakeParams({{"arx_b", {"0.1"}}})),
            "w.yaml:8:5: controller.params.arx_b: expected a list of 4 numbers, got a scalar");
  EXPECT_EQ(CreateError(MakeParams({{"formulation", {"dense"}}})),
            "w.yaml:8:5: controller.params.formulation: expected auto, full or condensed, got 'dense'");
  EXPECT_EQ(CreateError(MakeParams({{"warm_start", {"yes"}}})),
            "w.yaml:8:5: controller.params.warm_start: expected true or false, got 'yes'");
  EXPECT_EQ(CreateError(MakeParams({{"spacing", {"tight"}}})),
            "w.yaml:8:5: controller.params.spacing: expected none, constant or time_gap, got 'tight'");
  EXPECT_EQ(CreateError(MakeParams({{"spacing_gap_m", {"5"}}})),
            "w.yaml:8:5: controller.params.spacing_gap_m: expected a number in [10, 1000], got 5");
  EXPECT_EQ(CreateError(MakeParams({{"terminal_set", {"none"}}})),
            "w.yaml:8:5: controller.params.terminal_set: expected braking or speed_order, got 'none'");
}

// The MPC's model of the human is its own: a model file its parameters name, or, as a
// labelled diagnostic, the true human the host hands it. The world's driver is no option.
TEST(NominalMpcParams, HvPredictionMessages) {
  const std::string model = std::string(MIXSIM_SOURCE_DIR) + "/models/human_hitl.yaml";
  EXPECT_EQ(CreateError(MakeParams({{"hv_prediction", {"driver"}}})),
            "w.yaml:8:5: controller.params.hv_prediction: 'driver' predicted the human with the world's own driver, "
            "which no controller sees any more; write hv_prediction: model with hv_model: <a model file, e.g. "
            "../models/human_hitl.yaml> (the controller's own prior), or oracle (the true human, a diagnostic)");
  EXPECT_EQ(CreateError(MakeParams({{"hv_prediction", {"model"}}})),
            "w.yaml:7:3: controller.params.hv_model: missing key; expected the controller's model of the human with "
            "hv_prediction: model, a model file of mixsim train --type idm or gap_learned, e.g. "
            "../models/human_hitl.yaml");
  EXPECT_EQ(CreateError(MakeParams({{"hv_prediction", {"model"}}, {"hv_model", {model}}, {"hv_model_profile", {"XY"}}})),
            "w.yaml:10:5: controller.params.hv_model_profile: expected one of pooled, RZ, YN, ZH, got 'XY'");
  EXPECT_EQ(CreateError(MakeParams({{"hv_model", {model}}})),
            "w.yaml:8:5: controller.params.hv_model: only with hv_prediction: model or oracle");
  EXPECT_EQ(CreateError(MakeParams({{"hv_prediction", {"oracle"}}})),
            "w.yaml:8:5: controller.params.hv_prediction: the host handed no oracle: mixsim hands the true human to a "
            "controller only for idm and gap_learned humans (hv.driver.type)");
  EXPECT_EQ(CreateError(MakeParams({{"hv_prediction", {"model"}}, {"hv_model", {model}}})), "no error");
}

TEST(NominalMpcParams, ContextWithoutAvsIsAConfigError) {
  try {
    CreateNominalMpc(Context(0), Params{});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "controller: platoon mpc: needs at least one AV");
  }
}


}  // namespace
}  // namespace mixsim
