// Running the runs of a plan: one run (what a worker process does), and the local
// backend, a bounded pool of child processes (one run each: Ipopt's MUMPS is not
// thread-safe, and a run that crashes takes only its own process down).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "app/sweep/sweep_dir.h"

namespace mixsim::sweep {

// Runs `index` of the plan in `dir` (absolute) unless it is complete: 0 when it is
// complete, else the exit code `mixsim run` would have given (the failure is written
// to runs/NNNNNN.failed.json). Rethrows Interrupted, leaving the run pending.
int RunOne(const std::string& dir, const Plan& plan, int index);

struct Counts {
  int complete = 0, failed = 0, pending = 0;
};
Counts CountStates(const std::string& dir, const Plan& plan);
// The runs not complete: the pending ones, and with `include_failed` the failed ones.
std::vector<int> RunsToDo(const std::string& dir, const Plan& plan, bool include_failed);

// "[#####.....] 12/20 complete, 1 failed, ETA 0:35" on a terminal's stderr, at most
// five times a second; nothing when stderr is not a terminal.
class SweepProgress {
 public:
  SweepProgress(int total, bool wanted);
  ~SweepProgress();
  void Update(int complete, int failed);

 private:
  int total_;
  bool enabled_, shown_ = false;
  int first_complete_ = -1;
  double start_s_ = 0.0, last_s_ = -1.0;
};

struct LocalOptions {
  int jobs = 1;
  bool progress = true;
};
// Runs `indices` in at most `jobs` child processes at once. Returns how many failed.
// On SIGINT/SIGTERM stops the children (they remove their temporaries), waits for
// them and throws Interrupted.
int RunLocal(const std::string& dir, const Plan& plan, const std::vector<int>& indices, const LocalOptions& options);

}  // namespace mixsim::sweep
