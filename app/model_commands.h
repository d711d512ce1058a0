// `mixsim train` and `mixsim evaluate`: the learned human-driver model.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mixsim {

struct TrainArgs {
  std::string type = "arx_gp";  // arx_gp | idm | gap_learned | residual_gp
  std::vector<std::string> runs;
  std::string out;
  int inducing = 20;
  int subsample = 5;
  std::string eta = "prior";  // residual_gp: eta from the prior's OU, or learned
  int restarts = 5;
  std::uint64_t seed = 1;
  bool seed_given = false;  // idm's and gap_learned's default seed is 42 (docs/hv_model.md)
  bool keep_collisions = false;
  // gap_learned: the correction's selection grids (empty: the defaults of GapLearnedTrainOptions).
  std::vector<double> speed_gains_per_s, gap_gains_per_s2, ridges;
  // residual_gp: the human model file (and profile) the residual is taken against.
  std::string prior;
  std::string prior_profile = "pooled";
};
int TrainCommand(const TrainArgs& a);

struct EvaluateArgs {
  std::string model;
  std::vector<std::string> runs;
  std::string json;
  bool leave_one_out = false;  // retrain without each run, evaluate on it
  bool keep_collisions = false;
  std::string profile = "pooled";  // idm and gap_learned models: pooled | auto
};
int EvaluateCommand(const EvaluateArgs& a);

}  // namespace mixsim
