#include "models/arx_gp/arx_gp_driver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "models/arx/arx_driver.h"
#include "tests/models/arx_gp/trained_model.h"
#include "tests/models/driver_harness.h"

namespace mixsim {
namespace {

std::vector<double> Drive(const DriverModel& model, int steps) {
  DriverHarness d(model);
  d.Reset(15.0, 15.0);
  std::vector<double> v;
  for (int k = 0; k < steps; ++k) v.push_back(d.Step(15.0 + 5.0 * std::sin(0.05 * k)));
  return v;
}

TEST(ArxGpDriver, WithoutGpIsTheArxDriver) {
  const std::shared_ptr<const HvModel> m = TrainedModel();
  const ArxGpDriver gp(m, {GpKind::kNone, GpDriverMode::kMean, 1, false});
  const ArxDriver arx(m->arx());
  EXPECT_EQ(Drive(gp, 300), Drive(arx, 300));
}

// (10a) recomputed by hand: ARX on its own history plus the FITC mean at the previous output.
TEST(ArxGpDriver, MeanModeAddsTheGpMeanAtThePreviousOutput) {
  const std::shared_ptr<const HvModel> m = TrainedModel();
  const ArxGpDriver d(m, {GpKind::kFitc, GpDriverMode::kMean, 1, false});
  const std::vector<double> got = Drive(d, 200);
  History4 y, u;
  y.fill(15.0);
  u.fill(15.0);
  double prev = 15.0;
  for (int k = 0; k < 200; ++k) {
    const double av = 15.0 + 5.0 * std::sin(0.05 * k);
    const double a[2] = {prev, av};
    const double g = m->fitc().Predict(a).mean;
    PushHistory(&u, av);
    const double v_arx = ArxPredict(m->arx(), y, u);
    PushHistory(&y, v_arx);
    prev = std::max(0.0, v_arx + g);
    ASSERT_EQ(got[k], prev) << k;
  }
}

// On a physics plant the GP sees the car's real speed, while the ARX keeps its own
// history (how each was identified): the same recursion with `prev` the perceived speed.
TEST(ArxGpDriver, PerceivedSpeedFeedsTheGpNotTheArx) {
  const std::shared_ptr<const HvModel> m = TrainedModel();
  const ArxGpDriver model(m, {GpKind::kFitc, GpDriverMode::kMean, 1, false});
  DriverHarness d(model);
  d.Reset(15.0, 15.0);
  History4 y, u;
  y.fill(15.0);
  u.fill(15.0);
  for (int k = 0; k < 50; ++k) {
    const double real = 14.0 + 0.02 * k;  // the car lags its driver
    const double av = 15.0 + 5.0 * std::sin(0.05 * k);
    const double got = d.Step(av, real);
    const double a[2] = {real, av};
    PushHistory(&u, av);
    const double v_arx = ArxPredict(m->arx(), y, u);
    PushHistory(&y, v_arx);
    ASSERT_EQ(got, std::max(0.0, v_arx + m->fitc().Predict(a).mean)) << k;
  }
  const ArxDriver arx_model(m->arx());
  DriverHarness arx(arx_model);
  arx.Reset(15.0, 15.0);
  const double free_step = arx.Step(16.0);
  arx.Reset(15.0, 15.0);
  EXPECT_EQ(arx.Step(16.0, 3.0), free_step);  // the ARX alone ignores it
}

TEST(ArxGpDriver, SampleModeIsReproduciblePerSeedAndDiffersAcrossSeeds) {
  const std::shared_ptr<const HvModel> m = TrainedModel();
  for (const GpKind kind : {GpKind::kFitc, GpKind::kExact}) {
    const ArxGpDriver a(m, {kind, GpDriverMode::kSample, 7, false});
    const ArxGpDriver b(m, {kind, GpDriverMode::kSample, 7, false});
    const ArxGpDriver c(m, {kind, GpDriverMode::kSample, 8, false});
    const ArxGpDriver mean(m, {kind, GpDriverMode::kMean, 7, false});
    const std::vector<double> va = Drive(a, 300);
    EXPECT_EQ(va, Drive(b, 300));
    EXPECT_EQ(va, Drive(a, 300)) << "Reset() restarts the random stream";
    EXPECT_NE(va, Drive(c, 300));
    EXPECT_NE(va, Drive(mean, 300));
    for (const double v : va) ASSERT_GE(v, 0.0);
  }
}

}  // namespace
}  // namespace mixsim
