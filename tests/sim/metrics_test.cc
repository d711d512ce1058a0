#include "sim/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/world_loader.h"

namespace mixsim {
namespace {

constexpr const char* kWorld = R"(dt_s: 0.5
duration_s: 1
platoon:
  length_m: 5
  avs: [{p0_m: 0, v0_mps: 10}, {p0_m: -20, v0_mps: 10}]
hv: {p0_m: -40, v0_mps: 10, length_m: 5}
reference: {type: steps, initial_mps: 10}
controller: {name: acc}
)";

SimState At(std::int64_t step, std::vector<double> p, std::vector<double> v, std::vector<double> a) {
  SimState s;
  s.step = step;
  s.t_s = 0.5 * static_cast<double>(step);
  s.av_p_m = {p[0], p[1]};
  s.av_v_mps = {v[0], v[1]};
  s.av_a_mps2 = {a[0], a[1]};
  s.hv_p_m = p[2];
  s.hv_v_mps = v[2];
  s.hv_a_mps2 = a[2];
  return s;
}

TEST(Metrics, TimeToCollisionDecelerationAndJerkByHand) {
  const WorldSpec w = ParseWorld(kWorld, "w.yaml", ".");
  MetricsCollector m;
  const SimState s0 = At(0, {0, -20, -40}, {10, 10, 10}, {0, 0, 0});
  // av2 closes on av1 at 2 m/s with a 15 m bumper gap (7.5 s); the HV falls back.
  const SimState s1 = At(1, {5, -15, -36}, {10, 12, 8}, {0, 4, -4});
  const SimState s2 = At(2, {10, -9, -32}, {8, 12, 6}, {-4, 0, -4});
  m.OnStart(w, s0);
  StepRecord rec;
  m.OnStep(s0, rec);
  m.OnStep(s1, rec);
  m.OnEnd(s2);
  const RunMetrics& r = m.metrics();
  // s2: gap 19 m - 5 m length = 14 m bumper to bumper, closing at 4 m/s.
  EXPECT_DOUBLE_EQ(r.min_ttc_s[0], std::min(15.0 / 2.0, 14.0 / 4.0));
  EXPECT_EQ(r.min_ttc_s[1], std::numeric_limits<double>::infinity());  // never closing
  EXPECT_DOUBLE_EQ(r.max_decel_mps2[0], 4.0);
  EXPECT_DOUBLE_EQ(r.max_decel_mps2[1], 0.0);
  EXPECT_DOUBLE_EQ(r.max_decel_mps2[2], 4.0);
  // Jerk between the periods ending at s1 and s2 (the state at t_0 has no acceleration).
  EXPECT_DOUBLE_EQ(r.max_jerk_mps3[0], 4.0 / 0.5);
  EXPECT_DOUBLE_EQ(r.max_jerk_mps3[1], 4.0 / 0.5);
  EXPECT_DOUBLE_EQ(r.max_jerk_mps3[2], 0.0);
  EXPECT_EQ(r.collisions, 0);
}

// Time below Δ counts a step when any consecutive gap is below Δ; the AV-HV figure (the
// chance constraint's) only when the last AV's gap to the human is.
TEST(Metrics, TimeBelowDeltaForAnyGapAndForTheAvHvGap) {
  std::string text = kWorld;
  text.replace(text.find("  length_m: 5\n"), 13, "  length_m: 5\n  delta_m: 10\n");
  const WorldSpec w = ParseWorld(text, "w.yaml", ".");
  MetricsCollector m;
  const SimState s0 = At(0, {0, -20, -40}, {10, 10, 10}, {0, 0, 0});   // gaps 20, 20
  const SimState s1 = At(1, {5, -3, -23}, {10, 10, 10}, {0, 0, 0});    // 8 (AV-AV), 20
  const SimState s2 = At(2, {10, -10, -19}, {10, 10, 10}, {0, 0, 0});  // 20, 9 (AV-HV)
  const SimState s3 = At(3, {15, -5, -14}, {10, 10, 10}, {0, 0, 0});
  m.OnStart(w, s0);
  StepRecord rec;
  m.OnStep(s0, rec);
  m.OnStep(s1, rec);
  m.OnStep(s2, rec);
  m.OnEnd(s3);
  EXPECT_DOUBLE_EQ(m.metrics().time_below_delta_s, 2 * 0.5);
  EXPECT_DOUBLE_EQ(m.metrics().time_below_delta_av_hv_s, 1 * 0.5);
}

// A gap the solver holds at Δ to within kBelowDeltaMargin_m is not below it; 2 µm under is.
TEST(Metrics, AGapWithinTheMarginOfDeltaIsNotBelowIt) {
  std::string text = kWorld;
  text.replace(text.find("  length_m: 5\n"), 13, "  length_m: 5\n  delta_m: 10\n");
  const WorldSpec w = ParseWorld(text, "w.yaml", ".");
  MetricsCollector m;
  const SimState s0 = At(0, {0, -20, -30 + 5e-7}, {10, 10, 10}, {0, 0, 0});  // AV-HV gap 10 - 5e-7
  const SimState s1 = At(1, {5, -15, -25 + 2e-6}, {10, 10, 10}, {0, 0, 0});  // 10 - 2e-6
  m.OnStart(w, s0);
  StepRecord rec;
  m.OnStep(s0, rec);
  m.OnStep(s1, rec);
  m.OnEnd(At(2, {10, -10, -20}, {10, 10, 10}, {0, 0, 0}));
  EXPECT_DOUBLE_EQ(m.metrics().time_below_delta_av_hv_s, 1 * 0.5);
}

TEST(Metrics, ContactFlagsDecideCollisionsWhenPresent) {
  const WorldSpec w = ParseWorld(kWorld, "w.yaml", ".");
  MetricsCollector m;
  SimState s0 = At(0, {0, -20, -40}, {10, 10, 10}, {0, 0, 0});
  s0.pair_contact = {false, false};
  SimState s1 = s0;
  s1.step = 1;
  s1.pair_contact = {true, false};  // touching with a positive gap: a physics contact
  SimState s2 = s1;
  s2.step = 2;
  m.OnStart(w, s0);
  StepRecord rec;
  m.OnStep(s0, rec);
  m.OnStep(s1, rec);
  m.OnEnd(s2);
  EXPECT_EQ(m.metrics().collisions, 1);  // one event, held over two states
}

}  // namespace
}  // namespace mixsim
