// The human model file of the `idm` driver (format mixsim-human-model, version 2):
// a pooled IDM profile, one profile per driver of the training logs, the population of
// drivers (models/idm/population.h), the vehicle limits the fit assumed, the
// Ornstein-Uhlenbeck calibration of sample mode and the provenance (runs, seed,
// optimiser, loss, the keys held fixed). Version 1 files (no population, no
// provenance.fixed_keys) are still read; they have no population to sample from. Written by `mixsim train --type idm`;
// numbers are shortest round-trip text, so a reloaded model drives bit for bit as the
// saved one did. models/human_hitl.yaml is the shipped one.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "models/idm/idm_driver.h"
#include "models/idm/population.h"

namespace YAML {
class Node;
}

namespace mixsim {

struct YamlSource;

inline constexpr std::string_view kHumanModelFormat = "mixsim-human-model";
inline constexpr int kHumanModelVersion = 2;
inline constexpr int kHumanModelOldestVersion = 1;

struct HumanModelRun {
  std::string file;    // as given to train, without directories
  std::string driver;  // from scenario<S>_driver<D>.csv; empty when the name has none
  int rows_in_file = 0;
  int rows_used = 0;
  bool cut_at_collision = false;
};

struct HumanModelProvenance {
  std::vector<HumanModelRun> runs;
  std::uint64_t seed = 42;
  std::string algorithm;                   // the optimiser chain, e.g. "GN_CRS2_LM + LN_BOBYQA"
  std::string loss;                        // the closed-loop loss, in words
  double pooled_loss = 0.0;                // its value at the pooled optimum
  std::vector<std::string> profile_keys;   // the keys a driver profile refits (the population's)
  std::vector<std::string> fixed_keys;     // the keys held at their pooled value, not fitted (version 2)
  double coverage_target = 0.94;           // the OU calibration's training coverage target
  double train_coverage_2sigma = 0.0;      // what the shipped OU reached on the training runs
  int ensemble_members = 100;
};

struct HumanModel {
  IdmParams pooled;
  std::map<std::string, IdmParams> profiles;  // by driver initials
  IdmPopulation population;                   // empty keys: none (a version 1 file)
  DriverAccelLimits limits;
  OuParams ou;
  HumanModelProvenance provenance;
};

std::string HumanModelToYaml(const HumanModel& model);
// Strict: wrong format or version, unknown, missing or duplicate keys, non-numbers and
// values out of range throw ConfigError "source:line:col: key.path: ...". Writes version 2;
// reads 1 and 2.
HumanModel HumanModelFromYaml(std::string_view yaml, const std::string& source);
HumanModel ReadHumanModel(const std::string& path);

// For model files that hold a HumanModel and more (driver type gap_learned): the
// sections above (vehicle, pooled, profiles, stochastic, provenance) as YAML text, and
// a strict reader of a file of `kind` whose `read_extra` reads the extra top-level
// maps (models/ only: it sees yaml-cpp's nodes).
std::string HumanModelSectionsYaml(const HumanModel& model);
// Both formats went to version 2 together (the population); file version v holds the
// idm sections of mixsim-human-model version v.
struct HumanModelFileKind {
  std::string_view format;
  int version = kHumanModelVersion;          // the newest, which is written
  std::vector<std::string> extra_sections;  // required top-level maps beyond the idm ones
  int oldest_version = kHumanModelOldestVersion;  // the oldest still read
};
using ExtraSectionsReader = std::function<void(const YAML::Node& root, const YamlSource& src)>;
HumanModel HumanModelFromYaml(std::string_view yaml, const std::string& source, const HumanModelFileKind& kind,
                              const ExtraSectionsReader& read_extra);

// The `format:` of a YAML model file (either kind), or nullopt when it has none.
// Throws ConfigError when the file cannot be read or is not YAML.
std::optional<std::string> ModelFileFormat(const std::string& path);

// "scenario2_driverRZ.csv" -> "RZ"; "" when the name does not follow the pattern.
std::string DriverOfRunName(std::string_view file_name);

}  // namespace mixsim
