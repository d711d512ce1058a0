#include "render/run_log.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace mixsim::render {
namespace {

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  size_t start = 0;
  for (;;) {
    const size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

double Num(const std::string& s, const std::string& file, int line) {
  if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
  try {
    size_t used = 0;
    const double v = std::stod(s, &used);
    if (used == s.size()) return v;
  } catch (const std::exception&) {
  }
  throw std::runtime_error(file + ":" + std::to_string(line) + ": expected a number, got '" + s + "'");
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    if (!l.empty()) out.push_back(l);
  }
  return out;
}

// The manifest is ours and flat enough that a key search beats a JSON dependency.
std::string JsonString(const std::string& json, const std::string& key) {
  const size_t k = json.find("\"" + key + "\"");
  if (k == std::string::npos) return "";
  const size_t q = json.find('"', json.find(':', k) + 1);
  if (q == std::string::npos) return "";
  return json.substr(q + 1, json.find('"', q + 1) - q - 1);
}

double JsonNumber(const std::string& json, const std::string& key) {
  const size_t k = json.find("\"" + key + "\"");
  if (k == std::string::npos) return 0.0;
  return std::strtod(json.c_str() + json.find(':', k) + 1, nullptr);
}

}  // namespace

RunLog ParseRunLog(const std::map<std::string, std::string>& files) {
  RunLog log;
  const auto traj = files.find("trajectory.csv");
  if (traj == files.end()) throw std::runtime_error("trajectory.csv: missing from the run");
  const std::vector<std::string> lines = Lines(traj->second);
  if (lines.empty()) throw std::runtime_error("trajectory.csv: empty");
  const std::vector<std::string> header = SplitCsv(lines[0]);
  std::vector<int> p_col, v_col, a_col, gap_col;
  for (size_t c = 0; c < header.size(); ++c) {
    const std::string& h = header[c];
    auto ends = [&](const std::string& s) {
      return h.size() > s.size() && h.compare(h.size() - s.size(), s.size(), s) == 0;
    };
    if (h.rfind("gap_", 0) == 0) {
      gap_col.push_back(static_cast<int>(c));
    } else if (ends("_p_m")) {
      log.vehicles.push_back(h.substr(0, h.size() - 4));
      p_col.push_back(static_cast<int>(c));
    } else if (ends("_v_mps") && h != "v_ref_mps") {
      v_col.push_back(static_cast<int>(c));
    } else if (ends("_a_mps2")) {
      a_col.push_back(static_cast<int>(c));
    }
  }
  if (log.vehicles.empty() || v_col.size() != p_col.size() || header[0] != "t_s") {
    throw std::runtime_error("trajectory.csv:1: unexpected header '" + lines[0] + "'");
  }
  // Optional `<veh>_lateral_m` columns (curved-road runs); -1 where a vehicle has none.
  std::vector<int> lat_col;
  for (const std::string& veh : log.vehicles) {
    const auto c = std::find(header.begin(), header.end(), veh + "_lateral_m");
    lat_col.push_back(c == header.end() ? -1 : static_cast<int>(c - header.begin()));
  }
  const bool any_lateral = std::any_of(lat_col.begin(), lat_col.end(), [](int c) { return c >= 0; });
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> f = SplitCsv(lines[i]);
    const int ln = static_cast<int>(i) + 1;
    if (f.size() != header.size()) {
      throw std::runtime_error("trajectory.csv:" + std::to_string(ln) + ": expected " +
                               std::to_string(header.size()) + " fields, got " + std::to_string(f.size()));
    }
    LogRow r;
    r.t_s = Num(f[0], "trajectory.csv", ln);
    r.v_ref_mps = Num(f[1], "trajectory.csv", ln);
    for (size_t v = 0; v < p_col.size(); ++v) {
      r.p_m.push_back(Num(f[p_col[v]], "trajectory.csv", ln));
      r.v_mps.push_back(Num(f[v_col[v]], "trajectory.csv", ln));
      r.a_mps2.push_back(v < a_col.size() ? Num(f[a_col[v]], "trajectory.csv", ln) : 0.0);
    }
    for (int c : gap_col) r.gap_m.push_back(Num(f[c], "trajectory.csv", ln));
    if (any_lateral) {
      for (int c : lat_col) {
        r.lateral_m.push_back(c < 0 ? std::numeric_limits<double>::quiet_NaN() : Num(f[c], "trajectory.csv", ln));
      }
    }
    log.rows.push_back(std::move(r));
  }
  if (log.rows.empty()) throw std::runtime_error("trajectory.csv: no rows");

  // Rows are at multiples of dt from t_0, so a time maps to its row by rounding.
  const double dt = log.rows.size() > 1 ? log.rows[1].t_s - log.rows[0].t_s : 1.0;
  auto row_of = [&](double t) {
    const long k = std::lround((t - log.rows[0].t_s) / dt);
    return k < 0 || k >= static_cast<long>(log.rows.size()) ? -1L : k;
  };
  log.plans.assign(log.rows.size(), {});
  log.controller_time_s.assign(log.rows.size(), std::numeric_limits<double>::quiet_NaN());
  if (const auto plan = files.find("plan.csv"); plan != files.end()) {
    const std::vector<std::string> pl = Lines(plan->second);
    for (size_t i = 1; i < pl.size(); ++i) {
      const std::vector<std::string> f = SplitCsv(pl[i]);
      const int ln = static_cast<int>(i) + 1;
      if (f.size() != 5) throw std::runtime_error("plan.csv:" + std::to_string(ln) + ": expected 5 fields");
      const long k = row_of(Num(f[0], "plan.csv", ln));
      const auto v = std::find(log.vehicles.begin(), log.vehicles.end(), f[1]);
      if (k < 0 || v == log.vehicles.end()) continue;
      auto& tracks = log.plans[k];
      tracks.resize(log.vehicles.size());
      PlanTrack& tr = tracks[v - log.vehicles.begin()];
      tr.p_m.push_back(Num(f[3], "plan.csv", ln));
      tr.std_m.push_back(Num(f[4], "plan.csv", ln));
    }
  }
  if (const auto timing = files.find("timing.csv"); timing != files.end()) {
    const std::vector<std::string> tl = Lines(timing->second);
    for (size_t i = 1; i < tl.size(); ++i) {
      const std::vector<std::string> f = SplitCsv(tl[i]);
      if (f.size() != 2) continue;
      const int ln = static_cast<int>(i) + 1;
      const long k = row_of(Num(f[0], "timing.csv", ln));
      if (k >= 0) log.controller_time_s[k] = Num(f[1], "timing.csv", ln);
    }
  }
  if (const auto m = files.find("manifest.json"); m != files.end()) {
    const size_t c = m->second.find("\"controller\"");
    log.controller = c == std::string::npos ? "" : JsonString(m->second.substr(c + 12), "name");
    log.world_name = JsonString(m->second, "world_name");
    log.delta_m = JsonNumber(m->second, "delta_m");
  }
  if (const auto t = files.find("track.csv"); t != files.end()) log.track = ParseTrackCsv(t->second);
  return log;
}

