// Reads `plant.road.track` of a world file (docs/worlds.md) strictly, with the same
// file:line:col messages as the rest of the loader.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "sim/track.h"
#include "common/yaml_params.h"

namespace mixsim {

TrackSpec ReadTrackSpec(const YAML::Node& node, const std::string& path, const YamlSource& src);

}  // namespace mixsim
