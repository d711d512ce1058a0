// `mixsim compare WORLD --controllers a,b`: the world run once per controller, each
// through RunToDirectory into <out>/<controller>/, then comparison.json, report.md,
// the overlaid plots and report.html.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/command.h"
#include "app/run_to_directory.h"
#include "common/error.h"
#include "common/run_files.h"
#include "render/html_report.h"
#include "render/plots.h"
#include "sim/comparison.h"
#include "sim/output.h"
#include "sim/plugin_loader.h"
#include "sim/runner.h"
#include "sim/world_loader.h"

namespace mixsim {
namespace {

namespace fs = std::filesystem;
namespace rf = run_files;

std::vector<std::string> SplitNames(const std::string& csv) {
  std::vector<std::string> names;
  for (size_t start = 0; start <= csv.size();) {
    const size_t comma = csv.find(',', start);
    const std::string n = csv.substr(start, comma - start);
    // Each names a run directory inside the comparison's.
    if (n.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos) {
      throw ConfigError(SourceMark{"--controllers " + csv, 0, 0}, "",
                        "expected plugin names of lower-case letters, digits and _, got '" + n + "'");
    }
    if (!n.empty()) names.push_back(n);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (names.empty()) {
    throw ConfigError(SourceMark{"--controllers", 0, 0}, "",
                      "expected a comma-separated list of controllers, got '" + csv + "'");
  }
  return names;
}

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// plots/*.png (every run overlaid) and report.html (report.md with the plots inside),
// drawn from the files already in `out`'s staging directory.
void AddFigures(const std::string& report_md, OutputDirectory* out) {
  const fs::path staging(out->staging_dir());
  const std::vector<std::string> pngs = render::WritePlots(staging.string(), (staging / rf::kPlotsDir).string());
  std::vector<render::Figure> figures;
  for (const std::string& png : pngs) figures.push_back({fs::path(png).filename().string(), ReadFile(png)});
  out->Write(rf::kReportHtml, render::HtmlReport(report_md, figures));
}

class CompareCommand final : public CliCommand {
 public:
  CLI::App* Register(CLI::App* app) override {
    CLI::App* cmd = app->add_subcommand("compare", "Run a world with several controllers and compare them");
    AddWorldArgs(cmd, &world_);
    cmd->add_option("--controllers", controllers_, "Comma-separated controller names")->capture_default_str();
    AddOutOption(cmd, &out_dir_, "Output directory (default: <output.dir>_compare)");
    cmd->add_flag("--force", force_, "Replace an existing output directory");
    cmd->add_flag("--quiet", quiet_, "Do not print the tables");
    return cmd;
  }

  int Run() override {
    const WorldSpec world = LoadWorld(world_.world, world_.sets);
    const std::vector<std::string> names = SplitNames(controllers_);
    const std::string out_dir = out_dir_.empty() ? world.output.dir + "_compare" : out_dir_;
    OutputDirectory out(out_dir, force_);
    // Load every controller first, so a bad name or parameter fails before any run.
    const SourceMark names_mark{"--controllers " + controllers_, 0, 0};
    for (const std::string& n : names) {
      WorldSpec w = world.WithController(n);
      w.controller.name_mark = names_mark;
      LoadController(w, PluginSearchPath(world_.plugin_dirs));
    }
    std::vector<ComparisonEntry> entries;
    std::string invalid;  // the first run stopped at an invalid state
    for (const std::string& n : names) {
      RunSpec spec;
      spec.world_file = world_.world;
      spec.overrides = world_.sets;
      spec.plugin_dirs = world_.plugin_dirs;
      spec.controller = n;
      spec.controller_mark = names_mark;
      spec.out_dir = (fs::path(out.staging_dir()) / n).string();
      const RunOutcome o = RunToDirectory(spec);
      if (!quiet_) std::cout << MetricsTable(o.world, o.metrics) << "\n";
      entries.push_back({n, o.metrics});
      if (invalid.empty() && !o.metrics.invalid_state.empty()) invalid = n + ": " + o.metrics.invalid_state;
    }
    out.Write(rf::kComparisonJson, ComparisonJson(world, entries));
    const std::string report = ComparisonMarkdown(world, entries);
    out.Write(rf::kReportMd, report);
    AddFigures(report, &out);
    out.Commit();
    if (!quiet_) std::cout << report << "\nresults in " << out_dir << "/\n";
    if (!invalid.empty()) {
      std::cerr << "mixsim: " << invalid << "; that run stopped, the comparison up to then is in " << out_dir << "/\n";
      return kExitInvalidState;
    }
    return 0;
  }

 private:
  WorldArgs world_;
  std::string controllers_ = "nominal_mpc,gp_mpc";
  std::string out_dir_;
  bool force_ = false, quiet_ = false;
};

}  // namespace

std::unique_ptr<CliCommand> MakeCompareCommand() { return std::make_unique<CompareCommand>(); }

}  // namespace mixsim
