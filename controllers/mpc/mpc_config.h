// Settings of the platoon MPC of eq. (17), shared by nominal_mpc and gp_mpc.
// One struct with the defaults, read strictly from controller.params; every
// YAML key is spelled like its field.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "common/params.h"
#include "controllers/api/controller.h"
#include "models/arx.h"
#include "models/idm/idm_driver.h"
#include "models/residual_gp/residual_gp.h"

namespace mixsim {

enum class QpFormulation {
  kAuto,       // condensed up to kCondensedMaxHorizon steps, full beyond
  kFull,       // states kept as variables, dynamics as sparse equalities
  kCondensed,  // states substituted out: accelerations and slacks only
};

// How the MPC predicts the HV (17c)-(17e).
enum class HvPredictionKind {
  kArx,     // the paper's: eq. (2) on the planned last-AV speeds (+ gp_mpc's GP terms)
  kModel,   // the controller's own model of the human (hv_model), rolled and linearised
            // along the previous plan (human_predictor.h)
  kOracle,  // the same with the true human's drawn profile, handed by the host: a
            // diagnostic (the value of knowing who drives), labelled in every table
};

enum class TerminalSet { kBraking, kSpeedOrder };
enum class SpacingPolicy { kNone, kConstant, kTimeGap };

// Measured with mpc_bench (emergency braking, N_a = 2..10): condensed is ~30 %
// faster at N = 6, even at N = 20, and 2.5x slower at N = 50, where its dense
// per-vehicle blocks make MUMPS' fronts large.
inline constexpr int kCondensedMaxHorizon = 20;

struct MpcConfig {
  int horizon_steps = 6;   // N
  double q_ref = 5.0;      // Q1 in (17a): leader speed vs reference
  double q_follow = 5.0;   // Q2 in (17a): speed difference to the AV in front
  double r_acc = 10.0;     // R in (17a): acceleration
  // R of the last AV, which the human follows (0: r_acc): larger, it brakes more gently
  // than the AVs in front and uses the room to them, so the human behind needs to brake less.
  double r_acc_last = 0.0;
  double q_dv = 0.0;       // speed increments (v_{i+1} - v_i)^2
  double q_da = 0.0;       // acceleration increments (acc_i - acc_{i-1})^2
  // Cost per metre of AV-HV gap shortfall per step: an L1 exact penalty on the
  // slack of (17g), which leaves the optimum of the hard problem unchanged whenever
  // the weight exceeds the gap's multiplier. Measured on the emergency-braking loop
  // (mpc_bench --param slack_weight=...): 1e4, 1e5 and 1e6 give the identical
  // closed loop (slack only where the hard problem has no solution), 1e3 already
  // lets the HV run into the last AV; above 1e4 Ipopt needs more iterations
  // (1e6: 2.6 per step against 1.5).
  double slack_weight = 1e4;
  // The plans keep the AV-AV gaps at Delta plus this: room for a plant that does not follow
  // (9) exactly (Bullet's pedal loops lag a plan by centimetres), so that the gap realised
  // still holds Delta and the next solve is not infeasible for a few millimetres.
  double gap_margin_m = 0.0;
  // First predicted step i with gap constraints (17f)/(17g); p_1 is fixed by the
  // measured state, so i = 1 can only make the problem infeasible.
  int gap_from_step = 2;
  // A solve whose plan needs more AV-HV slack than this is SolveStatus::kSolvedWithSlack.
  double slack_tolerance_m = 0.01;
  // A terminal safe set for every follower: with (17f) at step N it makes the shifted
  // plan plus one step of full braking feasible at the next step, so a solve that
  // succeeded is never followed by an infeasible one (controllers/README.md, "Recursive
  // feasibility"). The paper has none.
  bool terminal_safe_stop = true;
  // kBraking: the follower can stop behind the AV in front if both brake at a_min from
  // step N, p_{n-1,N} + D(v_{n-1,N}) - p_{n,N} - D(v_{n,N}) >= Delta, with D the exact
  // stopping distance of (9) (terminal_set.h): a follower may be faster than its leader
  // when the gap allows. kSpeedOrder: v_{n,N} <= v_{n-1,N}, which forbids a follower ever
  // to catch up (and is what a world with v_min > 0, where nothing stops, gets).
  TerminalSet terminal_set = TerminalSet::kBraking;
  // The spacing the followers are steered to by the cost (the world's policy):
  // q_spacing (p_{n-1,i} - p_{n,i} - d(v_{n,i}))^2 with d = spacing_gap_m + spacing_time_gap_s v
  // (time_gap) or spacing_gap_m (constant); none: only q_follow's speed matching.
  SpacingPolicy spacing = SpacingPolicy::kNone;
  double spacing_gap_m = 12.0;      // at standstill, positions (1.2 Delta, Sec. VI-A)
  double spacing_time_gap_s = 0.6;  // h
  double q_spacing = 1.0;
  HvPredictionKind hv_prediction = HvPredictionKind::kArx;
  // hv_prediction: model: the controller's prior, one profile of an idm or gap_learned
  // model file (models/human_prior.h), read from hv_model / hv_model_profile.
  std::shared_ptr<const IdmHuman> hv_model;
  std::string hv_model_path;
  // gp_mpc: the residual acceleration the MPC learns online about the human it follows
  // (models/residual_gp/; with no inducing inputs, the unexplained acceleration eta
  // alone). Null: nothing is learned and the prediction has no variance (nominal_mpc).
  std::shared_ptr<const ResidualGp> residual;
  double tol = 1e-6;       // Ipopt tol
  int max_iter = 100;      // Ipopt max_iter
  bool warm_start = true;  // start from the previous solution (held or shifted)
  QpFormulation formulation = QpFormulation::kAuto;
  // (2): ARX coefficients of the HV prediction (17c).
  std::array<double, 4> arx_c = ArxCoefficients::Paper().c;
  std::array<double, 4> arx_b = ArxCoefficients::Paper().b;
  // Fallback gap-keeping law (fallback.h), used when a solve fails.
  double fallback_time_gap_s = 0.1;
  // Strongest braking the fallback gives the leader while the HV is close behind.
  double fallback_brake_mps2 = 2.0;

  ArxCoefficients Arx() const { return ArxCoefficients{arx_c, arx_b}; }
  // kAuto resolved for this horizon.
  QpFormulation ResolvedFormulation() const {
    if (formulation != QpFormulation::kAuto) return formulation;
    return horizon_steps <= kCondensedMaxHorizon ? QpFormulation::kCondensed : QpFormulation::kFull;
  }
};

// Reads the MpcConfig keys (and loads hv_model); the caller reads its own keys, then calls
// Finish(). `ctx` says whether the host handed an oracle (hv_prediction: oracle needs one).
MpcConfig ReadMpcConfig(ParamReader* reader, const ControllerContext& ctx);

const char* ToString(QpFormulation f);
const char* ToString(HvPredictionKind p);
const char* ToString(TerminalSet t);
const char* ToString(SpacingPolicy s);

}  // namespace mixsim
