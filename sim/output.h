// The files a run writes (their names and columns: common/run_files.h). Everything but
// the wall-clock figures (timing.csv, the controller_time_s / wall_time_s fields of
// metrics.json, and so the hashes of those files in manifest.json) is byte-identical
// for the same world, overrides and build.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "common/format.h"
#include "common/run_files.h"
#include "sim/metric_list.h"
#include "sim/metrics.h"
#include "sim/simulation.h"

namespace mixsim {

// trajectory.csv, timing.csv and plan.csv (columns: common/run_files.h). Row k is
// written once the state t_{k+1} is known, since its `<veh>_a_mps2` is the acceleration
// realised over [t_k, t_{k+1}); the final row's accelerations and solver fields are empty.
class TrajectoryLogger final : public RunObserver {
 public:
  void OnStart(const WorldSpec& world, const SimState& state) override;
  void OnStep(const SimState& before, const StepRecord& record) override;
  void OnEnd(const SimState& final_state) override;
  const std::string& csv() const { return csv_; }
  const std::string& timing_csv() const { return timing_; }
  const std::string& plan_csv() const { return plan_; }

 private:
  // Row k from the state at t_k, its step's record and the state at t_{k+1} (both null
  // on the final row).
  void Row(const SimState& s, const StepRecord* rec, const SimState* next);
  const WorldSpec* world_ = nullptr;
  std::string csv_, timing_, plan_;
  bool telemetry_ = false;  // the plant fills SimState::telemetry: log its columns
  bool pending_ = false;    // row k waits for the state t_{k+1}
  SimState pending_state_;
  StepRecord pending_record_;
};

// metrics.json, from the metric list (sim/metric_list.h).
std::string MetricsJson(const WorldSpec& world, const RunMetrics& m,
                        const std::vector<MetricDef>& metrics = BuiltinMetrics());

// track.csv, for worlds with a track: the centreline every metre (and at its end),
// `s_m,x_m,y_m,z_m,heading_rad,half_width_m`, in the physics plant's frame.
std::string TrackCsv(const Track& track);

struct ManifestInfo {
  std::string controller_name;
  std::string controller_version;
  std::string plugin_file;  // file name only: the absolute path would break reproducibility
};
// Everything manifest.json says but its file list, which OutputDirectory::Commit fills.
run_files::Manifest MakeManifest(const WorldSpec& world, const ManifestInfo& info);

// A human-readable summary for the terminal: a title line, then one row per value of
// every metric of `metrics` shown in tables, with the paper's value where the world has it.
std::string MetricsTable(const WorldSpec& world, const RunMetrics& m,
                         const std::vector<MetricDef>& metrics = BuiltinMetrics());

// Writes a run's files into a temporary sibling directory and renames it into
// place on Commit(), so a failed or interrupted run leaves no partial output.
class OutputDirectory {
 public:
  // Throws ConfigError when `dir` exists and !overwrite.
  OutputDirectory(const std::string& dir, bool overwrite);
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;
  ~OutputDirectory();  // removes the temporary directory unless committed

  void Write(const std::string& name, const std::string& content);
  // Makes Commit() write manifest.json: `m` with every file then in the directory
  // (written here or by anyone else into staging_dir()), each with its SHA-256.
  void SetManifest(run_files::Manifest m);
  void Commit();
  const std::string& dir() const { return dir_; }
  // Where the files are until Commit(), for writers that need a path (a nested run).
  const std::string& staging_dir() const { return tmp_; }

 private:
  std::string dir_, tmp_;
  bool overwrite_ = false, committed_ = false;
  bool has_manifest_ = false;
  run_files::Manifest manifest_;
};

// The git revision the binary was built from ("unknown" outside a checkout).
const char* GitRevision();
const char* MixsimVersion();

}  // namespace mixsim
