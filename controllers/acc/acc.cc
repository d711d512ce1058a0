// acc: a constant-time-gap adaptive cruise controller, the smallest plugin and the
// template to copy for a new controller (see controllers/README.md).
//
// Leader: a = k_ref (v_ref - v). Follower n: a = k_gap (gap - d_des) + k_speed (v_{n-1} - v_n)
// with d_des = standstill_m + time_gap_s * v_n. It ignores the HV behind, which is
// what makes it a baseline: it shows what happens when nobody plans for the human.
#include <algorithm>
#include <memory>

#include "controllers/api/controller.h"

namespace mixsim {
namespace {

struct AccConfig {
  double time_gap_s = 1.2;
  double standstill_m = 12.0;
  double k_gap = 0.25;     // 1/s^2
  double k_speed = 0.8;    // 1/s
  double k_ref = 0.5;      // 1/s
};

class Acc final : public Controller {
 public:
  Acc(const ControllerContext& ctx, const AccConfig& cfg) : ctx_(ctx), cfg_(cfg) {}

  int PreviewSteps() const override { return 1; }
  void Reset() override {}  // stateless

  void Step(const Observation& obs, Command* cmd, Diagnostics* diag) override {
    const int n = ctx_.num_avs;
    cmd->av_a_mps2.assign(n, 0.0);
    for (int i = 0; i < n; ++i) {
      double a = 0.0;
      if (i == 0) {
        a = cfg_.k_ref * (obs.v_ref_mps[0] - obs.av_v_mps[0]);
      } else {
        const double gap = obs.av_p_m[i - 1] - obs.av_p_m[i];
        const double desired = cfg_.standstill_m + cfg_.time_gap_s * obs.av_v_mps[i];
        a = cfg_.k_gap * (gap - desired) + cfg_.k_speed * (obs.av_v_mps[i - 1] - obs.av_v_mps[i]);
      }
      cmd->av_a_mps2[i] = std::clamp(a, ctx_.limits.a_min_mps2, ctx_.limits.a_max_mps2);
    }
    diag->status = SolveStatus::kNoSolver;
  }

 private:
  ControllerContext ctx_;
  AccConfig cfg_;
};

std::unique_ptr<Controller> CreateAcc(const ControllerContext& ctx, const Params& params) {
  ParamReader r(params);
  AccConfig cfg;
  cfg.time_gap_s = r.Double("time_gap_s", cfg.time_gap_s, 0.0);
  cfg.standstill_m = r.Double("standstill_m", std::max(cfg.standstill_m, ctx.delta_m), 0.0);
  cfg.k_gap = r.Double("k_gap", cfg.k_gap, 0.0);
  cfg.k_speed = r.Double("k_speed", cfg.k_speed, 0.0);
  cfg.k_ref = r.PositiveDouble("k_ref", cfg.k_ref);
  r.Finish();
  return std::make_unique<Acc>(ctx, cfg);
}

}  // namespace
}  // namespace mixsim

MIXSIM_DEFINE_CONTROLLER("acc", "1.0.0", &mixsim::CreateAcc)
