// The plugin's only exported symbol: its descriptor (controllers/api/controller.h).
#include "controllers/wave_damper/wave_damper.h"

MIXSIM_DEFINE_CONTROLLER("pi_saturation", "1.0.0", &mixsim::CreatePiSaturation)
