// Shared fixtures of the MPC core tests (tests/controllers/mpc/*_test.cc): contexts,
// configurations, steady-state observations, and parameter maps.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "controllers/api/controller.h"
#include "controllers/mpc/condensed_qp.h"
#include "controllers/mpc/fallback.h"
#include "controllers/mpc/feasibility.h"
#include "controllers/mpc/mpc_config.h"
#include "controllers/mpc/nominal.h"
#include "controllers/mpc/platoon_mpc.h"
#include "controllers/mpc/platoon_qp.h"
#include "models/arx.h"

namespace mixsim::mpc_test {

using Eigen::MatrixXd;
using Eigen::VectorXd;

inline ControllerContext Context(int num_avs) {
  ControllerContext ctx;
  ctx.num_avs = num_avs;
  ctx.dt_s = 0.1;
  ctx.delta_m = 10.0;
  return ctx;
}

// The paper's eq. (17): ARX prediction of the HV, no terminal rows. Most tests check
// the formulation against a dense transcription of (17), so they use this one.
inline MpcConfig Config(int horizon, QpFormulation form = QpFormulation::kAuto) {
  MpcConfig cfg;
  cfg.horizon_steps = horizon;
  cfg.formulation = form;
  cfg.tol = 1e-9;  // tight, so that comparisons at 1e-5 test the formulation, not tol
  cfg.hv_prediction = HvPredictionKind::kArx;
  cfg.terminal_safe_stop = false;
  return cfg;
}

// The defaults: the world's driver predicts the HV, terminal safe-stopping rows on.
inline MpcConfig DefaultConfig(int horizon, QpFormulation form = QpFormulation::kAuto) {
  MpcConfig cfg = Config(horizon, form);
  const MpcConfig defaults;
  cfg.hv_prediction = defaults.hv_prediction;
  cfg.terminal_safe_stop = defaults.terminal_safe_stop;
  return cfg;
}

// A platoon in steady state: AVs at `v` spaced `gap`, the HV `hv_gap` behind.
inline Observation Cruise(int num_avs, int horizon, double v, double gap, double hv_gap, double v_ref) {
  Observation obs;
  for (int n = 0; n < num_avs; ++n) {
    obs.av_p_m.push_back(-gap * n);
    obs.av_v_mps.push_back(v);
    obs.av_a_mps2.push_back(0.0);
  }
  obs.hv_p_m = obs.av_p_m.back() - hv_gap;
  obs.hv_v_mps = v;
  obs.hv_v_hist_mps = {v, v, v, v};
  obs.last_av_v_hist_mps = {v, v, v, v};
  obs.v_ref_mps.assign(horizon, v_ref);
  return obs;
}

struct Solved {
  Command cmd;
  Diagnostics diag;
};

inline Solved StepOnce(PlatoonMpc* mpc, const Observation& obs, const HvCorrection& hv = {}) {
  Solved s;
  mpc->Step(obs, hv, &s.cmd, &s.diag);
  return s;
}


// The QP's equality rows (triplets) and Rollout (a forward simulation) are two
// implementations of (9), (17c), (17d): a point rolled out satisfies the rows.
inline Observation Irregular(int num_avs, int horizon) {
  Observation obs = Cruise(num_avs, horizon, 15.0, 14.0, 20.0, 18.0);
  obs.av_v_mps = {15.0, 16.5, 14.2};
  obs.av_v_mps.resize(num_avs, 15.5);
  obs.hv_v_hist_mps = {15.0, 14.8, 14.5, 14.1};
  obs.hv_v_mps = 15.0;
  obs.last_av_v_hist_mps = {obs.av_v_mps.back(), 15.2, 15.9, 15.0};
  return obs;
}

inline HvCorrection SomeCorrection(int horizon) {
  HvCorrection hv;
  for (int i = 0; i < horizon; ++i) {
    hv.mean_offset_mps.push_back(0.1 * std::sin(i));
    hv.variance_m2ps2.push_back(0.2 + 0.05 * i);
  }
  hv.quantile = 1.645;
  return hv;
}


inline Params MakeParams(std::vector<std::pair<std::string, std::vector<std::string>>> entries, bool list = false) {
  Params p;
  p.mark = {"w.yaml", 7, 3};
  int line = 8;
  for (auto& [k, v] : entries) {
    ParamEntry e;
    e.key = k;
    e.kind = list || v.size() != 1 ? ParamKind::kList : ParamKind::kScalar;
    e.values = v;
    e.key_mark = {"w.yaml", line, 3};
    e.mark = {"w.yaml", line++, 5};
    p.entries.push_back(e);
  }
  return p;
}

inline std::string CreateError(const Params& p) {
  try {
    CreateNominalMpc(Context(2), p);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}


}  // namespace mixsim::mpc_test
