// Prediction cost of the exact GP and of FITC (Sec. IV-B: 0.0037 s vs 0.00021 s per
// prediction, 18x) on the residual data of the six bundled HITL runs.
//
// The exact GP holds every 5th residual pair of the six runs (collisions cut), ~1600
// points, the paper's "about 20 %". Its hyperparameters are fitted on every 25th pair so
// that the benchmark starts in about a second (prediction cost does not depend on their
// values); FITC inherits them and gets 20 inducing inputs (k-means + FITC likelihood).
// Pass a model file (mixsim train output) as the first argument to time that instead.
//
// Usage: gp_bench [model.yaml]
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "models/gp.h"
#include "models/gp_train.h"
#include "models/hitl_data.h"
#include "models/arx_gp/model_file.h"

namespace {

using mixsim::GpKind;
using Clock = std::chrono::steady_clock;

volatile double g_sink = 0.0;  // keeps the timed predictions from being optimised away

// Nanoseconds per call of f(i) over `reps` passes of n queries.
template <typename F>
double NsPerCall(int n, int reps, F&& f) {
  double acc = 0.0;
  for (int i = 0; i < n; ++i) acc += f(i);  // warm-up
  const auto t0 = Clock::now();
  for (int r = 0; r < reps; ++r)
    for (int i = 0; i < n; ++i) acc += f(i);
  const auto t1 = Clock::now();
  g_sink = acc;
  return std::chrono::duration<double, std::nano>(t1 - t0).count() /
         (static_cast<double>(n) * reps);
}

mixsim::HvModel BuildModel() {
  const char* names[] = {"scenario1_driverYN", "scenario1_driverZH", "scenario2_driverRZ",
                         "scenario2_driverZH", "scenario3_driverRZ", "scenario3_driverZH"};
  std::vector<mixsim::HitlRun> runs;
  for (const char* n : names) {
    runs.push_back(
        mixsim::LoadHitlRun(std::string(MIXSIM_SOURCE_DIR) + "/data/hitl/" + n + ".csv"));
  }
  const mixsim::ArxCoefficients arx = mixsim::ArxCoefficients::Paper();
  std::vector<mixsim::ResidualSet> fit_sets, sets;
  for (const mixsim::HitlRun& r : runs) {
    fit_sets.push_back(mixsim::BuildResiduals(arx, r, {4, 25, 0}));
    sets.push_back(mixsim::BuildResiduals(arx, r, {4, 5, 0}));
  }
  const mixsim::ResidualSet fit = mixsim::ConcatResiduals(fit_sets);
  const mixsim::ResidualSet all = mixsim::ConcatResiduals(sets);
  mixsim::ExactTrainOptions eo;
  eo.restarts = 2;
  const mixsim::GpHyperparameters hyp = mixsim::TrainExactGp(fit.inputs, fit.targets, eo).hyp;
  const mixsim::FitcTrainResult fitc = mixsim::TrainFitcInducing(all.inputs, all.targets, hyp, {});
  return mixsim::HvModel(arx, hyp, all.inputs, all.targets, fitc.inducing);
}

}  // namespace

int main(int argc, char** argv) {
  const mixsim::HvModel model = argc > 1 ? mixsim::ReadHvModel(argv[1]) : BuildModel();
  // Queries: speeds where the platoon drives, on a 0.25 m/s grid over [0, 25]^2 m/s.
  std::vector<double> hv, av;
  for (double a = 0.0; a <= 25.0; a += 0.25)
    for (double b = 0.0; b <= 25.0; b += 0.25) {
      hv.push_back(a);
      av.push_back(b);
    }
  const int nq = static_cast<int>(hv.size());
  mixsim::GpWorkspace wf = model.MakeWorkspace(GpKind::kFitc);
  mixsim::GpWorkspace we = model.MakeWorkspace(GpKind::kExact);
  auto both = [&](GpKind k, mixsim::GpWorkspace* ws) {
    return [&model, &hv, &av, k, ws](int i) {
      const mixsim::GpPrediction p = model.Correction(k, hv[i], av[i], ws);
      return p.mean + p.latent_var;
    };
  };
  auto mean = [&](GpKind k, mixsim::GpWorkspace* ws) {
    return [&model, &hv, &av, k, ws](int i) { return model.CorrectionMean(k, hv[i], av[i], ws); };
  };
  const double fitc_both = NsPerCall(nq, 200, both(GpKind::kFitc, &wf));
  const double fitc_mean = NsPerCall(nq, 200, mean(GpKind::kFitc, &wf));
  const double exact_both = NsPerCall(nq / 8, 1, both(GpKind::kExact, &we));
  const double exact_mean = NsPerCall(nq, 2, mean(GpKind::kExact, &we));

  std::printf("GP prediction cost: n = %d training points, m = %d inducing inputs, %d queries\n\n",
              static_cast<int>(model.training_targets().size()), model.fitc().num_inducing(), nq);
  std::printf("| GP | mean + variance [ns/point] | mean only [ns/point] |\n");
  std::printf("| --- | ---: | ---: |\n");
  std::printf("| FITC (m = %d) | %.0f | %.0f |\n", model.fitc().num_inducing(), fitc_both,
              fitc_mean);
  std::printf("| exact (n = %d) | %.0f | %.0f |\n",
              static_cast<int>(model.training_targets().size()), exact_both, exact_mean);
  std::printf("| ratio exact / FITC | %.0fx | %.0fx |\n", exact_both / fitc_both,
              exact_mean / fitc_mean);
  std::printf("\nPaper (Sec. IV-B, MATLAB): exact 3.7 ms, FITC 0.21 ms per prediction, 18x.\n");
  return 0;
}
