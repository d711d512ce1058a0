#include "render/run_log.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "common/error.h"
#include "common/run_files.h"

namespace mixsim::render {
namespace {

namespace rf = run_files;
namespace col = run_files::col;

bool EndsWith(const std::string& s, std::string_view suffix) {
  return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

const double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

RunLog ParseRunLog(const std::map<std::string, std::string>& files, const std::string& dir) {
  const auto source = [&](const char* name) {
    return dir.empty() ? std::string(name) : (std::filesystem::path(dir) / name).string();
  };
  RunLog log;
  const auto traj = files.find(rf::kTrajectoryCsv);
  if (traj == files.end()) throw ConfigError(std::string(rf::kTrajectoryCsv) + ": missing from the run");
  const CsvTable t = CsvTable::Parse(traj->second, source(rf::kTrajectoryCsv));
  const std::string expected = "t_s, v_ref_mps and <veh>_p_m, <veh>_v_mps per vehicle";
  log.columns = t.header();
  const int t_col = t.Require(col::kTime, expected);
  const int vref_col = t.Require(col::kVRef, expected);
  std::vector<int> gap_col;
  for (size_t c = 0; c < t.header().size(); ++c) {
    const std::string& h = t.header()[c];
    if (h.rfind("gap_", 0) == 0) {
      gap_col.push_back(static_cast<int>(c));
    } else if (EndsWith(h, col::kPosition)) {
      log.vehicles.push_back(h.substr(0, h.size() - std::string_view(col::kPosition).size()));
    }
  }
  if (log.vehicles.empty()) {
    t.Fail(CsvTable::kHeader, 0, "expected a <veh>_p_m column per vehicle, got none");
  }
  // Per vehicle; `<veh>_a_mps2` and `<veh>_lateral_m` (curved-road runs) are optional, -1.
  std::vector<int> p_col, v_col, a_col, lat_col;
  for (const std::string& veh : log.vehicles) {
    p_col.push_back(t.Require(rf::VehicleColumn(veh, col::kPosition), expected));
    v_col.push_back(t.Require(rf::VehicleColumn(veh, col::kSpeed), expected));
    a_col.push_back(t.Find(rf::VehicleColumn(veh, col::kAccel)));
    lat_col.push_back(t.Find(rf::VehicleColumn(veh, col::kLateral)));
  }
  const bool any_lateral = std::any_of(lat_col.begin(), lat_col.end(), [](int c) { return c >= 0; });
  if (t.num_rows() == 0) throw ConfigError(SourceMark{source(rf::kTrajectoryCsv), 2, 1}, "", "expected rows, got none");
  for (size_t i = 0; i < t.num_rows(); ++i) {
    const bool last = i + 1 == t.num_rows();
    LogRow r;
    r.t_s = t.Number(i, t_col);
    if (!log.rows.empty() && !(r.t_s > log.rows.back().t_s)) {
      t.Fail(i, t_col, "t_s: expected a time after the previous row's (> " + std::string(t.Text(i - 1, t_col)) +
                           "), got " + std::string(t.Text(i, t_col)));
    }
    r.v_ref_mps = t.Number(i, vref_col);
    for (size_t v = 0; v < log.vehicles.size(); ++v) {
      r.p_m.push_back(t.Number(i, p_col[v]));
      r.v_mps.push_back(t.Number(i, v_col[v]));
      // The final row has no step, so no acceleration (docs/worlds.md).
      const int a = a_col[v];
      r.a_mps2.push_back(a < 0 || (last && t.Text(i, a).empty()) ? kNaN : t.Number(i, a));
    }
    for (int c : gap_col) r.gap_m.push_back(t.Number(i, c));
    if (any_lateral) {
      for (int c : lat_col) r.lateral_m.push_back(c < 0 ? kNaN : t.Number(i, c));
    }
    log.rows.push_back(std::move(r));
  }

  // Rows are at multiples of dt from t_0, so a time maps to its row by rounding.
  const double dt = log.rows.size() > 1 ? log.rows[1].t_s - log.rows[0].t_s : 1.0;
  auto row_of = [&](double time) {
    const long k = std::lround((time - log.rows[0].t_s) / dt);
    return k < 0 || k >= static_cast<long>(log.rows.size()) ? -1L : k;
  };
  log.plans.assign(log.rows.size(), {});
  log.controller_time_s.assign(log.rows.size(), kNaN);
  if (const auto plan = files.find(rf::kPlanCsv); plan != files.end()) {
    const CsvTable pl = rf::ReadCsvWithHeader(plan->second, source(rf::kPlanCsv), rf::PlanColumns());
    for (size_t i = 0; i < pl.num_rows(); ++i) {
      const long k = row_of(pl.Number(i, 0));
      const auto v = std::find(log.vehicles.begin(), log.vehicles.end(), pl.Text(i, 1));
      if (k < 0 || v == log.vehicles.end()) continue;
      auto& tracks = log.plans[k];
      tracks.resize(log.vehicles.size());
      PlanTrack& tr = tracks[v - log.vehicles.begin()];
      tr.p_m.push_back(pl.Number(i, 3));
      tr.std_m.push_back(pl.Number(i, 4));
      tr.epistemic_std_m.push_back(pl.Number(i, 5));
    }
  }
  if (const auto timing = files.find(rf::kTimingCsv); timing != files.end()) {
    const CsvTable tl = rf::ReadCsvWithHeader(timing->second, source(rf::kTimingCsv), rf::TimingColumns());
    for (size_t i = 0; i < tl.num_rows(); ++i) {
      const long k = row_of(tl.Number(i, 0));
      if (k >= 0) log.controller_time_s[k] = tl.Number(i, 1);
    }
  }
  if (const auto m = files.find(rf::kManifestJson); m != files.end()) {
    const rf::Manifest manifest = rf::ParseManifest(m->second, source(rf::kManifestJson));
    log.controller = manifest.controller_name;
    log.world_name = manifest.world_name;
    log.delta_m = manifest.delta_m;
  }
  if (const auto tr = files.find(rf::kTrackCsv); tr != files.end()) log.track = ParseTrackCsv(tr->second, source(rf::kTrackCsv));
  return log;
}

std::vector<TrackSample> ParseTrackCsv(const std::string& text, const std::string& source) {
  const CsvTable t = rf::ReadCsvWithHeader(text, source, rf::TrackColumns());
  std::vector<TrackSample> track;
  for (size_t i = 0; i < t.num_rows(); ++i) {
    double v[6];
    for (int c = 0; c < 6; ++c) v[c] = t.Number(i, c);
    const TrackSample s{v[0], v[1], v[2], v[3], v[4], v[5]};
    if (!track.empty() && !(s.s_m > track.back().s_m)) {
      t.Fail(i, 0, "s_m: expected an increasing value, got " + std::string(t.Text(i, 0)) + " after " +
                       std::string(t.Text(i - 1, 0)));
    }
    if (!(s.half_width_m > 0)) {
      t.Fail(i, 5, "half_width_m: expected a number > 0, got " + std::string(t.Text(i, 5)));
    }
    track.push_back(s);
  }
  if (track.size() < 2) {
    throw ConfigError(SourceMark{source, 0, 0}, "",
                      "expected at least 2 samples, got " + std::to_string(track.size()));
  }
  return track;
}

RunLog LoadRunLog(const std::string& run_dir) {
  std::map<std::string, std::string> files;
  for (const char* name : {rf::kTrajectoryCsv, rf::kPlanCsv, rf::kTimingCsv, rf::kManifestJson, rf::kTrackCsv}) {
    const std::filesystem::path p = std::filesystem::path(run_dir) / name;
    std::ifstream in(p, std::ios::binary);
    if (!in) continue;
    std::ostringstream s;
    s << in.rdbuf();
    files[name] = s.str();
  }
  if (!files.count(rf::kTrajectoryCsv)) {
    throw ConfigError(run_dir + ": not a run directory (no " + rf::kTrajectoryCsv + ")");
  }
  return ParseRunLog(files, run_dir);
}

FrameState FrameAt(const RunLog& log, double t_s) {
  FrameState f;
  f.t_s = t_s;
  f.vehicles = log.vehicles;
  f.controller = log.controller;
  f.delta_m = log.delta_m;
  const auto& rows = log.rows;
  // The last row at or before t (rows are sorted by time).
  const auto it = std::upper_bound(rows.begin(), rows.end(), t_s,
                                   [](double t, const LogRow& r) { return t < r.t_s; });
  const size_t k = it == rows.begin() ? 0 : static_cast<size_t>(it - rows.begin()) - 1;
  const size_t k1 = std::min(k + 1, rows.size() - 1);
  const double span = rows[k1].t_s - rows[k].t_s;
  const double w = span > 0 ? std::clamp((t_s - rows[k].t_s) / span, 0.0, 1.0) : 0.0;
  auto lerp = [w](double a, double b) { return a + w * (b - a); };
  for (size_t v = 0; v < log.vehicles.size(); ++v) {
    f.p_m.push_back(lerp(rows[k].p_m[v], rows[k1].p_m[v]));
    f.v_mps.push_back(lerp(rows[k].v_mps[v], rows[k1].v_mps[v]));
  }
  for (size_t g = 0; g < rows[k].gap_m.size(); ++g) f.gap_m.push_back(lerp(rows[k].gap_m[g], rows[k1].gap_m[g]));
  for (size_t v = 0; v < rows[k].lateral_m.size(); ++v) {
    f.lateral_m.push_back(lerp(rows[k].lateral_m[v], rows[k1].lateral_m[v]));
  }
  if (!log.track.empty()) f.track = &log.track;
  // The final row has no step of its own: show the last step's plan and time.
  size_t kc = k;
  if (kc > 0 && std::isnan(log.controller_time_s[kc])) --kc;
  if (!log.plans[kc].empty()) f.plan = &log.plans[kc];
  f.controller_time_s = log.controller_time_s[kc];
  return f;
}

}  // namespace mixsim::render
