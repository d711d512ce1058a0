// `mixsim plot DIR`: DIR/plots/*.png for a run or a comparison directory.
#include <filesystem>
#include <iostream>

#include "app/command.h"
#include "common/error.h"
#include "common/run_files.h"
#include "render/plots.h"

namespace mixsim {
namespace {

namespace fs = std::filesystem;
namespace rf = run_files;

class PlotCommand final : public CliCommand {
 public:
  CLI::App* Register(CLI::App* app) override {
    CLI::App* cmd = app->add_subcommand("plot", "Write plots/*.png for a run or compare directory (gnuplot)");
    cmd->add_option("dir", dir_, "Run or compare directory")->required();
    cmd->add_flag("--quiet", quiet_, "Do not list the files");
    return cmd;
  }

  int Run() override {
    const bool compare = fs::exists(fs::path(dir_) / rf::kComparisonJson);
    if (compare ? render::ComparisonControllers(dir_).empty() : !fs::exists(fs::path(dir_) / rf::kTrajectoryCsv)) {
      throw ConfigError(dir_ + ": expected a run directory (trajectory.csv) or a compare directory "
                        "(comparison.json and its runs), got neither");
    }
    const fs::path plots = fs::path(dir_) / rf::kPlotsDir;
    // Written beside and swapped in, so an existing plots/ survives a failed run of gnuplot.
    const fs::path tmp = fs::path(dir_) / ".plots.tmp";
    fs::remove_all(tmp);
    std::vector<std::string> files;
    try {
      files = render::WritePlots(dir_, tmp.string());
    } catch (...) {
      fs::remove_all(tmp);
      throw;
    }
    fs::remove_all(plots);
    fs::rename(tmp, plots);
    if (!quiet_) {
      for (const std::string& f : files) std::cout << (plots / fs::path(f).filename()).string() << "\n";
    }
    return 0;
  }

 private:
  std::string dir_;
  bool quiet_ = false;
};

}  // namespace

std::unique_ptr<CliCommand> MakePlotCommand() { return std::make_unique<PlotCommand>(); }

}  // namespace mixsim
