#include "models/arx_gp/model_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "common/error.h"
#include "tests/models/arx_gp/trained_model.h"

namespace mixsim {
namespace {

// Line numbers matter: the error tests below point into this text.
constexpr const char* kSmallModel = R"(format: mixsim-hv-model
version: 1
provenance:
  seed: 3
  first_sample: 4
  subsample: 5
  offset: 0
  restarts: 1
  inducing_points: 2
  exact_log_marginal_likelihood: -1.5
  fitc_log_marginal_likelihood: -1.75
  runs:
    - {file: "a.csv", rows_in_file: 10, rows_used: 8, pairs: 3, cut_at_collision: true}
arx:
  c: [-3.0227, 3.3543, -1.6329, 0.3014]
  b: [0.0063, -0.0303, 0.0495, -0.0254]
kernel:
  length_scale_mps: [3.0, 1.0]
  signal_std_mps: 2.0
  noise_std_mps: 0.5
fitc:
  jitter_rel: 1e-08
  inducing_inputs:
    - [10.0, 10.0]
    - [20.0, 19.0]
training_set:
  inputs:
    - [10.0, 11.0]
    - [15.0, 14.0]
    - [20.0, 21.0]
  targets:
    - 0.5
    - -0.25
    - 1.0
)";

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string LoadError(const std::string& yaml) {
  try {
    HvModelFromYaml(yaml, "m.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(HvModelFile, ReadsTheSmallModel) {
  const HvModel m = HvModelFromYaml(kSmallModel, "m.yaml");
  EXPECT_EQ(m.training_inputs().rows(), 3);
  EXPECT_EQ(m.inducing_inputs().rows(), 2);
  EXPECT_EQ(m.hyperparameters().length_scale[0], 3.0);
  EXPECT_EQ(m.hyperparameters().noise_std, 0.5);
  EXPECT_EQ(m.arx().c[1], 3.3543);
  EXPECT_EQ(m.training_targets()[1], -0.25);
  ASSERT_EQ(m.provenance().runs.size(), 1u);
  EXPECT_EQ(m.provenance().runs[0].file, "a.csv");
  EXPECT_TRUE(m.provenance().runs[0].cut_at_collision);
  EXPECT_EQ(m.provenance().seed, 3u);
  // Writing it back and reading again is a fixed point of the text.
  const std::string text = HvModelToYaml(m);
  EXPECT_EQ(HvModelToYaml(HvModelFromYaml(text, "again.yaml")), text);
}

TEST(HvModelFile, RoundTripPredictsBitForBit) {
  const std::shared_ptr<const HvModel> m = TrainedModel();
  const std::string path = ::testing::TempDir() + "/hv_model_roundtrip.yaml";
  WriteHvModel(*m, path);
  const HvModel back = ReadHvModel(path);
  EXPECT_EQ(back.hyperparameters().ToLog(), m->hyperparameters().ToLog());
  EXPECT_EQ(back.training_inputs(), m->training_inputs());
  EXPECT_EQ(back.training_targets(), m->training_targets());
  EXPECT_EQ(back.inducing_inputs(), m->inducing_inputs());
  EXPECT_EQ(back.fitc().weights(), m->fitc().weights());
  EXPECT_EQ(back.fitc().variance_matrix(), m->fitc().variance_matrix());
  EXPECT_EQ(back.provenance().runs[0].rows_used, m->provenance().runs[0].rows_used);
  EXPECT_EQ(back.provenance().exact_log_marginal_likelihood,
            m->provenance().exact_log_marginal_likelihood);
  for (const GpKind kind : {GpKind::kExact, GpKind::kFitc}) {
    GpWorkspace wa = m->MakeWorkspace(kind), wb = back.MakeWorkspace(kind);
    for (double hv = 0.0; hv <= 25.0; hv += 2.5)
      for (double av = 0.0; av <= 25.0; av += 2.5) {
        const GpPrediction a = m->Correction(kind, hv, av, &wa);
        const GpPrediction b = back.Correction(kind, hv, av, &wb);
        ASSERT_EQ(a.mean, b.mean) << GpKindName(kind) << " " << hv << " " << av;
        ASSERT_EQ(a.latent_var, b.latent_var) << GpKindName(kind) << " " << hv << " " << av;
      }
  }
}

TEST(HvModelFile, RejectsWrongFormatAndVersion) {
  EXPECT_EQ(LoadError(Replace(kSmallModel, "version: 1", "version: 2")),
            "m.yaml:2:10: version: expected 1, got 2 (this build reads mixsim-hv-model version 1)");
  EXPECT_EQ(LoadError(Replace(kSmallModel, "format: mixsim-hv-model", "format: mixsim-world")),
            "m.yaml:1:9: format: expected 'mixsim-hv-model', got 'mixsim-world'");
  EXPECT_EQ(LoadError("[1, 2]"),
            "m.yaml:1:1: expected a mixsim-hv-model file (a map), got a sequence");
}

TEST(HvModelFile, RejectsWrongShapes) {
  EXPECT_EQ(LoadError(Replace(kSmallModel, "- [15.0, 14.0]", "- [15.0, 14.0, 1.0]")),
            "m.yaml:29:7: training_set.inputs[1]: expected 2 values (v^H, v^{N_a} in m/s), got 3");
  EXPECT_EQ(LoadError(Replace(kSmallModel, "    - 1.0\n", "")),
            "m.yaml:32:5: training_set.targets: expected 3 values (one per training input), got 2");
  EXPECT_EQ(LoadError(Replace(kSmallModel, "[3.0, 1.0]", "[3.0, 1.0, 2.0]")),
            "m.yaml:18:21: kernel.length_scale_mps: expected 2 values (one per GP input), got 3");
  EXPECT_EQ(
      LoadError(Replace(kSmallModel, "c: [-3.0227, 3.3543, -1.6329, 0.3014]", "c: [1, 2, 3]")),
      "m.yaml:15:6: arx.c: expected 4 values (c_1..c_4 of eq. 2), got 3");
  EXPECT_EQ(
      LoadError(Replace(kSmallModel, "  inducing_inputs:\n    - [10.0, 10.0]\n    - [20.0, 19.0]\n",
                        "  inducing_inputs: []\n")),
      "m.yaml:23:20: fitc.inducing_inputs: expected at least 1 points, got 0");
}

TEST(HvModelFile, RejectsBadValuesAndKeys) {
  EXPECT_EQ(LoadError(Replace(kSmallModel, "noise_std_mps: 0.5", "noise_std_mps: 0")),
            "m.yaml:20:18: kernel.noise_std_mps: expected a number > 0, got 0");
  EXPECT_EQ(LoadError(Replace(kSmallModel, "[3.0, 1.0]", "[3.0, -1.0]")),
            "m.yaml:18:27: kernel.length_scale_mps[1]: expected a number > 0, got -1.0");
  EXPECT_EQ(LoadError(Replace(kSmallModel, "signal_std_mps: 2.0", "signal_std_mps: abc")),
            "m.yaml:19:19: kernel.signal_std_mps: expected a finite number, got 'abc'");
  EXPECT_EQ(
      LoadError(Replace(kSmallModel, "  noise_std_mps: 0.5\n", "  noise_std_mps: 0.5\n  foo: 1\n")),
      "m.yaml:21:3: kernel.foo: unknown key; expected one of length_scale_mps, signal_std_mps, "
      "noise_std_mps");
  EXPECT_EQ(LoadError(Replace(kSmallModel, "  noise_std_mps: 0.5\n",
                              "  noise_std_mps: 0.5\n  signal_std_mps: 3.0\n")),
            "m.yaml:21:3: kernel.signal_std_mps: duplicate key");
  EXPECT_EQ(LoadError(Replace(kSmallModel, "  noise_std_mps: 0.5\n", "")),
            "m.yaml:18:3: kernel: missing key 'noise_std_mps'");
  EXPECT_EQ(LoadError(Replace(kSmallModel, "seed: 3", "seed: -3")),
            "m.yaml:4:9: provenance.seed: expected an unsigned integer, got '-3'");
  EXPECT_EQ(LoadError("format: mixsim-hv-model\nversion: 1\nkernel: {\n"),
            "m.yaml:4:1: end of map flow not found");
  EXPECT_THROW(ReadHvModel("/nonexistent/model.yaml"), ConfigError);
}

}  // namespace
}  // namespace mixsim
