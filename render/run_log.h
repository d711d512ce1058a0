// A run's logs as the renderer needs them, parsed from the files a run writes
// (trajectory.csv, plan.csv, timing.csv, manifest.json; track.csv on a curved road).
// Read-only: nothing here can change a logged number.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "common/run_files.h"
#include "render/track.h"

namespace mixsim::render {

struct LogRow {
  double t_s = 0.0, v_ref_mps = 0.0;
  // Per vehicle, AVs leader first then the HV; a_mps2 is the acceleration realised
  // over [t, t + dt) (NaN on the final row, or where the file has no such column).
  std::vector<double> p_m, v_mps, a_mps2;
  std::vector<double> gap_m;               // gap_m[i]: vehicle i to vehicle i+1
  // Per vehicle, signed offset from the centreline (+ left); NaN where `<veh>_lateral_m`
  // is not logged, empty when no vehicle's is.
  std::vector<double> lateral_m;
};

// One vehicle's plan from one control step: positions 1..N steps ahead.
struct PlanTrack {
  std::vector<double> p_m, std_m, epistemic_std_m;
};

struct RunLog {
  std::vector<std::string> vehicles;  // av1, av2, ..., hv
  std::vector<std::string> columns;   // trajectory.csv's header
  std::vector<LogRow> rows;           // 10 Hz (the world's dt_s)
  // plans[k][v]: the plan made at rows[k].t_s for vehicle v (empty when not logged).
  std::vector<std::vector<PlanTrack>> plans;
  std::vector<double> controller_time_s;  // per row; NaN when missing
  std::string controller, world_name;
  double delta_m = 0.0;  // 0 without a manifest
  // track.csv's centreline; empty for a straight road along x.
  std::vector<TrackSample> track;

  double EndTime() const { return rows.empty() ? 0.0 : rows.back().t_s; }
};

// The state drawn in one frame: log rows interpolated to `t_s`, plans and solve time
// from the last control step at or before it.
struct FrameState {
  double t_s = 0.0;
  std::vector<std::string> vehicles;
  std::vector<double> p_m, v_mps, gap_m;
  const std::vector<PlanTrack>* plan = nullptr;
  double controller_time_s = 0.0;
  std::string controller;
  double delta_m = 0.0;
  const std::vector<TrackSample>* track = nullptr;  // the log's; null on a straight road
  std::vector<double> lateral_m;                    // per vehicle; empty or NaN when not logged
};

// `files` maps file name to content, as RunResult::files does. Throws ConfigError
// "file:line:col: ..." on a malformed file (a missing column, an empty or non-numeric
// field; only the final row's accelerations may be empty, and read as NaN).
// `dir`, when given, prefixes the file names in messages ("run/trajectory.csv:2:8: ...").
RunLog ParseRunLog(const std::map<std::string, std::string>& files, const std::string& dir = "");
RunLog LoadRunLog(const std::string& run_dir);
// track.csv alone (`text` is its content): header s_m,x_m,y_m,z_m,heading_rad,half_width_m,
// then two rows or more with s strictly increasing. Throws ConfigError
// "track.csv:LINE:COL: ..." on the first malformed field.
std::vector<TrackSample> ParseTrackCsv(const std::string& text, const std::string& source = run_files::kTrackCsv);

FrameState FrameAt(const RunLog& log, double t_s);

}  // namespace mixsim::render
