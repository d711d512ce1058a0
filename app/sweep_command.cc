// `mixsim sweep plan|run|resume|status|gather`: many runs of worlds over parameter
// axes and sampled humans, on a local process pool or a Slurm cluster (docs/sweeps.md).
// `sweep worker` is what a Slurm array task (and nothing else) calls.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

#include "app/command.h"
#include "app/sweep/slurm.h"
#include "app/sweep/sweep_dir.h"
#include "app/sweep/sweep_exec.h"
#include "app/sweep/sweep_gather.h"
#include "app/sweep/sweep_plan.h"
#include "app/sweep/sweep_spec.h"
#include "common/error.h"
#include "common/interrupt.h"

namespace mixsim {
namespace {

namespace fs = std::filesystem;
using namespace sweep;

inline constexpr int kExitIncomplete = 5;  // gather/run: a run failed or is missing

std::string Absolute(const std::string& dir) { return fs::absolute(dir).lexically_normal().string(); }

struct ExecArgs {
  std::string dir;
  std::string backend = "local";
  int jobs = 0;
  bool detach = false, no_progress = false;
  SlurmOptions slurm;
  bool no_gather_job = false;
};

void AddExecOptions(CLI::App* cmd, ExecArgs* a) {
  cmd->add_option("dir", a->dir, "Sweep directory (made by `mixsim sweep plan`)")->required();
  cmd->add_option("--backend", a->backend, "local (a pool of processes) or slurm (job arrays through sbatch)")
      ->check(CLI::IsMember({"local", "slurm"}));
  cmd->add_option("-j,--jobs", a->jobs, "local: processes at once (default: the number of cores)")
      ->check(CLI::Range(1, 1024));
  cmd->add_flag("--detach", a->detach,
                "Return at once (slurm: once submitted; local: the pool goes on in the background, output in "
                "DIR/local.log); follow with status/gather");
  cmd->add_flag("--no-progress", a->no_progress, "No progress bar");
  cmd->add_option("--runs-per-task", a->slurm.runs_per_task, "slurm: runs per array task (default: about a minute's)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--mem-per-cpu", a->slurm.mem_per_cpu, "slurm: sbatch --mem-per-cpu (default 1G)");
  cmd->add_option("--time", a->slurm.time, "slurm: sbatch --time per array task (default: estimated)");
  cmd->add_option("--partition", a->slurm.partition, "slurm: sbatch --partition");
  cmd->add_option("--account", a->slurm.account, "slurm: sbatch --account");
  cmd->add_option("--qos", a->slurm.qos, "slurm: sbatch --qos");
  cmd->add_flag("--no-gather-job", a->no_gather_job, "slurm: do not submit the gather job");
}

void PrintCounts(const std::string& dir, const Plan& plan) {
  const Counts c = CountStates(dir, plan);
  std::cout << dir << ": " << plan.runs.size() << " runs: " << c.complete << " complete, " << c.failed << " failed, "
            << c.pending << " pending\n";
}

// The plan's relative paths start where it was made (Slurm jobs get --chdir to it).
void EnterPlanDirectory(const std::string& dir, const Plan& plan) {
  std::error_code ec;
  fs::current_path(plan.cwd, ec);
  if (ec) {
    throw ConfigError(SourceMark{dir, 0, 0}, "",
                      "cannot enter the directory the plan was made in; expected " + plan.cwd + ", got '" +
                          ec.message() + "'");
  }
}

int Execute(const ExecArgs& a, bool include_failed) {
  const std::string dir = Absolute(a.dir);
  const Plan plan = ReadPlan(dir);
  if (a.backend == "local") EnterPlanDirectory(dir, plan);
  const std::vector<int> todo = RunsToDo(dir, plan, include_failed);
  const Counts before = CountStates(dir, plan);
  if (todo.empty()) {
    PrintCounts(dir, plan);
    if (before.failed > 0) std::cout << "  " << before.failed << " failed: `mixsim sweep resume` redoes them\n";
    return before.complete == static_cast<int>(plan.runs.size()) ? 0 : kExitIncomplete;
  }
  if (a.backend == "local") {
    DirectoryLock lock(dir);
    LocalOptions o;
    o.jobs = a.jobs > 0 ? a.jobs : std::max(1, static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN)));
    o.progress = !a.no_progress && !a.detach;
    std::cout << "sweep: " << todo.size() << " runs on " << o.jobs << " local processes\n" << std::flush;
    if (a.detach) {
      // The pool goes on in a process of its own session, holding the lock (its copy of
      // the descriptor), its output in DIR/local.log; `status` and `gather` follow it.
      const std::string log = (fs::path(dir) / "local.log").string();
      const pid_t pid = fork();
      if (pid < 0) throw std::runtime_error("sweep: cannot start the detached pool (fork failed)");
      if (pid > 0) {
        std::cout << "sweep: detached (pid " << pid << ", output in " << log << "); follow with `mixsim sweep status "
                  << a.dir << "`\n";
        return 0;
      }
      setsid();
      if (!std::freopen(log.c_str(), "a", stdout) || !std::freopen(log.c_str(), "a", stderr)) _exit(1);
      if (!std::freopen("/dev/null", "r", stdin)) _exit(1);
      int code = 0;
      try {
        code = RunLocal(dir, plan, todo, o) > 0 ? kExitIncomplete : 0;
        PrintCounts(dir, plan);
      } catch (const Interrupted& e) {
        code = 128 + e.signal();
      } catch (const std::exception& e) {
        std::cerr << "mixsim: " << e.what() << "\n";
        code = 1;
      }
      std::fflush(nullptr);
      _exit(code);
    }
    RunLocal(dir, plan, todo, o);
  } else {
    const QueueState q = QueryQueue(dir);
    if (!q.available) throw std::runtime_error("sweep: cannot query Slurm (" + q.error + ")");
    if (q.Active() > 0) {
      throw ConfigError(SourceMark{dir, 0, 0}, "",
                        std::to_string(q.Active()) + " Slurm jobs of this sweep are still queued or running; "
                        "expected none (wait for them, or scancel --name=" + SweepJobName(dir) + ")");
    }
    SlurmOptions so = a.slurm;
    so.gather = !a.no_gather_job;
    for (int i : todo) RemoveFailure(dir, i);  // resume: a failed run is pending again
    const Submission s = SubmitSlurm(dir, plan, todo, so);
    std::cout << "sweep: " << todo.size() << " runs as " << s.tasks << " array tasks of " << s.runs_per_task
              << " (--time " << s.time << " min each), jobs";
    for (const std::string& id : s.array_jobs) std::cout << " " << id;
    if (!s.gather_job.empty()) std::cout << ", gather job " << s.gather_job << " (afterany)";
    std::cout << "\n" << std::flush;
    if (a.detach) return 0;
    SweepProgress progress(static_cast<int>(plan.runs.size()), !a.no_progress);
    for (;;) {
      ThrowIfInterrupted();  // the jobs go on; `status` follows them
      const Counts c = CountStates(dir, plan);
      progress.Update(c.complete, c.failed);
      const QueueState now = QueryQueue(dir);
      if (now.available && now.Active() == 0) break;
      std::this_thread::sleep_for(std::chrono::seconds(1));
    }
  }
  const Counts after = CountStates(dir, plan);
  PrintCounts(dir, plan);
  return after.complete == static_cast<int>(plan.runs.size()) ? 0 : kExitIncomplete;
}

