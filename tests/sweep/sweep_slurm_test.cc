// `mixsim sweep --backend slurm` on a real, throw-away one-node Slurm (slurmctld, slurmd
// and munged from Debian's packages, started by tests/sweep/slurm_cluster.sh with
// MaxArraySize=4 so that a sweep of more tasks is split into several arrays). Skipped,
// with the reason, where Slurm is not installed.
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdlib>

#include <gtest/gtest.h>

#include "tests/sweep/sweep_test_util.h"

namespace mixsim::testing {
namespace {

namespace fs = std::filesystem;

const std::string kScript = std::string(MIXSIM_SOURCE_DIR) + "/tests/sweep/slurm_cluster.sh";

Result Shell(const std::string& cmd) {
  Result r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  std::array<char, 4096> buf{};
  for (size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class SweepSlurm : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Result a = Shell(kScript + " available");
    if (a.code != 0) {
      skip_ = "Slurm is not installed here (" + a.out + "); scripts/test.sh installs it";
      return;
    }
    cluster_ = fs::path(::testing::TempDir()) / "sweep_slurm_cluster";
    fs::remove_all(cluster_);
    const Result s = Shell("SLURM_TEST_EXTRA_CONF=MaxArraySize=4 " + kScript + " start " + cluster_.string() +
                           " 2>" + (fs::path(::testing::TempDir()) / "sweep_slurm_start.log").string());
    if (s.code != 0) {
      failure_ = "the test cluster did not start: " + s.out;
      return;
    }
    setenv("SLURM_CONF", (cluster_ / "slurm.conf").string().c_str(), 1);
    setenv("PATH", (std::string(getenv("PATH")) + ":/usr/sbin:/sbin").c_str(), 1);
  }
  static void TearDownTestSuite() {
    if (!cluster_.empty()) Shell(kScript + " stop " + cluster_.string());
  }
  void SetUp() override {
    if (!skip_.empty()) GTEST_SKIP() << skip_;
    ASSERT_TRUE(failure_.empty()) << failure_;
  }
  // Waits until no job of the cluster is queued or running (at most `seconds`).
  static bool QueueDrains(int seconds) {
    for (int i = 0; i < seconds * 5; ++i) {
      if (Shell("squeue -h -o %i").out.empty()) return true;
      Shell("sleep 0.2");
    }
    return false;
  }

  static inline std::string skip_, failure_;
  static inline fs::path cluster_;
};

TEST_F(SweepSlurm, CancelledMidWayThenResumedEveryRunCompleteNoneTwice) {
  const fs::path t = FreshTestDir("sweep_slurm_");
  WriteText(t / "s.yaml", BrakingSweep(10, 20));
  const fs::path dir = t / "sw";
  ASSERT_EQ(Mixsim("sweep plan " + (t / "s.yaml").string() + " --out " + dir.string()).code, 0);
  // 10 runs, 1 per task: 10 tasks, split into arrays of at most MaxArraySize = 4.
  Result r = Mixsim("sweep run " + dir.string() + " --backend slurm --runs-per-task 1 --mem-per-cpu 200M --detach");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("10 runs as 10 array tasks of 1"), std::string::npos) << r.out;
  const std::string jobs = ReadFile(dir / "slurm" / "jobs.txt");
  int arrays = 0;
  for (size_t at = 0; (at = jobs.find("array ", at)) != std::string::npos; ++at) ++arrays;
  EXPECT_EQ(arrays, 3) << jobs;  // 4 + 4 + 2 tasks
  // Cancel once two runs are complete.
  for (int i = 0; i < 600 && CompleteRuns(dir, 10) < 2; ++i) Shell("sleep 0.1");
  ASSERT_GE(CompleteRuns(dir, 10), 2);
  r = Shell("scancel --name=$(squeue -h -o %j | head -1)");
  ASSERT_TRUE(QueueDrains(60));
  const int before = CompleteRuns(dir, 10);
  EXPECT_LT(before, 10) << "every run finished before scancel: nothing was cancelled";
  std::vector<int> finished;
  for (int i = 0; i < 10; ++i) {
    if (sweep::StateOf(dir.string(), i) == sweep::RunState::kComplete) finished.push_back(i);
  }
  r = Mixsim("sweep status " + dir.string());
  EXPECT_NE(r.out.find("slurm: 0 pending, 0 running"), std::string::npos) << r.out;

  r = Mixsim("sweep resume " + dir.string() + " --backend slurm --runs-per-task 3 --mem-per-cpu 200M");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(CompleteRuns(dir, 10), 10);
  EXPECT_EQ(Debris(dir), 0);
  const std::map<int, int> starts = Starts(dir);
  for (int i : finished) EXPECT_EQ(starts.at(i), 1) << "run " << i << " finished before the cancel";
  // The gather job ran after the arrays (afterany) and found everything complete.
  EXPECT_TRUE(fs::exists(dir / "summary" / "runs.csv"));
  EXPECT_FALSE(fs::exists(dir / "summary" / "missing.txt"));
}

TEST_F(SweepSlurm, AFailedRunIsReportedAndDoesNotBlockTheGather) {
  const fs::path t = FreshTestDir("sweep_slurm_");
  WriteText(t / "s.yaml", FaultSweep(t));
  const fs::path dir = t / "sw";
  ASSERT_EQ(Mixsim("sweep plan " + (t / "s.yaml").string() + " --out " + dir.string()).code, 0);
  Result r = Mixsim("sweep run " + dir.string() + " --backend slurm --runs-per-task 1 --mem-per-cpu 200M");
  EXPECT_EQ(r.code, 5) << r.out;
  EXPECT_NE(r.out.find(": 2 runs: 1 complete, 1 failed, 0 pending\n"), std::string::npos) << r.out;
  // The gather job (afterany: it runs although a task failed) wrote missing.txt.
  EXPECT_EQ(ReadFile(dir / "summary" / "missing.txt"),
            "1 failed exit 4: controller 'fault_test' failed at t = 0.50 s (step 5): it threw: injected fault\n");
}

}  // namespace
}  // namespace mixsim::testing
