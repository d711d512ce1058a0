#include "models/arx/arx_driver.h"

#include <algorithm>

namespace mixsim {
namespace {

History4 Load(const std::vector<double>& m, int at) { return {m[at], m[at + 1], m[at + 2], m[at + 3]}; }

void Store(const History4& h, int at, std::vector<double>* m) {
  std::copy(h.begin(), h.end(), m->begin() + at);
}

}  // namespace

void ArxMemory::Reset(double hv_v0_mps, double front_v0_mps, std::vector<double>* m) {
  m->assign(kSize, 0.0);
  std::fill(m->begin() + kY, m->begin() + kY + 4, hv_v0_mps);
  std::fill(m->begin() + kU, m->begin() + kU + 4, front_v0_mps);
  (*m)[kOut] = hv_v0_mps;
}

double ArxMemory::Advance(const ArxCoefficients& arx, double front_v_mps, std::vector<double>* m) {
  History4 y = Load(*m, kY), u = Load(*m, kU);
  PushHistory(&u, front_v_mps);  // now u[0] = v^{N_a}_k
  // v^H_{k+1} from v^H_{k..k-3} and v^{N_a}_{k..k-3}: eq. (2) shifted by one step.
  const double v_next = ArxPredict(arx, y, u);
  PushHistory(&y, v_next);
  Store(y, kY, m);
  Store(u, kU, m);
  return v_next;
}

void ArxDriver::Reset(const DriverInput& at_start, DriverState* s) const {
  ArxMemory::Reset(at_start.v_mps, at_start.front_v_mps, &s->memory);
}

DesiredMotion ArxDriver::Step(const DriverInput& in, DriverState* s) const {
  DesiredMotion d;
  d.v_start_mps = s->memory[ArxMemory::kOut];
  d.v_end_mps = std::max(0.0, ArxMemory::Advance(arx_, in.front_v_mps, &s->memory));
  d.a_mps2 = (d.v_end_mps - d.v_start_mps) / in.dt_s;
  s->memory[ArxMemory::kOut] = d.v_end_mps;
  return d;
}

}  // namespace mixsim
