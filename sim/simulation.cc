#include "sim/simulation.h"

#include <chrono>
#include <cmath>
#include <exception>
#include <string>

#include "common/format.h"
#include "common/interrupt.h"
#include "common/limits.h"
#include "common/run_files.h"
#include "models/gp_train.h"

namespace mixsim {
namespace {

// The first quantity of `s` that is non-finite or faster than any vehicle, as
// "veh: quantity at t = T s: expected ..., got X unit", or empty.
std::string InvalidQuantity(const SimState& s) {
  const int n = static_cast<int>(s.av_p_m.size());
  const std::vector<std::string> names = run_files::VehicleNames(n);
  const std::string speed_limit = FormatShortest(limits::kMaxSpeedMps);
  for (int i = 0; i <= n; ++i) {
    const bool hv = i == n;
    const struct {
      const char* name;
      double value;
      const char* unit;
    } q[] = {{"position", hv ? s.hv_p_m : s.av_p_m[i], "m"},
             {"speed", hv ? s.hv_v_mps : s.av_v_mps[i], "m/s"},
             {"acceleration", hv ? s.hv_a_mps2 : s.av_a_mps2[i], "m/s^2"}};
    for (const auto& [name, value, unit] : q) {
      const bool speed = std::string_view(name) == "speed";
      if (std::isfinite(value) && !(speed && std::abs(value) > limits::kMaxSpeedMps)) continue;
      return names[i] + ": " + name + " at t = " + FormatShortest(s.t_s) + " s: expected a finite " + name +
             (speed ? " within ±" + speed_limit + " m/s" : std::string()) + ", got " + FormatShortest(value) + " " +
             unit;
    }
  }
  return {};
}

}  // namespace

Simulation::Simulation(const WorldSpec& world, Controller* controller, Plant* plant,
                       const DriverModel* driver)
    : world_(world), controller_(controller), plant_(plant), driver_(driver) {
  preview_steps_ = std::max(1, controller_->PreviewSteps());
  Reset();
}

void Simulation::Reset() {
  plant_->Reset(&state_);
  // The sensor's own stream, so that sensing changes no other random number of the run.
  state_.sensor = SensorState{};
  state_.sensor.rng.seed(world_.seed ^ 0x5e4a50d1c0ffee01ULL);
  state_.v2v = V2vChannel(world_.v2v, world_.NumAvs(), world_.dt_s, world_.seed ^ 0x7a2b9c4d5e6f0123ULL);
  driver_->Reset(Perceive(), &state_.driver);
  controller_->Reset();
  state_.status = RunStatus{};  // a rerun starts valid, whatever ended the last one
  const bool collided = !StartContacts(world_, state_, &state_.status.contacts).empty();
  state_.status.stopped_at_collision = collided && world_.StopsAtCollision();
}

DriverInput Simulation::Perceive() const {
  const int last = world_.NumAvs() - 1;
  DriverInput in;
  in.v_mps = state_.hv_v_mps;
  in.front_v_mps = state_.av_v_mps[last];
  in.front_a_mps2 = state_.av_a_mps2[last];
  // Bumper to bumper, as sim/metrics.cc judges gaps: the last AV's rear minus the HV's front.
  in.gap_m = state_.av_p_m[last] - world_.avs[last].length_m - state_.hv_p_m;
  in.dt_s = world_.dt_s;
  return in;
}

void Simulation::Observe() {
  obs_.step = state_.step;
  obs_.t_s = state_.t_s;
  obs_.av_p_m = state_.av_p_m;
  obs_.av_v_mps = state_.av_v_mps;
  obs_.av_a_mps2 = state_.av_a_mps2;
  // The human as the last AV's sensor measures it: the gap and the speed with white noise.
  const int last = world_.NumAvs() - 1;
  const double rear = state_.av_p_m[last] - world_.avs[last].length_m;
  SensorState& sensor = state_.sensor;
  double gap = rear - state_.hv_p_m, v = state_.hv_v_mps;
  if (world_.sensing.gap_std_m > 0.0) gap += world_.sensing.gap_std_m * StandardNormal(&sensor.rng);
  if (world_.sensing.speed_std_mps > 0.0) v += world_.sensing.speed_std_mps * StandardNormal(&sensor.rng);
  if (!sensor.started) {
    sensor.hv_v_hist_mps.fill(v);
    sensor.started = true;
  } else {
    PushHistory(&sensor.hv_v_hist_mps, v);
  }
  obs_.hv_p_m = rear - gap;
  obs_.hv_v_mps = v;
  obs_.hv_v_hist_mps = sensor.hv_v_hist_mps;
  obs_.last_av_v_hist_mps = state_.last_av_v_hist_mps;
  obs_.v_ref_mps.resize(preview_steps_);
  for (int i = 0; i < preview_steps_; ++i) {
    // Time from the step index, never by accumulation, so every run sees the same floats.
    obs_.v_ref_mps[i] = world_.reference.profile.At(static_cast<double>(state_.step + 1 + i) * world_.dt_s);
  }
  // Shaped once at load for every step (sim/reference.h), read at k+1 .. k+P like v_ref.
  const SpeedCeiling& ceiling = world_.reference.ceiling;
  obs_.v_limit_mps.resize(ceiling.empty() ? 0 : static_cast<std::size_t>(preview_steps_));
  for (std::size_t i = 0; i < obs_.v_limit_mps.size(); ++i) {
    obs_.v_limit_mps[i] = ceiling.AtStep(state_.step + 1 + static_cast<std::int64_t>(i));
  }
  const std::vector<V2vReceived>& received = state_.v2v.Receive(state_.step);
  obs_.v2v_a_mps2.resize(received.size());
  obs_.v2v_age_s.resize(received.size());
  for (std::size_t i = 0; i < received.size(); ++i) {
    obs_.v2v_a_mps2[i] = received[i].a_mps2;
    obs_.v2v_age_s[i] = received[i].age_s;
  }
}

void Simulation::Fault(const std::string& why) const {
  throw ControllerFault("controller '" + world_.controller.name + "' failed at t = " +
                        FormatFixed(state_.t_s, 2) + " s (step " + std::to_string(state_.step) + "): " + why);
}

// The plugin call site (issue 12, fault injection): what a plugin throws and a command
// that is not a finite number per AV stop the run with a ControllerFault; commands
// outside the limits are clamped by the plant and counted (metrics.json `clamped_steps`),
// and trajectory.csv logs both the clamped command (_a_cmd_mps2) and what was realised
// (_a_mps2).
void Simulation::CallController() {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    controller_->Step(obs_, &cmd_, &record_.diagnostics);
  } catch (const std::exception& e) {
    Fault(std::string("it threw: ") + e.what());
  } catch (...) {
    Fault("it threw something that is not a std::exception");
  }
  const auto t1 = std::chrono::steady_clock::now();
  record_.controller_time_s = std::chrono::duration<double>(t1 - t0).count();
  if (static_cast<int>(cmd_.av_a_mps2.size()) != world_.NumAvs()) {
    Fault("it returned " + std::to_string(cmd_.av_a_mps2.size()) + " accelerations for " +
          std::to_string(world_.NumAvs()) + " AVs");
  }
  for (std::size_t i = 0; i < cmd_.av_a_mps2.size(); ++i) {
    if (!std::isfinite(cmd_.av_a_mps2[i])) {
      Fault("it returned a non-finite acceleration for av" + std::to_string(i + 1) + " (" +
            std::to_string(cmd_.av_a_mps2[i]) + ")");
    }
  }
  // Beyond a solver's bound tolerance (Ipopt may return a_min - 1e-8): clamped and counted.
  constexpr double kTolMps2 = 1e-6;
  record_.clamped_commands = 0;
  for (const double a : cmd_.av_a_mps2) {
    record_.clamped_commands += a < world_.limits.a_min_mps2 - kTolMps2 || a > world_.limits.a_max_mps2 + kTolMps2;
  }
}

