// The nominal MPC of Sec. VI-A: eq. (17) with the ARX prediction alone (no GP
// offset, no variance, no tightening). The nominal_mpc plugin only registers this
// factory; tests call it directly.
#pragma once

#include <memory>

#include "controllers/api/controller.h"

namespace mixsim {

// Reads MpcConfig strictly from `params`; throws ConfigError for bad values and
// unknown keys.
std::unique_ptr<Controller> CreateNominalMpc(const ControllerContext& ctx, const Params& params);

}  // namespace mixsim
