// Two run directories against each other under the reproducibility contract
// (common/reproducibility.h, docs/reliability.md): the same set-up (manifest.json), the
// same trajectory.csv rows and columns with every number within its unit's tolerance,
// the same metrics.json but its wall-clock keys, and plan.csv when the runs wrote one.
// timing.csv holds wall-clock times only and is left out. `mixsim diff` prints this.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/reproducibility.h"

namespace mixsim {

struct RunDiff {
  bool byte_identical = false;  // every compared file, byte for byte
  // The first disagreement ("b/trajectory.csv:413:11: hv_p_m at t_s = 41.2: ..."), or
  // nothing when the runs agree within the contract.
  std::optional<std::string> difference;
  std::string summary;  // what was compared: "trajectory.csv (1301 rows, 20 columns), ..."
  // The largest difference of every numeric trajectory column and metric that differs
  // (`mixsim diff --report`), trajectory.csv's first, then metrics.json's.
  std::vector<repro::LargestDifference> largest;
};

// The precision of a plant's numbers (plant.type): Bullet's are single precision.
repro::Precision PlantPrecision(const std::string& plant);

// Throws ConfigError for a directory that is not a run directory or a file that does
// not parse ("a/metrics.json: cannot read the file").
RunDiff DiffRunDirectories(const std::string& actual_dir, const std::string& expected_dir);

}  // namespace mixsim