class SweepCommand final : public CliCommand {
 public:
  CLI::App* Register(CLI::App* app) override {
    CLI::App* cmd = app->add_subcommand("sweep", "Many runs over parameter axes and sampled humans (docs/sweeps.md)");
    cmd->require_subcommand(1);
    plan_ = cmd->add_subcommand("plan", "Expand a sweep file into a sweep directory (written once)");
    plan_->add_option("sweep", sweep_file_, "Sweep file (YAML)")->required();
    AddOutOption(plan_, &out_, "The sweep directory to create");
    plan_->get_option("--out")->required();
    run_ = cmd->add_subcommand("run", "Run every run not yet complete or failed");
    AddExecOptions(run_, &run_args_);
    resume_ = cmd->add_subcommand("resume", "Run every run not complete: the pending and the failed");
    AddExecOptions(resume_, &resume_args_);
    status_ = cmd->add_subcommand("status", "Runs complete, failed and pending; Slurm jobs queued and running");
    status_->add_option("dir", status_dir_, "Sweep directory")->required();
    gather_ = cmd->add_subcommand("gather", "runs.csv, summary.json, summary.md and plots into DIR/summary/");
    gather_->add_option("dir", gather_dir_, "Sweep directory")->required();
    gather_->add_flag("--no-plots", no_plots_, "Skip the figures (they need gnuplot)");
    worker_ = cmd->add_subcommand("worker", "Run the given runs one after another (what a Slurm task calls)");
    worker_->group("");  // not listed: users call run/resume
    worker_->add_option("dir", worker_dir_, "Sweep directory")->required();
    worker_->add_option("runs", worker_runs_, "Run indices")->required();
    return cmd;
  }

