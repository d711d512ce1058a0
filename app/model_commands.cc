#include "app/model_commands.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "models/arx_gp/evaluation.h"
#include "models/arx_gp/model_file.h"
#include "models/arx_gp/training.h"
#include "sim/output.h"

namespace mixsim {
namespace {

namespace fs = std::filesystem;

std::vector<HitlRun> LoadRuns(const std::vector<std::string>& paths, bool keep_collisions) {
  HitlLoadOptions opt;
  opt.cut_at_collision = !keep_collisions;
  std::vector<HitlRun> runs;
  for (const std::string& p : paths) {
    runs.push_back(LoadHitlRun(p, opt));
    for (const std::string& w : runs.back().warnings) std::cerr << "warning: " << w << "\n";
  }
  return runs;
}

// Writes `text` to a temporary sibling and renames it over `path`, so a failed
// write never leaves a half-written model.
void WriteAtomically(const std::string& path, const std::string& text) {
  const fs::path target = fs::absolute(path);
  fs::create_directories(target.parent_path());
  const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw ConfigError(SourceMark{path, 0, 0}, "", "cannot write the model file");
  }
  fs::rename(tmp, target);
}

HvTrainOptions TrainOptions(int inducing, int subsample, int restarts, std::uint64_t seed) {
  HvTrainOptions o;
  o.seed = seed;
  o.residuals.subsample = subsample;
  o.exact.restarts = restarts;
  o.fitc.inducing_points = inducing;
  return o;
}

// Eq. (8) pieces accumulated over samples, so runs can be pooled point by point.
struct Acc {
  double se = 0.0;
  long n = 0;
  void Add(double e) {
    se += e * e;
    ++n;
  }
  double Rmse() const { return n ? std::sqrt(se / static_cast<double>(n)) : 0.0; }
};

struct RunScores {
  std::string file;
  long n = 0;
  Acc arx, onestep_exact, onestep_fitc, rollout_exact, rollout_fitc;
  long inside_exact = 0, inside_fitc = 0;
  double Coverage(long inside) const { return n ? static_cast<double>(inside) / static_cast<double>(n) : 0.0; }
};

// Scores one run. The ±2σ band is that of a measured speed: the GP's latent variance
// plus its noise variance (a measurement carries the noise the GP was trained with).
void Score(const HvModel& model, const HitlRun& run, RunScores* s) {
  const HvEvaluation ex = EvaluateHvModel(model, run, GpKind::kExact);
  const HvEvaluation fi = EvaluateHvModel(model, run, GpKind::kFitc);
  const double noise = model.exact().noise_var();
  const size_t first = ex.t_s.size() - static_cast<size_t>(ex.samples);
  for (size_t k = first; k < ex.t_s.size(); ++k) {
    const double y = ex.measured_mps[k];
    s->arx.Add(ex.arx_mps[k] - y);
    s->onestep_exact.Add(ex.corrected_mps[k] - y);
    s->onestep_fitc.Add(fi.corrected_mps[k] - y);
    s->rollout_exact.Add(ex.driver_mps[k] - y);
    s->rollout_fitc.Add(fi.driver_mps[k] - y);
    const double sd_ex = std::sqrt(ex.latent_std_mps[k] * ex.latent_std_mps[k] + noise);
    const double sd_fi = std::sqrt(fi.latent_std_mps[k] * fi.latent_std_mps[k] + noise);
    if (std::abs(ex.corrected_mps[k] - y) <= 2.0 * sd_ex) ++s->inside_exact;
    if (std::abs(fi.corrected_mps[k] - y) <= 2.0 * sd_fi) ++s->inside_fitc;
    ++s->n;
  }
}

void Pool(const RunScores& r, RunScores* p) {
  auto add = [](const Acc& a, Acc* b) {
    b->se += a.se;
    b->n += a.n;
  };
  add(r.arx, &p->arx);
  add(r.onestep_exact, &p->onestep_exact);
  add(r.onestep_fitc, &p->onestep_fitc);
  add(r.rollout_exact, &p->rollout_exact);
  add(r.rollout_fitc, &p->rollout_fitc);
  p->inside_exact += r.inside_exact;
  p->inside_fitc += r.inside_fitc;
  p->n += r.n;
}

std::string Json(const RunScores& s) {
  std::ostringstream o;
  o << "{\"file\": \"" << s.file << "\", \"n\": " << s.n
    << ", \"rmse_arx\": " << FormatShortest(s.arx.Rmse())
    << ", \"rmse_onestep_exact\": " << FormatShortest(s.onestep_exact.Rmse())
    << ", \"rmse_onestep_fitc\": " << FormatShortest(s.onestep_fitc.Rmse())
    << ", \"rmse_rollout_exact\": " << FormatShortest(s.rollout_exact.Rmse())
    << ", \"rmse_rollout_fitc\": " << FormatShortest(s.rollout_fitc.Rmse())
    << ", \"coverage_2sigma_exact\": " << FormatShortest(s.Coverage(s.inside_exact))
    << ", \"coverage_2sigma_fitc\": " << FormatShortest(s.Coverage(s.inside_fitc)) << "}";
  return o.str();
}

void PrintRow(const RunScores& s) {
  std::printf("| %-24s | %5ld | %6.3f | %6.3f | %6.3f | %6.3f | %6.3f | %5.1f %% | %5.1f %% |\n",
              s.file.c_str(), s.n, s.arx.Rmse(), s.onestep_exact.Rmse(), s.onestep_fitc.Rmse(),
              s.rollout_exact.Rmse(), s.rollout_fitc.Rmse(), 100.0 * s.Coverage(s.inside_exact),
              100.0 * s.Coverage(s.inside_fitc));
}

void PrintHeader(const char* title) {
  std::printf("%s\n\n| run | n | ARX | 1-step exact | 1-step FITC | rollout exact | rollout FITC "
              "| ±2σ exact | ±2σ FITC |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|\n",
              title);
}

// Prediction time per point (mean + variance), averaged over the training inputs.
double NsPerPoint(const HvModel& m, GpKind kind) {
  GpWorkspace ws = m.MakeWorkspace(kind);
  const Eigen::MatrixXd& x = m.training_inputs();
  const int reps = kind == GpKind::kFitc ? 200 : 2;
  double sink = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < reps; ++r) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) sink += m.Correction(kind, x(i, 0), x(i, 1), &ws).latent_var;
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (sink == 42.0) std::puts("");  // keeps the loop from being optimised away
  return 1e9 * s / (static_cast<double>(reps) * static_cast<double>(x.rows()));
}

}  // namespace

