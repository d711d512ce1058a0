#include "models/hv_model.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/error.h"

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

// ---------------------------------------------------------------- writing

namespace {

// Shortest text that reads back as the same double (std::to_chars without a format).
std::string Num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

template <typename Vec>
std::string Flow(const Vec& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(v.size()); ++i) {
    if (i > 0) out += ", ";
    out += Num(v[i]);
  }
  return out + "]";
}

}  // namespace

std::string HvModelToYaml(const HvModel& model) {
  const HvModelProvenance& p = model.provenance();
  const GpHyperparameters& h = model.hyperparameters();
  std::ostringstream o;
  o << "# mixsim human-driver model: the ARX of eq. (2) plus a GP correction of its residual\n"
       "# (eq. 3b). GP input (v^H_{k-1}, v^{N_a}_{k-1}) in m/s, target r_k = v^H_k - ARX_k in "
       "m/s.\n"
       "# Written by models/hv_model.cc; FITC's w and B are recomputed from these at load.\n";
  o << "format: " << kHvModelFormat << "\n";
  o << "version: " << kHvModelVersion << "\n";
  o << "provenance:\n";
  o << "  seed: " << p.seed << "\n";
  o << "  first_sample: " << p.first_sample << "\n";
  o << "  subsample: " << p.subsample << "\n";
  o << "  offset: " << p.offset << "\n";
  o << "  restarts: " << p.restarts << "\n";
  o << "  inducing_points: " << p.inducing_points << "\n";
  o << "  exact_log_marginal_likelihood: " << Num(p.exact_log_marginal_likelihood) << "\n";
  o << "  fitc_log_marginal_likelihood: " << Num(p.fitc_log_marginal_likelihood) << "\n";
  o << "  runs:" << (p.runs.empty() ? " []" : "") << "\n";
  for (const HvModelRun& r : p.runs) {
    o << "    - {file: " << Quoted(r.file) << ", rows_in_file: " << r.rows_in_file
      << ", rows_used: " << r.rows_used << ", pairs: " << r.pairs
      << ", cut_at_collision: " << (r.cut_at_collision ? "true" : "false") << "}\n";
  }
  o << "arx:\n";
  o << "  c: " << Flow(model.arx().c) << "\n";
  o << "  b: " << Flow(model.arx().b) << "\n";
  o << "kernel:\n";
  o << "  length_scale_mps: " << Flow(h.length_scale) << "\n";
  o << "  signal_std_mps: " << Num(h.signal_std) << "\n";
  o << "  noise_std_mps: " << Num(h.noise_std) << "\n";
  o << "fitc:\n";
  o << "  jitter_rel: " << Num(model.fitc_options().jitter_rel) << "\n";
  o << "  inducing_inputs:\n";
  const Eigen::MatrixXd& z = model.inducing_inputs();
  for (Eigen::Index j = 0; j < z.rows(); ++j)
    o << "    - " << Flow(Eigen::VectorXd(z.row(j).transpose())) << "\n";
  o << "training_set:\n";
  o << "  inputs:\n";
  const Eigen::MatrixXd& x = model.training_inputs();
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    o << "    - " << Flow(Eigen::VectorXd(x.row(i).transpose())) << "\n";
  o << "  targets:\n";
  for (Eigen::Index i = 0; i < model.training_targets().size(); ++i) {
    o << "    - " << Num(model.training_targets()[i]) << "\n";
  }
  return o.str();
}

void WriteHvModel(const HvModel& model, const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw ConfigError(SourceMark{path, 0, 0}, "", "cannot open the model file for writing");
  out << HvModelToYaml(model);
  out.close();
  if (!out) throw ConfigError(SourceMark{path, 0, 0}, "", "writing the model file failed");
}

// ---------------------------------------------------------------- reading

