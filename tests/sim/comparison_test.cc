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

// The shipped worlds: the gap-aware human behind, the MPCs predicting it with their own
// model (GP-MPC learning its residual online), the braking terminal set, a time-gap
// spacing, the emergency a hard ceiling. Both MPCs stop for the emergency instead of
// fleeing the human (the paper set-up above runs 4108 m), no solve fails, every AV-AV
// gap holds Δ, and GP-MPC keeps the AV-HV gap ≥ Δ on at least p_def = 0.95 of the steps
// where some command could have kept it (cc_satisfaction_attainable, docs/worlds.md):
// the smallest gaps, ~7 m, are the human's own standstill gap behind a stopped platoon,
// which no command can change. The leader travels less than the paper's 2413.70 m:
// obeying the ceiling shaped by a_min = -4 m/s^2 it can cover at most 2238 m
// (docs/reproduction.md).
void ExpectSafe(const RunMetrics& nom, const RunMetrics& gp, double delta_m) {
  EXPECT_EQ(nom.collisions + gp.collisions, 0);
  EXPECT_EQ(nom.solver_failures + gp.solver_failures, 0);
  EXPECT_EQ(nom.fallback_steps + gp.fallback_steps, 0);
  EXPECT_GE(nom.min_gap_av_av_m, delta_m - 1e-6);
  EXPECT_GE(gp.min_gap_av_av_m, delta_m - 1e-6);
  const auto attainable = [](const RunMetrics& m) {
    return static_cast<double>(m.cc_attainable_satisfied) / static_cast<double>(m.cc_attainable);
  };
  // The promise of (12d) for p_def = 0.95. Whether GP-MPC keeps it more often than the
  // nominal MPC is a question for a population of humans, not for this one: this human is
  // the controllers' own prior, noise-free, so GP-MPC learns a spread of centimetres and
  // drives nearly as the nominal MPC does (docs/reproduction.md, "Chance constraint").
  EXPECT_GE(attainable(gp), 0.95);
  EXPECT_GE(attainable(nom), 0.95);
}

TEST(ShippedComparison, EmergencyBraking) {
  const auto r = Compare("emergency_braking");
  ExpectNear(r[0].metrics, {2201.70, 2203.50, 2208.25, 7.25}, "nominal_mpc");
  ExpectNear(r[1].metrics, {2201.65, 2203.45, 2208.27, 7.19}, "gp_mpc");
  ExpectSafe(r[0].metrics, r[1].metrics, 10.0);
  // The platoon stays a platoon: AV2 ends 10.2 m behind AV1 (the 126 m of a platoon
  // whose follower may never be faster than its leader are gone).
  const double final_gap_m = 12.0 + r[0].metrics.distance_m[0] - r[0].metrics.distance_m[1];  // 12 m at rest
  EXPECT_LT(final_gap_m, 12.5);
}

TEST(ShippedComparison, Wltp) {
  const auto r = Compare("wltp");
  ExpectNear(r[0].metrics, {2271.78, 2263.63, 2179.42, 9.97}, "nominal_mpc");
  ExpectNear(r[1].metrics, {2272.26, 2264.10, 2179.89, 10.03}, "gp_mpc");
  ExpectSafe(r[0].metrics, r[1].metrics, 10.0);
  // The leader covers the cycle's 2326.6 m within 3 %: (17a)'s q_follow term, symmetric
  // as in the paper, holds it back towards its followers (the paper's Table III: 2163.82 m).
  EXPECT_NEAR(r[0].metrics.distance_m[0], 2326.6, 0.03 * 2326.6);
}

// The same comparison on the Bullet plant, on the curved, bumpy test track (issue 4),
// with the gap-aware human: no chassis touches, no car leaves the road, GP-MPC keeps
// the AV-HV gap on at least the nominal MPC's share of the attainable steps. The report
// carries the physics columns.
TEST(PhysicsComparison, TestTrack) {
  const auto r = Compare("test_track");
  const RunMetrics& nom = r[0].metrics;
  const RunMetrics& gp = r[1].metrics;
  ExpectNear(nom, {691.50, 693.30, 698.22, 7.04}, "nominal_mpc");
  ExpectNear(gp, {691.91, 693.71, 698.70, 6.99}, "gp_mpc");
  EXPECT_GE(gp.cc_attainable_satisfied * nom.cc_attainable, nom.cc_attainable_satisfied * gp.cc_attainable);
  EXPECT_EQ(nom.collisions + gp.collisions, 0);
  EXPECT_EQ(nom.solver_failures + gp.solver_failures, 0);
  EXPECT_EQ(nom.off_road_s + gp.off_road_s, 0.0);
  EXPECT_GE(std::min(nom.min_gap_av_av_m, gp.min_gap_av_av_m), 10.0 - 0.2);  // Bullet: Δ - 0.2 m
  const WorldSpec w = LoadWorld(std::string(MIXSIM_SOURCE_DIR) + "/worlds/test_track.yaml");
  const std::string md = ComparisonMarkdown(w, r);
  EXPECT_NE(md.find("| controller | time below Δ [s] | slack integral [m·s] | min TTC [s] | time TTC < 1.5 s [s] | "
                    "max DRAC [m/s²] | min time headway [s] | gap ≥ Δ, share of steps | gap ≥ Δ, attainable | "
                    "max decel [m/s²] | max jerk [m/s³] | max lateral [m] | off road [s] |"),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace mixsim
