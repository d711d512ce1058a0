// `mixsim diff RUN_DIR EXPECTED_DIR`: whether two runs of one set-up agree within the
// reproducibility contract (sim/run_diff.h), e.g. a rerun on another machine against a
// committed result. Exit 0 when they agree, 6 when they do not (the first disagreement
// is printed), 2 for a directory that is not a run.
#include <iostream>

#include "app/command.h"
#include "common/format.h"
#include "sim/run_diff.h"

namespace mixsim {
namespace {

class DiffCommand final : public CliCommand {
 public:
  CLI::App* Register(CLI::App* app) override {
    CLI::App* cmd = app->add_subcommand(
        "diff", "Check that two runs of one world agree within the reproducibility contract (docs/reliability.md)");
    cmd->add_option("run", actual_, "Run directory")->required();
    cmd->add_option("expected", expected_, "Run directory to compare it with")->required();
    cmd->add_flag("--report", report_, "Also print the largest difference of every number that differs");
    return cmd;
  }

  int Run() override {
    const RunDiff d = DiffRunDirectories(actual_, expected_);
    if (report_) {
      // One line per field: name, largest |difference|, where, tolerance (0: must be equal).
      for (const auto& l : d.largest) {
        std::cout << l.name << " " << FormatSignificant(l.abs, 3) << " " << (l.at.empty() ? "-" : l.at) << " "
                  << FormatSignificant(l.tolerance, 3) << "\n";
      }
    }
    if (d.difference) {
      std::cout << *d.difference << "\n"
                << actual_ << " and " << expected_
                << " differ beyond the reproducibility contract (docs/reliability.md, \"Reproducibility\")\n";
      return kExitDiffer;
    }
    std::cout << actual_ << " and " << expected_ << " agree "
              << (d.byte_identical ? "byte for byte" : "within the reproducibility contract") << ": " << d.summary
              << "\n";
    return 0;
  }

 private:
  std::string actual_, expected_;
  bool report_ = false;
};

}  // namespace

std::unique_ptr<CliCommand> MakeDiffCommand() { return std::make_unique<DiffCommand>(); }

}  // namespace mixsim