namespace {

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string Kind(const YAML::Node& n) {
  if (n.IsSequence()) return "a sequence";
  if (n.IsMap()) return "a map";
  if (n.IsNull()) return "nothing";
  return "'" + n.Scalar() + "'";
}

// Strict reading in the Drake manner: every key known, none twice, each value of the
// expected type and shape, errors at the value's own file:line:col.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  SourceMark At(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();  // 0-based; (-1, -1) when unknown
    if (m.line < 0) return SourceMark{source_, 0, 0};
    return SourceMark{source_, m.line + 1, m.column + 1};
  }
  [[noreturn]] void Fail(const YAML::Node& at, const std::string& path,
                         const std::string& what) const {
    throw ConfigError(At(at), path, what);
  }

  void Map(const YAML::Node& node, const std::string& path,
           std::initializer_list<std::string_view> allowed) const {
    if (!node.IsMap()) Fail(node, path, "expected a map, got " + Kind(node));
    std::set<std::string> seen;
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (const std::string_view a : allowed) list.append(list.empty() ? "" : ", ").append(a);
        Fail(kv.first, Join(path, key), "unknown key; expected one of " + list);
      }
      if (!seen.insert(key).second) Fail(kv.first, Join(path, key), "duplicate key");
    }
  }
  YAML::Node Get(const YAML::Node& map, const std::string& path, const char* key) const {
    const YAML::Node n = map[key];
    if (!n.IsDefined()) Fail(map, path, std::string("missing key '") + key + "'");
    return n;
  }

  double Number(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) Fail(n, path, "expected a number, got " + Kind(n));
    const std::string& s = n.Scalar();
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) {
      Fail(n, path, "expected a finite number, got '" + s + "'");
    }
    return v;
  }
  double Positive(const YAML::Node& n, const std::string& path) const {
    const double v = Number(n, path);
    if (!(v > 0.0)) Fail(n, path, "expected a number > 0, got " + n.Scalar());
    return v;
  }
  long long Integer(const YAML::Node& n, const std::string& path, long long min) const {
    if (!n.IsScalar()) Fail(n, path, "expected an integer, got " + Kind(n));
    const std::string& s = n.Scalar();
    long long v = 0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || ptr != s.data() + s.size()) {
      Fail(n, path, "expected an integer, got '" + s + "'");
    }
    if (v < min) Fail(n, path, "expected an integer >= " + std::to_string(min) + ", got " + s);
    return v;
  }
  std::uint64_t Unsigned(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) Fail(n, path, "expected an unsigned integer, got " + Kind(n));
    const std::string& s = n.Scalar();
    std::uint64_t v = 0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || ptr != s.data() + s.size()) {
      Fail(n, path, "expected an unsigned integer, got '" + s + "'");
    }
    return v;
  }
  bool Bool(const YAML::Node& n, const std::string& path) const {
    if (n.IsScalar() && n.Scalar() == "true") return true;
    if (n.IsScalar() && n.Scalar() == "false") return false;
    Fail(n, path, "expected true or false, got " + Kind(n));
  }
  std::string String(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) Fail(n, path, "expected a string, got " + Kind(n));
    return n.Scalar();
  }
  const YAML::Node& Sequence(const YAML::Node& n, const std::string& path) const {
    if (!n.IsSequence()) Fail(n, path, "expected a sequence, got " + Kind(n));
    return n;
  }
  // A sequence of exactly `count` numbers; `what` names them in the error.
  Eigen::VectorXd Numbers(const YAML::Node& n, const std::string& path, std::size_t count,
                          const std::string& what) const {
    Sequence(n, path);
    if (n.size() != count) {
      Fail(n, path,
           "expected " + std::to_string(count) + " values (" + what + "), got " +
               std::to_string(n.size()));
    }
    Eigen::VectorXd v(static_cast<Eigen::Index>(count));
    for (std::size_t i = 0; i < count; ++i) {
      v[static_cast<Eigen::Index>(i)] = Number(n[i], path + "[" + std::to_string(i) + "]");
    }
    return v;
  }
  // A sequence of rows of two numbers: (v^H, v^{N_a}) points.
  Eigen::MatrixXd Points(const YAML::Node& n, const std::string& path, std::size_t min_rows) const {
    Sequence(n, path);
    if (n.size() < min_rows) {
      Fail(n, path,
           "expected at least " + std::to_string(min_rows) + " points, got " +
               std::to_string(n.size()));
    }
    Eigen::MatrixXd m(static_cast<Eigen::Index>(n.size()), 2);
    for (std::size_t i = 0; i < n.size(); ++i) {
      m.row(static_cast<Eigen::Index>(i)) =
          Numbers(n[i], path + "[" + std::to_string(i) + "]", 2, "v^H, v^{N_a} in m/s").transpose();
    }
    return m;
  }

 private:
  std::string source_;
};

