#include "models/gap_learned/evaluation.h"

#include <memory>

#include "models/gap_learned/gap_learned_driver.h"

namespace mixsim {

ProfileDriverMaker GapLearnedProfileDrivers(const GapLearnedModel& model) {
  return [limits = model.nominal.limits, ou = model.nominal.ou, c = model.correction](
             const IdmParams& p, bool sample, std::uint64_t seed) {
    IdmDriverOptions o;
    o.params = p;
    o.limits = limits;
    o.sample = sample;
    o.ou = ou;
    o.seed = seed;
    return std::unique_ptr<const DriverModel>(std::make_unique<const GapLearnedDriver>(o, c));
  };
}

IdmEvaluationSet EvaluateGapLearnedModel(const GapLearnedModel& model, const std::vector<HitlRun>& runs,
                                         ProfileChoice choice, const ClosedLoopOptions& o) {
  return EvaluateHumanModel(model.nominal, GapLearnedProfileDrivers(model), runs, choice, o);
}

IdmLeaveOneOut LeaveOneRunOutGapLearned(const std::vector<HitlRun>& runs, const GapLearnedTrainOptions& train,
                                        const ClosedLoopOptions& o) {
  return LeaveOneRunOut(
      runs,
      [&train](const std::vector<HitlRun>& rest) {
        const GapLearnedModel m = TrainGapLearnedModel(rest, train);
        return TrainedHuman{m.nominal, GapLearnedProfileDrivers(m)};
      },
      o);
}

}  // namespace mixsim
