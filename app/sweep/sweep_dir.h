// A sweep directory (docs/sweeps.md, "The sweep directory"): plan.json, written once by
// `sweep plan`; runs/NNNNNN/, one run directory per run index, created by the atomic
// temporary-then-rename of every run (its existence is the completion marker);
// runs/NNNNNN.failed.json for a run that failed; events.log, one line per run started
// and ended (who ran it), appended with O_APPEND; slurm/, the submitted job scripts and
// the job ids; summary/, what `sweep gather` writes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/sweep/sweep_spec.h"

namespace mixsim::sweep {

inline constexpr const char* kPlanJson = "plan.json";
inline constexpr const char* kRunsDir = "runs";
inline constexpr const char* kEventsLog = "events.log";
inline constexpr const char* kSlurmDir = "slurm";
inline constexpr const char* kSummaryDir = "summary";
inline constexpr const char* kLockFile = ".lock";

struct InputFile {
  std::string file;  // as the plan resolved it
  std::string sha256;
};

struct Plan {
  std::string mixsim_version, git_revision;
  std::string name, description;
  std::string sweep_file, sweep_sha256;
  std::string cwd;  // absolute: where `plan` ran; the runs resolve their paths from here
  std::vector<std::string> axes;     // PlanAxes
  std::vector<std::string> metrics;  // to summarise
  std::vector<std::string> plugin_dirs;
  std::vector<InputFile> inputs;     // the worlds and every file they name
  std::vector<PlannedRun> runs;
  // Per run: the controller's chance-constraint level p_def, NaN when it has none;
  // and the run's number of steps (duration_s / dt_s), for Slurm's time estimates.
  std::vector<double> p_def;
  std::vector<std::int64_t> steps;
};

std::string PlanToJson(const Plan& p);
// Throws ConfigError "DIR: ..." when DIR holds no readable plan.json.
Plan ReadPlan(const std::string& dir);
// Creates DIR with plan.json and an empty runs/ (atomically); refuses an existing DIR.
void WritePlanDirectory(const std::string& dir, const Plan& p);

std::string RunDirName(int index);  // "000042"
std::string RunDir(const std::string& dir, int index);

enum class RunState { kPending, kComplete, kFailed };
RunState StateOf(const std::string& dir, int index);

struct Failure {
  int exit_code = 1;
  std::string message;
};
std::optional<Failure> ReadFailure(const std::string& dir, int index);
void WriteFailure(const std::string& dir, int index, const Failure& f);
void RemoveFailure(const std::string& dir, int index);
// Removes what an interrupted attempt at `index` left behind (its hidden temporary
// directory); only the one process that runs `index` may call it.
void RemoveDebris(const std::string& dir, int index);

// Appends "<unix ms> <host>:<pid> <what>\n" to events.log in one write.
void AppendEvent(const std::string& dir, const std::string& what);
// The index of every "start" line, in order (with repeats).
std::vector<int> StartedRuns(const std::string& dir);

// `text` into `path` through a temporary sibling and a rename.
void WriteFileAtomically(const std::string& path, const std::string& text);

// An exclusive lock on DIR/.lock, held until destruction; throws ConfigError when
// another process holds it (another `sweep run` or `resume` on the same directory).
class DirectoryLock {
 public:
  explicit DirectoryLock(const std::string& dir);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace mixsim::sweep
