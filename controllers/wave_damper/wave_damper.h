// Single-vehicle wave-dampening controllers after Stern et al., "Dissipation of stop-and-go
// waves via control of autonomous vehicles: field experiments", Transportation Research
// Part C 89 (2018): each follower commands a speed from the gap and speeds its radar
// measures, and tracks it (controllers/wave_damper/README.md).
//   follower_stopper: v_cmd = 0 below dx1, rising to the lead's speed at dx2 and to the
//     desired speed U at dx3, with dx_k = dx_k0 + (dv-)^2 / (2 d_k), dv- = min(v_lead - v, 0);
//   pi_saturation: U = the vehicle's own mean speed over the last 38 s, a target
//     U + v_catch clamp((dx - g_l) / (g_u - g_l), 0, 1), blended with the lead's speed by
//     alpha = clamp((dx - max(2 (v - v_lead), 4)) / gamma, 0, 1) and smoothed by beta = 1 - alpha / 2
//     (the smoothed command starts from the own speed).
// Gaps dx are bumper to bumper. The platoon leader, which has the reference ahead and no
// car, tracks the reference speed (capped by the ceiling) like every other command:
// a = clamp((v_cmd - v) / speed_time_s, limits).
#pragma once

#include <deque>
#include <memory>
#include <vector>

#include "controllers/api/controller.h"

namespace mixsim {

enum class WaveDamperLaw { kFollowerStopper, kPiSaturation };  // one per plugin

struct WaveDamperConfig {
  WaveDamperLaw law = WaveDamperLaw::kFollowerStopper;
  double desired_speed_mps = 0;  // follower_stopper: U; 0 = the reference speed
  double speed_time_s = 0;       // time constant of the speed tracking; 0 = dt (one step)
  // follower_stopper (Stern et al. 2018, Table 1)
  double dx10_m = 4.5, dx20_m = 5.25, dx30_m = 6.0;
  double d1_mps2 = 1.5, d2_mps2 = 1.0, d3_mps2 = 0.5;
  // pi_saturation (Stern et al. 2018, Sec. 5.2)
  double window_s = 38.0;
  double g_l_m = 7.0, g_u_m = 30.0, v_catch_mps = 1.0, gamma_m = 2.0;
};

// Reads the config strictly for the plugin `law`; throws ConfigError.
WaveDamperConfig ReadWaveDamperConfig(WaveDamperLaw law, const Params& params);

class WaveDamper final : public Controller {
 public:
  WaveDamper(const ControllerContext& ctx, const WaveDamperConfig& cfg);
  int PreviewSteps() const override { return 1; }
  void Step(const Observation& obs, Command* cmd, Diagnostics* diag) override;
  void Reset() override;

 private:
  double FollowerStopper(double dx, double v, double v_lead, double u) const;
  double PiSaturation(int i, double dx, double v, double v_lead);

  ControllerContext ctx_;
  WaveDamperConfig cfg_;
  std::vector<std::deque<double>> history_mps_;  // pi_saturation: each AV's own speeds
  std::vector<double> history_sum_mps_;
  std::vector<double> v_cmd_mps_;                // pi_saturation: the smoothed command
};

std::unique_ptr<Controller> CreateFollowerStopper(const ControllerContext& ctx, const Params& params);
std::unique_ptr<Controller> CreatePiSaturation(const ControllerContext& ctx, const Params& params);

}  // namespace mixsim
