#include "sim/output.h"

#include <algorithm>
#include <charconv>
#include <limits>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "common/sha256.h"
#include "sim/version.h"

namespace mixsim {
namespace fs = std::filesystem;

namespace {

// JSON numbers cannot be inf/nan: those become null.
std::string JsonNum(double v) { return std::isfinite(v) ? FormatShortest(v) : "null"; }

std::string JsonStr(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char b[8];
          std::snprintf(b, sizeof b, "\\u%04x", c);
          o += b;
        } else {
          o += c;
        }
    }
  }
  return o + "\"";
}

std::string Fixed(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

}  // namespace

void TrajectoryLogger::OnStart(const WorldSpec& world, const SimState& state) {
  world_ = &world;
  const std::vector<std::string> names = VehicleNames(world.NumAvs());
  csv_ = "t_s,v_ref_mps";
  for (const std::string& n : names) csv_ += "," + n + "_p_m," + n + "_v_mps," + n + "_a_mps2";
  for (size_t i = 1; i < names.size(); ++i) csv_ += ",gap_" + names[i - 1] + "_" + names[i] + "_m";
  csv_ += ",solver_status,solver_iterations,fallback,slack_max_m";
  // Physics plants add their low level; the kinematic file keeps its columns.
  telemetry_ = !state.telemetry.empty();
  if (telemetry_) {
    for (const std::string& n : names) {
      csv_ += "," + n + "_a_cmd_mps2," + n + "_a_achieved_mps2," + n + "_throttle," + n + "_brake," +
              n + "_gear," + n + "_engine_rpm," + n + "_lateral_m," + n + "_steer_rad," + n +
              "_ride_height_m," + n + "_wheels_in_contact";
    }
  }
  csv_ += '\n';
  timing_ = "t_s,controller_time_s\n";
  plan_ = "t_s,vehicle,steps_ahead,p_m,std_m\n";
}

void TrajectoryLogger::Row(const SimState& s, const StepRecord* rec) {
  std::string& o = csv_;
  o += FormatShortest(s.t_s);
  o += ',';
  o += FormatShortest(world_->reference.profile.At(s.t_s));
  const int n = static_cast<int>(s.av_p_m.size());
  for (int i = 0; i <= n; ++i) {
    const bool hv = i == n;
    o += ',' + FormatShortest(hv ? s.hv_p_m : s.av_p_m[i]);
    o += ',' + FormatShortest(hv ? s.hv_v_mps : s.av_v_mps[i]);
    o += ',';
    if (rec) o += FormatShortest(hv ? rec->hv_a_mps2 : rec->command.av_a_mps2[i]);
  }
  for (double g : Gaps(s)) o += ',' + FormatShortest(g);
  if (rec) {
    const Diagnostics& d = rec->diagnostics;
    o += ',';
    o += ToString(d.status);
    o += ',' + std::to_string(d.iterations) + ',' + (d.fallback_used ? "1" : "0") + ',' +
         FormatShortest(d.slack_max_m);
  } else {
    o += ",,,,";
  }
  if (telemetry_) {
    for (const VehicleTelemetry& t : s.telemetry) {
      o += ',' + FormatShortest(t.a_cmd_mps2) + ',' + FormatShortest(t.a_achieved_mps2) + ',' +
           FormatShortest(t.throttle) + ',' + FormatShortest(t.brake) + ',' + std::to_string(t.gear) +
           ',' + FormatShortest(t.engine_rpm) + ',' + FormatShortest(t.lateral_m) + ',' +
           FormatShortest(t.steer_rad) + ',' + FormatShortest(t.ride_height_m) + ',' +
           std::to_string(t.wheels_in_contact);
    }
  }
  o += '\n';
}

