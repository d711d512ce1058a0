// gp_mpc: the paper's GP-MPC (eq. 17 with the learned HV model); see gp_mpc.h.
#include "controllers/api/controller.h"
#include "controllers/gp_mpc/gp_mpc.h"

MIXSIM_DEFINE_CONTROLLER("gp_mpc", "1.0.0", &mixsim::CreateGpMpc)
