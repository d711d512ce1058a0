#include "models/idm/model_file.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "common/error.h"
#include "common/format.h"
#include "common/text_file.h"
#include "common/yaml_params.h"
#include "models/idm/idm_params_io.h"

namespace mixsim {
namespace {

// A nested map of `parent` (already declared used by the caller), read strictly.
Params Child(const YAML::Node& parent, const std::string& key, const std::string& path,
             const YamlSource& src) {
  return MapToParams(parent[key], path, src);
}

DriverAccelLimits ReadLimits(const Params& p) {
  ParamReader r(p);
  r.Require("a_min_mps2", "the vehicle's braking limit in m/s^2 (< 0)");
  r.Require("a_max_mps2", "the vehicle's acceleration limit in m/s^2 (> 0)");
  DriverAccelLimits l;
  l.a_min_mps2 = r.Double("a_min_mps2", l.a_min_mps2, -100.0, -1e-9);
  l.a_max_mps2 = r.PositiveDouble("a_max_mps2", l.a_max_mps2);
  r.Finish();
  return l;
}

std::string PopulationYaml(const IdmPopulation& pop) {
  if (pop.keys.empty()) return "population: {}\n";
  std::ostringstream o;
  o << "population:\n  keys:\n";
  for (const PopulationKey& k : pop.keys) {
    o << "    " << k.key << ": {mean_log: " << FormatShortest(k.mean_log) << ", sd_log: " << FormatShortest(k.sd_log)
      << ", mean_log_se: " << FormatShortest(k.mean_log_se) << ", min: " << FormatShortest(k.min)
      << ", max: " << FormatShortest(k.max) << "}\n";
  }
  const PopulationFitInfo& f = pop.fit;
  o << "  fit: {method: " << QuoteYaml(f.method) << ", prior_sd_log_mode: " << FormatShortest(f.prior_sd_log_mode)
    << ", mean_log_prior_sd: " << FormatShortest(f.mean_log_prior_sd) << ", effective_samples: {";
  bool first = true;
  for (const auto& [driver, n] : f.effective_samples) {
    o << (first ? "" : ", ") << driver << ": " << FormatShortest(n);
    first = false;
  }
  o << "}}\n";
  return o.str();
}

// population: {} (none) or {keys: {<IDM key>: {mean_log, sd_log, mean_log_se, min, max}}, fit: {...}}.
IdmPopulation ReadPopulation(const YAML::Node& node, const YamlSource& src) {
  IdmPopulation pop;
  const Params top = MapToParams(node, "population", src);
  if (top.entries.empty()) return pop;
  ParamReader r(top);
  r.Require("keys", "the population's keys, a map of IDM keys");
  r.Require("fit", "how the population was fitted");
  r.Use("keys");
  r.Use("fit");
  r.Finish();
  const Params keys = MapToParams(node["keys"], "population.keys", src);
  ParamReader kr(keys);
  for (std::string_view name : kIdmParamKeys) {
    if (!kr.Has(name)) continue;
    kr.Use(name);
    const std::string key(name);
    const Params params = MapToParams(node["keys"][key], "population.keys." + key, src);
    ParamReader pr(params);
    pr.Require("mean_log", "the population mean of ln " + key);
    pr.Require("sd_log", "the between-driver standard deviation of ln " + key);
    pr.Require("mean_log_se", "the standard error of mean_log");
    pr.Require("min", "the lower physical bound of " + key);
    pr.Require("max", "the upper physical bound of " + key);
    PopulationKey k;
    k.key = key;
    k.mean_log = pr.Double("mean_log", 0.0);
    k.sd_log = pr.Double("sd_log", 0.0, 0.0);
    k.mean_log_se = pr.Double("mean_log_se", 0.0, 0.0);
    k.min = pr.PositiveDouble("min", 1.0);
    k.max = pr.PositiveDouble("max", 1.0, k.min);
    pr.Finish();
    pop.keys.push_back(k);
  }
  kr.Finish();
  if (pop.keys.empty()) {
    throw ConfigError(MarkOf(node["keys"], "population.keys", src), "population.keys",
                      "expected at least one IDM key, got none (write population: {} for no population)");
  }
  const Params fit = MapToParams(node["fit"], "population.fit", src);
  ParamReader fr(fit);
  for (const char* field : {"method", "prior_sd_log_mode", "mean_log_prior_sd", "effective_samples"}) {
    fr.Require(field, "the population fit's " + std::string(field));
  }
  PopulationFitInfo& f = pop.fit;
  f.method = fr.String("method", "");
  f.prior_sd_log_mode = fr.Double("prior_sd_log_mode", 0.0, 0.0);
  f.mean_log_prior_sd = fr.Double("mean_log_prior_sd", 0.0, 0.0);
  fr.Use("effective_samples");
  const Params ns = MapToParams(node["fit"]["effective_samples"], "population.fit.effective_samples", src);
  ParamReader nr(ns);
  for (const ParamEntry& e : ns.entries) f.effective_samples[e.key] = nr.Double(e.key, 0.0, 0.0);
  fr.Finish();
  return pop;
}

}  // namespace

std::string DriverOfRunName(std::string_view file_name) {
  const std::size_t slash = file_name.find_last_of('/');
  if (slash != std::string_view::npos) file_name.remove_prefix(slash + 1);
  if (file_name.ends_with(".csv")) file_name.remove_suffix(4);
  const std::size_t at = file_name.rfind("_driver");
  if (!file_name.starts_with("scenario") || at == std::string_view::npos) return "";
  return std::string(file_name.substr(at + 7));
}

std::string HumanModelToYaml(const HumanModel& m) {
  return "# mixsim human-driver model for driver type idm (models/idm/idm_driver.h, docs/hv_model.md):\n"
         "# IDM (delta = 4) with a reaction delay on the car ahead, a departure reaction, an\n"
         "# actuation lag and the vehicle limits; gaps are bumper to bumper. Written by\n"
         "# mixsim train --type idm (models/idm/model_file.cc).\n"
         "format: " + std::string(kHumanModelFormat) + "\nversion: " + std::to_string(kHumanModelVersion) + "\n" +
         HumanModelSectionsYaml(m);
}

std::string HumanModelSectionsYaml(const HumanModel& m) {
  const HumanModelProvenance& p = m.provenance;
  std::ostringstream o;
  o << "vehicle: {a_min_mps2: " << FormatShortest(m.limits.a_min_mps2)
    << ", a_max_mps2: " << FormatShortest(m.limits.a_max_mps2) << "}\n";
  o << "pooled: " << IdmParamsFlow(m.pooled) << "\n";
  o << "profiles:" << (m.profiles.empty() ? " {}" : "") << "\n";
  for (const auto& [name, params] : m.profiles) o << "  " << name << ": " << IdmParamsFlow(params) << "\n";
  o << PopulationYaml(m.population);
  o << "stochastic: {ou_theta_s: " << FormatShortest(m.ou.theta_s)
    << ", ou_sigma_mps2: " << FormatShortest(m.ou.sigma_mps2) << "}\n";
  o << "provenance:\n";
  o << "  seed: " << p.seed << "\n";
  o << "  algorithm: " << QuoteYaml(p.algorithm) << "\n";
  o << "  loss: " << QuoteYaml(p.loss) << "\n";
  o << "  pooled_loss: " << FormatShortest(p.pooled_loss) << "\n";
  o << "  profile_keys: [";
  for (std::size_t i = 0; i < p.profile_keys.size(); ++i) o << (i ? ", " : "") << p.profile_keys[i];
  o << "]\n";
  o << "  fixed_keys: [";
  for (std::size_t i = 0; i < p.fixed_keys.size(); ++i) o << (i ? ", " : "") << p.fixed_keys[i];
  o << "]\n";
  o << "  coverage_target: " << FormatShortest(p.coverage_target) << "\n";
  o << "  train_coverage_2sigma: " << FormatShortest(p.train_coverage_2sigma) << "\n";
  o << "  ensemble_members: " << p.ensemble_members << "\n";
  o << "  runs:" << (p.runs.empty() ? " []" : "") << "\n";
  for (const HumanModelRun& r : p.runs) {
    o << "    - {file: " << QuoteYaml(r.file) << ", driver: " << QuoteYaml(r.driver)
      << ", rows_in_file: " << r.rows_in_file << ", rows_used: " << r.rows_used
      << ", cut_at_collision: " << (r.cut_at_collision ? "true" : "false") << "}\n";
  }
  return o.str();
}

HumanModel HumanModelFromYaml(std::string_view yaml, const std::string& source) {
  const HumanModelFileKind kind{kHumanModelFormat, kHumanModelVersion, {}, kHumanModelOldestVersion};
  return HumanModelFromYaml(yaml, source, kind, nullptr);
}

HumanModel HumanModelFromYaml(std::string_view yaml, const std::string& source, const HumanModelFileKind& kind,
                              const ExtraSectionsReader& read_extra) {
  const std::string format_name(kind.format);
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    throw ConfigError(SourceMark{source, e.mark.line + 1, e.mark.column + 1}, "", e.msg);
  }
  if (!root.IsMap()) {
    throw ConfigError(SourceMark{source, 1, 1}, "", "expected a " + format_name + " file (a map)");
  }
  const YamlSource src{source, "", {}};
  const Params top = MapToParams(root, "", src);
  ParamReader r(top);
  // Format and version first: a newer file is reported as such, not as unknown keys.
  r.Require("format", "'" + format_name + "'");
  const std::string format = r.String("format", "");
  if (format != format_name) r.Fail("format", "expected '" + format_name + "', got '" + format + "'");
  const int span = kind.version - kind.oldest_version;
  const std::string versions = std::to_string(kind.oldest_version) +
                               (span == 0 ? "" : (span == 1 ? " or " : " to ") + std::to_string(kind.version));
  r.Require("version", versions);
  const std::int64_t version = r.Int("version", 0, 0);
  if (version < kind.oldest_version || version > kind.version) {
    const std::string reads = span == 0 ? "version " + versions
                              : "versions " + std::to_string(kind.oldest_version) + (span == 1 ? " and " : " to ") +
                                    std::to_string(kind.version);
    r.Fail("version", "expected " + versions + ", got " + std::to_string(version) + " (this build reads " +
                          format_name + " " + reads + ")");
  }
  HumanModel m;
  std::vector<std::string> sections = {"vehicle", "pooled", "profiles", "stochastic", "provenance"};
  if (version >= 2) sections.insert(sections.begin() + 3, "population");
  sections.insert(sections.end(), kind.extra_sections.begin(), kind.extra_sections.end());
  for (const std::string& key : sections) {
    r.Require(key, "the '" + key + "' map");
    r.Use(key);
  }
  r.Finish();

