// mixsim: the command-line front end. Exit codes: 0 success, 2 bad input (world
// file, parameters, plugin, arguments), 1 an internal error.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/model_commands.h"
#include "app/render_command.h"
#include "sim/comparison.h"
#include "sim/output.h"
#include "sim/runner.h"
#include "sim/world_loader.h"

namespace mixsim {
namespace {

// A progress bar on stderr, only on a terminal and only once a run has taken a second.
class ProgressBar {
 public:
  ProgressBar() : enabled_(isatty(STDERR_FILENO) == 1), start_(Clock::now()) {}
  ~ProgressBar() {
    if (shown_) std::fputs("\r\033[K", stderr);
  }
  void operator()(double fraction) {
    if (!enabled_) return;
    const auto now = Clock::now();
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    shown_ = true;
    const int width = 40, filled = static_cast<int>(fraction * width);
    std::string bar(filled, '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r[%s] %5.1f%%", bar.c_str(), 100.0 * fraction);
    std::fflush(stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_ = false, shown_ = false;
  Clock::time_point start_, last_;
};

struct CommonArgs {
  std::string world;
  std::vector<std::string> sets;
  std::vector<std::string> plugin_dirs;
};

void AddCommon(CLI::App* cmd, CommonArgs* a) {
  cmd->add_option("world", a->world, "World file (YAML)")->required();
  cmd->add_option("--set", a->sets, "Override a world value: key.path=value (repeatable)");
  cmd->add_option("--plugin-dir", a->plugin_dirs,
                  "Directory searched first for controller plugins (repeatable)");
}

int Run(const CommonArgs& a, std::string out_dir, bool force, bool quiet, const VideoArgs& video) {
  const WorldSpec world = LoadWorld(a.world, a.sets);
  if (out_dir.empty()) out_dir = world.output.dir;
  OutputDirectory out(out_dir, force);  // refuses an existing directory before the run
  RunResult result;
  {
    ProgressBar bar;
    result = RunWorld(world, PluginSearchPath(a.plugin_dirs), [&](double f) { bar(f); });
  }
  for (const auto& [name, content] : result.files) out.Write(name, content);
  const std::string clip = video.path.empty() ? "" : AddRunVideo(video, result.files, &out);
  out.Commit();
  if (!quiet) {
    std::cout << MetricsTable(world, result.metrics) << "  results in " << out_dir << "/\n";
    if (!clip.empty()) std::cout << "  clip " << clip << "\n";
  }
  return 0;
}

int Compare(const CommonArgs& a, const std::string& controllers_csv, std::string out_dir,
            bool force, bool quiet) {
  const WorldSpec world = LoadWorld(a.world, a.sets);
  std::vector<std::string> names;
  for (size_t start = 0; start <= controllers_csv.size();) {
    const size_t comma = controllers_csv.find(',', start);
    const std::string n = controllers_csv.substr(start, comma - start);
    if (!n.empty()) names.push_back(n);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (names.empty()) {
    throw ConfigError(SourceMark{"--controllers", 0, 0}, "",
                      "expected a comma-separated list of controllers, got '" + controllers_csv + "'");
  }
  if (out_dir.empty()) out_dir = world.output.dir + "_compare";
  OutputDirectory out(out_dir, force);
  // Load every controller first, so a bad name or parameter fails before any run.
  std::vector<WorldSpec> worlds;
  for (const std::string& n : names) {
    worlds.push_back(world.WithController(n));
    LoadController(worlds.back(), PluginSearchPath(a.plugin_dirs));
  }
  std::vector<ComparisonEntry> entries;
  std::vector<std::pair<std::string, std::map<std::string, std::string>>> run_files;
  for (size_t i = 0; i < names.size(); ++i) {
    RunResult result;
    {
      ProgressBar bar;
      result = RunWorld(worlds[i], PluginSearchPath(a.plugin_dirs), [&](double f) { bar(f); });
    }
    for (const auto& [file, content] : result.files) out.Write(names[i] + "/" + file, content);
    if (!quiet) std::cout << MetricsTable(worlds[i], result.metrics) << "\n";
    entries.push_back({names[i], result.metrics});
    run_files.emplace_back(names[i], std::move(result.files));
  }
  const std::string json = ComparisonJson(world, entries);
  out.Write("comparison.json", json);
  const std::string report = ComparisonMarkdown(world, entries);
  out.Write("report.md", report);
  AddComparisonFigures(run_files, json, report, &out);
  out.Commit();
  if (!quiet) std::cout << report << "\nresults in " << out_dir << "/\n";
  return 0;
}

int Validate(const CommonArgs& a) {
  const WorldSpec world = LoadWorld(a.world, a.sets);
  // Creating the controller validates its parameters too.
  LoadedController lc = LoadController(world, PluginSearchPath(a.plugin_dirs));
  std::cout << a.world << ": ok (" << world.NumAvs() << " AVs + HV, " << world.Steps()
            << " steps of " << world.dt_s << " s, controller " << world.controller.name << " "
            << lc.plugin->descriptor().version << ", plant " << world.plant.type << ")\n";
  return 0;
}

int Main(int argc, char** argv) {
  CLI::App app{"mixsim: a mixed-traffic platoon simulator (AV platoon + human-driven vehicle)"};
  app.set_version_flag("--version", std::string(MixsimVersion()) + " (" + GitRevision() + ")");
  app.require_subcommand(1);

  CommonArgs run_args;
  std::string out_dir;
  bool force = false, quiet = false;
  CLI::App* run = app.add_subcommand("run", "Run a world headless and write its results");
  AddCommon(run, &run_args);
  run->add_option("--out", out_dir, "Output directory (default: the world's output.dir)");
  run->add_flag("--force", force, "Replace an existing output directory");
  run->add_flag("--quiet", quiet, "Do not print the metrics table");

  VideoArgs run_video;
  AddVideoOptions(run, &run_video, false);

  std::string render_dir;
  VideoArgs render_video;
  CLI::App* render = app.add_subcommand("render", "Render the clip of an existing run from its logs");
  render->add_option("run_dir", render_dir, "Run directory")->required();
  AddVideoOptions(render, &render_video, true);
  render->add_flag("--quiet", quiet, "Do not print the clip's figures");

  std::string plot_dir;
  CLI::App* plot = app.add_subcommand("plot", "Write plots/*.png for a run or compare directory (gnuplot)");
  plot->add_option("dir", plot_dir, "Run or compare directory")->required();
  plot->add_flag("--quiet", quiet, "Do not list the files");

  CommonArgs cmp_args;
  std::string controllers = "nominal_mpc,gp_mpc";
  CLI::App* compare = app.add_subcommand("compare", "Run a world with several controllers and compare them");
  AddCommon(compare, &cmp_args);
  compare->add_option("--controllers", controllers, "Comma-separated controller names")
      ->capture_default_str();
  compare->add_option("--out", out_dir, "Output directory (default: <output.dir>_compare)");
  compare->add_flag("--force", force, "Replace an existing output directory");
  compare->add_flag("--quiet", quiet, "Do not print the tables");

  TrainArgs train_args;
  CLI::App* train = app.add_subcommand("train", "Train the ARX+GP human-driver model on driving logs");
  train->add_option("--runs", train_args.runs, "Run CSVs (data/hitl/ format)")->required()->expected(1, -1);
  train->add_option("--out", train_args.out, "Model file to write (YAML)")->required();
  train->add_option("--inducing", train_args.inducing, "FITC inducing points")->capture_default_str()
      ->check(CLI::Range(1, 10000));
  train->add_option("--subsample", train_args.subsample, "Keep every n-th residual pair")
      ->capture_default_str()->check(CLI::Range(1, 1000));
  train->add_option("--restarts", train_args.restarts, "Hyperparameter optimiser restarts")
      ->capture_default_str()->check(CLI::Range(1, 100));
  train->add_option("--seed", train_args.seed, "Seed for restarts and k-means")->capture_default_str();
  train->add_flag("--keep-collisions", train_args.keep_collisions,
                  "Do not cut runs at a detected rear-end collision");

  EvaluateArgs eval_args;
  CLI::App* evaluate = app.add_subcommand("evaluate", "Score a driver model on driving logs");
  evaluate->add_option("--model", eval_args.model, "Model file (YAML)")->required();
  evaluate->add_option("--runs", eval_args.runs, "Run CSVs")->required()->expected(1, -1);
  evaluate->add_option("--json", eval_args.json, "Also write the scores as JSON");
  evaluate->add_flag("--leave-one-out", eval_args.leave_one_out,
                     "Also retrain without each run and score it (slow: one training per run)");
  evaluate->add_flag("--keep-collisions", eval_args.keep_collisions,
                     "Do not cut runs at a detected rear-end collision");

  CommonArgs val_args;
  CLI::App* validate = app.add_subcommand("validate", "Check a world file without running it");
  AddCommon(validate, &val_args);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  try {
    if (*run) return Run(run_args, out_dir, force, quiet, run_video);
    if (*render) return RenderCommand(render_dir, render_video, quiet);
    if (*plot) return PlotCommand(plot_dir, quiet);
    if (*validate) return Validate(val_args);
    if (*train) return TrainCommand(train_args);
    if (*evaluate) return EvaluateCommand(eval_args);
    if (*compare) return Compare(cmp_args, controllers, out_dir, force, quiet);
  } catch (const ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mixsim: internal error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}

}  // namespace
}  // namespace mixsim

int main(int argc, char** argv) { return mixsim::Main(argc, argv); }
