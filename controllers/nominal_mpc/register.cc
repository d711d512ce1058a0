// nominal_mpc: the baseline MPC of the paper (Sec. VI-A), eq. (17) with the ARX
// HV prediction only. The controller lives in controllers/mpc/ (shared with
// gp_mpc); this file only registers it.
#include "controllers/api/controller.h"
#include "controllers/mpc/nominal.h"

MIXSIM_DEFINE_CONTROLLER("nominal_mpc", "1.0.0", &mixsim::CreateNominalMpc)
