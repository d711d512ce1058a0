// The files a run writes. Everything but the wall-clock figures (timing.csv and the
// controller_time_s / wall_time_s fields of metrics.json) is byte-identical for the
// same world, overrides and build.
#pragma once

#include <string>
#include <vector>

#include "common/format.h"
#include "sim/metrics.h"
#include "sim/simulation.h"

namespace mixsim {

// trajectory.csv: one row per state t_0 .. t_K; a row's acceleration, solver and
// slack fields describe the step from that state (empty on the final row).
class TrajectoryLogger final : public RunObserver {
 public:
  void OnStart(const WorldSpec& world, const SimState& state) override;
  void OnStep(const SimState& before, const StepRecord& record) override;
  void OnEnd(const SimState& final_state) override;
  const std::string& csv() const { return csv_; }
  const std::string& timing_csv() const { return timing_; }
  const std::string& plan_csv() const { return plan_; }

 private:
  void Row(const SimState& s, const StepRecord* rec);
  const WorldSpec* world_ = nullptr;
  std::string csv_, timing_, plan_;
  bool telemetry_ = false;  // the plant fills SimState::telemetry: log its columns
};

std::string MetricsJson(const WorldSpec& world, const RunMetrics& m);

// track.csv, for worlds with a track: the centreline every metre (and at its end),
// `s_m,x_m,y_m,z_m,heading_rad,half_width_m`, in the physics plant's frame.
std::string TrackCsv(const Track& track);

struct ManifestInfo {
  std::string controller_name;
  std::string controller_version;
  std::string plugin_file;  // file name only: the absolute path would break reproducibility
};
std::string ManifestJson(const WorldSpec& world, const ManifestInfo& info);

// A human-readable summary for the terminal.
std::string MetricsTable(const WorldSpec& world, const RunMetrics& m);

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
  void Commit();
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_, tmp_;
  bool overwrite_ = false, committed_ = false;
};

// The git revision the binary was built from ("unknown" outside a checkout).
const char* GitRevision();
const char* MixsimVersion();

}  // namespace mixsim
