#include "sim/v2v_channel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "sim/world_loader.h"

namespace mixsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Sends step k's value 100 + k from the one sender, then reads what step k + 1 sees.
std::vector<V2vReceived> Drive(V2vChannel* ch, int steps) {
  std::vector<V2vReceived> seen;
  for (int k = 0; k < steps; ++k) {
    seen.push_back(ch->Receive(k)[0]);
    ch->Send(k, {100.0 + k});
  }
  return seen;
}

TEST(V2vChannel, IdealChannelShowsTheLastStepsCommand) {
  V2vChannel ch(V2vSpec{}, 1, 0.1, 1);
  const std::vector<V2vReceived> seen = Drive(&ch, 5);
  EXPECT_EQ(seen[0].a_mps2, 0.0);
  EXPECT_EQ(seen[0].age_s, kInf);
  for (int k = 1; k < 5; ++k) {
    EXPECT_DOUBLE_EQ(seen[k].a_mps2, 100.0 + (k - 1));
    EXPECT_DOUBLE_EQ(seen[k].age_s, 0.1);
  }
}

TEST(V2vChannel, DelayIsRoundedUpToTheGrid) {
  // 0.15 s at dt 0.05: exactly 3 steps; at dt 0.1: 2 steps (0.2 s, never early).
  V2vChannel fine(V2vSpec{0.15, 0.0, 0.0}, 1, 0.05, 1);
  const std::vector<V2vReceived> a = Drive(&fine, 8);
  EXPECT_EQ(a[2].age_s, kInf);
  EXPECT_DOUBLE_EQ(a[3].a_mps2, 100.0);
  EXPECT_NEAR(a[3].age_s, 0.15, 1e-12);
  EXPECT_DOUBLE_EQ(a[7].a_mps2, 104.0);
  V2vChannel coarse(V2vSpec{0.15, 0.0, 0.0}, 1, 0.1, 1);
  const std::vector<V2vReceived> b = Drive(&coarse, 4);
  EXPECT_EQ(b[1].age_s, kInf);
  EXPECT_DOUBLE_EQ(b[2].a_mps2, 100.0);
  EXPECT_NEAR(b[2].age_s, 0.2, 1e-12);
}

TEST(V2vChannel, APeriodLongerThanTheStepHoldsTheLastMessage) {
  V2vChannel ch(V2vSpec{0.0, 0.3, 0.0}, 1, 0.1, 1);
  const std::vector<V2vReceived> seen = Drive(&ch, 7);
  // Sent at steps 0, 3, 6; each seen from the next step on, and aging until the next.
  EXPECT_DOUBLE_EQ(seen[1].a_mps2, 100.0);
  EXPECT_NEAR(seen[3].age_s, 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(seen[3].a_mps2, 100.0);
  EXPECT_DOUBLE_EQ(seen[4].a_mps2, 103.0);
  EXPECT_NEAR(seen[4].age_s, 0.1, 1e-12);
}

TEST(V2vChannel, LossIsSeededAndHoldsTheLastValue) {
  const V2vSpec lossy{0.0, 0.0, 0.3};
  V2vChannel a(lossy, 1, 0.1, 7), b(lossy, 1, 0.1, 7), c(lossy, 1, 0.1, 8);
  const int n = 20000;
  const std::vector<V2vReceived> sa = Drive(&a, n), sb = Drive(&b, n), sc = Drive(&c, n);
  int lost = 0, differs = 0;
  for (int k = 1; k < n; ++k) {
    EXPECT_EQ(sa[k].a_mps2, sb[k].a_mps2);
    EXPECT_EQ(sa[k].age_s, sb[k].age_s);
    differs += sa[k].age_s != sc[k].age_s;
    if (sa[k].a_mps2 != 100.0 + (k - 1)) {
      ++lost;
      // The previous value is held, one step older.
      EXPECT_DOUBLE_EQ(sa[k].a_mps2, sa[k - 1].a_mps2);
      EXPECT_NEAR(sa[k].age_s, sa[k - 1].age_s + 0.1, 1e-9);
    }
  }
  // 0.3 of n - 1 messages, within 4 standard deviations (sqrt(n p (1 - p)) = 65).
  EXPECT_NEAR(lost, 0.3 * (n - 1), 4 * 65);
  EXPECT_GT(differs, 1000);  // another seed, another pattern
}

TEST(V2vChannel, SendersAreIndependentAndOrdered) {
  V2vChannel ch(V2vSpec{0.1, 0.0, 0.0}, 3, 0.1, 1);
  ch.Send(0, {1.0, 2.0, 3.0});
  ch.Send(1, {4.0, 5.0, 6.0});
  const std::vector<V2vReceived>& r = ch.Receive(2);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_DOUBLE_EQ(r[0].a_mps2, 4.0);
  EXPECT_DOUBLE_EQ(r[2].a_mps2, 6.0);
  EXPECT_NEAR(r[1].age_s, 0.1, 1e-12);
}

constexpr const char* kWorld = R"(name: tiny
dt_s: 0.05
duration_s: 2
platoon:
  avs:
    - {p0_m: 0, v0_mps: 5}
hv: {p0_m: -24, v0_mps: 5}
reference: {type: steps, initial_mps: 10}
controller: {name: acc}
)";

std::string ErrorOf(const std::string& v2v) {
  try {
    ParseWorld(std::string(kWorld) + v2v, "w.yaml", ".");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(V2vChannel, WorldKeys) {
  const WorldSpec w = ParseWorld(std::string(kWorld) + "v2v: {delay_s: 0.15, period_s: 0.1, loss: 0.2}\n", "w.yaml", ".");
  EXPECT_DOUBLE_EQ(w.v2v.delay_s, 0.15);
  EXPECT_DOUBLE_EQ(w.v2v.period_s, 0.1);
  EXPECT_DOUBLE_EQ(w.v2v.loss, 0.2);
  EXPECT_EQ(ParseWorld(std::string(kWorld) + "v2v: ideal\n", "w.yaml", ".").v2v.delay_s, 0.0);
  EXPECT_EQ(ErrorOf("v2v: {period_s: 0.12}\n"),
            "w.yaml:10:17: v2v.period_s: expected a whole multiple of dt_s = 0.05, got 0.12");
  EXPECT_EQ(ErrorOf("v2v: {loss: 1}\n"), "w.yaml:10:13: v2v.loss: expected a number in [0, 0.999], got 1");
  EXPECT_EQ(ErrorOf("v2v: lossy\n"), "w.yaml:10:6: v2v: expected ideal or a map {delay_s, period_s, loss}, got 'lossy'");
}

}  // namespace
}  // namespace mixsim
