// cacc: cooperative adaptive cruise control of a platoon, one law per follower with the
// predecessor's (and for PATH the leader's) commanded acceleration received over V2V
// (Observation::v2v_a_mps2, the world's `v2v` channel). Two published designs
// (controllers/cacc/README.md):
//   ploeg: Ploeg et al. (ITSC 2011; IEEE T-ITS 15(2), 2014), a time-gap policy
//          d_des = r + h v_i, the dynamic law h du_i/dt = -u_i + k_p e_i + k_d de_i/dt + u_{i-1},
//          e_i = d_i - d_des, de_i/dt = v_{i-1} - v_i - h a_i, integrated by Euler at dt;
//   path:  the PATH design (Rajamani, Tan, Law & Zhang, IEEE TCST 8(4), 2000; Rajamani,
//          Vehicle Dynamics and Control, ch. 7), constant spacing with leader and
//          predecessor feedforward:
//          a_i = (1 - C1) a_{i-1} + C1 a_0 - (2 xi - C1 (xi + sqrt(xi^2 - 1))) w eps_dot
//                - (xi + sqrt(xi^2 - 1)) w C1 (v_i - v_0) - w^2 eps,  eps = spacing - d_i.
// The leader is a cruise controller on the reference, a = k_ref (v_ref - v), held below the
// world's speed ceiling. Gaps d_i are front-to-front position differences, like Delta.
// V2V data older than max_age_s is not used: a follower then degrades to its law without
// the feedforward (as Ploeg et al. 2015 describe the fallback to ACC).
#pragma once

#include <memory>
#include <vector>

#include "controllers/api/controller.h"

namespace mixsim {

enum class CaccLaw { kPloeg, kPath };

struct CaccConfig {
  CaccLaw law = CaccLaw::kPloeg;  // law: ploeg | path
  double k_ref = 0.5;          // 1/s, the leader's cruise control
  // ploeg (the defaults of Ploeg et al. 2011's experiments, h of their 2014 paper's range)
  double time_gap_s = 0.7;     // h
  double standstill_m = 12.0;  // r, raised to the world's delta_m when that is larger
  double kp = 0.2;             // 1/s^2
  double kd = 0.7;             // 1/s
  // path (the PATH parameters, also Plexe's defaults)
  double spacing_m = 12.0;     // constant spacing, raised to delta_m when that is larger
  double c1 = 0.5;
  double xi = 1.0;
  double omega_n = 0.2;        // rad/s
  double max_age_s = 1.0;      // V2V data older than this is not used
};

// Reads CaccConfig strictly (ranges, unknown keys); throws ConfigError.
CaccConfig ReadCaccConfig(const ControllerContext& ctx, const Params& params);

class Cacc final : public Controller {
 public:
  Cacc(const ControllerContext& ctx, const CaccConfig& cfg);
  int PreviewSteps() const override { return 1; }
  void Step(const Observation& obs, Command* cmd, Diagnostics* diag) override;
  void Reset() override;

 private:
  // The feedforward of AV j as received, or 0 when stale or never received.
  double Received(const Observation& obs, int j) const;

  ControllerContext ctx_;
  CaccConfig cfg_;
  std::vector<double> u_mps2_;  // ploeg: each follower's controller state u_i
};

std::unique_ptr<Controller> CreateCacc(const ControllerContext& ctx, const Params& params);

}  // namespace mixsim