template <std::size_t N>
std::array<double, N> ToArray(const Eigen::VectorXd& v) {
  std::array<double, N> a{};
  for (std::size_t i = 0; i < N; ++i) a[i] = v[static_cast<Eigen::Index>(i)];
  return a;
}

}  // namespace

HvModel HvModelFromYaml(std::string_view yaml, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    throw ConfigError(SourceMark{source, e.mark.line + 1, e.mark.column + 1}, "", e.msg);
  }
  const Reader r(source);
  const YAML::Node& doc = root;
  if (!doc.IsMap()) r.Fail(doc, "", "expected a mixsim-hv-model file (a map), got " + Kind(doc));
  // Format and version first: a newer file is reported as such, not as unknown keys.
  const YAML::Node format = r.Get(doc, "", "format");
  if (r.String(format, "format") != kHvModelFormat) {
    r.Fail(format, "format",
           "expected '" + std::string(kHvModelFormat) + "', got '" + format.Scalar() + "'");
  }
  const YAML::Node version = r.Get(doc, "", "version");
  const long long v = r.Integer(version, "version", 0);
  if (v != kHvModelVersion) {
    r.Fail(version, "version",
           "expected " + std::to_string(kHvModelVersion) + ", got " + std::to_string(v) +
               " (this build reads " + std::string(kHvModelFormat) + " version " +
               std::to_string(kHvModelVersion) + ")");
  }
  r.Map(doc, "", {"format", "version", "provenance", "arx", "kernel", "fitc", "training_set"});

  HvModelProvenance prov;
  const YAML::Node pn = r.Get(doc, "", "provenance");
  r.Map(pn, "provenance",
        {"seed", "first_sample", "subsample", "offset", "restarts", "inducing_points",
         "exact_log_marginal_likelihood", "fitc_log_marginal_likelihood", "runs"});
  prov.seed = r.Unsigned(r.Get(pn, "provenance", "seed"), "provenance.seed");
  prov.first_sample = static_cast<int>(
      r.Integer(r.Get(pn, "provenance", "first_sample"), "provenance.first_sample", 1));
  prov.subsample =
      static_cast<int>(r.Integer(r.Get(pn, "provenance", "subsample"), "provenance.subsample", 1));
  prov.offset =
      static_cast<int>(r.Integer(r.Get(pn, "provenance", "offset"), "provenance.offset", 0));
  prov.restarts =
      static_cast<int>(r.Integer(r.Get(pn, "provenance", "restarts"), "provenance.restarts", 0));
  prov.inducing_points = static_cast<int>(
      r.Integer(r.Get(pn, "provenance", "inducing_points"), "provenance.inducing_points", 0));
  prov.exact_log_marginal_likelihood =
      r.Number(r.Get(pn, "provenance", "exact_log_marginal_likelihood"),
               "provenance.exact_log_marginal_likelihood");
  prov.fitc_log_marginal_likelihood =
      r.Number(r.Get(pn, "provenance", "fitc_log_marginal_likelihood"),
               "provenance.fitc_log_marginal_likelihood");
  const YAML::Node runs = r.Sequence(r.Get(pn, "provenance", "runs"), "provenance.runs");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string path = "provenance.runs[" + std::to_string(i) + "]";
    const YAML::Node rn = runs[i];
    r.Map(rn, path, {"file", "rows_in_file", "rows_used", "pairs", "cut_at_collision"});
    HvModelRun run;
    run.file = r.String(r.Get(rn, path, "file"), path + ".file");
    run.rows_in_file =
        static_cast<int>(r.Integer(r.Get(rn, path, "rows_in_file"), path + ".rows_in_file", 0));
    run.rows_used =
        static_cast<int>(r.Integer(r.Get(rn, path, "rows_used"), path + ".rows_used", 0));
    run.pairs = static_cast<int>(r.Integer(r.Get(rn, path, "pairs"), path + ".pairs", 0));
    run.cut_at_collision = r.Bool(r.Get(rn, path, "cut_at_collision"), path + ".cut_at_collision");
    prov.runs.push_back(std::move(run));
  }

  const YAML::Node an = r.Get(doc, "", "arx");
  r.Map(an, "arx", {"c", "b"});
  ArxCoefficients arx;
  arx.c = ToArray<4>(r.Numbers(r.Get(an, "arx", "c"), "arx.c", 4, "c_1..c_4 of eq. 2"));
  arx.b = ToArray<4>(r.Numbers(r.Get(an, "arx", "b"), "arx.b", 4, "b_1..b_4 of eq. 2"));

  const YAML::Node kn = r.Get(doc, "", "kernel");
  r.Map(kn, "kernel", {"length_scale_mps", "signal_std_mps", "noise_std_mps"});
  GpHyperparameters hyp;
  const YAML::Node ln = r.Get(kn, "kernel", "length_scale_mps");
  hyp.length_scale = r.Numbers(ln, "kernel.length_scale_mps", 2, "one per GP input");
  for (std::size_t d = 0; d < 2; ++d) {
    r.Positive(ln[d], "kernel.length_scale_mps[" + std::to_string(d) + "]");
  }
  hyp.signal_std = r.Positive(r.Get(kn, "kernel", "signal_std_mps"), "kernel.signal_std_mps");
  hyp.noise_std = r.Positive(r.Get(kn, "kernel", "noise_std_mps"), "kernel.noise_std_mps");

  const YAML::Node fn = r.Get(doc, "", "fitc");
  r.Map(fn, "fitc", {"jitter_rel", "inducing_inputs"});
  FitcOptions fitc;
  fitc.jitter_rel = r.Number(r.Get(fn, "fitc", "jitter_rel"), "fitc.jitter_rel");
  if (fitc.jitter_rel < 0.0) r.Fail(fn["jitter_rel"], "fitc.jitter_rel", "expected a number >= 0");
  Eigen::MatrixXd z = r.Points(r.Get(fn, "fitc", "inducing_inputs"), "fitc.inducing_inputs", 1);

  const YAML::Node tn = r.Get(doc, "", "training_set");
  r.Map(tn, "training_set", {"inputs", "targets"});
  Eigen::MatrixXd x = r.Points(r.Get(tn, "training_set", "inputs"), "training_set.inputs", 1);
  const YAML::Node yn = r.Sequence(r.Get(tn, "training_set", "targets"), "training_set.targets");
  if (static_cast<Eigen::Index>(yn.size()) != x.rows()) {
    r.Fail(yn, "training_set.targets",
           "expected " + std::to_string(x.rows()) + " values (one per training input), got " +
               std::to_string(yn.size()));
  }
  Eigen::VectorXd y(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    y[i] = r.Number(yn[static_cast<std::size_t>(i)],
                    "training_set.targets[" + std::to_string(i) + "]");
  }
  try {
    return HvModel(arx, hyp, std::move(x), std::move(y), std::move(z), std::move(prov), fitc);
  } catch (const std::exception& e) {
    throw ConfigError(SourceMark{source, 0, 0}, "", e.what());
  }
}