int TrainCommand(const TrainArgs& a) {
  if (a.runs.empty()) throw ConfigError(SourceMark{"--runs", 0, 0}, "", "expected at least one run CSV, got none");
  const std::vector<HitlRun> runs = LoadRuns(a.runs, a.keep_collisions);
  HvTrainReport report;
  const auto t0 = std::chrono::steady_clock::now();
  const HvModel model = TrainHvModel(runs, TrainOptions(a.inducing, a.subsample, a.restarts, a.seed), &report);
  for (const std::string& line : report.log) std::cout << line << "\n";
  WriteAtomically(a.out, HvModelToYaml(model));
  std::printf("trained on %zu runs, %ld pairs, in %.1f s; wrote %s\n", runs.size(),
              static_cast<long>(model.training_inputs().rows()),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), a.out.c_str());
  return 0;
}

int EvaluateCommand(const EvaluateArgs& a) {
  if (a.runs.empty()) throw ConfigError(SourceMark{"--runs", 0, 0}, "", "expected at least one run CSV, got none");
  const HvModel model = ReadHvModel(a.model);
  const std::vector<HitlRun> runs = LoadRuns(a.runs, a.keep_collisions);
  std::vector<RunScores> scores;
  RunScores pooled;
  pooled.file = "pooled";
  for (const HitlRun& run : runs) {
    RunScores s;
    s.file = run.name;
    Score(model, run, &s);
    Pool(s, &pooled);
    scores.push_back(s);
  }
  PrintHeader("RMSE [m/s] (eq. 8) and ±2σ coverage of the model on the given runs");
  for (const RunScores& s : scores) PrintRow(s);
  PrintRow(pooled);

  std::vector<RunScores> loro;
  RunScores loro_pooled;
  loro_pooled.file = "pooled";
  if (a.leave_one_out) {
    const HvModelProvenance& p = model.provenance();
    std::printf("\n");
    for (size_t i = 0; i < runs.size(); ++i) {
      std::vector<HitlRun> train;
      for (size_t j = 0; j < runs.size(); ++j) {
        if (j != i) train.push_back(runs[j]);
      }
      std::fprintf(stderr, "leave-one-run-out: training without %s (%zu/%zu)\n", runs[i].name.c_str(),
                   i + 1, runs.size());
      const HvModel m = TrainHvModel(train, TrainOptions(p.inducing_points, p.subsample, p.restarts, p.seed));
      RunScores s;
      s.file = runs[i].name;
      Score(m, runs[i], &s);
      Pool(s, &loro_pooled);
      loro.push_back(s);
    }
    PrintHeader("Leave-one-run-out: each run scored by a model trained on the others");
    for (const RunScores& s : loro) PrintRow(s);
    PrintRow(loro_pooled);
  }
  const double ns_fitc = NsPerPoint(model, GpKind::kFitc), ns_exact = NsPerPoint(model, GpKind::kExact);
  std::printf("\nprediction time per point (mean + variance): FITC %.0f ns, exact %.0f ns (%.0fx)\n",
              ns_fitc, ns_exact, ns_exact / ns_fitc);
  if (!a.json.empty()) {
    std::ostringstream o;
    o << "{\n  \"model\": \"" << a.model << "\",\n  \"runs\": [\n";
    for (size_t i = 0; i < scores.size(); ++i) o << "    " << Json(scores[i]) << (i + 1 < scores.size() ? ",\n" : "\n");
    o << "  ],\n  \"pooled\": " << Json(pooled) << ",\n";
    if (a.leave_one_out) {
      o << "  \"leave_one_run_out\": {\"runs\": [\n";
      for (size_t i = 0; i < loro.size(); ++i) o << "    " << Json(loro[i]) << (i + 1 < loro.size() ? ",\n" : "\n");
      o << "  ], \"pooled\": " << Json(loro_pooled) << "},\n";
    }
    o << "  \"prediction_ns_per_point\": {\"fitc\": " << FormatShortest(std::round(ns_fitc))
      << ", \"exact\": " << FormatShortest(std::round(ns_exact)) << "}\n}\n";
    WriteAtomically(a.json, o.str());
  }
  return 0;
}

}  // namespace mixsim
