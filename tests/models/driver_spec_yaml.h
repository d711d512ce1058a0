// Reads an `hv.driver` map written inline as YAML, as a world at worlds/w.yaml would give it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "common/yaml_params.h"
#include "models/driver_factory.h"
#include "tests/testing/error_of.h"

namespace mixsim::test_support {

inline DriverSpec ReadDriverYaml(const std::string& yaml) {
  YamlSource src;
  src.file = "w.yaml";
  src.base_dir = std::string(MIXSIM_SOURCE_DIR) + "/worlds";
  return ReadDriverSpec(MapToParams(YAML::Load(yaml), "hv.driver", src));
}

// The exact message a bad `hv.driver` map gives, or "(no error)".
inline std::string DriverYamlError(const std::string& yaml) {
  return ErrorOf([&] { ReadDriverYaml(yaml); });
}

}  // namespace mixsim::test_support
