// Reads a world file strictly: unknown keys, wrong types, out-of-range values and
// duplicate keys are ConfigErrors "file:line:col: key.path: what; expected …, got …".
#pragma once

#include <string>
#include <vector>

#include "sim/world_spec.h"

namespace mixsim {

// `overrides` are --set assignments "key.path=value", applied before validation.
WorldSpec LoadWorld(const std::string& path, const std::vector<std::string>& overrides = {});

// The same from text (tests write small worlds inline). `display_name` appears in
// messages; relative paths in the world resolve against `base_dir`.
WorldSpec ParseWorld(const std::string& text, const std::string& display_name,
                     const std::string& base_dir,
                     const std::vector<std::string>& overrides = {});

}  // namespace mixsim
