#include "app/command.h"

namespace mixsim {

void AddWorldArgs(CLI::App* cmd, WorldArgs* a) {
  cmd->add_option("world", a->world, "World file (YAML)")->required();
  cmd->add_option("--set", a->sets, "Override a world value: key.path=value (repeatable)");
  cmd->add_option("--plugin-dir", a->plugin_dirs,
                  "Directory searched first for controller plugins (repeatable)");
}

void AddOutOption(CLI::App* cmd, std::string* dir, const std::string& description) {
  cmd->add_option("--out", *dir, description)->check([](const std::string& s) {
    return s.empty() ? std::string("expected a directory path, got ''") : std::string();
  });
}

}  // namespace mixsim
