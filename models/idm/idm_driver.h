// Driver type `idm`: the Intelligent Driver Model (Treiber, Hennecke & Helbing 2000,
// delta = 4) as a human sees the road: the gap and the speed of the car ahead with a
// reaction delay, its own speed at once (speedometer and inner ear), a departure
// reaction while stopped, a first-order actuation lag, and the vehicle's acceleration
// limits. Fitted to the HITL logs in closed loop (docs/hv_model.md; models/idm/training.h).
//
//   s*    = s0 + max(0, v T + v (v - v_l) / (2 sqrt(a b)))
//   a_cmd = a [1 - (v / v0)^4 - (s* / max(s, 0.1 m))^2] (+ sigma eta_k in sample mode)
// with s and v_l the bumper-to-bumper gap and the leader's speed at t - reaction_s,
// linearly interpolated between the samples the driver saw (before the first sample:
// the first sample). Departure: while v <= 0 the driver holds (a_cmd = 0, lag reset)
// until departure_s after the leader last started moving (its speed rising above
// 0.1 m/s). Lag: a_act += (a_cmd - a_act) min(1, dt / lag_s); then the vehicle clips
// a_act to [a_min, a_max] and v_{k+1} = max(0, v + a dt).
// Sample mode: eta is an Ornstein-Uhlenbeck process of unit stationary variance and
// correlation time theta, discretised exactly:
//   eta_{k+1} = eta_k e^{-dt/theta} + sqrt(1 - e^{-2 dt/theta}) xi_k,  xi_k ~ N(0, 1).
#pragma once

#include <cstdint>
#include <memory>

#include "models/driver_model.h"

namespace mixsim {

// One parameter set (a pooled or a per-driver profile); keys as in the world file.
struct IdmParams {
  double v0_mps = 31.0;        // desired speed
  double time_gap_s = 1.0;     // T
  double s0_m = 3.4;           // standstill gap, bumper to bumper
  double a_max_mps2 = 3.9;     // a: the IDM's maximum acceleration
  double b_comf_mps2 = 8.0;    // b: comfortable deceleration
  double reaction_s = 0.74;    // tau: delay on the car ahead
  double lag_s = 0.064;        // tau_a: actuation lag (> 0)
  double departure_s = 1.0;    // t_go: departure reaction after the leader starts
};

// The vehicle's acceleration limits as the driver model holds them: no command leaves them.
// (Named apart from the controller API's VehicleLimits: two classes of one name in one
// program are an ODR violation, which a Debug build turned into a_min = 0.)
struct DriverAccelLimits {
  double a_min_mps2 = -8.0;
  double a_max_mps2 = 4.0;
};

// The Ornstein-Uhlenbeck acceleration disturbance of sample mode.
struct OuParams {
  double theta_s = 4.0;       // correlation time
  double sigma_mps2 = 1.425;  // stationary standard deviation
};

// The IDM acceleration (delta = 4) for gap s, own speed v and leader speed v_l.
double IdmAcceleration(const IdmParams& p, double gap_m, double v_mps, double lead_v_mps);

// An acceleration and its partial derivatives in the perceived gap, the own speed and the
// perceived leader speed (a predictor's tangent-linear model).
struct AccelJet {
  double a_mps2 = 0.0;
  double d_gap = 0.0;     // 1/s^2
  double d_v = 0.0;       // 1/s
  double d_lead_v = 0.0;  // 1/s
};
// IdmAcceleration with its exact partials (one-sided where a max() switches).
AccelJet IdmAccelerationJet(const IdmParams& p, double gap_m, double v_mps, double lead_v_mps);

// An additive correction of the IDM command (driver type gap_learned, models/gap_learned/):
// a_cmd = IdmAcceleration + MeanMps2(what the driver perceives: the delayed gap and leader
// speed, and its own speed). Called once per Step, before the departure rule.
class AccelerationCorrection {
 public:
  virtual ~AccelerationCorrection() = default;
  virtual double MeanMps2(double gap_m, double v_mps, double lead_v_mps) const = 0;
  // MeanMps2 with its partials; by central differences unless a correction knows better.
  virtual AccelJet MeanJet(double gap_m, double v_mps, double lead_v_mps) const;
};

// An IDM-family human as a predictor models it (controllers/mpc/human_predictor.h): one
// parameter set, the vehicle limits, the OU disturbance and, for driver type gap_learned,
// the correction added to the command. Read-only, shared.
struct IdmHuman {
  IdmParams params;
  DriverAccelLimits limits;
  OuParams ou;
  std::shared_ptr<const AccelerationCorrection> correction;  // null: none
};

struct IdmDriverOptions {
  IdmParams params;
  DriverAccelLimits limits;
  bool sample = false;  // add the OU disturbance
  OuParams ou;
  std::uint64_t seed = 1;  // sample mode: the stream restarts from it at every Reset()
};

// DriverState::memory: [kTime] t_k since Reset, [kLag] a_act, [kOu] eta_k,
// [kLeaderStart] when the leader last started (NaN: not yet), [kPrevLeadV] the
// leader's previous speed, [kHead], [kCount] the ring of seen samples, then the ring:
// triples (t, gap, leader speed), grown when a finer dt needs more than it holds.
class IdmDriver final : public DriverModel {
 public:
  static constexpr int kTime = 0, kLag = 1, kOu = 2, kLeaderStart = 3, kPrevLeadV = 4, kHead = 5,
                       kCount = 6, kRing = 7;
  explicit IdmDriver(const IdmDriverOptions& options);
  void Reset(const DriverInput& at_start, DriverState* state) const override;
  DesiredMotion Step(const DriverInput& in, DriverState* state) const override;
  // Step with `correction` (may be null: Step itself) added to the IDM command.
  DesiredMotion StepCorrected(const DriverInput& in, DriverState* state,
                              const AccelerationCorrection* correction) const;
  const IdmDriverOptions& options() const { return options_; }

 private:
  IdmDriverOptions options_;
};

}  // namespace mixsim
