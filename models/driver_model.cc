#include "models/driver_model.h"

#include <algorithm>

namespace mixsim {

void ArxDriver::Reset(double hv_v0_mps, double last_av_v0_mps) {
  y_.fill(hv_v0_mps);
  u_.fill(last_av_v0_mps);
}

double ArxDriver::Step(double last_av_v_mps) {
  PushHistory(&u_, last_av_v_mps);  // now u_[0] = v^{N_a}_k
  // v^H_{k+1} from v^H_{k..k-3} and v^{N_a}_{k..k-3}: eq. (2) shifted by one step.
  const double v_next = ArxPredict(arx_, y_, u_);
  PushHistory(&y_, v_next);
  return std::max(0.0, v_next);
}

}  // namespace mixsim
