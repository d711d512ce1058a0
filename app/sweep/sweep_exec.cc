#include "app/sweep/sweep_exec.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <thread>

#include "app/run_to_directory.h"
#include "common/error.h"
#include "common/interrupt.h"
#include "sim/simulation.h"

namespace mixsim::sweep {
namespace {

double NowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string OneLine(std::string s) {
  for (char& c : s) {
    if (c == '\n') c = ' ';
  }
  return s;
}

}  // namespace

int RunOne(const std::string& dir, const Plan& plan, int index) {
  if (StateOf(dir, index) == RunState::kComplete) return 0;
  const PlannedRun& r = plan.runs.at(static_cast<size_t>(index));
  RemoveDebris(dir, index);
  RemoveFailure(dir, index);
  AppendEvent(dir, "start " + std::to_string(index));
  RunSpec spec;
  spec.world_file = r.world;
  spec.overrides = r.overrides;
  spec.controller = r.controller;
  spec.plugin_dirs = plan.plugin_dirs;
  spec.out_dir = RunDir(dir, index);
  spec.progress = false;
  Failure f;
  try {
    RunToDirectory(spec);
    AppendEvent(dir, "complete " + std::to_string(index));
    return 0;
  } catch (const Interrupted&) {
    AppendEvent(dir, "interrupted " + std::to_string(index));
    throw;
  } catch (const ConfigError& e) {
    f = {2, e.what()};
  } catch (const ControllerFault& e) {
    f = {4, e.what()};
  } catch (const std::exception& e) {
    f = {1, std::string("internal error: ") + e.what()};
  }
  f.message = OneLine(f.message);
  WriteFailure(dir, index, f);
  AppendEvent(dir, "failed " + std::to_string(index) + " " + std::to_string(f.exit_code));
  return f.exit_code;
}

Counts CountStates(const std::string& dir, const Plan& plan) {
  Counts c;
  for (const PlannedRun& r : plan.runs) {
    switch (StateOf(dir, r.index)) {
      case RunState::kComplete: ++c.complete; break;
      case RunState::kFailed: ++c.failed; break;
      case RunState::kPending: ++c.pending; break;
    }
  }
  return c;
}

std::vector<int> RunsToDo(const std::string& dir, const Plan& plan, bool include_failed) {
  std::vector<int> out;
  for (const PlannedRun& r : plan.runs) {
    const RunState s = StateOf(dir, r.index);
    if (s == RunState::kPending || (include_failed && s == RunState::kFailed)) out.push_back(r.index);
  }
  return out;
}

SweepProgress::SweepProgress(int total, bool wanted)
    : total_(total), enabled_(wanted && isatty(STDERR_FILENO) == 1), start_s_(NowS()) {}

SweepProgress::~SweepProgress() {
  if (shown_) std::fputs("\n", stderr);
}

void SweepProgress::Update(int complete, int failed) {
  if (!enabled_) return;
  const double now = NowS();
  if (last_s_ >= 0 && now - last_s_ < 0.2 && complete + failed < total_) return;
  last_s_ = now;
  shown_ = true;
  if (first_complete_ < 0) {
    first_complete_ = complete + failed;
    start_s_ = now;
  }
  const int width = 30, done = complete + failed;
  const int filled = total_ > 0 ? width * done / total_ : width;
  std::string bar(static_cast<size_t>(filled), '#');
  bar.resize(width, '.');
  std::string eta = "--:--";
  const int new_done = done - first_complete_;
  if (new_done > 0 && done < total_) {
    const auto s = static_cast<long>((now - start_s_) / new_done * (total_ - done));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
    eta = buf;
  } else if (done >= total_) {
    eta = "0:00:00";
  }
  std::fprintf(stderr, "\r\033[K[%s] %d/%d complete, %d failed, ETA %s", bar.c_str(), complete, total_, failed,
               eta.c_str());
  std::fflush(stderr);
}

int RunLocal(const std::string& dir, const Plan& plan, const std::vector<int>& indices, const LocalOptions& o) {
  const Counts before = CountStates(dir, plan);
  int complete = before.complete, failed_before = before.failed, failed = 0;
  // Runs redone by resume count as failed until they complete again.
  for (int i : indices) {
    if (StateOf(dir, i) == RunState::kFailed) --failed_before;
  }
  SweepProgress progress(static_cast<int>(plan.runs.size()), o.progress);
  progress.Update(complete, failed_before);
  std::map<pid_t, int> running;  // pid -> run index
  size_t next = 0;
  const auto stop_children = [&](int sig) {
    for (const auto& [pid, index] : running) kill(pid, sig);
    for (const auto& [pid, index] : running) waitpid(pid, nullptr, 0);
    running.clear();
  };
  while (next < indices.size() || !running.empty()) {
    if (const int sig = PendingSignal()) {
      stop_children(SIGTERM);
      throw Interrupted(sig);
    }
    while (next < indices.size() && static_cast<int>(running.size()) < o.jobs) {
      const int index = indices[next++];
      std::fflush(nullptr);
      const pid_t pid = fork();
      if (pid < 0) {
        stop_children(SIGTERM);
        throw std::runtime_error("sweep: cannot start a process for a run (fork failed)");
      }
      if (pid == 0) {
        int code = 0;
        try {
          code = RunOne(dir, plan, index) == 0 ? 0 : 1;
        } catch (const Interrupted& e) {
          code = 128 + e.signal();
        } catch (...) {
          code = 1;
        }
        std::fflush(nullptr);
        _exit(code);
      }
      running[pid] = index;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      const int index = running[pid];
      running.erase(pid);
      const bool interrupted = WIFEXITED(status) && WEXITSTATUS(status) > 128;
      if (StateOf(dir, index) == RunState::kComplete) {
        ++complete;
      } else if (interrupted && PendingSignal()) {
        continue;  // the terminal's Ctrl-C reached the child too: stopped at the loop's top
      } else {
        ++failed;
        if (StateOf(dir, index) != RunState::kFailed) {
          // Killed before it could say why (a crash of a plugin, the OOM killer).
          WriteFailure(dir, index, {WIFSIGNALED(status) ? 128 + WTERMSIG(status) : WEXITSTATUS(status),
                                    WIFSIGNALED(status) ? "the run's process was killed by signal " +
                                                              std::to_string(WTERMSIG(status))
                                    : interrupted       ? "the run's process was interrupted"
                                                        : "the run's process ended without a result"});
        }
      }
      progress.Update(complete, failed_before + failed);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      progress.Update(complete, failed_before + failed);
    }
  }
  return failed;
}

}  // namespace mixsim::sweep
