// The CLI's commands behind one small interface: each registers its subcommand and
// options with CLI11 and runs when chosen. main.cc holds only the list of commands.
// Exit codes (docs/reliability.md): 0 success, 2 bad input (world file, parameters,
// plugin, arguments, malformed run files: ConfigError), 3 a run stopped at a
// non-finite or impossible state (its files written), 4 a controller fault, 5 a sweep
// with runs failed or missing (sweep run/resume/gather), 6 two runs that differ beyond the
// reproducibility contract (diff), 130 / 143 interrupted by SIGINT /
// SIGTERM (temporaries removed), 1 an internal error.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace mixsim {

class CliCommand {
 public:
  virtual ~CliCommand() = default;
  // Adds the subcommand and its options to `app`; returns the subcommand.
  virtual CLI::App* Register(CLI::App* app) = 0;
  // Runs after a successful parse when the subcommand was given; returns the exit code.
  virtual int Run() = 0;
};

// In `mixsim --help` order.
std::unique_ptr<CliCommand> MakeRunCommand();       // app/run_command.cc
std::unique_ptr<CliCommand> MakeRenderCommand();    // app/render_command.cc
std::unique_ptr<CliCommand> MakePlotCommand();      // app/plot_command.cc
std::unique_ptr<CliCommand> MakeCompareCommand();   // app/compare_command.cc
std::unique_ptr<CliCommand> MakeTrainCommand();     // app/model_cli.cc
std::unique_ptr<CliCommand> MakeEvaluateCommand();  // app/model_cli.cc
std::unique_ptr<CliCommand> MakeValidateCommand();  // app/validate_command.cc
std::unique_ptr<CliCommand> MakeSweepCommand();     // app/sweep_command.cc
std::unique_ptr<CliCommand> MakeDiffCommand();      // app/diff_command.cc

// The world argument and the options every world-reading command shares.
struct WorldArgs {
  std::string world;
  std::vector<std::string> sets;
  std::vector<std::string> plugin_dirs;
};
void AddWorldArgs(CLI::App* cmd, WorldArgs* a);
// --out DIR, which must not be empty.
void AddOutOption(CLI::App* cmd, std::string* dir, const std::string& description);

inline constexpr int kExitInvalidState = 3;
inline constexpr int kExitDiffer = 6;

}  // namespace mixsim