HvModel ReadHvModel(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(SourceMark{path, 0, 0}, "", "cannot open the model file");
  std::ostringstream text;
  text << in.rdbuf();
  return HvModelFromYaml(text.str(), path);
}

// ---------------------------------------------------------------- GpDriver

std::optional<GpDriverMode> ParseGpDriverMode(std::string_view name) {
  if (name == "mean") return GpDriverMode::kMean;
  if (name == "sample") return GpDriverMode::kSample;
  return std::nullopt;
}

GpDriver::GpDriver(std::shared_ptr<const HvModel> model, const GpDriverOptions& options)
    : model_(std::move(model)), options_(options), rng_(options.seed) {
  if (!model_) throw std::invalid_argument("GpDriver: no model");
  ws_ = model_->MakeWorkspace(options_.gp);
}

void GpDriver::Reset(double hv_v0_mps, double last_av_v0_mps) {
  y_.fill(hv_v0_mps);
  u_.fill(last_av_v0_mps);
  v_corrected_ = hv_v0_mps;
  rng_.seed(options_.seed);
  last_ = {};
}

double GpDriver::Step(double last_av_v_mps) {
  // (10a): the GP sees (v~^H_k, v^{N_a}_k) while the ARX advances v^H_{k+1}.
  const double hv_k = v_corrected_;
  PushHistory(&u_, last_av_v_mps);
  const double v_arx = ArxPredict(model_->arx(), y_, u_);
  PushHistory(&y_, v_arx);
  double g = 0.0;
  if (options_.gp != GpKind::kNone) {
    if (options_.mode == GpDriverMode::kMean && options_.gp == GpKind::kExact) {
      last_ = {model_->CorrectionMean(options_.gp, hv_k, last_av_v_mps, &ws_), 0.0};
      g = last_.mean;
    } else {
      last_ = model_->Correction(options_.gp, hv_k, last_av_v_mps, &ws_);
      g = last_.mean;
      if (options_.mode == GpDriverMode::kSample) {
        const double var =
            last_.latent_var + (options_.sample_includes_noise ? model_->exact().noise_var() : 0.0);
        g += std::sqrt(var) * StandardNormal(&rng_);
      }
    }
  }
  v_corrected_ = std::max(0.0, v_arx + g);
  return v_corrected_;
}

