// `mixsim run WORLD`: one run into a run directory, and its metrics table.
#include <iostream>

#include "app/command.h"
#include "app/run_to_directory.h"
#include "sim/output.h"

namespace mixsim {
namespace {

class RunCommand final : public CliCommand {
 public:
  CLI::App* Register(CLI::App* app) override {
    CLI::App* cmd = app->add_subcommand("run", "Run a world headless and write its results");
    AddWorldArgs(cmd, &world_);
    AddOutOption(cmd, &spec_.out_dir, "Output directory (default: the world's output.dir)");
    cmd->add_flag("--force", spec_.force, "Replace an existing run directory (or clip)");
    cmd->add_flag("--quiet", quiet_, "Do not print the metrics table");
    AddVideoOptions(cmd, &spec_.video, false);
    return cmd;
  }

  int Run() override {
    spec_.world_file = world_.world;
    spec_.overrides = world_.sets;
    spec_.plugin_dirs = world_.plugin_dirs;
    const RunOutcome o = RunToDirectory(spec_);
    if (!quiet_) {
      std::cout << MetricsTable(o.world, o.metrics) << "  results in " << o.out_dir << "/\n";
      if (!o.clip.empty()) std::cout << "  clip " << o.clip << "\n";
    }
    if (!o.metrics.invalid_state.empty()) {
      std::cerr << "mixsim: " << o.metrics.invalid_state << "; the run stopped, its log up to then is in "
                << o.out_dir << "/\n";
      return kExitInvalidState;
    }
    return 0;
  }

 private:
  WorldArgs world_;
  RunSpec spec_;
  bool quiet_ = false;
};

}  // namespace

std::unique_ptr<CliCommand> MakeRunCommand() { return std::make_unique<RunCommand>(); }

}  // namespace mixsim