void TrajectoryLogger::OnStep(const SimState& before, const StepRecord& rec) {
  Row(before, &rec);
  timing_ += FormatShortest(rec.t_s) + ',' + FormatShortest(rec.controller_time_s) + '\n';
  if (world_->output.write_plan && rec.diagnostics.plan_steps > 0) {
    const Diagnostics& d = rec.diagnostics;
    const std::vector<std::string> names = VehicleNames(world_->NumAvs());
    const int n = world_->NumAvs();
    for (int v = 0; v <= n; ++v) {
      if (v == n && d.plan_hv_p_m.empty()) break;
      for (int i = 0; i < d.plan_steps; ++i) {
        const double p = v < n ? d.plan_av_p_m[v * d.plan_steps + i] : d.plan_hv_p_m[i];
        const double sd = v < n || d.plan_hv_std_m.empty() ? 0.0 : d.plan_hv_std_m[i];
        plan_ += FormatShortest(rec.t_s) + ',' + names[v] + ',' + std::to_string(i + 1) + ',' +
                 FormatShortest(p) + ',' + FormatShortest(sd) + '\n';
      }
    }
  }
}

void TrajectoryLogger::OnEnd(const SimState& s) {
  Row(s, nullptr);
}

std::string TrackCsv(const Track& track) {
  std::string o = "s_m,x_m,y_m,z_m,heading_rad,half_width_m\n";
  const int n = static_cast<int>(std::ceil(track.end_s() - track.start_s()));
  for (int i = 0; i <= n; ++i) {
    const double s = std::min(track.end_s(), track.start_s() + i);
    const TrackPose p = track.At(s);
    o += FormatShortest(s) + ',' + FormatShortest(p.x_m) + ',' + FormatShortest(p.y_m) + ',' +
         FormatShortest(p.z_m) + ',' + FormatShortest(p.heading_rad) + ',' +
         FormatShortest(track.half_width_m()) + '\n';
  }
  return o;
}

std::string MetricsJson(const WorldSpec& world, const RunMetrics& m) {
  const std::vector<std::string> names = VehicleNames(world.NumAvs());
  std::ostringstream o;
  o << "{\n  \"distance_m\": {";
  for (size_t i = 0; i < names.size(); ++i) {
    o << (i ? ", " : "") << JsonStr(names[i]) << ": " << JsonNum(m.distance_m[i]);
  }
  o << "},\n";
  o << "  \"min_gap_av_av_m\": " << JsonNum(m.min_gap_av_av_m) << ",\n";
  o << "  \"min_gap_av_hv_m\": " << JsonNum(m.min_gap_av_hv_m) << ",\n";
  o << "  \"min_gap_m\": {";
  for (size_t i = 1; i < names.size(); ++i) {
    o << (i > 1 ? ", " : "") << JsonStr(names[i - 1] + "_" + names[i]) << ": "
      << JsonNum(m.min_gap_m[i - 1]);
  }
  o << "},\n";
  const auto per = [&](const char* key, const std::vector<double>& v, bool pairs) {
    o << "  \"" << key << "\": {";
    for (size_t i = 0; i < v.size(); ++i) {
      const std::string name = pairs ? names[i] + "_" + names[i + 1] : names[i];
      o << (i ? ", " : "") << JsonStr(name) << ": " << JsonNum(v[i]);
    }
    o << "},\n";
  };
  per("min_ttc_s", m.min_ttc_s, true);
  per("max_decel_mps2", m.max_decel_mps2, false);
  per("max_jerk_mps3", m.max_jerk_mps3, false);
  o << "  \"time_below_delta_s\": " << JsonNum(m.time_below_delta_s) << ",\n";
  o << "  \"collisions\": " << m.collisions << ",\n";
  if (!m.max_lateral_m.empty()) {  // physics plants
    per("max_lateral_m", m.max_lateral_m, false);
    o << "  \"off_road_s\": " << JsonNum(m.off_road_s) << ",\n";
  }
  o << "  \"controller_time_s\": {\"mean\": " << JsonNum(m.controller_time.mean_s)
    << ", \"max\": " << JsonNum(m.controller_time.max_s)
    << ", \"std\": " << JsonNum(m.controller_time.std_s)
    << ", \"p99\": " << JsonNum(m.controller_time.p99_s) << "},\n";
  o << "  \"solver_failures\": " << m.solver_failures << ",\n";
  o << "  \"fallback_steps\": " << m.fallback_steps << ",\n";
  o << "  \"slack_max_m\": " << JsonNum(m.slack_max_m) << ",\n";
  o << "  \"steps\": " << m.steps << ",\n";
  o << "  \"sim_time_s\": " << JsonNum(m.sim_time_s) << ",\n";
  o << "  \"wall_time_s\": " << JsonNum(m.wall_time_s) << "\n}\n";
  return o.str();
}

