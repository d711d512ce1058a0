#include "controllers/mpc/mpc_config.h"

#include <vector>

#include "common/limits.h"

namespace mixsim {
namespace {

std::array<double, 4> ReadFour(ParamReader* r, const char* key, const std::array<double, 4>& def) {
  const std::vector<double> v = r->Doubles(key, {def.begin(), def.end()}, 4);
  return {v[0], v[1], v[2], v[3]};
}

}  // namespace

const char* ToString(QpFormulation f) {
  switch (f) {
    case QpFormulation::kFull: return "full";
    case QpFormulation::kCondensed: return "condensed";
    default: return "auto";
  }
}

const char* ToString(HvPredictionKind p) { return p == HvPredictionKind::kArx ? "arx" : "driver"; }

MpcConfig ReadMpcConfig(ParamReader* r) {
  MpcConfig c;
  c.horizon_steps = static_cast<int>(r->Int("horizon_steps", c.horizon_steps, 1, limits::kMaxHorizonSteps));
  c.q_ref = r->Double("q_ref", c.q_ref, 0.0);
  c.q_follow = r->Double("q_follow", c.q_follow, 0.0);
  // R > 0 keeps the QP strictly convex, so the plan (and the warm start) is unique.
  c.r_acc = r->PositiveDouble("r_acc", c.r_acc);
  c.q_dv = r->Double("q_dv", c.q_dv, 0.0);
  c.q_da = r->Double("q_da", c.q_da, 0.0);
  c.slack_weight = r->PositiveDouble("slack_weight", c.slack_weight);
  c.gap_from_step = static_cast<int>(r->Int("gap_from_step", c.gap_from_step, 1, limits::kMaxHorizonSteps));
  c.slack_tolerance_m = r->Double("slack_tolerance_m", c.slack_tolerance_m, 0.0);
  c.terminal_safe_stop = r->Bool("terminal_safe_stop", c.terminal_safe_stop);
  c.hv_prediction = r->Choice("hv_prediction", "driver", {"driver", "arx"}) == "arx" ? HvPredictionKind::kArx
                                                                                   : HvPredictionKind::kDriver;
  c.tol = r->PositiveDouble("tol", c.tol);
  c.max_iter = static_cast<int>(r->Int("max_iter", c.max_iter, 1, 100000));
  c.warm_start = r->Bool("warm_start", c.warm_start);
  const std::string form =
      r->Choice("formulation", ToString(c.formulation), {"auto", "full", "condensed"});
  for (QpFormulation f : {QpFormulation::kAuto, QpFormulation::kFull, QpFormulation::kCondensed}) {
    if (form == ToString(f)) c.formulation = f;
  }
  c.arx_c = ReadFour(r, "arx_c", c.arx_c);
  c.arx_b = ReadFour(r, "arx_b", c.arx_b);
  c.fallback_time_gap_s = r->Double("fallback_time_gap_s", c.fallback_time_gap_s, 0.0);
  c.fallback_brake_mps2 = r->PositiveDouble("fallback_brake_mps2", c.fallback_brake_mps2);
  return c;
}

}  // namespace mixsim
