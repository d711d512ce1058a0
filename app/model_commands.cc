#include "app/model_commands.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>

#include "common/error.h"
#include "models/arx_gp/evaluation.h"
#include "models/arx_gp/model_file.h"
#include "models/arx_gp/training.h"
#include "models/gap_learned/evaluation.h"
#include "models/gap_learned/model_file.h"
#include "models/gap_learned/training.h"
#include "models/human_prior.h"
#include "models/residual_gp/model_file.h"
#include "models/residual_gp/training.h"
#include "models/idm/evaluation.h"
#include "models/idm/model_file.h"
#include "models/idm/training.h"

namespace mixsim {
namespace {

namespace fs = std::filesystem;

// Fewer rows than this train and score nothing (the ARX model alone needs 4 of history).
constexpr size_t kMinRunRows = 20;

// Throws ConfigError "path: ..." unless `path` can name a file to write (it is not a
// directory); checked before the work that produces it.
void CheckOutputFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw ConfigError(SourceMark{path, 0, 0}, "", "cannot write the " + what + "; expected a file path, got a directory");
  }
}

std::vector<HitlRun> LoadRuns(const std::vector<std::string>& paths, bool keep_collisions) {
  HitlLoadOptions opt;
  opt.cut_at_collision = !keep_collisions;
  std::vector<HitlRun> runs;
  for (const std::string& p : paths) {
    runs.push_back(LoadHitlRun(p, opt));
    if (runs.back().rows.size() < kMinRunRows) {
      throw ConfigError(SourceMark{p, 0, 0}, "",
                        "expected a run of at least " + std::to_string(kMinRunRows) + " rows (before any collision), got " +
                            std::to_string(runs.back().rows.size()));
    }
    for (const std::string& w : runs.back().warnings) std::cerr << "warning: " << w << "\n";
  }
  return runs;
}

// Writes `text` to a temporary sibling and renames it over `path`, so a failed
// write never leaves a half-written file. `what` names the file in the error.
void WriteAtomically(const std::string& path, const std::string& text, const std::string& what) {
  CheckOutputFile(path, what);
  const fs::path target = fs::absolute(path);
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec) throw ConfigError(SourceMark{path, 0, 0}, "", "cannot write the " + what + "; expected a path in a writable directory, got '" + ec.message() + "'");
  const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
      fs::remove(tmp, ec);
      throw ConfigError(SourceMark{path, 0, 0}, "", "cannot write the " + what);
    }
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw ConfigError(SourceMark{path, 0, 0}, "", "cannot write the " + what + "; expected a writable file path");
  }
}

HvTrainOptions TrainOptions(int inducing, int subsample, int restarts, std::uint64_t seed) {
  HvTrainOptions o;
  o.seed = seed;
  o.residuals.subsample = subsample;
  o.exact.restarts = restarts;
  o.fitc.inducing_points = inducing;
  return o;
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

void PrintIdmRow(const std::string& file, const std::string& profile, const ClosedLoopScores& arx,
                 const ClosedLoopScores& m) {
  const double cov = m.Coverage();
  char coverage[16] = "–";
  if (!std::isnan(cov)) std::snprintf(coverage, sizeof coverage, "%.1f %%", 100.0 * cov);
  std::printf("| %-24s | %-7s | %5ld | %6.3f | %6.2f | %6.3f | %6.2f | %6.2f | %2d | %5.2f | %s |\n", file.c_str(),
              profile.c_str(), m.n, arx.SpeedRmse(), arx.GapRmse(), m.SpeedRmse(), m.GapRmse(), m.min_gap_m,
              m.false_collisions, m.max_abs_accel_mps2, coverage);
}

void PrintIdmSet(const char* title, const IdmEvaluationSet& set) {
  std::printf("%s\n\n| run | profile | n | ARX speed | ARX gap | speed | gap | min gap | false coll. | max abs a "
              "| ±2σ coverage |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
              title);
  for (const IdmRunScores& r : set.runs) PrintIdmRow(r.file, r.profile, r.arx, r.model);
  PrintIdmRow("pooled", "", set.arx_pooled, set.model_pooled);
}

IdmTrainOptions IdmOptions(std::uint64_t seed) {
  IdmTrainOptions o;
  o.seed = seed;
  return o;
}

int TrainIdm(const TrainArgs& a, const std::vector<HitlRun>& runs) {
  IdmTrainReport report;
  const auto t0 = std::chrono::steady_clock::now();
  const HumanModel model = TrainIdmModel(runs, IdmOptions(a.seed_given ? a.seed : 42), &report);
  for (const std::string& line : report.log) std::cout << line << "\n";
  WriteAtomically(a.out, HumanModelToYaml(model), "model file");
  std::printf("trained on %zu runs (%d closed-loop rollouts of the training set) in %.1f s; wrote %s\n", runs.size(),
              report.evaluations, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
              a.out.c_str());
  return 0;
}

// The seed and, when given, the selection grids (a model file's provenance or train's options).
GapLearnedTrainOptions GapLearnedOptions(std::uint64_t seed, const std::vector<double>& speed_gains,
                                         const std::vector<double>& gap_gains, const std::vector<double>& ridges) {
  GapLearnedTrainOptions o;
  o.idm = IdmOptions(seed);
  if (!speed_gains.empty()) o.speed_gains_per_s = speed_gains;
  if (!gap_gains.empty()) o.gap_gains_per_s2 = gap_gains;
  if (!ridges.empty()) o.ridges = ridges;
  return o;
}

int TrainGapLearned(const TrainArgs& a, const std::vector<HitlRun>& runs) {
  GapLearnedTrainReport report;
  const auto t0 = std::chrono::steady_clock::now();
  const GapLearnedModel model = TrainGapLearnedModel(
      runs, GapLearnedOptions(a.seed_given ? a.seed : 42, a.speed_gains_per_s, a.gap_gains_per_s2, a.ridges), &report);
  for (const std::string& line : report.log) std::cout << line << "\n";
  WriteAtomically(a.out, GapLearnedModelToYaml(model), "model file");
  std::printf("trained on %zu runs (%d closed-loop rollouts of the training set for the nominal fit) in %.1f s; "
              "wrote %s\n",
              runs.size(), report.evaluations,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), a.out.c_str());
  return 0;
}

