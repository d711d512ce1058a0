// models/residual_gp/online_residual.cc: the online learner converges on a synthetic human
// whose residual is known, its epistemic variance shrinks where the human was watched and
// stays at the prior where it was not.
#include "models/residual_gp/online_residual.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "models/gp_train.h"

namespace mixsim {
namespace {

// The residual the synthetic human has on top of the model's acceleration.
double TrueResidual(const ResidualInput& x) { return 0.8 * std::tanh((x[0] - 25.0) / 10.0); }

std::shared_ptr<const ResidualGp> Gp() {
  ResidualGpParams p;
  p.length_scale = {10.0, 8.0, 4.0};
  p.signal_std_mps2 = 1.0;
  p.ou_std_mps2 = 0.3;
  p.ou_theta_s = 2.0;
  p.white_std_mps2 = 0.05;
  // Inducing inputs about a length scale apart: FITC can then represent f between them.
  for (double g : {5.0, 12.5, 20.0, 27.5, 35.0, 42.5}) {
    for (double v : {10.0, 15.0, 20.0}) {
      for (double dv : {-2.0, 2.0}) p.inducing.push_back({g, v, dv});
    }
  }
  return std::make_shared<const ResidualGp>(p);
}

struct Posterior {
  double mean = 0.0, var = 0.0;
};

Posterior PosteriorOf(const OnlineResidual& l, const ResidualInput& x) {
  const int m = l.gp().num_inducing();
  std::vector<double> a(m);
  const double lambda = l.gp().Weights(x, a.data());
  const Eigen::Map<const Eigen::VectorXd> av(a.data(), m);
  return {av.dot(l.mean().tail(m)), av.dot(l.cov().bottomRightCorner(m, m) * av) + lambda};
}

TEST(OnlineResidual, ConvergesOnASyntheticHumanAndShrinksOnlyWhereItWatched) {
  const double T = 0.1;
  OnlineResidual l(Gp(), T);
  std::mt19937_64 rng(3);
  double p = 0.0, v = 15.0, eta = 0.0;
  const double rho = std::exp(-T / 2.0);
  Posterior early;
  const ResidualInput watched = {20.0, 15.0, 0.0}, unseen = {120.0, 35.0, 0.0};
  for (int k = 0; k < 3000; ++k) {
    const double t = k * T;
    // The human drives gaps of 10..40 m at 12..18 m/s.
    const ResidualInput x = {25.0 + 15.0 * std::sin(0.05 * t), v, 1.5 * std::sin(0.11 * t)};
    l.Measure(p + 0.1 * StandardNormal(&rng), v + 0.05 * StandardNormal(&rng), 0.1, 0.05);
    const double a_model = 0.5 * (15.0 - v) + 0.4 * std::sin(0.2 * t);  // what the controller's model says
    const double a = a_model + TrueResidual(x) + eta;
    l.Advance(a_model, x);
    p += T * v;
    v += T * a;
    eta = rho * eta + std::sqrt(1.0 - rho * rho) * 0.3 * StandardNormal(&rng);
    if (k == 200) early = PosteriorOf(l, watched);
  }
  const Posterior late = PosteriorOf(l, watched), far = PosteriorOf(l, unseen);
  std::printf("watched: f %.3f (true %.3f), var %.4f (after 20 s: %.4f); unseen: var %.3f of prior 1\n", late.mean,
              TrueResidual(watched), late.var, early.var, far.var);
  EXPECT_NEAR(late.mean, TrueResidual(watched), std::max(0.1, 2.0 * std::sqrt(late.var)));
  EXPECT_LT(late.var, 0.05);          // sigma_f^2 = 1 before anything was watched
  EXPECT_LT(late.var, early.var);     // and it kept shrinking while the human was watched
  EXPECT_GT(far.var, 0.95);           // where it never was, the prior comes back
  EXPECT_NEAR(far.mean, 0.0, 0.05);
  // The human's state is tracked within its sensor's noise.
  EXPECT_NEAR(l.mean()[OnlineResidual::kV], v, 0.1);
}

// A stopped human says nothing about its residual: eta and u are left as they were.
TEST(OnlineResidual, AStoppedHumanTeachesNothing) {
  OnlineResidual l(Gp(), 0.1);
  l.Measure(0.0, 0.0, 0.1, 0.05);
  const Eigen::MatrixXd before = l.cov().bottomRightCorner(l.size() - 2, l.size() - 2);
  for (int k = 0; k < 50; ++k) {
    l.Advance(-1.0, {8.0, 0.0, 0.0});  // the model brakes a car that stands
    l.Measure(0.0, 0.0, 0.1, 0.05);
  }
  const int m = l.gp().num_inducing();
  EXPECT_NEAR((l.cov().bottomRightCorner(m, m) - before.bottomRightCorner(m, m)).norm(), 0.0, 1e-9);
  EXPECT_EQ(l.mean()[OnlineResidual::kV], 0.0);
}

// When a stopped human sets off is its own: one that departs while the controller's model
// still holds it is followed within a few steps, not held at 0 by the filter.
TEST(OnlineResidual, FollowsAHumanThatDepartsBeforeTheModelSays) {
  const double T = 0.1;
  OnlineResidual l(Gp(), T);
  double p = 0.0, v = 0.0;
  for (int k = 0; k < 40; ++k) {
    l.Measure(p, v, 0.1, 0.05);
    l.Advance(0.0, {8.0, v, 0.0});  // the model: still waiting to go
    const double a = k >= 20 ? 2.0 : 0.0;  // the human: off at 2 m/s^2 from step 20
    p += T * v;
    v += T * a;
    if (k == 26) {
      EXPECT_NEAR(l.mean()[OnlineResidual::kV], v - T * a, 0.25) << "six steps after departing";
    }
  }
  l.Measure(p, v, 0.1, 0.05);
  EXPECT_NEAR(l.mean()[OnlineResidual::kV], v, 0.1);
}

}  // namespace
}  // namespace mixsim
