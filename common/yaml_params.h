// Turns yaml-cpp maps into mixsim::Params so that world files and controller
// parameters are read by the same strict ParamReader (types, ranges, unknown keys,
// file:line:col messages).
#pragma once

#include <set>
#include <string>

#include <yaml-cpp/yaml.h>

#include "common/params.h"

namespace mixsim {

struct YamlSource {
  std::string file;                 // as given by the user, used in messages
  std::string base_dir;             // directory of the file, for relative paths
  std::set<std::string> overridden; // key paths replaced by --set (no file position)
};

// 1-based mark of a node, or the --set origin when `key_path` was overridden.
SourceMark MarkOf(const YAML::Node& node, const std::string& key_path, const YamlSource& src);

// Flattens one map level. Scalars and lists of scalars become values; nested maps
// (and lists holding maps) become kMap entries that the caller reads with
// ParamReader::Use() and its own code. Throws ConfigError if `node` is not a map
// or a key repeats (yaml-cpp keeps the first silently).
Params MapToParams(const YAML::Node& node, const std::string& key_path, const YamlSource& src);

// Parses a whole YAML document: ConfigError "name:line:col: malformed YAML: ..." for
// bad syntax, "name:1:1: expected <what> (a YAML map), got an empty document" for none.
YAML::Node ParseYamlDocument(const std::string& text, const std::string& display_name, const std::string& what);

// Applies `key.path=value` to a parsed document: the value is parsed as YAML (so
// lists work), intermediate maps are created, numeric parts index sequences.
// Throws ConfigError for a malformed override.
void ApplyOverride(YAML::Node root, const std::string& assignment, YamlSource* src);

}  // namespace mixsim
