#include "sim/bullet/bullet_plant.h"

#include <algorithm>
#include <cmath>

namespace mixsim {
namespace {
constexpr double kHvSpeedGain = 1.0;  // 1/s: the driver closes a speed error in ~1 s
}  // namespace

BulletPlant::BulletPlant(const WorldSpec& world) : world_(world) {
  substeps_ = static_cast<int>(std::llround(world.dt_s / world.plant.physics_dt_s));
}

BulletPlant::~BulletPlant() = default;

void BulletPlant::Observe(SimState* s) const {
  const int n = world_.NumAvs();
  for (int i = 0; i < n; ++i) {
    s->av_p_m[i] = physics_->FrontS(i);
    s->av_v_mps[i] = physics_->Speed(i);
  }
  s->hv_p_m = physics_->FrontS(n);
  s->hv_v_mps = physics_->Speed(n);
  for (int i = 0; i <= n; ++i) {
    VehicleTelemetry& t = s->telemetry[i];
    t.throttle = physics_->throttle(i);
    t.brake = physics_->brake(i);
    t.gear = physics_->drivetrain(i).gear();
    t.engine_rpm = physics_->drivetrain(i).engine_rpm();
    t.engine_work_j = physics_->drivetrain(i).engine_work_j();
    t.lateral_m = physics_->LateralM(i);
    t.steer_rad = physics_->SteerRad(i);
    t.ride_height_m = physics_->Height(i);
    t.wheels_in_contact = physics_->WheelsInContact(i);
  }
}

void BulletPlant::Reset(SimState* s) {
  const int n = world_.NumAvs();
  const PlantSpec& ps = world_.plant;
  physics_ = std::make_unique<PhysicsWorld>(ps.road, ps.physics_dt_s);
  control_.clear();
  s->low_level = LowLevelState{};
  for (int i = 0; i <= n; ++i) {
    const bool hv = i == n;
    VehicleParams p = hv ? ps.hv : ps.av;
    // The world's vehicle length is the one gaps and collisions are judged by.
    const VehicleSpec& spec = hv ? world_.hv : world_.avs[i];
    p.length_m = spec.length_m;
    physics_->AddVehicle(p, spec.p0_m, spec.v0_mps);
    control_.emplace_back(p, ps.kp_accel, ps.ki_accel);
    s->low_level.accel.push_back(AccelController::Start(spec.v0_mps));
  }
  s->step = 0;
  s->t_s = 0.0;
  s->av_p_m.resize(n);
  s->av_v_mps.resize(n);
  s->av_a_mps2.assign(n, 0.0);
  s->hv_a_mps2 = 0.0;
  s->telemetry.assign(n + 1, VehicleTelemetry{});
  Observe(s);
  s->pair_contact.assign(n, false);  // no physics step yet
  s->hv_v_hist_mps.fill(world_.hv.v0_mps);
  s->last_av_v_hist_mps.fill(world_.avs.back().v0_mps);
}

void BulletPlant::Advance(const Command& cmd, const DesiredMotion& hv, SimState* s,
                          Command* applied) {
  const double T = world_.dt_s;
  const VehicleLimits& lim = world_.limits;
  const int n = world_.NumAvs();
  applied->av_a_mps2.resize(n);
  // The desired speed can leave the Jeep's real one behind (the learned driver asks for
  // > 4 m/s^2 at launch, the Jeep gives ~2.3 above 15 m/s). Following it as a speed
  // ramp, the driver's own acceleration plus a gentle pull towards it, keeps the lagged
  // pedal loop damped; a dead-beat (v_desired - v) / T would give a loop gain of
  // T^-1 * lag = 2.5 and ring.
  const double hv_a_desired = hv.a_mps2;
  const double hv_v_desired_start = hv.v_start_mps;
  double& hv_a_lagged = s->low_level.hv_a_lagged_mps2;
  std::vector<double> target(n + 1);
  for (int i = 0; i < n; ++i) {
    target[i] = std::clamp(cmd.av_a_mps2[i], lim.a_min_mps2, lim.a_max_mps2);
    applied->av_a_mps2[i] = target[i];
  }
  std::vector<double> v0(s->av_v_mps);
  v0.push_back(s->hv_v_mps);
  const double dt = world_.plant.physics_dt_s;
  const double lag = std::min(1.0, dt / world_.plant.hv_pedal_lag_s);
  const HvLimits& hl = world_.hv_limits;
  const double jerk_step = hl.jerk_max_mps3 * dt;
  // A pair is in contact at t_{k+1} if its bodies touched in any physics step of the
  // period: an impact is over in a few milliseconds and the bodies may have parted by
  // the period's end.
  std::vector<bool> touched(n, false);
  for (int k = 0; k < substeps_; ++k) {
    const double v_desired_now = hv_v_desired_start + hv_a_desired * dt * (k + 1);
    // What the driver's foot asks of the drivetrain is held to hv.limits: the
    // acceleration to [a_min, a_max], its change to jerk_max per second. With
    // `hv.limits: none` both clamps are the identity (the bounds are infinite).
    const double hv_a_wanted =
        std::clamp(hv_a_desired + kHvSpeedGain * (v_desired_now - physics_->Speed(n)),
                   hl.a_min_mps2, hl.a_max_mps2);
    hv_a_lagged += std::clamp((hv_a_wanted - hv_a_lagged) * lag, -jerk_step, jerk_step);
    target[n] = hv_a_lagged;
    for (int i = 0; i <= n; ++i) {
      const Pedals pd = control_[i].Step(target[i], physics_->Speed(i), physics_->GradeRad(i), dt,
                                         physics_->drivetrain(i), &s->low_level.accel[i]);
      physics_->SetPedals(i, pd.throttle, pd.brake);
    }
    physics_->Step();
    for (int i = 0; i < n; ++i) touched[i] = touched[i] || physics_->Touching(i, i + 1);
  }
  Observe(s);
  s->pair_contact = touched;
  for (int i = 0; i < n; ++i) s->av_a_mps2[i] = (s->av_v_mps[i] - v0[i]) / T;
  s->hv_a_mps2 = (s->hv_v_mps - v0[n]) / T;
  for (int i = 0; i <= n; ++i) {
    s->telemetry[i].a_cmd_mps2 = i < n ? target[i] : hv_a_desired;
    s->telemetry[i].a_achieved_mps2 = i < n ? s->av_a_mps2[i] : s->hv_a_mps2;
  }
  PushHistory(&s->hv_v_hist_mps, s->hv_v_mps);
  PushHistory(&s->last_av_v_hist_mps, s->av_v_mps[n - 1]);
  s->step += 1;
  s->t_s = static_cast<double>(s->step) * T;
}

}  // namespace mixsim
