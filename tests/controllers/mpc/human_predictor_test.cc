// controllers/mpc/human_predictor.cc: the MPC's model of the human follows the rules of
// the idm driver bit for bit; its tangent-linear model matches finite differences of the
// roll; its propagated variance is the Monte Carlo variance of the model it linearises.
#include "controllers/mpc/human_predictor.h"

#include <random>

#include "models/gp_train.h"
#include "models/human_prior.h"
#include "models/residual_gp/residual_gp.h"
#include "tests/controllers/mpc/fixtures.h"

namespace mixsim {
namespace {

using namespace mpc_test;  // NOLINT(build/namespaces): test fixtures only

std::shared_ptr<const IdmHuman> Pooled() {
  return ReadHumanPrior(std::string(MIXSIM_SOURCE_DIR) + "/models/human_hitl.yaml", "pooled");
}

ControllerContext Ctx() {
  ControllerContext ctx = Context(2);
  ctx.av_length_m = {4.9, 4.9};
  return ctx;
}

// The last AV's acceleration at step k of a manoeuvre: cruise, brake, speed up again.
double LeaderAccel(int k) { return k < 30 ? 0.0 : k < 55 ? -2.0 : k < 90 ? 1.0 : 0.0; }

// A closed loop: the platoon's last AV runs LeaderAccel, the human is an IdmDriver in
// mean mode on the kinematic rule v' = v_end, p' = p + T v.
struct Loop {
  std::vector<Observation> obs;  // every step's exact observation
  std::vector<double> hv_p, hv_v, hv_a;
};

Loop RunLoop(const IdmHuman& h, int steps) {
  IdmDriverOptions o;
  o.params = h.params;
  o.limits = h.limits;
  const IdmDriver driver(o);
  const double T = 0.1, len = 4.9;
  double p_av = 0.0, v_av = 15.0, a_av = 0.0, p = -22.0, v = 14.0;
  DriverState s;
  Loop l;
  for (int k = 0; k < steps; ++k) {
    Observation obs = Cruise(2, 20, v_av, 14.0, 0.0, v_av);
    obs.av_p_m = {p_av + 14.0, p_av};
    obs.av_v_mps = {v_av, v_av};
    obs.av_a_mps2 = {a_av, a_av};
    obs.hv_p_m = p;
    obs.hv_v_mps = v;
    const DriverInput in{v, v_av, a_av, p_av - len - p, T};
    if (k == 0) driver.Reset(in, &s);
    const DesiredMotion m = driver.Step(in, &s);
    l.obs.push_back(obs);
    l.hv_p.push_back(p);
    l.hv_v.push_back(v);
    l.hv_a.push_back(m.a_mps2);
    p += T * v;
    v = m.v_end_mps;
    a_av = LeaderAccel(k);
    p_av += T * v_av;
    v_av += T * a_av;
  }
  return l;
}

// Fed the exact human state, the model's steps are the idm driver's, and its roll along
// the leader's true accelerations is the human's future, bit for bit.
TEST(HumanPredictor, FollowsTheIdmDriverBitForBit) {
  const std::shared_ptr<const IdmHuman> h = Pooled();
  const int n = 20, steps = 120;
  const Loop l = RunLoop(*h, steps + n);
  HumanPredictor pred(Ctx(), n, h);
  ResidualInput x;
  for (int k = 0; k < steps; ++k) {
    ASSERT_EQ(pred.Observe(l.obs[k], l.obs[k].hv_p_m, l.hv_v[k], &x), l.hv_a[k]) << "step " << k;
    if (k % 10 != 5) continue;
    std::vector<double> u(n);
    for (int j = 0; j < n; ++j) u[j] = LeaderAccel(k + j);
    HvPrediction out;
    pred.Predict(l.obs[k], l.hv_p[k], l.hv_v[k], u, nullptr, &out);
    for (int i = 1; i <= n; ++i) ASSERT_EQ(out.p_m[i - 1], l.hv_p[k + i]) << "k " << k << " i " << i;
    for (int i = 0; i < n; ++i) ASSERT_EQ(out.v_mps[i], l.hv_v[k + i]) << "k " << k << " i " << i;
  }
}

// dp/du from the tangent-linear model against central differences of the roll, on a state
// where the human reacts to the leader within the horizon.
TEST(HumanPredictor, SensitivitiesMatchFiniteDifferences) {
  const std::shared_ptr<const IdmHuman> h = Pooled();
  const int n = 20;
  const Loop l = RunLoop(*h, 60);
  HumanPredictor pred(Ctx(), n, h);
  ResidualInput x;
  const int k = 40;  // the leader is braking
  for (int s = 0; s <= k; ++s) pred.Observe(l.obs[s], l.obs[s].hv_p_m, l.hv_v[s], &x);
  std::vector<double> u(n);
  for (int j = 0; j < n; ++j) u[j] = LeaderAccel(k + j);
  HvPrediction base;
  pred.Predict(l.obs[k], l.hv_p[k], l.hv_v[k], u, nullptr, &base);
  double largest = 0.0;
  for (int j = 0; j < n; ++j) {
    std::vector<double> up = u, dn = u;
    up[j] += 1e-4;
    dn[j] -= 1e-4;
    HvPrediction a, b;
    pred.Predict(l.obs[k], l.hv_p[k], l.hv_v[k], up, nullptr, &a);
    pred.Predict(l.obs[k], l.hv_p[k], l.hv_v[k], dn, nullptr, &b);
    for (int i = 1; i <= n; ++i) {
      const double fd = (a.p_m[i - 1] - b.p_m[i - 1]) / 2e-4;
      EXPECT_NEAR(base.dp_du[(i - 1) * n + j], fd, 1e-6 + 1e-4 * std::abs(fd)) << "i " << i << " j " << j;
      largest = std::max(largest, std::abs(fd));
    }
  }
  EXPECT_GT(largest, 1e-3);  // the human does react to the plan within 2 s
}

// A residual model with inducing inputs around the loop's states.
std::shared_ptr<const ResidualGp> SmallGp() {
  ResidualGpParams q;
  q.length_scale = {15.0, 8.0, 4.0};
  q.signal_std_mps2 = 0.4;
  q.ou_std_mps2 = 0.6;
  q.ou_theta_s = 2.0;
  q.white_std_mps2 = 0.2;
  for (double g : {10.0, 30.0}) {
    for (double v : {8.0, 16.0}) {
      for (double dv : {-2.0, 2.0}) q.inducing.push_back({g, v, dv});
    }
  }
  return std::make_shared<const ResidualGp>(q);
}

// The variance the predictor propagates is the Monte Carlo variance of the human it
// models: the model's rules plus a residual f(x) + eta + white, with the learner's
// uncertainty about (p, v, eta, u) at t_k.
TEST(HumanPredictor, VarianceIsTheMonteCarloVarianceOfTheModel) {
  const std::shared_ptr<const IdmHuman> h = Pooled();
  const std::shared_ptr<const ResidualGp> gp = SmallGp();
  const int n = 20, k = 40;
  const Loop l = RunLoop(*h, 60);
  const ControllerContext ctx = Ctx();
  HumanPredictor pred(ctx, n, h);
  OnlineResidual learner(gp, ctx.dt_s);
  ResidualInput x{}, x_prev{};
  double a_prev = 0.0;
  HumanPredictor before = pred;  // the model's memory before step k
  for (int s = 0; s <= k; ++s) {
    if (s > 0) learner.Advance(a_prev, x_prev);
    learner.Measure(l.hv_p[s], l.hv_v[s], 0.1, 0.05);
    if (s == k) before = pred;
    a_prev = pred.Observe(l.obs[s], learner.mean()[OnlineResidual::kP],
                          std::max(0.0, learner.mean()[OnlineResidual::kV]), &x);
    x_prev = x;
  }
  std::vector<double> u(n);
  for (int j = 0; j < n; ++j) u[j] = LeaderAccel(k + j);
  const double p0 = learner.mean()[OnlineResidual::kP], v0 = std::max(0.0, learner.mean()[OnlineResidual::kV]);
  HvPrediction out;
  pred.Predict(l.obs[k], p0, v0, u, &learner, &out);

  // Monte Carlo of the nonlinear model from the same memory: a copy of the model (as it
  // was before step k) fed each sample's own trajectory step by step, with the sampled
  // residual added to its accelerations.
  const int m = gp->num_inducing(), dim = 3 + m;
  const Eigen::MatrixXd chol = learner.cov().llt().matrixL();
  std::mt19937_64 rng(11);
  const int samples = 4000;
  std::vector<double> sum(n + 1, 0.0), sum2(n + 1, 0.0);
  const double T = ctx.dt_s, rho = learner.rho();
  std::vector<double> a(m);
  for (int r = 0; r < samples; ++r) {
    Eigen::VectorXd z(dim);
    for (int d = 0; d < dim; ++d) z[d] = StandardNormal(&rng);
    z = learner.mean() + chol * z;
    HumanPredictor copy = before;
    double p = z[0], v = std::max(0.0, z[1]), eta = z[2];
    Observation o = l.obs[k];  // step 0 perceives the measured gap, as the prediction does
    double lead_p = o.av_p_m[1], lead_v = o.av_v_mps[1];
    ResidualInput xi;
    for (int i = 0; i < n; ++i) {
      if (i > 0) {
        o.av_p_m = {lead_p + 14.0, lead_p};
        o.av_v_mps = {lead_v, lead_v};
        o.hv_p_m = p;
      }
      const double a_model = copy.Observe(o, o.hv_p_m, v, &xi);
      const double lam = gp->Weights(xi, a.data());
      double r_i = eta + std::sqrt(lam + gp->params().white_std_mps2 * gp->params().white_std_mps2) *
                             StandardNormal(&rng);
      for (int q = 0; q < m; ++q) r_i += a[q] * z[3 + q];
      const double acc = std::clamp(a_model + r_i, h->limits.a_min_mps2, h->limits.a_max_mps2);
      p += T * v;
      v = std::max(0.0, v + T * acc);
      eta = rho * eta + learner.eta_step_std() * StandardNormal(&rng);
      lead_p += T * lead_v;
      lead_v += T * u[i];
      sum[i + 1] += p;
      sum2[i + 1] += p * p;
    }
  }
  for (int i = 2; i <= n; i += 3) {
    const double mean = sum[i] / samples, var = sum2[i] / samples - mean * mean;
    std::printf("i = %2d: Sigma %.4g m^2 (epistemic %.3g), Monte Carlo %.4g m^2\n", i, out.p_var_m2[i - 1],
                out.p_var_epistemic_m2[i - 1], var);
    // 4000 samples: the variance's own standard error is about 2.2 %.
    EXPECT_NEAR(out.p_var_m2[i - 1], var, 0.08 * var) << "i " << i;
    EXPECT_NEAR(out.p_m[i - 1], mean, 0.1 * std::sqrt(var)) << "i " << i;
    EXPECT_GT(out.p_var_epistemic_m2[i - 1], 0.0);
    EXPECT_LT(out.p_var_epistemic_m2[i - 1], out.p_var_m2[i - 1]);
  }
}

}  // namespace
}  // namespace mixsim
