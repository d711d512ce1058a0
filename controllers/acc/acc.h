// acc: a constant-time-gap adaptive cruise controller. The smallest plugin, and the
// template to copy for a new controller (controllers/acc/README.md): a config struct
// with units, a strict reader, the controller, a visible factory that tests call
// directly, and a one-line registration (register.cc).
//
// Leader: a = k_ref (v_ref - v). Follower n: a = k_gap (gap - d_des) + k_speed (v_{n-1} - v_n)
// with d_des = standstill_m + time_gap_s * v_n. It ignores the HV behind, which is
// what makes it a baseline: it shows what happens when nobody plans for the human.
#pragma once

#include <memory>

#include "controllers/api/controller.h"

namespace mixsim {

struct AccConfig {
  double time_gap_s = 1.2;
  double standstill_m = 12.0;  // raised to the world's delta_m when that is larger
  double k_gap = 0.25;         // 1/s^2
  double k_speed = 0.8;        // 1/s
  double k_ref = 0.5;          // 1/s
};

// Reads AccConfig strictly (ranges, unknown keys); throws ConfigError.
AccConfig ReadAccConfig(const ControllerContext& ctx, const Params& params);

class Acc final : public Controller {
 public:
  Acc(const ControllerContext& ctx, const AccConfig& cfg) : ctx_(ctx), cfg_(cfg) {}
  int PreviewSteps() const override { return 1; }
  void Step(const Observation& obs, Command* cmd, Diagnostics* diag) override;
  void Reset() override {}  // stateless: nothing to forget

 private:
  ControllerContext ctx_;
  AccConfig cfg_;
};

std::unique_ptr<Controller> CreateAcc(const ControllerContext& ctx, const Params& params);

}  // namespace mixsim
