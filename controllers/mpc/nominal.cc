#include "controllers/mpc/nominal.h"

#include <stdexcept>

#include "controllers/mpc/platoon_mpc.h"

namespace mixsim {
namespace {

class NominalMpc final : public Controller {
 public:
  NominalMpc(const ControllerContext& ctx, const MpcConfig& cfg) : mpc_(ctx, cfg) {}

  int PreviewSteps() const override { return mpc_.horizon_steps(); }

  void Step(const Observation& obs, Command* cmd, Diagnostics* diag) override {
    mpc_.Step(obs, HvCorrection{}, cmd, diag);
  }
  void Reset() override { mpc_.Reset(); }

 private:
  PlatoonMpc mpc_;
};

}  // namespace

std::unique_ptr<Controller> CreateNominalMpc(const ControllerContext& ctx, const Params& params) {
  ParamReader r(params);
  const MpcConfig cfg = ReadMpcConfig(&r, ctx);
  r.Finish();
  try {
    return std::make_unique<NominalMpc>(ctx, cfg);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(params.mark, "controller", e.what());
  }
}

}  // namespace mixsim
