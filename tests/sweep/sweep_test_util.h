// Shared by the sweep CLI tests (local and Slurm): sweep files written into a test's
// directory, and what a sweep directory says about its runs.
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "app/sweep/sweep_dir.h"
#include "tests/app/mixsim_process.h"

namespace mixsim::testing {

inline void WriteText(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

// `runs` runs of the emergency-braking world for `duration_s`, nominal MPC, sampled
// humans, seeds 1..runs.
inline std::string BrakingSweep(int runs, int duration_s) {
  return "name: test\nworld: " + std::string(MIXSIM_SOURCE_DIR) + "/worlds/emergency_braking.yaml\n" +
         "set: {duration_s: " + std::to_string(duration_s) + ", hv.driver.mode: sample}\n" +
         "seeds: {count: " + std::to_string(runs) + "}\n";
}

// A world driven by the fault_test plugin and a sweep of two runs: at_step 1000 never
// faults (a complete run), at_step 5 throws (a failed run, exit 4).
inline std::string FaultSweep(const std::filesystem::path& dir) {
  WriteText(dir / "fault_world.yaml",
            "name: fault\ndt_s: 0.1\nduration_s: 2\n"
            "platoon: {length_m: 5, limits: {v_min_mps: 0, v_max_mps: 30, a_min_mps2: -4, a_max_mps2: 2},\n"
            "          avs: [{p0_m: 0, v0_mps: 10}, {p0_m: -20, v0_mps: 10}]}\n"
            "hv: {p0_m: -40, v0_mps: 10, length_m: 5, limits: none,\n"
            "     driver: {type: arx, c: [-1, 0, 0, 0], b: [0, 0, 0, 0]}}\n"
            "reference: {type: steps, initial_mps: 10}\n"
            "controller: {name: fault_test, params: {fault: throw, at_step: 0}}\n");
  return "name: fault\nworld: fault_world.yaml\nplugin_dirs: [" + std::string(MIXSIM_TEST_PLUGIN_DIR) + "]\n" +
         "axes: [{key: controller.params.at_step, values: [1000, 5]}]\nseeds: [1]\n";
}

// How often each run index was started (events.log).
inline std::map<int, int> Starts(const std::filesystem::path& dir) {
  std::map<int, int> n;
  for (int i : sweep::StartedRuns(dir.string())) ++n[i];
  return n;
}

inline int CompleteRuns(const std::filesystem::path& dir, int runs) {
  int n = 0;
  for (int i = 0; i < runs; ++i) n += sweep::StateOf(dir.string(), i) == sweep::RunState::kComplete;
  return n;
}

// Hidden temporaries anywhere under runs/ (an interrupted run must leave none).
inline int Debris(const std::filesystem::path& dir) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / sweep::kRunsDir)) {
    n += e.path().filename().string().front() == '.';
  }
  return n;
}

}  // namespace mixsim::testing
