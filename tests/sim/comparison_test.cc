// The paper's comparison (nominal MPC vs GP-MPC on the same world and the same learned
// human) as a CI regression check.
//
// Expected figures: what this build produced on Debian 12 (Ipopt 3.11.9 + MUMPS, GCC 12,
// -ffp-contract=off) when the check was written. The runs are deterministic, so on this
// platform they reproduce to the last digit; the tolerances (1 % of a distance, 0.1 m of
// a gap) only absorb floating-point differences from another compiler, BLAS or Ipopt
// build, and are far below the effects compared (0.7 m and more between controllers).
// The properties the paper claims are checked as such, not through the numbers.
#include "sim/comparison.h"

#include <gtest/gtest.h>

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

std::vector<ComparisonEntry> Compare(const std::string& world_name) {
  // hv.limits=none: the paper's human, unlimited, which these figures were taken with
  // (with the Jeep's limits the arx_gp human no longer brakes at 22 m/s^2; issue 10).
  const WorldSpec w = LoadWorld(std::string(MIXSIM_SOURCE_DIR) + "/worlds/" + world_name + ".yaml",
                                {"hv.limits=none"});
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
  const auto r = Compare("emergency_braking");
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
  const auto r = Compare("wltp");
  const RunMetrics& nom = r[0].metrics;
  const RunMetrics& gp = r[1].metrics;
  ExpectNear(nom, {2193.04, 2121.66, 2089.79, 10.60}, "nominal_mpc");
  ExpectNear(gp, {2192.29, 2120.20, 2086.06, 12.00}, "gp_mpc");
  EXPECT_GT(gp.min_gap_av_hv_m, nom.min_gap_av_hv_m);
  EXPECT_GE(gp.min_gap_av_hv_m, 10.0);
  EXPECT_EQ(nom.collisions + gp.collisions, 0);
  EXPECT_EQ(nom.solver_failures + gp.solver_failures, 0);
}

// The same comparison on the Bullet plant, on the curved, bumpy test track (issue 4):
// GP-MPC keeps >= Δ where the nominal MPC dips below it, no chassis touches and no car
// leaves the road. The report carries the physics columns.
TEST(PhysicsComparison, TestTrack) {
  const auto r = Compare("test_track");
  const RunMetrics& nom = r[0].metrics;
  const RunMetrics& gp = r[1].metrics;
  ExpectNear(nom, {864.97, 866.96, 866.64, 9.82}, "nominal_mpc");
  ExpectNear(gp, {881.34, 883.34, 879.80, 11.07}, "gp_mpc");
  EXPECT_GT(gp.min_gap_av_hv_m, nom.min_gap_av_hv_m);
  EXPECT_GE(gp.min_gap_av_hv_m, 10.0);
  EXPECT_EQ(nom.collisions + gp.collisions, 0);
  EXPECT_EQ(nom.off_road_s + gp.off_road_s, 0.0);
  const WorldSpec w = LoadWorld(std::string(MIXSIM_SOURCE_DIR) + "/worlds/test_track.yaml", {"hv.limits=none"});
  const std::string md = ComparisonMarkdown(w, r);
  EXPECT_NE(md.find("| controller | time below Δ [s] | slack integral [m·s] | min TTC [s] | max decel [m/s²] | "
                    "max jerk [m/s³] | "
                    "max lateral [m] | off road [s] |"),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace mixsim
