#include "models/arx_gp/model_file.h"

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
#include "common/format.h"
#include "common/text_file.h"

namespace mixsim {

// ---------------------------------------------------------------- writing

namespace {

template <typename Vec>
std::string Flow(const Vec& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(v.size()); ++i) {
    if (i > 0) out += ", ";
    out += FormatShortest(v[i]);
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
       "# Written by models/arx_gp/model_file.cc; FITC's w and B are recomputed from these at load.\n";
  o << "format: " << kHvModelFormat << "\n";
  o << "version: " << kHvModelVersion << "\n";
  o << "provenance:\n";
  o << "  seed: " << p.seed << "\n";
  o << "  first_sample: " << p.first_sample << "\n";
  o << "  subsample: " << p.subsample << "\n";
  o << "  offset: " << p.offset << "\n";
  o << "  restarts: " << p.restarts << "\n";
  o << "  inducing_points: " << p.inducing_points << "\n";
  o << "  exact_log_marginal_likelihood: " << FormatShortest(p.exact_log_marginal_likelihood) << "\n";
  o << "  fitc_log_marginal_likelihood: " << FormatShortest(p.fitc_log_marginal_likelihood) << "\n";
  o << "  runs:" << (p.runs.empty() ? " []" : "") << "\n";
  for (const HvModelRun& r : p.runs) {
    o << "    - {file: " << QuoteYaml(r.file) << ", rows_in_file: " << r.rows_in_file
      << ", rows_used: " << r.rows_used << ", pairs: " << r.pairs
      << ", cut_at_collision: " << (r.cut_at_collision ? "true" : "false") << "}\n";
  }
  o << "arx:\n";
  o << "  c: " << Flow(model.arx().c) << "\n";
  o << "  b: " << Flow(model.arx().b) << "\n";
  o << "kernel:\n";
  o << "  length_scale_mps: " << Flow(h.length_scale) << "\n";
  o << "  signal_std_mps: " << FormatShortest(h.signal_std) << "\n";
  o << "  noise_std_mps: " << FormatShortest(h.noise_std) << "\n";
  o << "fitc:\n";
  o << "  jitter_rel: " << FormatShortest(model.fitc_options().jitter_rel) << "\n";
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
    o << "    - " << FormatShortest(model.training_targets()[i]) << "\n";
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
  const std::string text = ReadTextFile(path, "cannot open the model file");
  return HvModelFromYaml(text, path);
}
}  // namespace mixsim