  int Run() override {
    if (*plan_) return Plan();
    if (*run_) return Execute(run_args_, false);
    if (*resume_) return Execute(resume_args_, true);
    if (*status_) return Status();
    if (*gather_) return GatherCmd();
    return Worker();
  }

 private:
  int Plan() {
    const SweepSpec spec = LoadSweep(sweep_file_);
    const sweep::Plan plan = MakePlan(spec);
    WritePlanDirectory(out_, plan);
    std::cout << out_ << ": " << plan.runs.size() << " runs planned (" << spec.worlds.size() << " world"
              << (spec.worlds.size() > 1 ? "s" : "") << ", " << spec.controllers.size() << " controller"
              << (spec.controllers.size() > 1 ? "s" : "") << ", " << spec.seeds.size() << " seed"
              << (spec.seeds.size() > 1 ? "s" : "") << "); next: mixsim sweep run " << out_ << "\n";
    return 0;
  }

  int Status() {
    const std::string dir = Absolute(status_dir_);
    const sweep::Plan plan = ReadPlan(dir);
    PrintCounts(status_dir_, plan);
    if (fs::exists(fs::path(dir) / kSlurmDir / "jobs.txt")) {
      const QueueState q = QueryQueue(dir);
      if (q.available) {
        std::cout << "  slurm: " << q.pending << " pending, " << q.running << " running";
        if (q.other) std::cout << ", " << q.other << " in other states";
        std::cout << " (jobs named " << SweepJobName(dir) << ")\n";
      } else {
        std::cout << "  slurm: not queried (" << q.error << ")\n";
      }
    }
    return 0;
  }

  int GatherCmd() {
    const GatherResult r = Gather(Absolute(gather_dir_), !no_plots_);
    std::cout << r.summary_dir << ": " << r.complete << " complete, " << r.failed << " failed, " << r.missing
              << " missing" << (r.failed + r.missing ? " (missing.txt lists them)" : "") << "\n";
    return r.failed + r.missing > 0 ? kExitIncomplete : 0;
  }

  int Worker() {
    const std::string dir = Absolute(worker_dir_);
    const sweep::Plan plan = ReadPlan(dir);
    EnterPlanDirectory(dir, plan);
    int failed = 0;
    for (int i : worker_runs_) {
      if (i < 0 || i >= static_cast<int>(plan.runs.size())) {
        throw ConfigError(SourceMark{dir, 0, 0}, "", "expected run indices in [0, " + std::to_string(plan.runs.size()) +
                                                         "), got " + std::to_string(i));
      }
      if (RunOne(dir, plan, i) != 0) ++failed;
    }
    return failed > 0 ? kExitIncomplete : 0;
  }

  CLI::App *plan_ = nullptr, *run_ = nullptr, *resume_ = nullptr, *status_ = nullptr, *gather_ = nullptr,
           *worker_ = nullptr;
  std::string sweep_file_, out_, status_dir_, gather_dir_, worker_dir_;
  std::vector<int> worker_runs_;
  ExecArgs run_args_, resume_args_;
  bool no_plots_ = false;
};

}  // namespace

std::unique_ptr<CliCommand> MakeSweepCommand() { return std::make_unique<SweepCommand>(); }

}  // namespace mixsim
