// `mixsim evaluate` on gap_learned models: the idm models' closed-loop evaluation
// (models/idm/evaluation.h: per run, pooled, next to the paper's ARX, leave-one-run-out,
// `--profile pooled|auto`, the same JSON keys with "type": "gap_learned") with the
// drivers of this type: each profile of the nominal model plus the one correction.
#pragma once

#include <vector>

#include "models/gap_learned/model_file.h"
#include "models/gap_learned/training.h"
#include "models/idm/evaluation.h"

namespace mixsim {

ProfileDriverMaker GapLearnedProfileDrivers(const GapLearnedModel& model);

IdmEvaluationSet EvaluateGapLearnedModel(const GapLearnedModel& model, const std::vector<HitlRun>& runs,
                                         ProfileChoice choice, const ClosedLoopOptions& options = {});

// Run i scored by a model trained (nominal and correction) on the others.
IdmLeaveOneOut LeaveOneRunOutGapLearned(const std::vector<HitlRun>& runs, const GapLearnedTrainOptions& train,
                                        const ClosedLoopOptions& options = {});

}  // namespace mixsim
