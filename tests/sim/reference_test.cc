#include "sim/reference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/error.h"

namespace mixsim {
namespace {

namespace fs = std::filesystem;

const std::string kWltpPath = std::string(MIXSIM_SOURCE_DIR) + "/data/wltp_class3.csv";

double Before(double t) { return std::nextafter(t, -std::numeric_limits<double>::infinity()); }

// ---- Steps ------------------------------------------------------------------------

TEST(StepsTest, HoldsInitialBeforeFirstStepAndSwitchesExactlyAtStepTimes) {
  const auto p = ReferenceProfile::Steps(10.0, {{5.0, 20.0}, {8.0, 15.0}});
  EXPECT_EQ(p.kind(), ReferenceProfile::Kind::kSteps);
  EXPECT_EQ(p.At(-100.0), 10.0);
  EXPECT_EQ(p.At(0.0), 10.0);
  EXPECT_EQ(p.At(Before(5.0)), 10.0);
  EXPECT_EQ(p.At(5.0), 20.0);  // the step's own time already has the new value
  EXPECT_EQ(p.At(6.5), 20.0);
  EXPECT_EQ(p.At(Before(8.0)), 20.0);
  EXPECT_EQ(p.At(8.0), 15.0);
  EXPECT_EQ(p.At(1e9), 15.0);
}

TEST(StepsTest, NoStepsIsConstant) {
  const auto p = ReferenceProfile::Steps(12.5, {});
  EXPECT_EQ(p.At(-1.0), 12.5);
  EXPECT_EQ(p.At(0.0), 12.5);
  EXPECT_EQ(p.At(1e6), 12.5);
}

TEST(StepsTest, StepAtTimeZeroAppliesFromZero) {
  const auto p = ReferenceProfile::Steps(0.0, {{0.0, 7.0}});
  EXPECT_EQ(p.At(Before(0.0)), 0.0);
  EXPECT_EQ(p.At(0.0), 7.0);
}

TEST(StepsTest, OfTwoStepsAtTheSameTimeTheLaterWins) {
  const auto p = ReferenceProfile::Steps(1.0, {{2.0, 3.0}, {2.0, 4.0}});
  EXPECT_EQ(p.At(Before(2.0)), 1.0);
  EXPECT_EQ(p.At(2.0), 4.0);
}

TEST(StepsTest, RejectsUnsortedSteps) {
  EXPECT_THROW(ReferenceProfile::Steps(0.0, {{5.0, 1.0}, {4.0, 2.0}}), std::invalid_argument);
}

TEST(StepsTest, DefaultConstructedIsZero) {
  const ReferenceProfile p;
  EXPECT_EQ(p.At(3.0), 0.0);
}

// ---- Linear -----------------------------------------------------------------------

TEST(LinearTest, InterpolatesBetweenSamplesAndHoldsOutside) {
  const auto p = ReferenceProfile::Linear({0.0, 10.0, 20.0}, {0.0, 20.0, 10.0});
  EXPECT_EQ(p.kind(), ReferenceProfile::Kind::kLinear);
  EXPECT_EQ(p.At(-5.0), 0.0);
  EXPECT_EQ(p.At(0.0), 0.0);
  EXPECT_DOUBLE_EQ(p.At(2.5), 5.0);
  EXPECT_EQ(p.At(10.0), 20.0);
  EXPECT_DOUBLE_EQ(p.At(15.0), 15.0);
  EXPECT_DOUBLE_EQ(p.At(19.0), 11.0);
  EXPECT_EQ(p.At(20.0), 10.0);
  EXPECT_EQ(p.At(100.0), 10.0);
}

TEST(LinearTest, OneSampleIsConstant) {
  const auto p = ReferenceProfile::Linear({3.0}, {4.0});
  EXPECT_EQ(p.At(0.0), 4.0);
  EXPECT_EQ(p.At(3.0), 4.0);
  EXPECT_EQ(p.At(9.0), 4.0);
}

TEST(LinearTest, RejectsBadSamples) {
  EXPECT_THROW(ReferenceProfile::Linear({}, {}), std::invalid_argument);
  EXPECT_THROW(ReferenceProfile::Linear({0.0, 1.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(ReferenceProfile::Linear({0.0, 0.0}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(ReferenceProfile::Linear({1.0, 0.0}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(ReferenceProfile::Linear({0.0, NAN}, {1.0, 2.0}), std::invalid_argument);
}

// ---- PCHIP ------------------------------------------------------------------------

// Cubic Hermite piece in the textbook basis form, h00 y0 + h10 h d0 + h01 y1 + h11 h d1:
// a different arrangement of the arithmetic from the one in reference.cc.
double HermiteBasis(double x0, double x1, double y0, double y1, double d0, double d1, double t) {
  const double h = x1 - x0;
  const double u = (t - x0) / h;
  const double h00 = 2 * u * u * u - 3 * u * u + 1;
  const double h10 = u * u * u - 2 * u * u + u;
  const double h01 = -2 * u * u * u + 3 * u * u;
  const double h11 = u * u * u - u * u;
  return h00 * y0 + h10 * h * d0 + h01 * y1 + h11 * h * d1;
}

// Data set A by hand. x = 0 1 3 4 6, y = 0 2 3 3 1, so h = 1 2 1 2 and the
// secants are del = 2, 1/2, 0, -1.
//  d1: same-sign secants 2 and 1/2 with h_{k-1} = 1, h_k = 2: w1 = 2*2+1 = 5,
//      w2 = 2+2*1 = 4, (w1+w2)/d1 = 5/2 + 4/(1/2) = 21/2, so d1 = 9/(21/2) = 6/7.
//  d2, d3: a zero secant on one side, so 0.
//  d0: ((2*1+2)*2 - 1*(1/2))/(1+2) = 5/2; same sign as 2; secants agree in sign, no clamp.
//  d4: ((2*2+1)*(-1) - 2*0)/(2+1) = -5/3; same sign as -1; |-5/3| < 3, kept.
// Evaluated exactly (rational arithmetic) at t = 1/2, 2, 5/2, 7/2, 5, 11/2:
// 135/112, 19/7, 655/224, 3, 29/12, 57/32. SciPy's PchipInterpolator, which
// implements the same MATLAB algorithm, gives the same six numbers.
TEST(PchipTest, MatchesHandComputedValues) {
  const std::vector<double> x = {0, 1, 3, 4, 6};
  const std::vector<double> y = {0, 2, 3, 3, 1};
  const auto p = ReferenceProfile::Pchip(x, y);
  EXPECT_EQ(p.kind(), ReferenceProfile::Kind::kPchip);
  EXPECT_NEAR(p.At(0.5), 135.0 / 112.0, 1e-14);
  EXPECT_NEAR(p.At(2.0), 19.0 / 7.0, 1e-14);
  EXPECT_NEAR(p.At(2.5), 655.0 / 224.0, 1e-14);
  EXPECT_EQ(p.At(3.5), 3.0);  // flat between two equal samples: exactly, not nearly
  EXPECT_NEAR(p.At(5.0), 29.0 / 12.0, 1e-14);
  EXPECT_NEAR(p.At(5.5), 57.0 / 32.0, 1e-14);

  // Everywhere on a grid, the same curve through the basis form and the hand slopes.
  const std::vector<double> d = {5.0 / 2.0, 6.0 / 7.0, 0.0, 0.0, -5.0 / 3.0};
  for (std::size_t k = 0; k + 1 < x.size(); ++k) {
    for (int j = 0; j <= 50; ++j) {
      const double t = x[k] + (x[k + 1] - x[k]) * j / 50.0;
      EXPECT_NEAR(p.At(t), HermiteBasis(x[k], x[k + 1], y[k], y[k + 1], d[k], d[k + 1], t), 1e-13)
          << "t = " << t;
    }
  }
}

// Slopes from finite differences. At a knot the second derivative jumps, so even the
// symmetric difference is only O(eps) accurate there: eps is kept small.
double CentralSlope(const ReferenceProfile& p, double t, double eps = 1e-8) {
  return (p.At(t + eps) - p.At(t - eps)) / (2 * eps);
}
double RightSlope(const ReferenceProfile& p, double t, double eps = 1e-7) {
  return (p.At(t + eps) - p.At(t)) / eps;
}

// Data set B: x = 0 3 3.5 5, y = 0 1 4 4.5, del = 1/3, 6, 1/3.
//  d0 = ((2*3+0.5)*(1/3) - 3*6)/3.5 < 0, opposite to del0: set to 0.
//  d3 = ((2*1.5+0.5)*(1/3) - 1.5*6)/2 < 0, opposite to del2: set to 0.
TEST(PchipTest, EndSlopeOfWrongSignIsZero) {
  const auto p = ReferenceProfile::Pchip({0, 3, 3.5, 5}, {0, 1, 4, 4.5});
  EXPECT_NEAR(RightSlope(p, 0.0), 0.0, 1e-6);
  EXPECT_NEAR((p.At(5.0) - p.At(5.0 - 1e-7)) / 1e-7, 0.0, 1e-6);
  // Interior d1: secants 1/3 and 6, h = 3 and 0.5: w1 = 2*0.5+3 = 4, w2 = 0.5+2*3 = 6.5,
  // d1 = 10.5 / (4*3 + 6.5/6) = 10.5 / (157/12) = 126/157.
  EXPECT_NEAR(CentralSlope(p, 3.0), 126.0 / 157.0, 1e-6);
}

// Data set C: x = 0 1 1.2 3, y = 0 1 0.2 0.3, del = 1, -4, 1/18.
//  d0 = ((2*1+0.2)*1 - 1*(-4))/1.2 = 31/6 > 3*del0 while the secants change sign:
//  clamped to 3*del0 = 3. Then on [0, 1] with d1 = 0: v(1/2) = 7/8 by hand.
TEST(PchipTest, EndSlopeIsClampedToThreeSecants) {
  const auto p = ReferenceProfile::Pchip({0, 1, 1.2, 3}, {0, 1, 0.2, 0.3});
  EXPECT_NEAR(RightSlope(p, 0.0), 3.0, 1e-5);
  EXPECT_NEAR(p.At(0.5), 0.875, 1e-14);
  EXPECT_NEAR(CentralSlope(p, 1.0), 0.0, 1e-6);  // local maximum: slope 0
}

TEST(PchipTest, TwoPointsAreAStraightLine) {
  const auto p = ReferenceProfile::Pchip({1.0, 3.0}, {2.0, 6.0});
  EXPECT_EQ(p.At(0.0), 2.0);
  EXPECT_DOUBLE_EQ(p.At(1.5), 3.0);
  EXPECT_DOUBLE_EQ(p.At(2.0), 4.0);
  EXPECT_DOUBLE_EQ(p.At(2.9), 5.8);
  EXPECT_EQ(p.At(5.0), 6.0);
}

TEST(PchipTest, InterpolatesKnotsExactlyAndHoldsOutside) {
  const std::vector<double> x = {-2.0, 0.0, 0.7, 1.0, 4.0, 4.5, 9.0};
  const std::vector<double> y = {3.0, 0.0, 0.0, 2.0, 2.5, 8.0, 1.0};
  const auto p = ReferenceProfile::Pchip(x, y);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(p.At(x[i]), y[i]) << "knot " << i;
  EXPECT_EQ(p.At(-50.0), 3.0);
  EXPECT_EQ(p.At(50.0), 1.0);
  // Approaching each knot from the left reaches it as well (continuity).
  for (std::size_t i = 1; i < x.size(); ++i) {
    EXPECT_NEAR(p.At(x[i] - 1e-9), y[i], 1e-7) << "knot " << i;
  }
}

TEST(PchipTest, NoOvershootBetweenEqualValues) {
  // Stop, go, stop: between equal samples the curve is exactly flat, so a speed
  // reference never dips below zero at a standstill.
  const std::vector<double> x = {0, 1, 2, 3, 4, 5, 6};
  const std::vector<double> y = {0, 0, 0, 10, 10, 0, 0};
  const auto p = ReferenceProfile::Pchip(x, y);
  for (int j = 0; j <= 6000; ++j) {
    const double t = j / 1000.0;
    const double v = p.At(t);
    EXPECT_GE(v, 0.0) << "t = " << t;
    EXPECT_LE(v, 10.0) << "t = " << t;
    if (t <= 2.0 || t >= 5.0) {
      EXPECT_EQ(v, 0.0) << "t = " << t;
    }
    if (t >= 3.0 && t <= 4.0) {
      EXPECT_EQ(v, 10.0) << "t = " << t;
    }
  }
}

TEST(PchipTest, MonotoneBetweenMonotoneData) {
  // Deterministic pseudo-random data (a fixed LCG, not <random>, whose
  // distributions differ between standard libraries) with uneven spacing.
  std::uint64_t state = 12345;
  auto next = [&state] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / static_cast<double>(1ULL << 53);
  };
  std::vector<double> x = {0.0}, y = {0.0};
  for (int i = 0; i < 40; ++i) {
    x.push_back(x.back() + 0.05 + 3.0 * next());
    // Runs of increase, plateaus and decrease.
    const double r = next();
    const double dy = i < 15 ? 5.0 * r * r : (i < 20 ? 0.0 : -4.0 * r * r);
    y.push_back(y.back() + dy);
  }
  const auto p = ReferenceProfile::Pchip(x, y);
  for (std::size_t k = 0; k + 1 < x.size(); ++k) {
    const double lo = std::min(y[k], y[k + 1]);
    const double hi = std::max(y[k], y[k + 1]);
    const double sign = y[k + 1] > y[k] ? 1.0 : (y[k + 1] < y[k] ? -1.0 : 0.0);
    double prev = p.At(x[k]);
    for (int j = 1; j <= 200; ++j) {
      const double t = x[k] + (x[k + 1] - x[k]) * j / 200.0;
      const double v = p.At(t);
      // Within the two samples' range and moving one way only (a tiny rounding slack).
      EXPECT_GE(v, lo - 1e-12) << "interval " << k << " t = " << t;
      EXPECT_LE(v, hi + 1e-12) << "interval " << k << " t = " << t;
      EXPECT_GE(sign * (v - prev), -1e-12) << "interval " << k << " t = " << t;
      prev = v;
    }
  }
}

TEST(PchipTest, IsContinuouslyDifferentiableAtKnots) {
  const std::vector<double> x = {0.0, 1.0, 2.5, 3.0, 5.0, 5.2, 8.0};
  const std::vector<double> y = {1.0, 3.0, 3.5, 6.0, 2.0, 1.5, 4.0};
  const auto p = ReferenceProfile::Pchip(x, y);
  const double eps = 1e-5;
  for (std::size_t i = 1; i + 1 < x.size(); ++i) {
    const double left = (p.At(x[i]) - p.At(x[i] - eps)) / eps;
    const double right = (p.At(x[i] + eps) - p.At(x[i])) / eps;
    // One-sided differences of a cubic differ from the derivative by O(eps * |v''|).
    EXPECT_NEAR(left, right, 1e-3) << "knot " << i;
  }
  // 3.5 -> 6 -> 2 changes direction at x = 3: slope 0 there.
  EXPECT_NEAR(CentralSlope(p, 3.0), 0.0, 1e-6);
}

TEST(PchipTest, RejectsBadSamples) {
  EXPECT_THROW(ReferenceProfile::Pchip({}, {}), std::invalid_argument);
  EXPECT_THROW(ReferenceProfile::Pchip({0.0, 1.0, 1.0}, {0.0, 1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(ReferenceProfile::Pchip({0.0, 1.0}, {0.0}), std::invalid_argument);
}

TEST(PchipTest, NanTimeGivesNan) {
  const auto p = ReferenceProfile::Pchip({0.0, 1.0, 2.0}, {0.0, 1.0, 0.0});
  EXPECT_TRUE(std::isnan(p.At(std::numeric_limits<double>::quiet_NaN())));
}

// ---- WLTP -------------------------------------------------------------------------

TEST(WltpTest, ReadsTheBundledCycle) {
  const ProfileSamples s = ReadProfileCsv(kWltpPath);
  ASSERT_EQ(s.t_s.size(), 1801u);
  ASSERT_EQ(s.v_mps.size(), 1801u);
  EXPECT_EQ(s.t_s.front(), 0.0);
  EXPECT_EQ(s.t_s.back(), 1800.0);
  EXPECT_EQ(s.v_mps.front(), 0.0);
  EXPECT_EQ(s.v_mps.back(), 0.0);
  const double vmax = *std::max_element(s.v_mps.begin(), s.v_mps.end());
  EXPECT_DOUBLE_EQ(vmax, 131.3 / 3.6);
  EXPECT_NEAR(vmax, 36.47, 0.005);
  for (double v : s.v_mps) EXPECT_GE(v, 0.0);
}

TEST(WltpTest, CompressedCycleLastsOneTenthAndNeverGoesNegative) {
  const ProfileSamples s = ReadProfileCsv(kWltpPath);
  const auto p = LoadWltpProfile(kWltpPath, 10.0);
  EXPECT_EQ(p.kind(), ReferenceProfile::Kind::kPchip);
  // Knots land at t/10 with their sample values: the 1800 s cycle spans 180 s.
  for (std::size_t i = 0; i < s.t_s.size(); ++i) {
    ASSERT_EQ(p.At(s.t_s[i] / 10.0), s.v_mps[i]) << "sample " << i;
  }
  const auto peak = std::max_element(s.v_mps.begin(), s.v_mps.end()) - s.v_mps.begin();
  EXPECT_EQ(p.At(s.t_s[static_cast<std::size_t>(peak)] / 10.0), 131.3 / 3.6);
  EXPECT_EQ(p.At(180.0), 0.0);
  EXPECT_EQ(p.At(200.0), 0.0);
  EXPECT_EQ(p.At(-1.0), 0.0);

  // A 1 ms grid (the simulation step is coarser): never negative, never above the peak.
  double lo = 1e300, hi = -1e300;
  for (int j = 0; j <= 180000; ++j) {
    const double v = p.At(j * 1e-3);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_EQ(lo, 0.0);
  EXPECT_LE(hi, 131.3 / 3.6 + 1e-12);
}

TEST(WltpTest, TimeScaleOneKeepsTheCycleLength) {
  const auto p = LoadWltpProfile(kWltpPath, 1.0);
  const auto q = LoadWltpProfile(kWltpPath, 10.0);
  for (double t : {0.0, 12.3, 333.3, 1234.5, 1799.9}) {
    EXPECT_NEAR(p.At(t), q.At(t / 10.0), 1e-9) << "t = " << t;
  }
}

TEST(WltpTest, RejectsNonPositiveTimeScale) {
  EXPECT_THROW(LoadWltpProfile(kWltpPath, 0.0), std::invalid_argument);
  EXPECT_THROW(LoadWltpProfile(kWltpPath, -10.0), std::invalid_argument);
  EXPECT_THROW(LoadWltpProfile(kWltpPath, std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
}

// ---- CSV reading --------------------------------------------------------------------

class ProfileCsvTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / "mixsim_reference_test" / info->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    path_ = (dir_ / "profile.csv").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes `content` to path_ byte for byte (no newline translation) and returns path_.
  const std::string& Write(const std::string& content) {
    std::ofstream(path_, std::ios::binary | std::ios::trunc) << content;
    return path_;
  }

  // The full what() of the ConfigError that reading `content` throws.
  std::string ErrorOf(const std::string& content) {
    Write(content);
    try {
      ReadProfileCsv(path_);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  }

  fs::path dir_;
  std::string path_;
};

TEST_F(ProfileCsvTest, ReadsMetresPerSecond) {
  const ProfileSamples s = ReadProfileCsv(Write("t_s,v_mps\n0,10\n5,12.5\n10,0\n"));
  EXPECT_EQ(s.t_s, (std::vector<double>{0, 5, 10}));
  EXPECT_EQ(s.v_mps, (std::vector<double>{10, 12.5, 0}));
}

TEST_F(ProfileCsvTest, ConvertsKilometresPerHour) {
  const ProfileSamples s = ReadProfileCsv(Write("t_s,speed_kmh\n0,36\n1,90\n"));
  EXPECT_DOUBLE_EQ(s.v_mps[0], 10.0);
  EXPECT_DOUBLE_EQ(s.v_mps[1], 25.0);
}

TEST_F(ProfileCsvTest, AcceptsCrlfTrailingBlankLinesSpacesAndABom) {
  const ProfileSamples s =
      ReadProfileCsv(Write("\xEF\xBB\xBFt_s , v_mps\r\n0, 1\r\n 2 ,3 \r\n\r\n"));
  EXPECT_EQ(s.t_s, (std::vector<double>{0, 2}));
  EXPECT_EQ(s.v_mps, (std::vector<double>{1, 3}));
  // No newline at the end at all.
  EXPECT_EQ(ReadProfileCsv(Write("t_s,v_mps\n0,1\n2,3")).t_s.size(), 2u);
}

TEST_F(ProfileCsvTest, FindsColumnsByNameAndIgnoresOthers) {
  const ProfileSamples s = ReadProfileCsv(Write("note,v_mps,t_s\nstart,4,0\n-,5,1e1\n"));
  EXPECT_EQ(s.t_s, (std::vector<double>{0, 10}));
  EXPECT_EQ(s.v_mps, (std::vector<double>{4, 5}));
}

TEST_F(ProfileCsvTest, MissingFile) {
  const std::string path = (dir_ / "absent.csv").string();
  try {
    ReadProfileCsv(path);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot read the file");
  }
}

TEST_F(ProfileCsvTest, EmptyFile) {
  EXPECT_EQ(ErrorOf(""), path_ + ":1:1: expected a header line, got an empty file");
  EXPECT_EQ(ErrorOf("\n\n"), path_ + ":1:1: expected a header line, got an empty file");
}

TEST_F(ProfileCsvTest, HeaderWithoutTheColumns) {
  EXPECT_EQ(ErrorOf("a,b\n0,1\n1,2\n"),
            path_ + ":1:1: expected a header with columns t_s and v_mps (or speed_kmh), got 'a,b'");
  EXPECT_EQ(ErrorOf("t_s,speed\n0,1\n1,2\n"),
            path_ + ":1:1: expected a header with columns t_s and v_mps (or speed_kmh), got 't_s,speed'");
  // A data line where the header should be.
  EXPECT_EQ(ErrorOf("0,1\n1,2\n"),
            path_ + ":1:1: expected a header with columns t_s and v_mps (or speed_kmh), got '0,1'");
}

TEST_F(ProfileCsvTest, TwoSpeedColumns) {
  EXPECT_EQ(ErrorOf("t_s,v_mps,speed_kmh\n0,1,3.6\n1,2,7.2\n"),
            path_ + ":1:11: expected one speed column (v_mps or speed_kmh), got a second one 'speed_kmh'");
}

TEST_F(ProfileCsvTest, NotANumber) {
  EXPECT_EQ(ErrorOf("t_s,v_mps\n0,1\n1,abc\n"), path_ + ":3:3: v_mps: expected a finite number, got 'abc'");
  EXPECT_EQ(ErrorOf("t_s,v_mps\n0,1\n1x,2\n"), path_ + ":3:1: t_s: expected a finite number, got '1x'");
  EXPECT_EQ(ErrorOf("t_s,v_mps\n0,1\n1,\n"), path_ + ":3:3: v_mps: expected a finite number, got ''");
  EXPECT_EQ(ErrorOf("t_s,v_mps\n0,1\n1,  nan\n"),
            path_ + ":3:5: v_mps: expected a finite number, got 'nan'");
}

TEST_F(ProfileCsvTest, TimesMustIncreaseStrictly) {
  EXPECT_EQ(ErrorOf("t_s,v_mps\n0,1\n3,2\n3,4\n"),
            path_ + ":4:1: expected t_s to increase strictly, got 3 after 3");
  EXPECT_EQ(ErrorOf("t_s,v_mps\n0,1\n3,2\n2.5,4\n"),
            path_ + ":4:1: expected t_s to increase strictly, got 2.5 after 3");
}

TEST_F(ProfileCsvTest, WrongNumberOfFields) {
  EXPECT_EQ(ErrorOf("t_s,v_mps\n0,1\n1,2,3\n"), path_ + ":3:5: expected 2 fields, got 3");
  EXPECT_EQ(ErrorOf("t_s,v_mps\n0,1\n1\n"), path_ + ":3:2: expected 2 fields, got 1");
  EXPECT_EQ(ErrorOf("t_s,v_mps\n0,1\n\n1,2\n"),
            path_ + ":3:1: expected 2 fields, got an empty line");
}

TEST_F(ProfileCsvTest, NegativeSpeed) {
  EXPECT_EQ(ErrorOf("t_s,v_mps\n0,1\n1,-1\n"), path_ + ":3:3: expected a speed >= 0, got -1");
  EXPECT_EQ(ErrorOf("t_s,speed_kmh\n0,1\n1,-3.6\n"),
            path_ + ":3:3: expected a speed >= 0, got -3.6");
}

TEST_F(ProfileCsvTest, FewerThanTwoRows) {
  EXPECT_EQ(ErrorOf("t_s,v_mps\n0,1\n"),
            path_ + ": expected at least 2 data rows after the header, got 1");
  EXPECT_EQ(ErrorOf("t_s,v_mps\n"),
            path_ + ": expected at least 2 data rows after the header, got 0");
}

TEST_F(ProfileCsvTest, ErrorsCarryTheirPosition) {
  const std::string path = Write("t_s,v_mps\n0,1\n1,-1\n");
  try {
    ReadProfileCsv(path);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    // The what() is FormatConfigError({path, 3, 3}, "", ...): no key path part.
    EXPECT_EQ(std::string(e.what()),
              FormatConfigError(SourceMark{path, 3, 3}, "", "expected a speed >= 0, got -1"));
  }
}

TEST_F(ProfileCsvTest, LoadWltpProfileReadsAnyProfileCsv) {
  const auto p = LoadWltpProfile(Write("t_s,speed_kmh\n0,0\n10,36\n20,36\n"), 2.0);
  EXPECT_EQ(p.At(0.0), 0.0);
  EXPECT_DOUBLE_EQ(p.At(5.0), 10.0);
  EXPECT_DOUBLE_EQ(p.At(7.5), 10.0);
  EXPECT_DOUBLE_EQ(p.At(10.0), 10.0);
}


// ---- SpeedCeiling -----------------------------------------------------------------

// The ceiling's definition, evaluated densely: c_k = min over j in [k, last_step] of
// v_ref(t_j) + b (t_j - t_k), with last_step past the profile's last change.
double DenseCeiling(const ReferenceProfile& v, double dt, double b, std::int64_t k,
                    std::int64_t last_step) {
  double c = std::numeric_limits<double>::infinity();
  for (std::int64_t j = k; j <= last_step; ++j) {
    c = std::min(c, v.At(static_cast<double>(j) * dt) + b * static_cast<double>(j - k) * dt);
  }
  return c;
}

TEST(SpeedCeilingTest, StepDropStartsFallingAtTheBrakingDistanceInTime) {
  // 35 -> 20 m/s at 40 s, b = 4 m/s^2: c(t) = min(35, 20 + 4 (40 - t)), 35 until 36.25 s.
  const auto v = ReferenceProfile::Steps(35.0, {{40.0, 20.0}});
  // dt = 0.25 s puts 36.25 s on the grid, and b dt = 1 m/s is exact in binary.
  const auto c = SpeedCeiling::Shape(v, 0.25, 4.0);
  EXPECT_FALSE(c.empty());
  EXPECT_EQ(c.AtStep(0), 35.0);
  EXPECT_EQ(c.AtStep(144), 35.0);  // 36 s
  EXPECT_EQ(c.AtStep(145), 35.0);  // 36.25 s: the last step at 35
  EXPECT_EQ(c.AtStep(146), 34.0);  // 36.5 s
  EXPECT_EQ(c.AtStep(152), 28.0);  // 38 s
  EXPECT_EQ(c.AtStep(159), 21.0);  // 39.75 s
  EXPECT_EQ(c.AtStep(160), 20.0);  // 40 s: the reference itself
  EXPECT_EQ(c.AtStep(1000000), 20.0);
  EXPECT_EQ(c.MinMps(), 20.0);
  EXPECT_EQ(c.MinStep(), 160);

  // At the paper's dt = 0.1 s: 36.2 s is still 35, 36.3 s is 20 + 4 x 3.7.
  const auto c10 = SpeedCeiling::Shape(v, 0.1, 4.0);
  EXPECT_EQ(c10.AtStep(362), 35.0);
  EXPECT_NEAR(c10.AtStep(363), 34.8, 1e-12);
  EXPECT_NEAR(c10.AtStep(380), 28.0, 1e-12);
  EXPECT_NEAR(c10.AtStep(399), 20.4, 1e-12);
  EXPECT_EQ(c10.AtStep(400), 20.0);
  for (std::int64_t k = 0; k <= 450; ++k) {
    ASSERT_NEAR(c10.AtStep(k), DenseCeiling(v, 0.1, 4.0, k, 450), 1e-12) << k;
  }
}

TEST(SpeedCeilingTest, RampSteeperThanTheBrakingLimitIsAnticipated) {
  // 30 m/s, then down at 10 m/s^2 to 10 m/s from 10 s to 12 s; b = 4 m/s^2.
  // Closed form: c(t) = clamp(10 + 4 (12 - t), 10, 30), 30 until 7 s.
  const auto v = ReferenceProfile::Linear({0.0, 10.0, 12.0}, {30.0, 30.0, 10.0});
  const auto c = SpeedCeiling::Shape(v, 0.1, 4.0);
  for (std::int64_t k = 0; k <= 300; ++k) {
    const double t = static_cast<double>(k) * 0.1;
    ASSERT_NEAR(c.AtStep(k), std::clamp(10.0 + 4.0 * (12.0 - t), 10.0, 30.0), 1e-9) << t;
    ASSERT_LE(c.AtStep(k), v.At(t)) << t;
  }
  EXPECT_EQ(c.AtStep(69), 30.0);           // 6.9 s: the reference still binds
  EXPECT_NEAR(c.AtStep(71), 29.6, 1e-9);   // 7.1 s: braking towards the ramp's foot
  EXPECT_NEAR(c.AtStep(100), 18.0, 1e-9);  // 12 m/s below the reference at the ramp's top
  EXPECT_NEAR(c.MinMps(), 10.0, 1e-9);
}

TEST(SpeedCeilingTest, ProfileNeverSteeperThanTheBrakingLimitIsItsOwnCeiling) {
  const std::vector<ReferenceProfile> gentle = {
      ReferenceProfile::Linear({0.0, 10.0, 20.0}, {20.0, 10.0, 12.0}),  // -1 m/s^2, then up
      ReferenceProfile::Steps(5.0, {{3.0, 10.0}, {6.0, 20.0}}),         // only steps up
      ReferenceProfile::Pchip({0.0, 10.0, 20.0, 30.0}, {0.0, 15.0, 5.0, 5.0}),  // <= 1.5 m/s^2
  };
  for (const ReferenceProfile& v : gentle) {
    const auto c = SpeedCeiling::Shape(v, 0.1, 4.0);
    for (std::int64_t k = 0; k <= 400; ++k) {
      ASSERT_EQ(c.AtStep(k), v.At(static_cast<double>(k) * 0.1)) << k;
    }
  }
}

TEST(SpeedCeilingTest, CompressedWltpMatchesTheDefinitionAndCanAlwaysBeObeyed) {
  // 10x compressed, WLTP brakes at up to ~15 m/s^2, well beyond b = 4.
  const auto v = LoadWltpProfile(kWltpPath, 10.0);
  const double dt = 0.1, b = 4.0;
  const auto c = SpeedCeiling::Shape(v, dt, b);
  const std::int64_t last = 1850;  // past the cycle's end at 180 s
  bool below_somewhere = false;
  for (std::int64_t k = 0; k <= last; ++k) {
    ASSERT_NEAR(c.AtStep(k), DenseCeiling(v, dt, b, k, last), 1e-9) << k;
    ASSERT_LE(c.AtStep(k), v.At(static_cast<double>(k) * dt)) << k;
    // A leader at c_k braking at b stays at or below c_{k+1}.
    ASSERT_GE(c.AtStep(k + 1), c.AtStep(k) - b * dt - 1e-12) << k;
    below_somewhere |= c.AtStep(k) < v.At(static_cast<double>(k) * dt) - 1.0;
  }
  EXPECT_TRUE(below_somewhere);
}

TEST(SpeedCeilingTest, NoBrakingMeansTheLowestSpeedAhead) {
  const auto v = ReferenceProfile::Steps(10.0, {{1.0, 4.0}, {2.0, 8.0}});
  const auto c = SpeedCeiling::Shape(v, 0.5, 0.0);
  EXPECT_EQ(c.AtStep(0), 4.0);
  EXPECT_EQ(c.AtStep(3), 4.0);
  EXPECT_EQ(c.AtStep(4), 8.0);
}

TEST(SpeedCeilingTest, RejectsBadArgumentsAndSteps) {
  const auto v = ReferenceProfile::Steps(10.0, {});
  EXPECT_TRUE(SpeedCeiling().empty());
  try {
    SpeedCeiling::Shape(v, 0.0, 4.0);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "SpeedCeiling::Shape: expected dt_s > 0, got 0.000000");
  }
  try {
    SpeedCeiling::Shape(v, 0.1, -1.0);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "SpeedCeiling::Shape: expected brake_mps2 >= 0, got -1.000000");
  }
  try {
    SpeedCeiling::Shape(v, 0.1, 4.0).AtStep(-1);
    FAIL() << "no error";
  } catch (const std::out_of_range& e) {
    EXPECT_STREQ(e.what(), "SpeedCeiling::AtStep: expected a step >= 0 of a shaped ceiling, got -1");
  }
  EXPECT_THROW(SpeedCeiling().AtStep(0), std::out_of_range);
}

}  // namespace
}  // namespace mixsim
