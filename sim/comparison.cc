#include "sim/comparison.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "sim/output.h"

namespace mixsim {
namespace {

std::string Indent(const std::string& json, const std::string& pad) {
  std::string out;
  std::istringstream in(json);
  bool first = true;
  for (std::string line; std::getline(in, line);) {
    out += (first ? "" : "\n" + pad) + line;
    first = false;
  }
  return out;
}

std::string F(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

}  // namespace

std::string ComparisonJson(const WorldSpec& world, const std::vector<ComparisonEntry>& runs) {
  std::ostringstream o;
  o << "{\n";
  for (const ComparisonEntry& r : runs) {
    o << "  \"" << r.controller << "\": " << Indent(MetricsJson(world, r.metrics), "  ") << ",\n";
  }
  o << "  \"time_ratio\": {";
  const double base = runs.empty() ? 0.0 : runs.front().metrics.controller_time.mean_s;
  for (size_t i = 0; i < runs.size(); ++i) {
    const double ratio = base > 0.0 ? runs[i].metrics.controller_time.mean_s / base : 0.0;
    o << (i ? ", " : "") << "\"" << runs[i].controller << "\": " << FormatShortest(ratio);
  }
  o << "}\n}\n";
  return o.str();
}

std::string ComparisonMarkdown(const WorldSpec& world, const std::vector<ComparisonEntry>& runs) {
  const std::vector<std::string> names = VehicleNames(world.NumAvs());
  std::ostringstream o;
  o << "# " << world.name << ": controller comparison\n\n";
  if (!world.description.empty()) o << world.description << "\n\n";
  o << "World `" << world.source_file << "`, " << world.Steps() << " steps of " << world.dt_s
    << " s, plant `" << world.plant.type << "`. Every controller drives the same world and the same "
    << "human-driver model.\n\n";
  o << "## Distance travelled and minimum AV-HV gap (paper Tables II and III)\n\n| controller |";
  for (const std::string& n : names) o << " " << n << " [m] |";
  o << " min AV-HV [m] | min AV-AV [m] | collisions | solver failures |\n|---|";
  for (size_t i = 0; i < names.size(); ++i) o << "---:|";
  o << "---:|---:|---:|---:|\n";
  for (const ComparisonEntry& r : runs) {
    o << "| " << r.controller << " |";
    for (double d : r.metrics.distance_m) o << " " << F(d, 2) << " |";
    o << " " << F(r.metrics.min_gap_av_hv_m, 2) << " | " << F(r.metrics.min_gap_av_av_m, 2) << " | "
      << r.metrics.collisions << " | " << r.metrics.solver_failures << " |\n";
    const auto p = world.paper.find(r.controller);
    if (p != world.paper.end()) {
      o << "| " << r.controller << " (paper) |";
      for (const std::string& n : names) {
        const auto d = p->second.distance_m.find(n);
        o << " " << (d == p->second.distance_m.end() ? "" : F(d->second, 2)) << " |";
      }
      o << " " << (p->second.has_min_gap ? F(p->second.min_gap_av_hv_m, 2) : "") << " | | | |\n";
    }
  }
  // Safety beyond the minimum gap: the worst pair and the worst vehicle of each run.
  o << "\n## Safety margins\n\n| controller | time below Δ [s] | min TTC [s] | max decel [m/s²] | "
       "max jerk [m/s³] |";
  const bool physics = !runs.empty() && !runs.front().metrics.max_lateral_m.empty();
  if (physics) o << " max lateral [m] | off road [s] |";
  o << "\n|---|---:|---:|---:|---:|" << (physics ? "---:|---:|" : "") << "\n";
  const auto worst = [](const std::vector<double>& v, bool lowest) {
    double w = lowest ? std::numeric_limits<double>::infinity() : 0.0;
    for (double x : v) w = lowest ? std::min(w, x) : std::max(w, x);
    return w;
  };
  for (const ComparisonEntry& r : runs) {
    const RunMetrics& m = r.metrics;
    const double ttc = worst(m.min_ttc_s, true);
    o << "| " << r.controller << " | " << F(m.time_below_delta_s, 1) << " | "
      << (std::isinf(ttc) ? "never closing" : F(ttc, 2)) << " | " << F(worst(m.max_decel_mps2, false), 2)
      << " | " << F(worst(m.max_jerk_mps3, false), 1) << " |";
    if (physics) o << " " << F(worst(m.max_lateral_m, false), 3) << " | " << F(m.off_road_s, 1) << " |";
    o << "\n";
  }
  if (physics) {
    o << "\nOn the physics plant a collision is two chassis bodies touching; accelerations are the "
         "realised ones.\n";
  }
  o << "\n## Controller time per step (paper Table IV)\n\n"
    << "| controller | mean [ms] | max [ms] | std [ms] | p99 [ms] | mean / " 
    << (runs.empty() ? "" : runs.front().controller) << " |\n|---|---:|---:|---:|---:|---:|\n";
  const double base = runs.empty() ? 0.0 : runs.front().metrics.controller_time.mean_s;
  for (const ComparisonEntry& r : runs) {
    const TimingStats& t = r.metrics.controller_time;
    o << "| " << r.controller << " | " << F(1e3 * t.mean_s, 3) << " | " << F(1e3 * t.max_s, 3)
      << " | " << F(1e3 * t.std_s, 3) << " | " << F(1e3 * t.p99_s, 3) << " | "
      << (base > 0 ? F(t.mean_s / base, 3) : "-") << " |\n";
  }
  o << "\nTimes are wall clock on the machine that ran the comparison; they vary between runs, "
       "everything else is reproducible.\n";
  return o.str();
}

}  // namespace mixsim
