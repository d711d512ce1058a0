#include "models/arx_gp/training.h"

#include <stdexcept>

#include "common/format.h"

namespace mixsim {

HvModel TrainHvModel(const std::vector<HitlRun>& runs, const HvTrainOptions& options,
                     HvTrainReport* report) {
  if (runs.empty()) throw std::invalid_argument("TrainHvModel: no runs");
  HvTrainReport local;
  HvTrainReport& rep = report != nullptr ? *report : local;
  HvModelProvenance prov;
  std::vector<ResidualSet> sets;
  for (const HitlRun& run : runs) {
    sets.push_back(BuildResiduals(options.arx, run, options.residuals));
    prov.runs.push_back({run.name, run.rows_in_file, static_cast<int>(run.rows.size()),
                         static_cast<int>(sets.back().targets.size()), run.cut});
  }
  const ResidualSet all = ConcatResiduals(sets);
  rep.log.push_back("training set: " + std::to_string(all.targets.size()) +
                    " residual pairs from " + std::to_string(runs.size()) + " runs (every " +
                    std::to_string(options.residuals.subsample) +
                    "th pair from k = " + std::to_string(options.residuals.first_sample) + ")");

  ExactTrainOptions exact = options.exact;
  exact.seed = options.seed;
  rep.exact = TrainExactGp(all.inputs, all.targets, exact);
  const GpHyperparameters& h = rep.exact.hyp;
  rep.log.push_back("exact GP: l = (" + FormatShortest(h.length_scale[0]) + ", " + FormatShortest(h.length_scale[1]) +
                    ") m/s, sigma_f = " + FormatShortest(h.signal_std) +
                    " m/s, sigma_n = " + FormatShortest(h.noise_std) + " m/s, log likelihood " +
                    FormatShortest(rep.exact.log_marginal_likelihood) + " (" +
                    std::to_string(rep.exact.restarts.size()) + " restarts, " +
                    std::to_string(rep.exact.evaluations) + " evaluations)");

  FitcTrainOptions fitc = options.fitc;
  fitc.seed = options.seed;
  rep.fitc = TrainFitcInducing(all.inputs, all.targets, h, fitc);
  rep.log.push_back("FITC: " + std::to_string(fitc.inducing_points) +
                    " inducing inputs, log likelihood " +
                    FormatShortest(rep.fitc.log_marginal_likelihood_initial) + " (k-means) -> " +
                    FormatShortest(rep.fitc.log_marginal_likelihood) + " (" + rep.fitc.status + ", " +
                    std::to_string(rep.fitc.evaluations) + " evaluations)");

  prov.seed = options.seed;
  prov.first_sample = options.residuals.first_sample;
  prov.subsample = options.residuals.subsample;
  prov.offset = options.residuals.offset;
  prov.restarts = exact.restarts;
  prov.inducing_points = fitc.inducing_points;
  prov.exact_log_marginal_likelihood = rep.exact.log_marginal_likelihood;
  prov.fitc_log_marginal_likelihood = rep.fitc.log_marginal_likelihood;
  return HvModel(options.arx, h, all.inputs, all.targets, rep.fitc.inducing, std::move(prov),
                 fitc.fitc);
}
}  // namespace mixsim
