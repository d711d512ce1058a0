// `mixsim sweep plan`: a sweep file expanded into a plan, every distinct world set-up
// loaded once to check it, and the inputs hashed.
#pragma once

#include <string>

#include "app/sweep/sweep_dir.h"
#include "app/sweep/sweep_spec.h"

namespace mixsim::sweep {

// Throws ConfigError for a world a run of the sweep cannot load, naming the run.
Plan MakePlan(const SweepSpec& spec);

}  // namespace mixsim::sweep
