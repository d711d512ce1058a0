// ns per DriverModel::Step of the idm and gap_learned drivers (mean and sample mode,
// the default = shipped pooled profile's parameters; gap_learned with a 19-feature
// correction of non-zero weights), on a synthetic stop-and-go leader at dt = 0.1 s, and
// ns per Correction::Predict (mean and variance, what the GP-MPC will call).
// Run: build/release/bin/driver_bench [steps]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "models/gap_learned/gap_learned_driver.h"
#include "models/idm/idm_driver.h"

namespace {

// The default basis with weights and a covariance that are not zero.
mixsim::Correction BenchCorrection() {
  const mixsim::CorrectionBasis b;
  const auto d = static_cast<std::size_t>(b.FeatureCount());
  std::vector<double> w(d), cov(d * d, 0.0);
  for (std::size_t i = 0; i < d; ++i) {
    w[i] = 0.01 * static_cast<double>(i) - 0.05;
    cov[i * d + i] = 1e-3;
  }
  return mixsim::Correction(b, w, cov, 0.5);
}

double NsPerStep(bool sample, bool learned, long steps) {
  mixsim::IdmDriverOptions o;
  o.sample = sample;
  const mixsim::IdmDriver idm(o);
  const mixsim::GapLearnedDriver learned_driver(o, BenchCorrection());
  const mixsim::DriverModel& d = learned ? static_cast<const mixsim::DriverModel&>(learned_driver) : idm;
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

double NsPerPredict(long calls) {
  const mixsim::Correction c = BenchCorrection();
  double sink = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < calls; ++k) {
    const double x = static_cast<double>(k % 1000);
    const mixsim::CorrectionPrediction p = c.Predict({5.0 + 0.04 * x, -4.0 + 0.008 * x, 0.03 * x});
    sink += p.mean_mps2 + p.var_mps4;
  }
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
  if (sink == 12345.678) std::printf("#");
  return ns / static_cast<double>(calls);
}

}  // namespace

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 2000000;
  std::printf("idm driver, %ld steps: mean %.1f ns/Step, sample %.1f ns/Step\n", steps,
              NsPerStep(false, false, steps), NsPerStep(true, false, steps));
  std::printf("gap_learned driver, %ld steps: mean %.1f ns/Step, sample %.1f ns/Step\n", steps,
              NsPerStep(false, true, steps), NsPerStep(true, true, steps));
  std::printf("gap_learned correction, %ld calls: Predict (mean + variance, 19 features) %.1f ns\n", steps,
              NsPerPredict(steps));
  return 0;
}