// ---------------------------------------------------------------- pipelines

HvModel TrainHvModel(const std::vector<HitlRun>& runs, const HvTrainOptions& options,
                     HvTrainReport* report) {
  if (runs.empty()) throw std::invalid_argument("TrainHvModel: no runs");
  HvTrainReport local;
  HvTrainReport& rep = report != nullptr ? *report : local;
  HvModelProvenance prov;
  std::vector<ResidualSet> sets;
  for (const HitlRun& run : runs) {
    sets.push_back(BuildResiduals(options.arx, run, options.residuals));
    prov.runs.push_back({run.name, run.rows_in_file, static_cast<int>(run.rows.size()),
                         static_cast<int>(sets.back().targets.size()), run.cut});
  }
  const ResidualSet all = ConcatResiduals(sets);
  rep.log.push_back("training set: " + std::to_string(all.targets.size()) +
                    " residual pairs from " + std::to_string(runs.size()) + " runs (every " +
                    std::to_string(options.residuals.subsample) +
                    "th pair from k = " + std::to_string(options.residuals.first_sample) + ")");

  ExactTrainOptions exact = options.exact;
  exact.seed = options.seed;
  rep.exact = TrainExactGp(all.inputs, all.targets, exact);
  const GpHyperparameters& h = rep.exact.hyp;
  rep.log.push_back("exact GP: l = (" + Num(h.length_scale[0]) + ", " + Num(h.length_scale[1]) +
                    ") m/s, sigma_f = " + Num(h.signal_std) +
                    " m/s, sigma_n = " + Num(h.noise_std) + " m/s, log likelihood " +
                    Num(rep.exact.log_marginal_likelihood) + " (" +
                    std::to_string(rep.exact.restarts.size()) + " restarts, " +
                    std::to_string(rep.exact.evaluations) + " evaluations)");

  FitcTrainOptions fitc = options.fitc;
  fitc.seed = options.seed;
  rep.fitc = TrainFitcInducing(all.inputs, all.targets, h, fitc);
  rep.log.push_back("FITC: " + std::to_string(fitc.inducing_points) +
                    " inducing inputs, log likelihood " +
                    Num(rep.fitc.log_marginal_likelihood_initial) + " (k-means) -> " +
                    Num(rep.fitc.log_marginal_likelihood) + " (" + rep.fitc.status + ", " +
                    std::to_string(rep.fitc.evaluations) + " evaluations)");

  prov.seed = options.seed;
  prov.first_sample = options.residuals.first_sample;
  prov.subsample = options.residuals.subsample;
  prov.offset = options.residuals.offset;
  prov.restarts = exact.restarts;
  prov.inducing_points = fitc.inducing_points;
  prov.exact_log_marginal_likelihood = rep.exact.log_marginal_likelihood;
  prov.fitc_log_marginal_likelihood = rep.fitc.log_marginal_likelihood;
  return HvModel(options.arx, h, all.inputs, all.targets, rep.fitc.inducing, std::move(prov),
                 fitc.fitc);
}