const StepRecord& Simulation::Step() {
  Observe();
  record_.step = state_.step;
  record_.t_s = state_.t_s;
  record_.v_ref_mps = world_.reference.profile.At(state_.t_s);
  record_.diagnostics = Diagnostics{};
  cmd_.av_a_mps2.assign(world_.NumAvs(), 0.0);
  CallController();
  // The driver reacts to what it sees at t_k, before anything moves.
  const DesiredMotion hv = driver_->Step(Perceive(), &state_.driver);
  plant_->Advance(cmd_, hv, &state_, &record_.command);
  state_.v2v.Send(record_.step, record_.command.av_a_mps2);  // what each AV was commanded from t_k
  record_.hv_a_mps2 = state_.hv_a_mps2;
  record_.hv_a_cmd_mps2 = hv.a_mps2;
  state_.status.invalid_state = InvalidQuantity(state_);
  if (!state_.status.invalid_state.empty()) return record_;
  const bool collided = !NextContacts(world_, state_, &state_.status.contacts).empty();
  if (collided && world_.StopsAtCollision()) state_.status.stopped_at_collision = true;
  return record_;
}

void RunToEnd(Simulation* sim, const WorldSpec& world, const std::vector<RunObserver*>& observers,
              const std::function<void(double)>& progress) {
  for (RunObserver* o : observers) o->OnStart(world, sim->state());
  const double total = static_cast<double>(world.Steps());
  SimState before;
  while (!sim->Done()) {
    ThrowIfInterrupted();
    before = sim->state();
    const StepRecord& rec = sim->Step();
    if (!sim->InvalidState().empty()) break;
    for (RunObserver* o : observers) o->OnStep(before, rec);
    if (progress) progress(static_cast<double>(sim->state().step) / total);
  }
  for (RunObserver* o : observers) o->OnEnd(sim->InvalidState().empty() ? sim->state() : before);
}

}  // namespace mixsim
