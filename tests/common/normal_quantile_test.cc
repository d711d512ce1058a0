#include "common/normal_quantile.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mixsim {
namespace {

TEST(NormalQuantile, KnownValuesAndRoundTrip) {
  EXPECT_NEAR(NormalQuantile(0.95), 1.6448536269514722, 1e-14);
  EXPECT_NEAR(NormalQuantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(NormalQuantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(NormalQuantile(1e-6), -4.753424308822899, 1e-12);
  for (double p : {1e-10, 0.01, 0.02425, 0.3, 0.7, 0.99, 1 - 1e-9}) {
    const double x = NormalQuantile(p);
    EXPECT_NEAR(0.5 * std::erfc(-x / std::sqrt(2.0)), p, 1e-15 + 1e-13 * p) << p;
  }
  EXPECT_TRUE(std::isnan(NormalQuantile(0.0)));
  EXPECT_TRUE(std::isnan(NormalQuantile(1.0)));
}

}  // namespace
}  // namespace mixsim
