#include "models/residual_gp/model_file.h"

#include <yaml-cpp/yaml.h>

#include <sstream>

#include "common/error.h"
#include "common/format.h"
#include "common/text_file.h"
#include "common/yaml_params.h"

namespace mixsim {
namespace {

Params Child(const YAML::Node& parent, const std::string& key, const YamlSource& src) {
  return MapToParams(parent[key], key, src);
}

std::string List(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + FormatShortest(v[i]);
  return s + "]";
}

// A grid axis: a list of 1..16 increasing finite numbers.
std::vector<double> ReadAxis(ParamReader* r, const char* key) {
  r->Require(key, "a list of increasing values");
  const std::vector<double> v = r->Doubles(key, {});
  if (v.empty() || v.size() > 16) r->Fail(key, "expected 1 to 16 values, got " + std::to_string(v.size()));
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (!(v[i] > v[i - 1])) {
      r->Fail(key, "expected increasing values, got " + FormatShortest(v[i]) + " after " + FormatShortest(v[i - 1]));
    }
  }
  return v;
}

}  // namespace

std::vector<ResidualInput> GridInputs(const std::vector<double>& gap_m, const std::vector<double>& v_mps,
                                      const std::vector<double>& rel_speed_mps) {
  std::vector<ResidualInput> z;
  for (const double g : gap_m) {
    for (const double v : v_mps) {
      for (const double dv : rel_speed_mps) z.push_back({g, v, dv});
    }
  }
  return z;
}

std::string ResidualGpModelToYaml(const ResidualGpModel& m) {
  const ResidualGpParams& p = m.params;
  const ResidualGpProvenance& q = m.provenance;
  std::ostringstream o;
  o << "# mixsim residual acceleration model (models/residual_gp/residual_gp.h, docs/hv_model.md): a GP over\n"
       "# what the human perceives (gap, speed, relative speed), FITC on the inducing grid, plus an OU process\n"
       "# and white noise, learned on the HITL logs against the prior below. Written by mixsim train --type\n"
       "# residual_gp (models/residual_gp/model_file.cc).\n";
  o << "format: " << kResidualGpFormat << "\nversion: " << kResidualGpVersion << "\n";
  o << "prior: {model: " << QuoteYaml(q.prior_model) << ", profile: " << QuoteYaml(q.prior_profile) << "}\n";
  o << "kernel: {gap_length_m: " << FormatShortest(p.length_scale[0])
    << ", speed_length_mps: " << FormatShortest(p.length_scale[1])
    << ", rel_speed_length_mps: " << FormatShortest(p.length_scale[2])
    << ", signal_std_mps2: " << FormatShortest(p.signal_std_mps2) << "}\n";
  o << "eta: {std_mps2: " << FormatShortest(p.ou_std_mps2) << ", theta_s: " << FormatShortest(p.ou_theta_s) << "}\n";
  o << "white_std_mps2: " << FormatShortest(p.white_std_mps2) << "\n";
  o << "inducing_grid: {gap_m: " << List(m.grid_gap_m) << ", v_mps: " << List(m.grid_v_mps)
    << ", rel_speed_mps: " << List(m.grid_rel_speed_mps) << "}\n";
  o << "provenance:\n";
  o << "  runs: [";
  for (std::size_t i = 0; i < q.runs.size(); ++i) o << (i ? ", " : "") << QuoteYaml(q.runs[i]);
  o << "]\n";
  o << "  samples: " << q.samples << "\n";
  o << "  subsample: " << q.subsample << "\n";
  o << "  neg_log_likelihood: " << FormatShortest(q.neg_log_likelihood) << "\n";
  if (q.label_noise_std_mps2 > 0.0) o << "  label_noise_std_mps2: " << FormatShortest(q.label_noise_std_mps2) << "\n";
  o << "  algorithm: " << QuoteYaml(q.algorithm) << "\n";
  return o.str();
}

