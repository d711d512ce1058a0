// Driver type gap_learned: the idm driver (models/idm/idm_driver.h, with its profiles,
// OU sample mode and vehicle limits) plus the learned correction of its command:
//   a_cmd = IDM(s, v, v_l) + Correction::Mean(s, v - v_l, v) (+ sigma eta_k in sample mode)
// with s and v_l as the driver perceives them (delayed by reaction_s). With a zero
// correction it drives bit for bit as the idm driver. DriverState::memory is the idm
// driver's layout.
#pragma once

#include "models/gap_learned/correction.h"
#include "models/idm/idm_driver.h"

namespace mixsim {

class GapLearnedDriver final : public DriverModel {
 public:
  GapLearnedDriver(const IdmDriverOptions& nominal, Correction correction);
  void Reset(const DriverInput& at_start, DriverState* state) const override;
  DesiredMotion Step(const DriverInput& in, DriverState* state) const override;
  const Correction& correction() const { return correction_; }

 private:
  IdmDriver nominal_;
  Correction correction_;
};

}  // namespace mixsim