int TrainResidual(const TrainArgs& a, const std::vector<HitlRun>& runs) {
  if (a.prior.empty()) {
    throw ConfigError(SourceMark{"--prior", 0, 0}, "",
                      "expected the human model file the residual is taken against, e.g. models/human_hitl.yaml");
  }
  std::shared_ptr<const IdmHuman> prior;
  try {
    prior = ReadHumanPrior(a.prior, a.prior_profile);
  } catch (const std::out_of_range& e) {
    throw ConfigError(SourceMark{"--prior-profile", 0, 0}, "", e.what());
  }
  std::vector<std::string> log;
  const auto t0 = std::chrono::steady_clock::now();
  ResidualGpTrainOptions o;
  o.subsample = a.subsample;
  o.eta_from_prior = a.eta == "prior";
  const ResidualGpModel model = TrainResidualGp(*prior, a.prior, a.prior_profile, runs, o, &log);
  for (const std::string& line : log) std::cout << line << "\n";
  WriteAtomically(a.out, ResidualGpModelToYaml(model), "model file");
  const ResidualGpParams& p = model.params;
  std::printf("length scales %.3g m, %.3g m/s, %.3g m/s; sigma_f %.3g m/s^2; eta %.3g m/s^2, theta %.3g s; white "
              "%.3g m/s^2\n",
              p.length_scale[0], p.length_scale[1], p.length_scale[2], p.signal_std_mps2, p.ou_std_mps2, p.ou_theta_s,
              p.white_std_mps2);
  std::printf("trained on %zu runs, %d residual samples, in %.1f s; wrote %s\n", runs.size(), model.provenance.samples,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), a.out.c_str());
  return 0;
}

// Evaluation of a model of the human-model kind (idm, gap_learned): its nominal part,
// its drivers, and how to retrain it without a run.
struct HumanModelUnderTest {
  std::string type;
  HumanModel nominal;
  ProfileDriverMaker make;
  std::function<IdmLeaveOneOut(const std::vector<HitlRun>&)> leave_one_out;
};

int EvaluateHuman(const EvaluateArgs& a, const HumanModelUnderTest& m, const std::vector<HitlRun>& runs) {
  IdmEvaluationReport report;
  report.model = a.model;
  report.profile = a.profile;
  const ProfileChoice choice = a.profile == "auto" ? ProfileChoice::kAuto : ProfileChoice::kPooled;
  report.set = EvaluateHumanModel(m.nominal, m.make, runs, choice);
  PrintIdmSet("Closed loop on the given runs (speed [m/s], gap [m], min gap [m], max abs a [m/s^2])", report.set);
  report.has_leave_one_out = a.leave_one_out;
  if (a.leave_one_out) {
    std::fprintf(stderr, "leave-one-run-out: %zu trainings\n", runs.size());
    report.leave_one_out = m.leave_one_out(runs);
    std::printf("\n");
    PrintIdmSet("Leave-one-run-out, pooled profile: each run by a model trained on the others",
                report.leave_one_out.pooled_profile);
    std::printf("\n");
    PrintIdmSet("Leave-one-run-out, driver profile (pooled when the driver has no other run)",
                report.leave_one_out.driver_profile);
  }
  if (!a.json.empty()) WriteAtomically(a.json, HumanEvaluationJson(report, m.type), "evaluation file");
  return 0;
}