std::vector<TrackSample> ParseTrackCsv(const std::string& text) {
  static const std::string kHeader = "s_m,x_m,y_m,z_m,heading_rad,half_width_m";
  const std::vector<std::string> lines = Lines(text);
  if (lines.empty()) throw std::runtime_error("track.csv: empty");
  if (lines[0] != kHeader) {
    throw std::runtime_error("track.csv:1: expected the header '" + kHeader + "', got '" + lines[0] + "'");
  }
  std::vector<TrackSample> track;
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> f = SplitCsv(lines[i]);
    const int ln = static_cast<int>(i) + 1;
    const std::string at = "track.csv:" + std::to_string(ln) + ": ";
    if (f.size() != 6) {
      throw std::runtime_error(at + "expected 6 fields, got " + std::to_string(f.size()));
    }
    double v[6];
    for (int c = 0; c < 6; ++c) {
      v[c] = Num(f[c], "track.csv", ln);
      if (!std::isfinite(v[c])) throw std::runtime_error(at + "expected a number, got '" + f[c] + "'");
    }
    const TrackSample t{v[0], v[1], v[2], v[3], v[4], v[5]};
    if (!track.empty() && !(t.s_m > track.back().s_m)) {
      throw std::runtime_error(at + "expected s_m to increase, got " + f[0] + " after " +
                               SplitCsv(lines[i - 1])[0]);
    }
    if (!(t.half_width_m > 0)) throw std::runtime_error(at + "expected half_width_m > 0, got " + f[5]);
    track.push_back(t);
  }
  if (track.size() < 2) {
    throw std::runtime_error("track.csv: expected at least 2 samples, got " + std::to_string(track.size()));
  }
  return track;
}

RunLog LoadRunLog(const std::string& run_dir) {
  std::map<std::string, std::string> files;
  for (const char* name : {"trajectory.csv", "plan.csv", "timing.csv", "manifest.json", "track.csv"}) {
    const std::filesystem::path p = std::filesystem::path(run_dir) / name;
    std::ifstream in(p, std::ios::binary);
    if (!in) continue;
    std::ostringstream s;
    s << in.rdbuf();
    files[name] = s.str();
  }
  if (!files.count("trajectory.csv")) {
    throw std::runtime_error(run_dir + ": not a run directory (no trajectory.csv)");
  }
  return ParseRunLog(files);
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
