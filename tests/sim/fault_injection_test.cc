// Fault injection (issue 12): a controller plugin that throws, returns NaN or
// accelerations beyond the limits, sleeps past the step or aborts (tests/sim/plugins/
// fault_test.cc); an ill-conditioned GP in a model file; a reference CSV that ends early.
// Each gives a status, a count or a clear error: never a crash of the host, never a
// silently wrong number. docs/reliability.md, "Fault injection".
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/csv.h"
#include "common/run_files.h"
#include "models/arx_gp/model_file.h"
#include "sim/reference.h"
#include "sim/runner.h"
#include "sim/simulation.h"
#include "sim/world_loader.h"
#include "tests/testing/error_of.h"

namespace mixsim {
namespace {

namespace rf = run_files;
using test_support::ErrorOf;

const std::vector<std::string> kPlugins = {MIXSIM_TEST_PLUGIN_DIR};

std::string World(const std::string& params) {
  return R"(dt_s: 0.1
duration_s: 1
platoon:
  length_m: 5
  limits: {v_min_mps: 0, v_max_mps: 30, a_min_mps2: -4, a_max_mps2: 2}
  avs: [{p0_m: 0, v0_mps: 10}, {p0_m: -20, v0_mps: 10}]
hv:
  p0_m: -40
  v0_mps: 10
  length_m: 5
  limits: none
  driver: {type: arx, c: [-1, 0, 0, 0], b: [0, 0, 0, 0]}
reference: {type: steps, initial_mps: 10}
controller: {name: fault_test, params: {)" + params + "}}\n";
}

RunResult RunFault(const std::string& params) { return RunWorld(ParseWorld(World(params), "fault.yaml", "."), kPlugins); }

std::string FaultOf(const std::string& params) {
  try {
    RunFault(params);
  } catch (const ControllerFault& e) {
    return e.what();
  }
  return "(no fault)";
}

TEST(FaultInjection, AThrowingPluginStopsTheRunWithAClearError) {
  EXPECT_EQ(FaultOf("fault: throw, at_step: 3"),
            "controller 'fault_test' failed at t = 0.30 s (step 3): it threw: injected fault");
  EXPECT_EQ(FaultOf("fault: throw_int"),
            "controller 'fault_test' failed at t = 0.00 s (step 0): it threw something that is not a std::exception");
}

TEST(FaultInjection, NonFiniteAccelerationsStopTheRun) {
  EXPECT_EQ(FaultOf("fault: nan, at_step: 5"),
            "controller 'fault_test' failed at t = 0.50 s (step 5): it returned a non-finite acceleration for av2 (nan)");
  EXPECT_EQ(FaultOf("fault: inf"),
            "controller 'fault_test' failed at t = 0.00 s (step 0): it returned a non-finite acceleration for av1 (-inf)");
}

// Out of the limits: the plant clamps the command to the limits (sim/kinematic_plant.cc),
// logs the clamped command and counts the steps; no state leaves the limits. (The
// plugin's raw value is not logged: docs/reliability.md.)
TEST(FaultInjection, AccelerationsBeyondTheLimitsAreClampedAndLogged) {
  const RunResult r = RunFault("fault: limits, a_mps2: 1000000");
  const CsvTable t = CsvTable::Parse(r.files.at(rf::kTrajectoryCsv), "trajectory.csv");
  const int cmd = t.Require("av1_a_cmd_mps2", ""), real = t.Require("av1_a_mps2", "");
  for (std::size_t k = 0; k + 1 < t.num_rows(); ++k) {
    EXPECT_EQ(t.Number(k, cmd), 2.0);
    EXPECT_LE(t.Number(k, real), 2.0 + 1e-9);
  }
  const RunResult low = RunFault("fault: limits, a_mps2: -1000");
  const CsvTable tl = CsvTable::Parse(low.files.at(rf::kTrajectoryCsv), "trajectory.csv");
  EXPECT_GE(tl.Number(0, tl.Require("av2_a_mps2", "")), -4.0 - 1e-9);
  // Every step from at_step 0 on was clamped; a controller within the limits never is.
  EXPECT_EQ(r.metrics.clamped_steps, r.metrics.steps);
  EXPECT_EQ(low.metrics.clamped_steps, low.metrics.steps);
  EXPECT_EQ(RunFault("fault: limits, a_mps2: 1.5").metrics.clamped_steps, 0);
  EXPECT_EQ(RunFault("fault: limits, a_mps2: 1000000, at_step: 4").metrics.clamped_steps, r.metrics.steps - 4);
}

// The simulator is not real time: a slow step slows the run and is measured in
// timing.csv (controller_time_s), one row per step.
TEST(FaultInjection, AStepThatSleepsPastDtIsMeasured) {
  const RunResult r = RunFault("fault: sleep, sleep_s: 0.15, at_step: 8");
  const CsvTable t = rf::ReadCsvWithHeader(r.files.at(rf::kTimingCsv), "timing.csv", rf::TimingColumns());
  int over = 0;
  for (std::size_t k = 0; k < t.num_rows(); ++k) over += t.Number(k, 1) >= 0.15 ? 1 : 0;
  EXPECT_EQ(over, 2);  // steps 8 and 9 of 10
}

// A plugin runs in the host process: abort() ends it, and no in-process host can stop
// that (docs/reliability.md). The test states it rather than pretending otherwise.
TEST(FaultInjectionDeathTest, APluginThatAbortsEndsTheProcess) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(RunFault("fault: abort, at_step: 2"), "");
}

// A GP whose inducing inputs coincide and whose noise is tiny: the FITC matrices are
// singular to working precision.
// It loads (the factorisations add jitter), and both GPs predict finite numbers with
// a non-negative variance, at the training point and away from it.
TEST(FaultInjection, AnIllConditionedGpPredictsFiniteNumbers) {
  std::ifstream in(std::string(MIXSIM_SOURCE_DIR) + "/tests/sim/data/ill_conditioned_gp.yaml");
  std::stringstream text;
  text << in.rdbuf();
  const HvModel model = HvModelFromYaml(text.str(), "gp.yaml");
  for (GpKind kind : {GpKind::kExact, GpKind::kFitc}) {
    for (double v : {10.0, 0.0, 25.0}) {
      const GpPrediction p = model.Correction(kind, v, v, nullptr);
      EXPECT_TRUE(std::isfinite(p.mean)) << GpKindName(kind) << " at " << v;
      EXPECT_TRUE(std::isfinite(p.latent_var) && p.latent_var >= 0.0) << GpKindName(kind) << " at " << v;
    }
  }
}

// Ends early: a profile is held at its last sample (sim/reference.h); a file cut
// inside a row is a located error.
TEST(FaultInjection, AReferenceCsvThatEndsEarly) {
  const ReferenceProfile p = ReferenceProfile::Linear({0.0, 1.0}, {10.0, 12.0});
  EXPECT_EQ(p.At(100.0), 12.0);
  const std::string path = (std::filesystem::temp_directory_path() / "mixsim_fault_ref.csv").string();
  std::ofstream(path) << "t_s,v_mps\n0,10\n1,";
  EXPECT_EQ(ErrorOf([&] { ReadProfileCsv(path); }), path + ":3:3: v_mps: expected a finite number, got ''");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace mixsim
