// ns per DriverModel::Step of the idm driver (mean and sample mode, the shipped pooled
// profile's parameters), on a synthetic stop-and-go leader at dt = 0.1 s.
// Run: build/ci/bin/driver_bench [steps]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "models/idm/idm_driver.h"

namespace {

double NsPerStep(bool sample, long steps) {
  mixsim::IdmDriverOptions o;
  o.sample = sample;
  const mixsim::IdmDriver d(o);
  mixsim::DriverState s;
  mixsim::DriverInput in;
  in.gap_m = 20.0;
  d.Reset(in, &s);
  double v = 0.0, gap = 20.0, sink = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) {
    const double lead = 10.0 + 8.0 * std::sin(0.01 * static_cast<double>(k));
    in.v_mps = v;
    in.front_v_mps = lead;
    in.gap_m = gap;
    const mixsim::DesiredMotion m = d.Step(in, &s);
    gap += (lead - m.v_end_mps) * 0.1;
    v = m.v_end_mps;
    sink += m.a_mps2;
  }
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
  if (sink == 12345.678) std::printf("#");
  return ns / static_cast<double>(steps);
}

}  // namespace

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 2000000;
  std::printf("idm driver, %ld steps: mean %.1f ns/Step, sample %.1f ns/Step\n", steps, NsPerStep(false, steps),
              NsPerStep(true, steps));
  return 0;
}
