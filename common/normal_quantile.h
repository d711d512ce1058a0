// Φ⁻¹, the standard normal quantile: the GP-MPC tightening of (14)/(16)/(17g), the
// sweeps' confidence intervals.
#pragma once

namespace mixsim {

// For p in (0, 1): Acklam's rational approximation (relative error < 1.2e-9) refined
// by one Halley step on erfc, which brings it to double precision.
double NormalQuantile(double p);

}  // namespace mixsim
