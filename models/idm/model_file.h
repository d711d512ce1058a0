// The human model file of the `idm` driver (format mixsim-human-model, version 1):
// a pooled IDM profile, one profile per driver of the training logs, the vehicle
// limits the fit assumed, the Ornstein-Uhlenbeck calibration of sample mode and the
// provenance (runs, seed, optimiser, loss). Written by `mixsim train --type idm`;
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

namespace YAML {
class Node;
}

namespace mixsim {

struct YamlSource;

inline constexpr std::string_view kHumanModelFormat = "mixsim-human-model";
inline constexpr int kHumanModelVersion = 1;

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
  std::vector<std::string> profile_keys;   // the keys a driver profile refits
  double coverage_target = 0.94;           // the OU calibration's training coverage target
  double train_coverage_2sigma = 0.0;      // what the shipped OU reached on the training runs
  int ensemble_members = 100;
};

struct HumanModel {
  IdmParams pooled;
  std::map<std::string, IdmParams> profiles;  // by driver initials
  DriverAccelLimits limits;
  OuParams ou;
  HumanModelProvenance provenance;
};

std::string HumanModelToYaml(const HumanModel& model);
// Strict: wrong format or version, unknown, missing or duplicate keys, non-numbers and
// values out of range throw ConfigError "source:line:col: key.path: ...".
HumanModel HumanModelFromYaml(std::string_view yaml, const std::string& source);
HumanModel ReadHumanModel(const std::string& path);

// For model files that hold a HumanModel and more (driver type gap_learned): the
// sections above (vehicle, pooled, profiles, stochastic, provenance) as YAML text, and
// a strict reader of a file of `kind` whose `read_extra` reads the extra top-level
// maps (models/ only: it sees yaml-cpp's nodes).
std::string HumanModelSectionsYaml(const HumanModel& model);
struct HumanModelFileKind {
  std::string_view format;
  int version = 1;
  std::vector<std::string> extra_sections;  // required top-level maps beyond the idm ones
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
