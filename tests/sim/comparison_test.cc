// The paper's comparison (nominal MPC vs GP-MPC on the same world and the same learned
// human) as a CI regression check.
//
// Expected figures: what this build produced on Debian 12 (Ipopt 3.11.9 + MUMPS, GCC 12,
// -ffp-contract=off) when the check was written. The runs are deterministic on one
// machine; the tolerances (1 % of a distance, 0.1 m of a gap) absorb the last-bit
// differences of other CPUs (docs/reliability.md, "Reproducibility"), another compiler,
// BLAS or Ipopt build, and are far below the effects compared (0.7 m and more between
// controllers).
// The properties the paper claims are checked as such, not through the numbers.
#include "sim/comparison.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "common/run_files.h"

#include "sim/runner.h"
#include "sim/world_loader.h"

namespace mixsim {
namespace {

const std::vector<std::string> kPlugins = {MIXSIM_PLUGIN_DIR};

struct Expected {
  double av1_m, av2_m, hv_m, min_gap_av_hv_m;
};

void ExpectNear(const RunMetrics& m, const Expected& e, const std::string& what) {
  EXPECT_NEAR(m.distance_m[0], e.av1_m, 0.01 * e.av1_m) << what;
  EXPECT_NEAR(m.distance_m[1], e.av2_m, 0.01 * e.av2_m) << what;
  EXPECT_NEAR(m.distance_m[2], e.hv_m, 0.01 * e.hv_m) << what;
  EXPECT_NEAR(m.min_gap_av_hv_m, e.min_gap_av_hv_m, 0.1) << what;
}

// `world_name` is a path under worlds/: "paper/wltp" is the paper's set-up (its ARX+GP
// human, unlimited, and the paper's MPC), "wltp" the shipped world (the gap-aware human).
std::vector<ComparisonEntry> Compare(const std::string& world_name) {
  const WorldSpec w = LoadWorld(std::string(MIXSIM_SOURCE_DIR) + "/worlds/" + world_name + ".yaml");
  std::vector<ComparisonEntry> out;
  for (const char* c : {"nominal_mpc", "gp_mpc"}) {
    out.push_back({c, RunWorld(w.WithController(c), kPlugins).metrics});
  }
  const nlohmann::ordered_json json = nlohmann::ordered_json::parse(ComparisonJson(w, out));
  EXPECT_EQ(json.at("nominal_mpc").at("distance_m").at("av1").get<double>(), out[0].metrics.distance_m[0]);
  EXPECT_EQ(json.at("time_ratio").at("nominal_mpc").get<double>(), 1.0);
  EXPECT_EQ(json.at("time_ratio").at("gp_mpc").get<double>(),
            out[1].metrics.controller_time.mean_s / out[0].metrics.controller_time.mean_s);
  EXPECT_EQ(run_files::ComparisonControllers(json.dump()), (std::vector<std::string>{"nominal_mpc", "gp_mpc"}));
  return out;
}

// Sec. VI-B. GP-MPC keeps a larger minimum AV-HV gap than the nominal MPC and nothing
// collides, as in the paper. Unlike the paper, neither keeps the gap >= Δ = 10 m: the
// HV (12 m behind at rest) closes in by 0.2 s x speed because the ARX of eq. (2) leads
// rather than lags its input, and above 25 m/s the learned GP has no data to correct
// it (docs/reproduction.md). Both MPCs then run ahead of the human instead of braking.
TEST(PaperComparison, EmergencyBraking) {
  const auto r = Compare("paper/emergency_braking");
  const RunMetrics& nom = r[0].metrics;
  const RunMetrics& gp = r[1].metrics;
  ExpectNear(nom, {4108.29, 4110.23, 4112.23, 7.64}, "nominal_mpc");
  ExpectNear(gp, {4271.42, 4273.38, 4276.05, 8.32}, "gp_mpc");
  EXPECT_GT(gp.min_gap_av_hv_m, nom.min_gap_av_hv_m);
  EXPECT_EQ(nom.collisions, 0);
  EXPECT_EQ(gp.collisions, 0);
}

// Sec. VI-C. Here the paper's claim holds in full: GP-MPC's minimum AV-HV gap exceeds
// the nominal MPC's and stays >= Δ, and nothing collides.
TEST(PaperComparison, Wltp) {
  const auto r = Compare("paper/wltp");
  const RunMetrics& nom = r[0].metrics;
  const RunMetrics& gp = r[1].metrics;
  ExpectNear(nom, {2193.04, 2121.66, 2089.79, 10.60}, "nominal_mpc");
  ExpectNear(gp, {2192.29, 2120.20, 2086.06, 12.00}, "gp_mpc");
  EXPECT_GT(gp.min_gap_av_hv_m, nom.min_gap_av_hv_m);
  EXPECT_GE(gp.min_gap_av_hv_m, 10.0);
  EXPECT_EQ(nom.collisions + gp.collisions, 0);
  EXPECT_EQ(nom.solver_failures + gp.solver_failures, 0);
}

// The shipped worlds (issue 11): the gap-aware human behind, the MPCs predicting it
// with its own model, terminal safe-stopping rows, the emergency a hard ceiling. Both
// MPCs stop for the emergency instead of fleeing the human (the paper set-up above runs
// 4108 m), no solve fails, every AV-AV gap holds Δ, and GP-MPC's smallest AV-HV gap is
// at least the nominal MPC's. The leader travels less than the paper's 2413.70 m: obeying
// the ceiling shaped by a_min = -4 m/s^2 it can cover at most 2238 m (docs/reproduction.md).
void ExpectSafe(const RunMetrics& nom, const RunMetrics& gp, double delta_m) {
  EXPECT_EQ(nom.collisions + gp.collisions, 0);
  EXPECT_EQ(nom.solver_failures + gp.solver_failures, 0);
  EXPECT_EQ(nom.fallback_steps + gp.fallback_steps, 0);
  EXPECT_GE(nom.min_gap_av_av_m, delta_m - 1e-6);
  EXPECT_GE(gp.min_gap_av_av_m, delta_m - 1e-6);
  EXPECT_GE(gp.min_gap_av_hv_m, nom.min_gap_av_hv_m);
}

TEST(ShippedComparison, EmergencyBraking) {
  const auto r = Compare("emergency_braking");
  ExpectNear(r[0].metrics, {2123.45, 2036.25, 2037.90, 9.10}, "nominal_mpc");
  ExpectNear(r[1].metrics, {2123.46, 2037.10, 2038.77, 9.13}, "gp_mpc");
  ExpectSafe(r[0].metrics, r[1].metrics, 10.0);
}

TEST(ShippedComparison, Wltp) {
  const auto r = Compare("wltp");
  ExpectNear(r[0].metrics, {2183.96, 1992.91, 1949.87, 10.00}, "nominal_mpc");
  ExpectNear(r[1].metrics, {2187.47, 1998.19, 1955.15, 10.15}, "gp_mpc");
  ExpectSafe(r[0].metrics, r[1].metrics, 10.0);
  EXPECT_NEAR(r[0].metrics.distance_m[0], 2163.82, 0.03 * 2163.82);  // paper Table III, within 3 %
}

// The same comparison on the Bullet plant, on the curved, bumpy test track (issue 4),
// with the gap-aware human: no chassis touches, no car leaves the road, GP-MPC keeps
// at least the nominal MPC's AV-HV gap. The report carries the physics columns.
TEST(PhysicsComparison, TestTrack) {
  const auto r = Compare("test_track");
  const RunMetrics& nom = r[0].metrics;
  const RunMetrics& gp = r[1].metrics;
  ExpectNear(nom, {658.68, 623.93, 625.67, 9.89}, "nominal_mpc");
  ExpectNear(gp, {656.64, 624.99, 626.51, 10.05}, "gp_mpc");
  EXPECT_GE(gp.min_gap_av_hv_m, nom.min_gap_av_hv_m);
  EXPECT_EQ(nom.collisions + gp.collisions, 0);
  EXPECT_EQ(nom.solver_failures + gp.solver_failures, 0);
  EXPECT_EQ(nom.off_road_s + gp.off_road_s, 0.0);
  EXPECT_GE(std::min(nom.min_gap_av_av_m, gp.min_gap_av_av_m), 10.0 - 0.2);  // Bullet: Δ - 0.2 m
  const WorldSpec w = LoadWorld(std::string(MIXSIM_SOURCE_DIR) + "/worlds/test_track.yaml");
  const std::string md = ComparisonMarkdown(w, r);
  EXPECT_NE(md.find("| controller | time below Δ [s] | slack integral [m·s] | min TTC [s] | max decel [m/s²] | "
                    "max jerk [m/s³] | "
                    "max lateral [m] | off road [s] |"),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace mixsim
