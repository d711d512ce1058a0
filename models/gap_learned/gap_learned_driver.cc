#include "models/gap_learned/gap_learned_driver.h"

#include <utility>

namespace mixsim {

GapLearnedDriver::GapLearnedDriver(const IdmDriverOptions& nominal, Correction correction)
    : nominal_(nominal), correction_(std::move(correction)) {}

void GapLearnedDriver::Reset(const DriverInput& at_start, DriverState* state) const {
  nominal_.Reset(at_start, state);
}

DesiredMotion GapLearnedDriver::Step(const DriverInput& in, DriverState* state) const {
  return nominal_.StepCorrected(in, state, correction_.IsZero() ? nullptr : &correction_);
}

}  // namespace mixsim
