// `mixsim evaluate` for idm models: the closed-loop protocol (models/closed_loop.h) on
// each run, pooled over runs, next to the paper's ARX (eq. 2, Sec. IV-A coefficients)
// on the same protocol; optionally leave-one-run-out (retrain without each run).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "models/closed_loop.h"
#include "models/hitl_data.h"
#include "models/idm/model_file.h"
#include "models/idm/training.h"

namespace mixsim {

enum class ProfileChoice { kPooled, kAuto };  // auto: the run's driver profile, else pooled

// The profile `choice` gives a run of `run_name`, and its name ("pooled" or initials).
const IdmParams& ProfileFor(const HumanModel& model, ProfileChoice choice, const std::string& run_name,
                            std::string* name = nullptr);

struct IdmRunScores {
  std::string file;
  std::string profile;  // the model's profile on this run
  ClosedLoopScores arx, model;
};

struct IdmEvaluationSet {
  std::vector<IdmRunScores> runs;
  ClosedLoopScores arx_pooled, model_pooled;
};

// Makes a model's driver for one of its profiles: mean mode, or sample mode (the OU of
// the model) seeded by `seed`. For the idm nominal model, or it plus a correction.
using ProfileDriverMaker =
    std::function<std::unique_ptr<const DriverModel>(const IdmParams& profile, bool sample, std::uint64_t seed)>;
ProfileDriverMaker IdmProfileDrivers(const HumanModel& model);

// Scores the drivers `make` gives for `model`'s profiles on `runs`; with the OU
// calibrated (sigma > 0) the ensemble coverage too.
IdmEvaluationSet EvaluateHumanModel(const HumanModel& model, const ProfileDriverMaker& make,
                                    const std::vector<HitlRun>& runs, ProfileChoice choice,
                                    const ClosedLoopOptions& options = {});
// EvaluateHumanModel with the idm drivers.
IdmEvaluationSet EvaluateIdmModel(const HumanModel& model, const std::vector<HitlRun>& runs,
                                  ProfileChoice choice, const ClosedLoopOptions& options = {});

// Leave-one-run-out: run i scored by a model trained (with `train`) on the others,
// with its pooled profile and with its profile for run i's driver (pooled when that
// driver has no other run).
struct IdmLeaveOneOut {
  IdmEvaluationSet pooled_profile, driver_profile;
};
// A model trained on some runs: its profiles and OU, and how to make its drivers.
struct TrainedHuman {
  HumanModel nominal;
  ProfileDriverMaker make;
};
using HumanTrainer = std::function<TrainedHuman(const std::vector<HitlRun>& training_runs)>;
IdmLeaveOneOut LeaveOneRunOut(const std::vector<HitlRun>& runs, const HumanTrainer& train,
                              const ClosedLoopOptions& options = {});
IdmLeaveOneOut LeaveOneRunOutIdm(const std::vector<HitlRun>& runs, const IdmTrainOptions& train,
                                 const ClosedLoopOptions& options = {});

struct IdmEvaluationReport {
  std::string model;  // the file as given
  std::string profile;  // "pooled" | "auto"
  IdmEvaluationSet set;
  bool has_leave_one_out = false;
  IdmLeaveOneOut leave_one_out;
};

// `evaluate --json` for idm models: {"model", "type": "idm", "profile", "runs": [{file,
// profile, arx: {...}, model: {...}}], "pooled": {"n", "arx": {rollout_speed_rmse_mps,
// rollout_gap_rmse_m, ...}, "model": {rollout_speed_rmse_mps, rollout_gap_rmse_m,
// rollout_min_gap_m, rollout_false_collisions, rollout_max_abs_accel_mps2,
// rollout_coverage_2sigma_speed}}, "leave_one_run_out": {"pooled_profile": {runs,
// pooled}, "driver_profile": {runs, pooled}} when asked}. Coverage is null without OU.
std::string IdmEvaluationJson(const IdmEvaluationReport& report);
// The same JSON with "type": `type` (gap_learned models).
std::string HumanEvaluationJson(const IdmEvaluationReport& report, std::string_view type);

}  // namespace mixsim
