// mixsim: the command-line front end. Each command lives in its own file behind
// CliCommand (app/command.h); this file only lists them and maps errors to exit codes.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/command.h"
#include "common/allocator.h"
#include "common/error.h"
#include "common/interrupt.h"
#include "sim/simulation.h"
#include "sim/output.h"

namespace mixsim {
namespace {

int Main(int argc, char** argv) {
  CLI::App app{"mixsim: a mixed-traffic platoon simulator (AV platoon + human-driven vehicle)"};
  app.set_version_flag("--version", std::string(MixsimVersion()) + " (" + GitRevision() + ")");
  app.require_subcommand(1);

  std::vector<std::unique_ptr<CliCommand>> commands;
  commands.push_back(MakeRunCommand());
  commands.push_back(MakeRenderCommand());
  commands.push_back(MakePlotCommand());
  commands.push_back(MakeCompareCommand());
  commands.push_back(MakeTrainCommand());
  commands.push_back(MakeEvaluateCommand());
  commands.push_back(MakeValidateCommand());
  commands.push_back(MakeSweepCommand());
  commands.push_back(MakeDiffCommand());
  std::vector<CLI::App*> subcommands;
  for (const auto& c : commands) subcommands.push_back(c->Register(&app));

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
    for (size_t i = 0; i < commands.size(); ++i) {
      if (!*subcommands[i]) continue;
      // Only the commands whose loops check for a signal take it over; the others
      // (train, evaluate, plot, validate) keep the default: the first Ctrl-C ends them.
      const std::string name = subcommands[i]->get_name();
      if (name == "run" || name == "render" || name == "compare" || name == "sweep") InstallInterruptHandlers();
      return commands[i]->Run();
    }
  } catch (const ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const ControllerFault& e) {
    // A plugin that threw or returned a non-finite command: the run stopped there.
    std::cerr << "mixsim: " << e.what() << "\n";
    return 4;
  } catch (const Interrupted& e) {
    // Thrown by the loops once the signal arrived; the unwinding removed the temporaries.
    std::cerr << "mixsim: " << e.what() << "\n";
    return 128 + e.signal();
  } catch (const std::exception& e) {
    std::cerr << "mixsim: internal error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}

}  // namespace
}  // namespace mixsim

int main(int argc, char** argv) {
  mixsim::TuneAllocatorForRepeatedSolves();
  return mixsim::Main(argc, argv);
}
