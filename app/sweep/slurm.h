// The Slurm backend (docs/sweeps.md, "Slurm"): the runs as job arrays through sbatch,
// K runs per array task, arrays split at the cluster's MaxArraySize, and a gather job
// that depends on them with afterany. Every job of a sweep carries the same name
// (mixsim-<hash of the directory>), so `status` finds them with squeue alone.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/sweep/sweep_dir.h"

namespace mixsim::sweep {

struct SlurmOptions {
  int runs_per_task = 0;  // K; 0: chosen so a task lasts about a minute
  std::string mem_per_cpu = "1G";
  std::string time;  // sbatch --time; empty: estimated from K and the runs' steps
  std::string partition, account, qos;
  bool gather = true;  // submit the gather job
};

// Seconds a run of `steps` steps is assumed to take when choosing K and --time: the
// MPC worlds measured 1.1-1.5 ms per 0.1 s step here (docs/performance.md); the --time
// limit keeps a factor of three on top.
inline constexpr double kEstimatedSecondsPerStep = 0.0015;

struct Submission {
  std::vector<std::string> array_jobs;
  std::string gather_job;
  int tasks = 0, runs_per_task = 0;
  std::string time;
};

// Submits `indices` (not empty). Throws std::runtime_error when sbatch or scontrol fail,
// with their output.
Submission SubmitSlurm(const std::string& dir, const Plan& plan, const std::vector<int>& indices,
                       const SlurmOptions& options);

std::string SweepJobName(const std::string& dir);

struct QueueState {
  bool available = false;  // squeue ran
  std::string error;       // why not
  int pending = 0, running = 0, other = 0;  // array tasks and jobs of this sweep in squeue
  int Active() const { return pending + running + other; }
};
QueueState QueryQueue(const std::string& dir);

// The cluster's MaxArraySize (`scontrol show config`): array indices run 0..MaxArraySize-1.
int MaxArraySize();

}  // namespace mixsim::sweep