ResidualGpModel ResidualGpModelFromYaml(std::string_view yaml, const std::string& source) {
  const std::string name(kResidualGpFormat);
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    throw ConfigError(SourceMark{source, e.mark.line + 1, e.mark.column + 1}, "", e.msg);
  }
  if (!root.IsMap()) throw ConfigError(SourceMark{source, 1, 1}, "", "expected a " + name + " file (a map)");
  const YamlSource src{source, "", {}};
  const Params top = MapToParams(root, "", src);
  ParamReader r(top);
  r.Require("format", "'" + name + "'");
  const std::string format = r.String("format", "");
  if (format != name) r.Fail("format", "expected '" + name + "', got '" + format + "'");
  r.Require("version", std::to_string(kResidualGpVersion));
  const std::int64_t version = r.Int("version", 0, 0);
  if (version != kResidualGpVersion) {
    r.Fail("version", "expected " + std::to_string(kResidualGpVersion) + ", got " + std::to_string(version));
  }
  for (const char* key : {"prior", "kernel", "eta", "inducing_grid", "provenance"}) {
    r.Require(key, std::string("the '") + key + "' map");
    r.Use(key);
  }
  ResidualGpModel m;
  ResidualGpParams& p = m.params;
  r.Require("white_std_mps2", "the white noise of the residual in m/s^2");
  p.white_std_mps2 = r.PositiveDouble("white_std_mps2", p.white_std_mps2);
  r.Finish();
  {
    const Params q = Child(root, "prior", src);
    ParamReader pr(q);
    pr.Require("model", "the human model file the residual was learned against");
    m.provenance.prior_model = pr.String("model", "");
    m.provenance.prior_profile = pr.String("profile", "pooled");
    pr.Finish();
  }
  {
    const Params q = Child(root, "kernel", src);
    ParamReader kr(q);
    const char* keys[] = {"gap_length_m", "speed_length_mps", "rel_speed_length_mps"};
    for (int d = 0; d < kResidualInputs; ++d) {
      kr.Require(keys[d], "a length scale > 0");
      p.length_scale[d] = kr.PositiveDouble(keys[d], 1.0);
    }
    kr.Require("signal_std_mps2", "sigma_f in m/s^2");
    p.signal_std_mps2 = kr.PositiveDouble("signal_std_mps2", 1.0);
    kr.Finish();
  }
  {
    const Params q = Child(root, "eta", src);
    ParamReader er(q);
    er.Require("std_mps2", "the stationary std of eta in m/s^2");
    er.Require("theta_s", "its correlation time in s");
    p.ou_std_mps2 = er.Double("std_mps2", 0.0, 0.0);
    p.ou_theta_s = er.PositiveDouble("theta_s", 1.0);
    er.Finish();
  }
  {
    const Params q = Child(root, "inducing_grid", src);
    ParamReader gr(q);
    m.grid_gap_m = ReadAxis(&gr, "gap_m");
    m.grid_v_mps = ReadAxis(&gr, "v_mps");
    m.grid_rel_speed_mps = ReadAxis(&gr, "rel_speed_mps");
    const std::size_t count = m.grid_gap_m.size() * m.grid_v_mps.size() * m.grid_rel_speed_mps.size();
    if (count > static_cast<std::size_t>(kMaxInducing)) {
      gr.Fail("gap_m", "expected at most " + std::to_string(kMaxInducing) + " grid points (the online budget), got " +
                           std::to_string(count));
    }
    gr.Finish();
    p.inducing = GridInputs(m.grid_gap_m, m.grid_v_mps, m.grid_rel_speed_mps);
  }
  {
    const Params q = Child(root, "provenance", src);
    ParamReader pr(q);
    pr.Use("runs");
    const YAML::Node runs = root["provenance"]["runs"];
    if (!runs.IsSequence()) {
      throw ConfigError(MarkOf(runs, "provenance.runs", src), "provenance.runs", "expected a list of file names");
    }
    for (const YAML::Node& k : runs) m.provenance.runs.push_back(k.Scalar());
    m.provenance.samples = static_cast<int>(pr.Int("samples", 0, 0));
    m.provenance.subsample = static_cast<int>(pr.Int("subsample", 1, 1));
    m.provenance.neg_log_likelihood = pr.Double("neg_log_likelihood", 0.0);
    m.provenance.label_noise_std_mps2 = pr.Double("label_noise_std_mps2", 0.0, 0.0);
    m.provenance.algorithm = pr.String("algorithm", "");
    pr.Finish();
  }
  return m;
}

ResidualGpModel ReadResidualGpModel(const std::string& path) {
  return ResidualGpModelFromYaml(ReadTextFile(path, "cannot open the model file"), path);
}

}  // namespace mixsim
