#include "models/gap_learned/model_file.h"

#include <yaml-cpp/yaml.h>

#include <sstream>

#include "common/error.h"
#include "common/format.h"
#include "common/text_file.h"
#include "common/yaml_params.h"

namespace mixsim {
namespace {

std::string List(const std::vector<double>& xs) {
  std::string s = "[";
  for (std::size_t i = 0; i < xs.size(); ++i) s += (i ? ", " : "") + FormatShortest(xs[i]);
  return s + "]";
}

CorrectionBasis ReadBasis(const Params& params) {
  ParamReader r(params);
  CorrectionBasis b;
  for (const char* key : {"gap_centres_m", "gap_width_m", "rel_speed_centres_mps", "rel_speed_width_mps",
                          "speed_centres_mps", "speed_width_mps"}) {
    r.Require(key, "the basis' " + std::string(key));
  }
  b.gap_centres_m = r.Doubles("gap_centres_m", {});
  b.gap_width_m = r.PositiveDouble("gap_width_m", b.gap_width_m);
  b.rel_speed_centres_mps = r.Doubles("rel_speed_centres_mps", {});
  b.rel_speed_width_mps = r.PositiveDouble("rel_speed_width_mps", b.rel_speed_width_mps);
  b.speed_centres_mps = r.Doubles("speed_centres_mps", {});
  b.speed_width_mps = r.PositiveDouble("speed_width_mps", b.speed_width_mps);
  if (b.FeatureCount() > kMaxCorrectionFeatures) {
    r.Fail("gap_centres_m", "expected at most " + std::to_string(kMaxCorrectionFeatures) + " features, got " +
                                std::to_string(b.FeatureCount()));
  }
  r.Finish();
  return b;
}

CorrectionProvenance ReadTraining(const Params& params) {
  ParamReader r(params);
  CorrectionProvenance t;
  for (const char* key : {"iterations", "speed_gain_per_s", "gap_gain_per_s2", "ridge", "speed_gain_grid",
                          "gap_gain_grid", "ridge_grid", "inner_loo_loss", "inner_loo_loss_zero"}) {
    r.Require(key, "the correction training's " + std::string(key));
  }
  t.iterations = static_cast<int>(r.Int("iterations", 0, 0));
  t.speed_gain_per_s = r.Double("speed_gain_per_s", 0.0, 0.0);
  t.gap_gain_per_s2 = r.Double("gap_gain_per_s2", 0.0, 0.0);
  t.ridge = r.PositiveDouble("ridge", 1.0);
  t.speed_gain_grid = r.Doubles("speed_gain_grid", {});
  t.gap_gain_grid = r.Doubles("gap_gain_grid", {});
  t.ridge_grid = r.Doubles("ridge_grid", {});
  t.inner_loo_loss = r.Doubles("inner_loo_loss", {});
  const std::size_t points = t.speed_gain_grid.size() * t.gap_gain_grid.size() * t.ridge_grid.size();
  if (!t.inner_loo_loss.empty() && t.inner_loo_loss.size() != points) {
    r.Fail("inner_loo_loss", "expected " + std::to_string(points) + " values (one per grid point) or none, got " +
                                 std::to_string(t.inner_loo_loss.size()));
  }
  t.inner_loo_loss_zero = r.Double("inner_loo_loss_zero", 0.0, 0.0);
  r.Finish();
  return t;
}

}  // namespace

std::string GapLearnedModelToYaml(const GapLearnedModel& m) {
  const Correction& c = m.correction;
  const CorrectionBasis& b = c.basis();
  const CorrectionProvenance& t = m.training;
  std::ostringstream o;
  o << "# mixsim human-driver model for driver type gap_learned (models/gap_learned/, docs/hv_model.md):\n"
       "# the idm driver's sections plus a learned correction of its command, a Bayesian linear\n"
       "# model on RBF features of (gap, relative speed, own speed), fitted on rollout error.\n"
       "# covariance_mps4 is row-major. Written by mixsim train --type gap_learned.\n";
  o << "format: " << kGapLearnedModelFormat << "\n";
  o << "version: " << kGapLearnedModelVersion << "\n";
  o << HumanModelSectionsYaml(m.nominal);
  o << "correction:\n";
  o << "  basis: {gap_centres_m: " << List(b.gap_centres_m) << ", gap_width_m: " << FormatShortest(b.gap_width_m)
    << ", rel_speed_centres_mps: " << List(b.rel_speed_centres_mps)
    << ", rel_speed_width_mps: " << FormatShortest(b.rel_speed_width_mps)
    << ", speed_centres_mps: " << List(b.speed_centres_mps)
    << ", speed_width_mps: " << FormatShortest(b.speed_width_mps) << "}\n";
  o << "  weights_mps2: " << List(c.weights_mps2()) << "\n";
  o << "  covariance_mps4: " << List(c.covariance_mps4()) << "\n";
  o << "  noise_var_mps4: " << FormatShortest(c.noise_var_mps4()) << "\n";
  o << "  training: {iterations: " << t.iterations << ", speed_gain_per_s: " << FormatShortest(t.speed_gain_per_s)
    << ", gap_gain_per_s2: " << FormatShortest(t.gap_gain_per_s2) << ", ridge: " << FormatShortest(t.ridge)
    << ", speed_gain_grid: " << List(t.speed_gain_grid) << ", gap_gain_grid: " << List(t.gap_gain_grid)
    << ", ridge_grid: " << List(t.ridge_grid) << ", inner_loo_loss: " << List(t.inner_loo_loss)
    << ", inner_loo_loss_zero: " << FormatShortest(t.inner_loo_loss_zero) << "}\n";
  return o.str();
}

GapLearnedModel GapLearnedModelFromYaml(std::string_view yaml, const std::string& source) {
  GapLearnedModel m;
  const HumanModelFileKind kind{kGapLearnedModelFormat, kGapLearnedModelVersion, {"correction"}};
  m.nominal = HumanModelFromYaml(yaml, source, kind, [&m](const YAML::Node& root, const YamlSource& src) {
    const Params params = MapToParams(root["correction"], "correction", src);
    ParamReader r(params);
    for (const char* key : {"basis", "weights_mps2", "covariance_mps4", "noise_var_mps4", "training"}) {
      r.Require(key, "the correction's " + std::string(key));
    }
    r.Use("basis");
    CorrectionBasis basis = ReadBasis(MapToParams(root["correction"]["basis"], "correction.basis", src));
    const int d = basis.FeatureCount();
    std::vector<double> w = r.Doubles("weights_mps2", {}, d);
    std::vector<double> cov = r.Doubles("covariance_mps4", {}, d * d);
    const double noise = r.Double("noise_var_mps4", 0.0, 0.0);
    r.Use("training");
    m.training = ReadTraining(MapToParams(root["correction"]["training"], "correction.training", src));
    r.Finish();
    m.correction = Correction(std::move(basis), std::move(w), std::move(cov), noise);
  });
  return m;
}

GapLearnedModel ReadGapLearnedModel(const std::string& path) {
  return GapLearnedModelFromYaml(ReadTextFile(path, "cannot open the model file"), path);
}

}  // namespace mixsim
