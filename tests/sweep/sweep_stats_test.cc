// The gather's statistics against published values (app/sweep/sweep_stats.h).
#include "app/sweep/sweep_stats.h"

#include <cmath>

#include <gtest/gtest.h>

namespace mixsim::sweep {
namespace {

TEST(SweepStats, StudentTQuantilesMatchTables) {
  // t_{0.975, ν} from any table.
  EXPECT_NEAR(StudentTQuantile(0.975, 1), 12.706205, 1e-6);
  EXPECT_NEAR(StudentTQuantile(0.975, 2), 4.302653, 1e-6);
  EXPECT_NEAR(StudentTQuantile(0.975, 3), 3.182446, 1e-6);
  EXPECT_NEAR(StudentTQuantile(0.975, 5), 2.570582, 1e-6);
  EXPECT_NEAR(StudentTQuantile(0.975, 10), 2.228139, 1e-6);
  EXPECT_NEAR(StudentTQuantile(0.975, 30), 2.042272, 1e-6);
  EXPECT_NEAR(StudentTQuantile(0.975, 1000), 1.962339, 1e-6);
  EXPECT_NEAR(StudentTQuantile(0.025, 4), -2.776445, 1e-6);
}

TEST(SweepStats, WilsonIntervals) {
  const Proportion a = WilsonInterval(8, 10);
  EXPECT_DOUBLE_EQ(a.rate, 0.8);
  EXPECT_NEAR(a.low, 0.490162, 1e-6);
  EXPECT_NEAR(a.high, 0.943318, 1e-6);
  const Proportion b = WilsonInterval(0, 3);  // never zero width, even with no event
  EXPECT_EQ(b.low, 0.0);
  EXPECT_NEAR(b.high, 0.561497, 1e-6);
  const Proportion c = WilsonInterval(0, 0);
  EXPECT_EQ(c.trials, 0);
  EXPECT_EQ(c.high, 0.0);
}

TEST(SweepStats, DescribeLeavesOutNonFiniteValues) {
  const SampleStats s = Describe({1.0, 2.0, 3.0, INFINITY, 4.0});
  EXPECT_EQ(s.n, 4);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.std, 1.290994, 1e-6);
  const double half = 3.182446 * 1.290994 / 2.0;  // t_{0.975, 3} · s / √4
  EXPECT_NEAR(s.ci_low, 2.5 - half, 1e-5);
  EXPECT_NEAR(s.ci_high, 2.5 + half, 1e-5);
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 4.0);
  const SampleStats one = Describe({5.0});
  EXPECT_EQ(one.std, 0.0);
  EXPECT_EQ(one.ci_low, 5.0);
  EXPECT_TRUE(std::isnan(Describe({}).mean));
}

}  // namespace
}  // namespace mixsim::sweep
