#include "models/idm/evaluation.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <memory>

#include "models/arx/arx_driver.h"

namespace mixsim {
namespace {

IdmRunScores ScoreOne(const HumanModel& model, const ProfileDriverMaker& make, const IdmParams& params,
                      const std::string& profile, const HitlRun& run, int run_index, const ClosedLoopOptions& o) {
  IdmRunScores s;
  s.file = run.name;
  s.profile = profile;
  const ArxDriver arx(ArxCoefficients::Paper());
  s.arx = ScoreTrajectory(run, RolloutOnRun(arx, run, o), o);
  s.model = ScoreTrajectory(run, RolloutOnRun(*make(params, false, 0), run, o), o);
  if (model.ou.sigma_mps2 > 0.0) {
    const DriverMaker sample = [&](std::uint64_t seed) { return make(params, true, seed); };
    AddEnsembleCoverage(sample, run, run_index, o, &s.model);
  }
  return s;
}

void AddRun(IdmEvaluationSet* set, IdmRunScores s) {
  set->arx_pooled.Add(s.arx);
  set->model_pooled.Add(s.model);
  set->runs.push_back(std::move(s));
}

nlohmann::json Scores(const ClosedLoopScores& s, bool stochastic) {
  nlohmann::json j;
  j["n"] = s.n;
  j["rollout_speed_rmse_mps"] = s.SpeedRmse();
  j["rollout_gap_rmse_m"] = s.GapRmse();
  j["rollout_min_gap_m"] = s.min_gap_m;
  j["rollout_false_collisions"] = s.false_collisions;
  j["rollout_max_abs_accel_mps2"] = s.max_abs_accel_mps2;
  if (stochastic) {
    j["rollout_coverage_2sigma_speed"] = s.has_coverage ? nlohmann::json(s.Coverage()) : nlohmann::json(nullptr);
  }
  return j;
}

nlohmann::json SetJson(const IdmEvaluationSet& set) {
  nlohmann::json runs = nlohmann::json::array();
  for (const IdmRunScores& r : set.runs) {
    runs.push_back({{"file", r.file}, {"profile", r.profile}, {"arx", Scores(r.arx, false)},
                    {"model", Scores(r.model, true)}});
  }
  return {{"runs", runs},
          {"pooled", {{"n", set.model_pooled.n}, {"arx", Scores(set.arx_pooled, false)},
                      {"model", Scores(set.model_pooled, true)}}}};
}

}  // namespace

const IdmParams& ProfileFor(const HumanModel& model, ProfileChoice choice, const std::string& run_name,
                            std::string* name) {
  if (choice == ProfileChoice::kAuto) {
    const std::string d = DriverOfRunName(run_name);
    const auto it = model.profiles.find(d);
    if (it != model.profiles.end()) {
      if (name) *name = d;
      return it->second;
    }
  }
  if (name) *name = "pooled";
  return model.pooled;
}

ProfileDriverMaker IdmProfileDrivers(const HumanModel& model) {
  return [limits = model.limits, ou = model.ou](const IdmParams& p, bool sample, std::uint64_t seed) {
    IdmDriverOptions o;
    o.params = p;
    o.limits = limits;
    o.sample = sample;
    o.ou = ou;
    o.seed = seed;
    return std::unique_ptr<const DriverModel>(std::make_unique<const IdmDriver>(o));
  };
}

IdmEvaluationSet EvaluateHumanModel(const HumanModel& model, const ProfileDriverMaker& make,
                                    const std::vector<HitlRun>& runs, ProfileChoice choice,
                                    const ClosedLoopOptions& o) {
  IdmEvaluationSet set;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    std::string name;
    const IdmParams& p = ProfileFor(model, choice, runs[i].name, &name);
    AddRun(&set, ScoreOne(model, make, p, name, runs[i], static_cast<int>(i), o));
  }
  return set;
}

IdmEvaluationSet EvaluateIdmModel(const HumanModel& model, const std::vector<HitlRun>& runs, ProfileChoice choice,
                                  const ClosedLoopOptions& o) {
  return EvaluateHumanModel(model, IdmProfileDrivers(model), runs, choice, o);
}

IdmLeaveOneOut LeaveOneRunOut(const std::vector<HitlRun>& runs, const HumanTrainer& train,
                              const ClosedLoopOptions& o) {
  IdmLeaveOneOut loo;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    std::vector<HitlRun> rest;
    for (std::size_t j = 0; j < runs.size(); ++j) {
      if (j != i) rest.push_back(runs[j]);
    }
    const TrainedHuman t = train(rest);
    const HumanModel& m = t.nominal;
    const int idx = static_cast<int>(i);
    AddRun(&loo.pooled_profile, ScoreOne(m, t.make, m.pooled, "pooled", runs[i], idx, o));
    std::string name;
    const IdmParams& p = ProfileFor(m, ProfileChoice::kAuto, runs[i].name, &name);
    AddRun(&loo.driver_profile, ScoreOne(m, t.make, p, name, runs[i], idx, o));
  }
  return loo;
}

IdmLeaveOneOut LeaveOneRunOutIdm(const std::vector<HitlRun>& runs, const IdmTrainOptions& train,
                                 const ClosedLoopOptions& o) {
  return LeaveOneRunOut(
      runs,
      [&train](const std::vector<HitlRun>& rest) {
        HumanModel m = TrainIdmModel(rest, train);
        ProfileDriverMaker make = IdmProfileDrivers(m);
        return TrainedHuman{std::move(m), std::move(make)};
      },
      o);
}

std::string IdmEvaluationJson(const IdmEvaluationReport& r) { return HumanEvaluationJson(r, "idm"); }

std::string HumanEvaluationJson(const IdmEvaluationReport& r, std::string_view type) {
  nlohmann::json j = SetJson(r.set);
  j["model"] = r.model;
  j["type"] = std::string(type);
  j["profile"] = r.profile;
  if (r.has_leave_one_out) {
    j["leave_one_run_out"] = {{"pooled_profile", SetJson(r.leave_one_out.pooled_profile)},
                              {"driver_profile", SetJson(r.leave_one_out.driver_profile)}};
  }
  return j.dump(2) + "\n";
}

}  // namespace mixsim
