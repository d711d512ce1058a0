// The plugin's only exported symbol: its descriptor (controllers/api/controller.h).
#include "controllers/acc/acc.h"

MIXSIM_DEFINE_CONTROLLER("acc", "1.0.0", &mixsim::CreateAcc)