std::string ManifestJson(const WorldSpec& world, const ManifestInfo& info) {
  std::ostringstream o;
  o << "{\n";
  o << "  \"mixsim_version\": " << JsonStr(MixsimVersion()) << ",\n";
  o << "  \"git_revision\": " << JsonStr(GitRevision()) << ",\n";
  o << "  \"world_file\": " << JsonStr(world.source_file) << ",\n";
  o << "  \"world_sha256\": " << JsonStr(Sha256Hex(world.source_text)) << ",\n";
  o << "  \"overrides\": [";
  for (size_t i = 0; i < world.overrides.size(); ++i) {
    o << (i ? ", " : "") << JsonStr(world.overrides[i]);
  }
  o << "],\n";
  o << "  \"world_name\": " << JsonStr(world.name) << ",\n";
  o << "  \"seed\": " << world.seed << ",\n";
  // Plots draw the Δ line from here, so a run directory is plottable on its own.
  o << "  \"delta_m\": " << JsonNum(world.delta_m) << ",\n";
  o << "  \"plant\": " << JsonStr(world.plant.type) << ",\n";
  o << "  \"controller\": {\"name\": " << JsonStr(info.controller_name)
    << ", \"version\": " << JsonStr(info.controller_version)
    << ", \"plugin\": " << JsonStr(info.plugin_file) << "},\n";
  o << "  \"files\": [\"trajectory.csv\", \"timing.csv\", \"metrics.json\", \"manifest.json\""
    << (world.output.write_plan ? ", \"plan.csv\"" : "") << "]\n}\n";
  return o.str();
}

