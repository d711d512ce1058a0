// The plugin's only exported symbol: its descriptor (controllers/api/controller.h).
#include "controllers/cacc/cacc.h"

MIXSIM_DEFINE_CONTROLLER("cacc", "1.0.0", &mixsim::CreateCacc)