  m.limits = ReadLimits(Child(root, "vehicle", "vehicle", src));
  {
    const Params params = Child(root, "pooled", "pooled", src);  // the reader keeps a reference
    ParamReader pr(params);
    m.pooled = ReadIdmParams(&pr, IdmParams{}, true);
    pr.Finish();
  }
  {
    const Params profiles = Child(root, "profiles", "profiles", src);  // checks map and duplicates
    for (const ParamEntry& e : profiles.entries) {
      if (e.kind != ParamKind::kMap) {
        throw ConfigError(e.mark, "profiles." + e.key, "expected a map of the IDM keys");
      }
      const Params params = Child(root["profiles"], e.key, "profiles." + e.key, src);
      ParamReader pr(params);
      m.profiles[e.key] = ReadIdmParams(&pr, IdmParams{}, true);
      pr.Finish();
    }
  }
  if (version >= 2) m.population = ReadPopulation(root["population"], src);
  {
    const Params params = Child(root, "stochastic", "stochastic", src);
    ParamReader sr(params);
    sr.Require("ou_theta_s", "the OU correlation time in s");
    sr.Require("ou_sigma_mps2", "the OU stationary standard deviation in m/s^2");
    m.ou.theta_s = sr.PositiveDouble("ou_theta_s", m.ou.theta_s);
    m.ou.sigma_mps2 = sr.Double("ou_sigma_mps2", m.ou.sigma_mps2, 0.0);
    sr.Finish();
  }
  {
    const Params prov = Child(root, "provenance", "provenance", src);
    ParamReader pr(prov);
    HumanModelProvenance& p = m.provenance;
    for (const char* key : {"seed", "algorithm", "loss", "pooled_loss", "profile_keys", "coverage_target",
                            "train_coverage_2sigma", "ensemble_members", "runs"}) {
      pr.Require(key, "the training's " + std::string(key));
    }
    if (version >= 2) pr.Require("fixed_keys", "the training's fixed_keys");
    p.seed = static_cast<std::uint64_t>(pr.Int("seed", 42, 0));
    p.algorithm = pr.String("algorithm", "");
    p.loss = pr.String("loss", "");
    p.pooled_loss = pr.Double("pooled_loss", 0.0);
    p.coverage_target = pr.Double("coverage_target", 0.94, 0.0, 1.0);
    p.train_coverage_2sigma = pr.Double("train_coverage_2sigma", 0.0, 0.0, 1.0);
    p.ensemble_members = static_cast<int>(pr.Int("ensemble_members", 100, 1, 10000));
    pr.Use("profile_keys");
    const YAML::Node keys = root["provenance"]["profile_keys"];
    if (!keys.IsSequence()) {
      throw ConfigError(MarkOf(keys, "provenance.profile_keys", src), "provenance.profile_keys",
                        "expected a list of key names");
    }
    for (const YAML::Node& k : keys) p.profile_keys.push_back(k.Scalar());
    if (version >= 2) {
      pr.Use("fixed_keys");
      const YAML::Node fixed = root["provenance"]["fixed_keys"];
      if (!fixed.IsSequence()) {
        throw ConfigError(MarkOf(fixed, "provenance.fixed_keys", src), "provenance.fixed_keys",
                          "expected a list of key names");
      }
      for (std::size_t i = 0; i < fixed.size(); ++i) {
        const std::string path = "provenance.fixed_keys[" + std::to_string(i) + "]";
        if (!fixed[i].IsScalar() || !IsIdmParamKey(fixed[i].Scalar())) {
          throw ConfigError(MarkOf(fixed[i], path, src), path,
                            "expected an IDM key, got '" + (fixed[i].IsScalar() ? fixed[i].Scalar() : "") + "'");
        }
        p.fixed_keys.push_back(fixed[i].Scalar());
      }
    }
    pr.Use("runs");
    const YAML::Node runs = root["provenance"]["runs"];
    if (!runs.IsSequence()) {
      throw ConfigError(MarkOf(runs, "provenance.runs", src), "provenance.runs", "expected a list of runs");
    }
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const std::string path = "provenance.runs[" + std::to_string(i) + "]";
      const Params params = MapToParams(runs[i], path, src);
      ParamReader rr(params);
      for (const char* key : {"file", "driver", "rows_in_file", "rows_used", "cut_at_collision"}) {
        rr.Require(key, std::string("the run's ") + key);
      }
      HumanModelRun run;
      run.file = rr.String("file", "");
      run.driver = rr.String("driver", "");
      run.rows_in_file = static_cast<int>(rr.Int("rows_in_file", 0, 0));
      run.rows_used = static_cast<int>(rr.Int("rows_used", 0, 0));
      run.cut_at_collision = rr.Bool("cut_at_collision", false);
      rr.Finish();
      p.runs.push_back(std::move(run));
    }
    pr.Finish();
  }
  if (read_extra) read_extra(root, src);
  return m;
}

HumanModel ReadHumanModel(const std::string& path) {
  const std::string text = ReadTextFile(path, "cannot open the model file");
  return HumanModelFromYaml(text, path);
}

std::optional<std::string> ModelFileFormat(const std::string& path) {
  const std::string text = ReadTextFile(path, "cannot open the model file");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(SourceMark{path, e.mark.line + 1, e.mark.column + 1}, "", e.msg);
  }
  if (!root.IsMap() || !root["format"] || !root["format"].IsScalar()) return std::nullopt;
  return root["format"].Scalar();
}

}  // namespace mixsim
