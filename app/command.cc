#include "app/command.h"

namespace mixsim {

void AddWorldArgs(CLI::App* cmd, WorldArgs* a) {
  cmd->add_option("world", a->world, "World file (YAML)")->required();
  cmd->add_option("--set", a->sets, "Override a world value: key.path=value (repeatable)");
  cmd->add_option("--plugin-dir", a->plugin_dirs,
                  "Directory searched first for controller plugins (repeatable)");
}

}  // namespace mixsim
