// A test controller (built into the test plugin directory, never the real one): every
// AV holds its speed until brake_from_s, then commands a_mps2; the first slack_steps
// steps report solved_with_slack with slack_m of AV-HV slack, the others optimal.
#include <limits>
#include <memory>

#include "controllers/api/controller.h"

namespace mixsim {
namespace {

class BrakeTest final : public Controller {
 public:
  BrakeTest(const ControllerContext& ctx, const Params& params) : n_(ctx.num_avs) {
    ParamReader r(params);
    brake_from_s_ = r.Double("brake_from_s", 0.0, 0.0);
    a_mps2_ = r.Double("a_mps2", ctx.limits.a_min_mps2);
    slack_m_ = r.Double("slack_m", 0.0, 0.0);
    slack_steps_ = r.Int("slack_steps", 0, 0);
    r.Finish();
  }
  int PreviewSteps() const override { return 1; }
  void Step(const Observation& obs, Command* cmd, Diagnostics* diag) override {
    cmd->av_a_mps2.assign(n_, obs.t_s + 1e-9 >= brake_from_s_ ? a_mps2_ : 0.0);
    const bool slack = obs.step < slack_steps_;
    diag->status = slack ? SolveStatus::kSolvedWithSlack : SolveStatus::kOptimal;
    diag->slack_max_m = slack ? slack_m_ : 0.0;
  }
  void Reset() override {}

 private:
  int n_;
  double brake_from_s_ = 0.0, a_mps2_ = 0.0, slack_m_ = 0.0;
  std::int64_t slack_steps_ = 0;
};

std::unique_ptr<Controller> Create(const ControllerContext& ctx, const Params& params) {
  return std::make_unique<BrakeTest>(ctx, params);
}

}  // namespace
}  // namespace mixsim

MIXSIM_DEFINE_CONTROLLER("brake_test", "1.0.0", &mixsim::Create)