HumanModelUnderTest IdmUnderTest(const std::string& path) {
  HumanModel model = ReadHumanModel(path);
  const std::uint64_t seed = model.provenance.seed;
  ProfileDriverMaker make = IdmProfileDrivers(model);
  return {"idm", std::move(model), std::move(make),
          [seed](const std::vector<HitlRun>& runs) { return LeaveOneRunOutIdm(runs, IdmOptions(seed)); }};
}

HumanModelUnderTest GapLearnedUnderTest(const std::string& path) {
  const GapLearnedModel model = ReadGapLearnedModel(path);
  const CorrectionProvenance& t = model.training;
  GapLearnedTrainOptions retrain =
      GapLearnedOptions(model.nominal.provenance.seed, t.speed_gain_grid, t.gap_gain_grid, t.ridge_grid);
  retrain.iterations = t.iterations;
  return {"gap_learned", model.nominal, GapLearnedProfileDrivers(model), [retrain](const std::vector<HitlRun>& runs) {
            return LeaveOneRunOutGapLearned(runs, retrain);
          }};
}

}  // namespace

int TrainCommand(const TrainArgs& a) {
  if (a.runs.empty()) throw ConfigError(SourceMark{"--runs", 0, 0}, "", "expected at least one run CSV, got none");
  CheckOutputFile(a.out, "model file");
  const std::vector<HitlRun> runs = LoadRuns(a.runs, a.keep_collisions);
  if (a.type == "idm") return TrainIdm(a, runs);
  if (a.type == "residual_gp") return TrainResidual(a, runs);
  if (a.type == "gap_learned") return TrainGapLearned(a, runs);
  HvTrainReport report;
  const auto t0 = std::chrono::steady_clock::now();
  const HvModel model = TrainHvModel(runs, TrainOptions(a.inducing, a.subsample, a.restarts, a.seed), &report);
  for (const std::string& line : report.log) std::cout << line << "\n";
  WriteAtomically(a.out, HvModelToYaml(model), "model file");
  std::printf("trained on %zu runs, %ld pairs, in %.1f s; wrote %s\n", runs.size(),
              static_cast<long>(model.training_inputs().rows()),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), a.out.c_str());
  return 0;
}

int EvaluateCommand(const EvaluateArgs& a) {
  if (a.runs.empty()) throw ConfigError(SourceMark{"--runs", 0, 0}, "", "expected at least one run CSV, got none");
  if (!a.json.empty()) CheckOutputFile(a.json, "evaluation file");
  const std::optional<std::string> format = ModelFileFormat(a.model);
  if (format == std::string(kHumanModelFormat)) {
    return EvaluateHuman(a, IdmUnderTest(a.model), LoadRuns(a.runs, a.keep_collisions));
  }
  if (format == std::string(kGapLearnedModelFormat)) {
    return EvaluateHuman(a, GapLearnedUnderTest(a.model), LoadRuns(a.runs, a.keep_collisions));
  }
  const HvModel model = ReadHvModel(a.model);
  const std::vector<HitlRun> runs = LoadRuns(a.runs, a.keep_collisions);
  EvaluationReport report;
  report.model = a.model;
  report.pooled.file = "pooled";
  for (const HitlRun& run : runs) {
    report.runs.push_back(ScoreRun(model, run));
    report.pooled.Add(report.runs.back());
  }
  PrintHeader("RMSE [m/s] (eq. 8) and ±2σ coverage of the model on the given runs");
  for (const RunScores& s : report.runs) PrintRow(s);
  PrintRow(report.pooled);

  report.has_leave_one_out = a.leave_one_out;
  report.leave_one_out_pooled.file = "pooled";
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
      report.leave_one_out_runs.push_back(ScoreRun(m, runs[i]));
      report.leave_one_out_pooled.Add(report.leave_one_out_runs.back());
    }
    PrintHeader("Leave-one-run-out: each run scored by a model trained on the others");
    for (const RunScores& s : report.leave_one_out_runs) PrintRow(s);
    PrintRow(report.leave_one_out_pooled);
  }
  report.prediction_ns_fitc = PredictionNsPerPoint(model, GpKind::kFitc);
  report.prediction_ns_exact = PredictionNsPerPoint(model, GpKind::kExact);
  std::printf("\nprediction time per point (mean + variance): FITC %.0f ns, exact %.0f ns (%.0fx)\n",
              report.prediction_ns_fitc, report.prediction_ns_exact,
              report.prediction_ns_exact / report.prediction_ns_fitc);
  if (!a.json.empty()) WriteAtomically(a.json, EvaluationJson(report), "evaluation file");
  return 0;
}

}  // namespace mixsim
