// `mixsim train --type residual_gp`: the hyperparameters of the residual acceleration
// (residual_gp.h) learned on the HITL logs against one profile of a human model (the
// controller's prior). On every logged step the model is driven by what the human saw
// (the logged own speed, the logged last AV and gap: teacher forcing) and
//   y_k = (v_{k+1} - v_k) / dt_k - a_model,k
// is the residual at the input x_k the model perceived (its reaction delay included).
// Steps at a standstill are left out (a stopped car's residual is censored: it cannot
// reverse), and every `subsample`-th step is kept. Each run is one human on one day: its
// residual is a draw of f plus eta plus white noise,
//   y_run ~ N(0, K_SE(X, X) + sigma_eta^2 exp(-|t - t'| / theta) + sigma_eps^2 I),
// independent between runs, so the fitted sigma_f holds how much humans differ from the
// prior and from each other, and sigma_eta, theta what one human does unexplained. The
// summed negative log marginal likelihood (exact GP per run) is minimised by NLopt
// LN_BOBYQA over the log hyperparameters within physical bounds, from three starts.
#pragma once

#include <string>
#include <vector>

#include "models/hitl_data.h"
#include "models/idm/idm_driver.h"
#include "models/residual_gp/model_file.h"

namespace mixsim {

struct ResidualGpTrainOptions {
  int subsample = 5;
  // eta's sigma and theta held at the prior's OU (its stochastic part, fitted in closed
  // loop on rollouts of the same logs) instead of learned here: one-step acceleration
  // residuals, differentiated from logged speeds, confound eta's timescale with the logs'
  // differentiation noise (learned here: theta = 0.51 s against 4 s in closed loop), and
  // a fast eta makes the predictive distribution too wide a few steps ahead.
  bool eta_from_prior = true;
  // With eta from the prior, the white noise the likelihood fits is the logs' noise of
  // differentiated speeds (1.45 m/s^2, where eta learned here took it as a fast OU): it is
  // recorded in the provenance, and the model's white noise on the human's acceleration,
  // which the filter adds every step, is this floor instead (as for eta alone, gp_mpc.h).
  double online_white_std_mps2 = 0.01;
  double car_length_m = 5.0;  // logged gap - this = the bumper-to-bumper gap (closed_loop.h)
  double lead_a_min_mps2 = -8.0, lead_a_max_mps2 = 4.0;
  // The inducing grid: about one length scale apart over the gaps and speeds the worlds
  // drive (60 inputs, within the online budget kMaxInducing).
  std::vector<double> grid_gap_m = {5.0, 10.0, 18.0, 30.0, 50.0};
  std::vector<double> grid_v_mps = {0.0, 6.0, 12.0, 18.0, 25.0, 33.0};
  std::vector<double> grid_rel_speed_mps = {-2.5, 2.5};
  int max_evaluations = 600;  // per start
};

// The residual samples of one run.
struct ResidualSamples {
  std::string run;
  std::vector<ResidualInput> x;
  std::vector<double> t_s, y_mps2;
};

std::vector<ResidualSamples> ResidualSamplesOf(const IdmHuman& prior, const std::vector<HitlRun>& runs,
                                               const ResidualGpTrainOptions& options);
// The summed negative log marginal likelihood of `data` under `params` (inducing unused).
double ResidualNegLogLikelihood(const ResidualGpParams& params, const std::vector<ResidualSamples>& data);

ResidualGpModel TrainResidualGp(const IdmHuman& prior, const std::string& prior_file, const std::string& prior_profile,
                                const std::vector<HitlRun>& runs, const ResidualGpTrainOptions& options,
                                std::vector<std::string>* log);

}  // namespace mixsim
