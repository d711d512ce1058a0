// A controller that misbehaves on cue, for tests/sim/fault_injection_test.cc (built into
// the test plugin directory, never the real one). Until step `at_step` every AV holds its
// speed; from then on it does `fault`: throw (a std::runtime_error), throw_int (not a
// std::exception), nan, inf, limits (commands a_mps2, by default far beyond any limit),
// sleep (sleep_s per step, longer than dt), or abort (std::abort()).
#include <chrono>
#include <cstdlib>
#include <limits>
#include <memory>
#include <stdexcept>
#include <thread>

#include "controllers/api/controller.h"

namespace mixsim {
namespace {

class FaultTest final : public Controller {
 public:
  FaultTest(const ControllerContext& ctx, const Params& params) : n_(ctx.num_avs) {
    ParamReader r(params);
    fault_ = r.String("fault", "throw");
    at_step_ = r.Int("at_step", 0, 0);
    a_mps2_ = r.Double("a_mps2", 1e6);
    sleep_s_ = r.Double("sleep_s", 0.2, 0.0);
    r.Finish();
  }
  int PreviewSteps() const override { return 1; }
  void Step(const Observation& obs, Command* cmd, Diagnostics* diag) override {
    cmd->av_a_mps2.assign(n_, 0.0);
    diag->status = SolveStatus::kNoSolver;
    if (obs.step < at_step_) return;
    if (fault_ == "throw") throw std::runtime_error("injected fault");
    if (fault_ == "throw_int") throw 42;
    if (fault_ == "nan") cmd->av_a_mps2.back() = std::numeric_limits<double>::quiet_NaN();
    if (fault_ == "inf") cmd->av_a_mps2.front() = -std::numeric_limits<double>::infinity();
    if (fault_ == "limits") cmd->av_a_mps2.assign(n_, a_mps2_);
    if (fault_ == "sleep") std::this_thread::sleep_for(std::chrono::duration<double>(sleep_s_));
    if (fault_ == "abort") std::abort();
  }
  void Reset() override {}

 private:
  int n_;
  std::string fault_;
  std::int64_t at_step_ = 0;
  double a_mps2_ = 0.0, sleep_s_ = 0.0;
};

std::unique_ptr<Controller> Create(const ControllerContext& ctx, const Params& params) {
  return std::make_unique<FaultTest>(ctx, params);
}

}  // namespace
}  // namespace mixsim

MIXSIM_DEFINE_CONTROLLER("fault_test", "1.0.0", &mixsim::Create)
