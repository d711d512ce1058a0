#include "app/sweep/slurm.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/sha256.h"

namespace mixsim::sweep {
namespace {

namespace fs = std::filesystem;

std::string ShellQuote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

struct Output {
  int code = -1;
  std::string text;
};

Output Shell(const std::string& cmd) {
  Output o;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return o;
  std::array<char, 4096> buf{};
  for (size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) o.text.append(buf.data(), n);
  const int status = pclose(p);
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

std::string Trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return s.substr(i);
}

std::string SelfExe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("mixsim") : p.string();
}

// sbatch --parsable prints "jobid[;cluster]".
std::string Sbatch(const std::string& args) {
  const Output o = Shell("sbatch --parsable " + args);
  if (o.code != 0) {
    throw std::runtime_error("sweep: sbatch failed (exit " + std::to_string(o.code) + "): " + Trim(o.text));
  }
  std::string id = Trim(o.text);
  id = id.substr(id.rfind('\n') == std::string::npos ? 0 : id.rfind('\n') + 1);
  return id.substr(0, id.find(';'));
}

std::string MinutesText(double seconds) {
  const long m = std::max(1L, static_cast<long>(std::ceil(seconds / 60.0)));
  return std::to_string(m);
}

}  // namespace

std::string SweepJobName(const std::string& dir) {
  return "mixsim-" + Sha256Hex(fs::absolute(dir).lexically_normal().string()).substr(0, 12);
}

int MaxArraySize() {
  const Output o = Shell("scontrol show config");
  if (o.code != 0) {
    throw std::runtime_error("sweep: scontrol show config failed (exit " + std::to_string(o.code) +
                             "): " + Trim(o.text));
  }
  std::istringstream in(o.text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("MaxArraySize", 0) == 0) {
      const size_t eq = line.find('=');
      if (eq != std::string::npos) return std::max(1, std::atoi(line.c_str() + eq + 1));
    }
  }
  return 1001;  // Slurm's default
}

Submission SubmitSlurm(const std::string& dir, const Plan& plan, const std::vector<int>& indices,
                       const SlurmOptions& o) {
  Submission sub;
  double longest_run_s = 1.0;
  for (int i : indices) {
    longest_run_s = std::max(longest_run_s, kEstimatedSecondsPerStep * static_cast<double>(plan.steps[i]));
  }
  sub.runs_per_task = o.runs_per_task > 0 ? o.runs_per_task
                                          : std::max(1, static_cast<int>(std::lround(60.0 / longest_run_s)));
  const int k = sub.runs_per_task;
  sub.tasks = static_cast<int>((indices.size() + k - 1) / k);
  // A task's limit: its runs at the estimate, three times over, plus a minute to start.
  sub.time = o.time.empty() ? MinutesText(3.0 * k * longest_run_s + 60.0) : o.time;

  const fs::path sdir = fs::path(dir) / kSlurmDir;
  fs::create_directories(sdir / "logs");
  int n = 0;
  while (fs::exists(sdir / ("tasks-" + std::to_string(n) + ".txt"))) ++n;
  const fs::path task_file = sdir / ("tasks-" + std::to_string(n) + ".txt");
  {
    std::ostringstream t;
    for (int task = 0; task < sub.tasks; ++task) {
      for (int j = task * k; j < std::min<int>((task + 1) * k, static_cast<int>(indices.size())); ++j) {
        t << (j > task * k ? " " : "") << indices[j];
      }
      t << "\n";
    }
    WriteFileAtomically(task_file.string(), t.str());
  }
  const std::string exe = SelfExe();
  const fs::path task_sh = sdir / "task.sh", gather_sh = sdir / "gather.sh";
  WriteFileAtomically(task_sh.string(),
                      "#!/bin/sh\n"
                      "# One array task of a mixsim sweep: the runs on line OFFSET + SLURM_ARRAY_TASK_ID + 1\n"
                      "# of TASK_FILE. Usage (by sbatch): task.sh TASK_FILE OFFSET\n"
                      "set -eu\n"
                      "runs=$(sed -n \"$(( $2 + SLURM_ARRAY_TASK_ID + 1 ))p\" \"$1\")\n"
                      "exec " + ShellQuote(exe) + " sweep worker " + ShellQuote(dir) + " $runs\n");
  WriteFileAtomically(gather_sh.string(), "#!/bin/sh\n# The gather job of a mixsim sweep.\nexec " + ShellQuote(exe) +
                                              " sweep gather " + ShellQuote(dir) + "\n");
  fs::permissions(task_sh, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
  fs::permissions(gather_sh, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);

  std::string common = "--job-name=" + SweepJobName(dir) + " --mem-per-cpu=" + ShellQuote(o.mem_per_cpu) +
                       " --cpus-per-task=1 --chdir=" + ShellQuote(plan.cwd);
  if (!o.partition.empty()) common += " --partition=" + ShellQuote(o.partition);
  if (!o.account.empty()) common += " --account=" + ShellQuote(o.account);
  if (!o.qos.empty()) common += " --qos=" + ShellQuote(o.qos);

  const int max_array = MaxArraySize();  // indices 0 .. max_array - 1
  std::ofstream jobs(sdir / "jobs.txt", std::ios::app);
  for (int offset = 0; offset < sub.tasks; offset += max_array) {
    const int count = std::min(max_array, sub.tasks - offset);
    const std::string id =
        Sbatch(common + " --time=" + ShellQuote(sub.time) + " --array=0-" + std::to_string(count - 1) +
               " --output=" + ShellQuote((sdir / "logs" / "%A_%a.out").string()) + " " +
               ShellQuote(task_sh.string()) + " " + ShellQuote(task_file.string()) + " " + std::to_string(offset));
    sub.array_jobs.push_back(id);
    jobs << "array " << id << " " << task_file.filename().string() << " " << offset << " " << count << "\n";
    jobs.flush();
  }
  if (o.gather) {
    std::string dep = "afterany";
    for (const std::string& id : sub.array_jobs) dep += ":" + id;
    sub.gather_job = Sbatch(common + " --time=10 --dependency=" + dep + " --output=" +
                            ShellQuote((sdir / "logs" / "gather-%j.out").string()) + " " +
                            ShellQuote(gather_sh.string()));
    jobs << "gather " << sub.gather_job << "\n";
  }
  return sub;
}

QueueState QueryQueue(const std::string& dir) {
  QueueState q;
  const Output o = Shell("squeue -h -r --name=" + ShellQuote(SweepJobName(dir)) + " -o %T");
  if (o.code != 0) {
    q.error = o.code == 127 ? "squeue is not installed" : "squeue failed: " + Trim(o.text);
    return q;
  }
  q.available = true;
  std::istringstream in(o.text);
  std::string state;
  while (in >> state) {
    if (state == "PENDING") {
      ++q.pending;
    } else if (state == "RUNNING" || state == "COMPLETING" || state == "CONFIGURING") {
      ++q.running;
    } else {
      ++q.other;
    }
  }
  return q;
}

}  // namespace mixsim::sweep