HvEvaluation EvaluateHvModel(const HvModel& model, const HitlRun& run, GpKind kind,
                             int first_sample) {
  const std::vector<double> u = run.LastAvSpeed(), y = run.HvSpeed();
  const std::size_t n = u.size();
  HvEvaluation e;
  e.arx_mps = ArxOpenLoop(model.arx(), u);
  e.measured_mps = y;
  e.t_s.resize(n);
  e.corrected_mps.resize(n);
  e.latent_std_mps.assign(n, 0.0);
  e.driver_mps.resize(n);
  GpWorkspace ws = model.MakeWorkspace(kind);
  for (std::size_t k = 0; k < n; ++k) {
    e.t_s[k] = run.rows[k].t_s;
    e.corrected_mps[k] = e.arx_mps[k];
    if (k >= 1) {  // (3b) with the measured a_{k-1}, as in training
      const GpPrediction p = model.Correction(kind, y[k - 1], u[k - 1], &ws);
      e.corrected_mps[k] += p.mean;
      e.latent_std_mps[k] = std::sqrt(p.latent_var);
    }
  }
  // Non-owning: the driver lives only inside this call.
  GpDriver driver(std::shared_ptr<const HvModel>(std::shared_ptr<const HvModel>(), &model),
                  GpDriverOptions{kind, GpDriverMode::kMean, 1, false});
  if (n > 0) {
    driver.Reset(y[0], u[0]);
    e.driver_mps[0] = y[0];
    for (std::size_t k = 0; k + 1 < n; ++k) e.driver_mps[k + 1] = driver.Step(u[k]);
  }
  double s_arx = 0.0, s_cor = 0.0, s_drv = 0.0;
  for (std::size_t k = static_cast<std::size_t>(std::max(0, first_sample)); k < n; ++k) {
    s_arx += std::pow(e.arx_mps[k] - y[k], 2);  // (8)
    s_cor += std::pow(e.corrected_mps[k] - y[k], 2);
    s_drv += std::pow(e.driver_mps[k] - y[k], 2);
    ++e.samples;
  }
  if (e.samples > 0) {
    e.rmse_arx_mps = std::sqrt(s_arx / e.samples);
    e.rmse_corrected_mps = std::sqrt(s_cor / e.samples);
    e.rmse_driver_mps = std::sqrt(s_drv / e.samples);
  }
  return e;
}

}  // namespace mixsim