std::string MetricsTable(const WorldSpec& world, const RunMetrics& m) {
  const std::vector<std::string> names = VehicleNames(world.NumAvs());
  const auto paper_it = world.paper.find(world.controller.name);
  const PaperValues* paper = paper_it == world.paper.end() ? nullptr : &paper_it->second;
  std::ostringstream o;
  o << world.name << " | controller " << world.controller.name << " | plant " << world.plant.type
    << " | " << m.steps << " steps, " << Fixed(m.sim_time_s, 1) << " s simulated in "
    << Fixed(m.wall_time_s, 2) << " s\n";
  char line[160];
  std::snprintf(line, sizeof line, "  %-22s %12s %12s\n", "", "mixsim", paper ? "paper" : "");
  o << line;
  for (size_t i = 0; i < names.size(); ++i) {
    std::string p;
    if (paper) {
      auto it = paper->distance_m.find(names[i]);
      if (it != paper->distance_m.end()) p = Fixed(it->second, 2);
    }
    std::snprintf(line, sizeof line, "  %-22s %12s %12s\n", ("distance " + names[i] + " [m]").c_str(),
                  Fixed(m.distance_m[i], 2).c_str(), p.c_str());
    o << line;
  }
  std::snprintf(line, sizeof line, "  %-22s %12s %12s\n", "min gap AV-AV [m]",
                Fixed(m.min_gap_av_av_m, 2).c_str(), "");
  o << line;
  std::snprintf(line, sizeof line, "  %-22s %12s %12s\n", "min gap AV-HV [m]",
                Fixed(m.min_gap_av_hv_m, 2).c_str(),
                paper && paper->has_min_gap ? Fixed(paper->min_gap_av_hv_m, 2).c_str() : "");
  o << line;
  std::snprintf(line, sizeof line, "  %-22s %12s\n", "time below delta [s]",
                Fixed(m.time_below_delta_s, 1).c_str());
  o << line;
  std::snprintf(line, sizeof line, "  %-22s %12d\n", "collisions", m.collisions);
  o << line;
  const auto lowest = [](const std::vector<double>& v) {
    return v.empty() ? std::numeric_limits<double>::infinity() : *std::min_element(v.begin(), v.end());
  };
  const auto highest = [](const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
  };
  std::snprintf(line, sizeof line, "  %-22s %12s\n", "min TTC [s]", Fixed(lowest(m.min_ttc_s), 2).c_str());
  o << line;
  if (!m.max_lateral_m.empty()) {
    std::snprintf(line, sizeof line, "  %-22s %12s   (off the road %s s)\n", "max lateral [m]",
                  Fixed(highest(m.max_lateral_m), 3).c_str(), Fixed(m.off_road_s, 1).c_str());
    o << line;
  }
  std::snprintf(line, sizeof line, "  %-22s %12s   (max jerk %s m/s^3)\n", "max decel [m/s^2]",
                Fixed(highest(m.max_decel_mps2), 2).c_str(), Fixed(highest(m.max_jerk_mps3), 1).c_str());
  o << line;
  std::snprintf(line, sizeof line, "  %-22s %12d   (fallback steps %d, max slack %.3f m)\n",
                "solver failures", m.solver_failures, m.fallback_steps, m.slack_max_m);
  o << line;
  std::snprintf(line, sizeof line, "  %-22s %12s   (max %s, p99 %s)\n", "controller time [ms]",
                Fixed(1e3 * m.controller_time.mean_s, 3).c_str(),
                Fixed(1e3 * m.controller_time.max_s, 3).c_str(),
                Fixed(1e3 * m.controller_time.p99_s, 3).c_str());
  o << line;
  return o.str();
}

OutputDirectory::OutputDirectory(const std::string& dir, bool overwrite)
    : dir_(dir), overwrite_(overwrite) {
  if (fs::exists(dir_) && !overwrite_) {
    throw ConfigError(SourceMark{dir_, 0, 0}, "",
                      "output directory exists; expected a new directory, got an existing one "
                      "(pass --force to replace it)");
  }
  const fs::path parent = fs::absolute(dir_).parent_path();
  fs::create_directories(parent);
  std::random_device rd;
  for (int attempt = 0; attempt < 100; ++attempt) {
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, "%08x", rd());
    const fs::path tmp = parent / ("." + fs::path(dir_).filename().string() + ".tmp-" + suffix);
    if (fs::create_directory(tmp)) {
      tmp_ = tmp.string();
      return;
    }
  }
  throw std::runtime_error("cannot create a temporary directory in " + parent.string());
}

OutputDirectory::~OutputDirectory() {
  if (!committed_ && !tmp_.empty()) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
}

void OutputDirectory::Write(const std::string& name, const std::string& content) {
  const fs::path path = fs::path(tmp_) / name;
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

void OutputDirectory::Commit() {
  if (fs::exists(dir_)) {
    if (!overwrite_) throw std::runtime_error("output directory appeared during the run: " + dir_);
    // Move the old directory aside first so that a failure leaves one complete copy.
    const std::string old = tmp_ + ".old";
    fs::rename(dir_, old);
    fs::rename(tmp_, dir_);
    fs::remove_all(old);
  } else {
    fs::rename(tmp_, dir_);
  }
  committed_ = true;
}

const char* GitRevision() { return MIXSIM_GIT_REVISION; }
const char* MixsimVersion() { return MIXSIM_VERSION; }

}  // namespace mixsim
