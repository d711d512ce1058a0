#include "render/plots.h"


#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/error.h"
#include "common/run_files.h"
#include "render/gnuplot.h"
#include "render/run_log.h"

namespace mixsim::render {
namespace {

namespace fs = std::filesystem;
namespace rf = run_files;
namespace col = run_files::col;

// Same hues as the renderer: AVs in blues, the HV in orange.
std::string VehicleColour(size_t v, size_t n) {
  static const char* av[] = {"#1a4dbf", "#2f8fe8", "#58b4d8", "#7d6bd6", "#3a5f7f"};
  return v + 1 == n ? "#f07f1a" : av[v % 5];
}

struct Series {
  std::string file, column, title, colour;
  int dash = 1;
  std::string using_expr;  // replaces "t_s":"column" when set
  double lw = 2;
  bool points = false;  // for series with gaps in every row (a line would break at each)
};

Series Column(const std::string& file, const std::string& column, const std::string& title,
              const std::string& colour, int dash) {
  Series s;
  s.file = file;
  s.column = column;
  s.title = title;
  s.colour = colour;
  s.dash = dash;
  return s;
}

std::string Figure(const std::string& png, const std::string& title, const std::string& ylabel,
                   const std::vector<Series>& series, double hline, const std::string& hline_title,
                   const std::string& yrange = "") {
  std::ostringstream g;
  g << "set output " << GnuplotQuote(png) << "\n";
  g << (yrange.empty() ? "set autoscale y\n" : "set yrange " + yrange + "\n");
  g << "set title " << GnuplotQuote(title) << "\nset xlabel 'time [s]'\nset ylabel " << GnuplotQuote(ylabel) << "\n";
  g << "plot ";
  for (size_t i = 0; i < series.size(); ++i) {
    const Series& s = series[i];
    g << (i ? ", \\\n     " : "") << GnuplotQuote(s.file) << " using "
      << (s.using_expr.empty() ? "\"t_s\":\"" + s.column + "\"" : s.using_expr) << (s.points ? " with points pt 7 ps 0.3" : " with lines") << " lw " << s.lw << " lc rgb "
      << GnuplotQuote(s.colour) << " dt " << s.dash << " title " << GnuplotQuote(s.title);
  }
  if (hline > 0) g << ", \\\n     " << hline << " with lines lw 1.5 lc rgb '#c00000' dt 2 title " << GnuplotQuote(hline_title);
  g << "\n";
  return g.str();
}

}  // namespace

std::vector<std::string> ComparisonControllers(const std::string& compare_dir) {
  const fs::path file = fs::path(compare_dir) / rf::kComparisonJson;
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  std::vector<std::string> names;
  for (const std::string& name : rf::ComparisonControllers(text.str(), file.string())) {
    if (fs::exists(fs::path(compare_dir) / name / rf::kTrajectoryCsv)) names.push_back(name);
  }
  return names;
}

std::vector<std::string> WritePlots(const std::string& dir, const std::string& out_dir, const PlotOptions& o) {
  const fs::path out(out_dir);
  fs::create_directories(out);
  const bool compare = fs::exists(fs::path(dir) / rf::kComparisonJson);
  std::vector<std::string> runs = compare ? ComparisonControllers(dir) : std::vector<std::string>{""};
  if (compare && runs.empty()) throw std::runtime_error(dir + ": " + rf::kComparisonJson + " names no run directory");
  std::vector<RunLog> logs;
  for (const std::string& r : runs) {
    const fs::path run = fs::path(dir) / r;
    // The figures are titled and labelled from it (world, controller, the Δ line).
    if (!fs::exists(run / rf::kManifestJson)) {
      throw ConfigError(SourceMark{(run / rf::kManifestJson).string(), 0, 0}, "",
                        "expected the run's manifest.json (mixsim run writes it), got no such file");
    }
    logs.push_back(LoadRunLog(run.string()));
  }
  const std::vector<std::string>& veh = logs.front().vehicles;
  const size_t n = veh.size();
  const double delta = logs.front().delta_m;
  const std::string name = logs.front().world_name.empty() ? "run" : logs.front().world_name;

  std::vector<Series> speeds, positions, gaps, accs;
  for (size_t r = 0; r < runs.size(); ++r) {
    const std::string csv = fs::absolute(fs::path(dir) / runs[r] / rf::kTrajectoryCsv).string();
    const std::string suffix = compare ? " (" + runs[r] + ")" : "";
    const int dash = static_cast<int>(r % 5) + 1;
    // Every column drawn, present: gnuplot would fail on a missing one without a word of which.
    const std::vector<std::string>& header = logs[r].columns;
    const auto need = [&](const std::string& column) {
      if (std::find(header.begin(), header.end(), column) == header.end()) {
        throw ConfigError(SourceMark{(fs::path(dir) / runs[r] / rf::kTrajectoryCsv).string(), 1, 1}, "",
                          "missing column '" + column + "'; expected every column the plots draw");
      }
    };
    for (size_t v = 0; v < n; ++v) {
      need(rf::VehicleColumn(veh[v], col::kSpeed));
      need(rf::VehicleColumn(veh[v], col::kPosition));
      if (v + 1 < n) need(rf::VehicleColumn(veh[v], col::kAccel)), need(rf::GapColumn(veh[v], veh[v + 1]));
    }
    if (r == 0) speeds.push_back(Column(csv, col::kVRef, "reference", "#000000", 3));
    for (size_t v = 0; v < n; ++v) {
      speeds.push_back(Column(csv, rf::VehicleColumn(veh[v], col::kSpeed), veh[v] + suffix, VehicleColour(v, n), dash));
      positions.push_back(Column(csv, rf::VehicleColumn(veh[v], col::kPosition), veh[v] + suffix, VehicleColour(v, n), dash));
      if (v + 1 < n) {
        // Realised accelerations: on a physics plant they show what the command hides
        // (the spikes of a contact, a braking limit below the command).
        accs.push_back(Column(csv, rf::VehicleColumn(veh[v], col::kAccel), veh[v] + suffix, VehicleColour(v, n), dash));
        gaps.push_back(Column(csv, rf::GapColumn(veh[v], veh[v + 1]), veh[v] + "-" + veh[v + 1] + suffix,
                              VehicleColour(v + 1, n), dash));
      }
    }
  }
  // With the HV's predicted σ logged (gp_mpc with output.write_plan), the gap figure
  // also shows Δ + 2σ of the one-step-ahead prediction: the margin the band in the
  // clip shows, close to gp_mpc's tightened bound Δ + Φ⁻¹(p_def)σ (p_def is not in
  // the logs, so 2σ, i.e. p = 0.977, stands in).
  for (size_t r = 0; r < runs.size() && delta > 0; ++r) {
    bool has_std = false;
    for (const auto& plan : logs[r].plans) {
      if (plan.size() == n && !plan[n - 1].std_m.empty() && plan[n - 1].std_m[0] > 0) has_std = true;
    }
    if (!has_std) continue;
    const std::string csv = fs::absolute(fs::path(dir) / runs[r] / rf::kPlanCsv).string();
    Series s = Column(csv, "", "Δ + 2σ, HV one step ahead" + (compare ? " (" + runs[r] + ")" : ""), "#c00000",
                      static_cast<int>(r % 5) + 1);
    s.using_expr = "1:((strcol(2) eq " + GnuplotQuote(veh[n - 1]) + " && $3 == 1) ? " + std::to_string(delta) + " + 2 * $5 : NaN)";
    s.lw = 1;
    s.points = true;
    gaps.push_back(s);
  }
  // The HV prediction's σ at the end of the horizon, and its epistemic part: what the
  // controller has not yet learned about this human shrinks while it watches and grows
  // back where the human goes where it was never watched.
  std::vector<Series> sigmas;
  for (size_t r = 0; r < runs.size(); ++r) {
    size_t horizon = 0;
    bool has_std = false;
    for (const auto& plan : logs[r].plans) {
      if (plan.size() != n || plan[n - 1].std_m.empty()) continue;
      horizon = std::max(horizon, plan[n - 1].std_m.size());
      has_std = has_std || plan[n - 1].std_m.back() > 0;
    }
    if (!has_std) continue;
    const std::string csv = fs::absolute(fs::path(dir) / runs[r] / rf::kPlanCsv).string();
    const std::string at_n = "(strcol(2) eq " + GnuplotQuote(veh[n - 1]) + " && $3 == " + std::to_string(horizon) + ")";
    const std::string suffix = " (" + std::to_string(horizon) + " steps ahead" + (compare ? ", " + runs[r] : "") + ")";
    Series total = Column(csv, "", "σ, total" + suffix, "#c00000", static_cast<int>(r % 5) + 1);
    total.using_expr = "1:(" + at_n + " ? $5 : NaN)";
    Series epistemic = Column(csv, "", "σ, epistemic" + suffix, "#5a2ca0", static_cast<int>(r % 5) + 1);
    epistemic.using_expr = "1:(" + at_n + " ? $6 : NaN)";
    for (Series* x : {&total, &epistemic}) {
      x->points = true;  // every other row of plan.csv is filtered out: points, not lines
      x->lw = 1;
      sigmas.push_back(*x);
    }
  }
  const std::string what = compare ? name + ": controllers compared" : name + (logs.front().controller.empty() ? "" : ", " + logs.front().controller);
  std::vector<std::string> files;
  std::string script = GnuplotHeader(o.width_px, o.height_px);
  auto add = [&](const std::string& file, const std::string& title, const std::string& ylabel,
                 const std::vector<Series>& s, double hline, const std::string& yrange = "") {
    files.push_back((out / file).string());
    script += Figure(files.back(), title + " (" + what + ")", ylabel, s, hline, "Δ", yrange);
  };
  add("speeds.png", "Speeds", "speed [m/s]", speeds, 0);
  add("positions.png", "Positions", "position [m]", positions, 0);
  add("gaps.png", "Inter-vehicle gaps", "gap [m]", gaps, delta);
  add("accelerations.png", "AV accelerations", "acceleration [m/s²]", accs, 0);
  if (!sigmas.empty()) add("hv_prediction_sigma.png", "HV position prediction σ", "σ [m]", sigmas, 0);
  // The paper's gap figures are about the last metres above Δ, invisible at full scale.
  if (delta > 0) {
    add("gaps_near_delta.png", "Gaps near Δ", "gap [m]", gaps, delta,
        "[" + std::to_string(delta - 3) + ":" + std::to_string(delta + 6) + "]");
  }
  // A physics run (trajectory.csv has the plant's low level): how well each vehicle
  // did what was asked of it, and how far it strayed from the road's centreline.
  if (!compare) {
    const std::vector<std::string>& columns = logs.front().columns;
    if (std::find(columns.begin(), columns.end(), rf::VehicleColumn(veh[0], col::kThrottle)) != columns.end()) {
      const std::string csv = fs::absolute(fs::path(dir) / rf::kTrajectoryCsv).string();
      std::vector<Series> low, lateral;
      for (size_t v = 0; v < n; ++v) {
        const std::string asked = v + 1 < n ? " commanded" : " driver-desired";
        low.push_back(Column(csv, rf::VehicleColumn(veh[v], col::kAccelCmd), veh[v] + asked, VehicleColour(v, n), 2));
        low.push_back(Column(csv, rf::VehicleColumn(veh[v], col::kAccel), veh[v] + " realised", VehicleColour(v, n), 1));
        lateral.push_back(Column(csv, rf::VehicleColumn(veh[v], col::kLateral), veh[v], VehicleColour(v, n), 1));
      }
      add("low_level.png", "Commanded and realised accelerations", "acceleration [m/s²]", low, 0);
      add("lateral.png", "Offset from the road centreline", "lateral offset [m]", lateral, 0);
    }
  }
  RunGnuplot(script, out.string());
  return files;
}

}  // namespace mixsim::render
