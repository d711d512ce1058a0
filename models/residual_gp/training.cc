#include "models/residual_gp/training.h"

#include <nlopt.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "common/format.h"

namespace mixsim {
namespace {

constexpr double kStoppedMps = 0.05;
constexpr int kDim = 7;  // log of l_gap, l_v, l_dv, sigma_f, sigma_eta, theta, sigma_eps
// Physical bounds: length scales from a tenth of a car to the whole range of the logs,
// accelerations from a hundredth of a m/s^2 to a hard stop, time from one step to a minute.
constexpr std::array<double, kDim> kLo = {1.0, 0.5, 0.2, 0.01, 0.001, 0.1, 0.01};
constexpr std::array<double, kDim> kHi = {200.0, 100.0, 50.0, 5.0, 5.0, 60.0, 5.0};

ResidualGpParams FromLog(const std::vector<double>& x) {
  ResidualGpParams p;
  p.length_scale = {std::exp(x[0]), std::exp(x[1]), std::exp(x[2])};
  p.signal_std_mps2 = std::exp(x[3]);
  p.ou_std_mps2 = std::exp(x[4]);
  p.ou_theta_s = std::exp(x[5]);
  p.white_std_mps2 = std::exp(x[6]);
  return p;
}

// The driver's perception at internal time tq of samples (t, gap, lead), the rule of
// models/idm/idm_driver.cc: the newest sample at or before tq, interpolated to the next.
void Perceive(const std::vector<std::array<double, 3>>& s, double tq, double* gap, double* lead) {
  int j = -1;
  while (j + 1 < static_cast<int>(s.size()) && s[j + 1][0] <= tq) ++j;
  if (j < 0 || j == static_cast<int>(s.size()) - 1) {
    const auto& a = s[j < 0 ? 0 : j];
    *gap = a[1];
    *lead = a[2];
    return;
  }
  const double w = (tq - s[j][0]) / (s[j + 1][0] - s[j][0]);
  *gap = s[j][1] + w * (s[j + 1][1] - s[j][1]);
  *lead = s[j][2] + w * (s[j + 1][2] - s[j][2]);
}

struct Problem {
  const std::vector<ResidualSamples>* data;
  int evaluations = 0;
};

double Objective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;
  auto* pb = static_cast<Problem*>(data);
  ++pb->evaluations;
  const double f = ResidualNegLogLikelihood(FromLog(std::vector<double>(x, x + n)), *pb->data);
  return std::isfinite(f) ? f : 1e300;
}

}  // namespace

std::vector<ResidualSamples> ResidualSamplesOf(const IdmHuman& prior, const std::vector<HitlRun>& runs,
                                               const ResidualGpTrainOptions& o) {
  std::vector<ResidualSamples> out;
  IdmDriverOptions opt;
  opt.params = prior.params;
  opt.limits = prior.limits;
  const IdmDriver driver(opt);
  for (const HitlRun& run : runs) {
    ResidualSamples s;
    s.run = run.name;
    DriverState st;
    std::vector<std::array<double, 3>> seen;  // what the driver was shown, at its own clock
    double clock = 0.0;
    const std::vector<HitlRow>& r = run.rows;
    for (std::size_t k = 0; k + 1 < r.size(); ++k) {
      const double dt = r[k + 1].t_s - r[k].t_s;
      DriverInput in;
      in.v_mps = r[k].hv_v_mps;
      in.front_v_mps = r[k].av2_v_mps;
      in.front_a_mps2 = std::clamp(r[k].av2_a_mps2, o.lead_a_min_mps2, o.lead_a_max_mps2);
      in.gap_m = r[k].av2_p_m - r[k].hv_p_m - o.car_length_m;
      in.dt_s = dt;
      if (k == 0) driver.Reset(in, &st);
      seen.push_back({clock, in.gap_m, in.front_v_mps});
      const DesiredMotion m = driver.StepCorrected(in, &st, prior.correction.get());
      double gap = 0.0, lead = 0.0;
      Perceive(seen, clock - prior.params.reaction_s, &gap, &lead);
      clock += dt;
      if (r[k].hv_v_mps < kStoppedMps && r[k + 1].hv_v_mps < kStoppedMps) continue;
      if (k % static_cast<std::size_t>(o.subsample) != 0) continue;
      s.x.push_back(MakeResidualInput(gap, in.v_mps, lead));
      s.t_s.push_back(r[k].t_s);
      s.y_mps2.push_back((r[k + 1].hv_v_mps - r[k].hv_v_mps) / dt - m.a_mps2);
    }
    out.push_back(std::move(s));
  }
  return out;
}

double ResidualNegLogLikelihood(const ResidualGpParams& p, const std::vector<ResidualSamples>& data) {
  const ResidualGp gp(ResidualGpParams{p.length_scale, p.signal_std_mps2, p.ou_std_mps2, p.ou_theta_s,
                                       p.white_std_mps2, {}});
  double nll = 0.0;
  for (const ResidualSamples& s : data) {
    const int n = static_cast<int>(s.y_mps2.size());
    if (n == 0) continue;
    Eigen::MatrixXd k(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j <= i; ++j) {
        const double ou = p.ou_std_mps2 * p.ou_std_mps2 * std::exp(-std::abs(s.t_s[i] - s.t_s[j]) / p.ou_theta_s);
        k(i, j) = k(j, i) = gp.Kernel(s.x[i], s.x[j]) + ou;
      }
      k(i, i) += p.white_std_mps2 * p.white_std_mps2;
    }
    const Eigen::LLT<Eigen::MatrixXd> llt(k);
    if (llt.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
    const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(s.y_mps2.data(), n);
    const Eigen::VectorXd alpha = llt.matrixL().solve(y);
    nll += 0.5 * alpha.squaredNorm() + llt.matrixLLT().diagonal().array().log().sum() +
           0.5 * n * std::log(2.0 * 3.14159265358979323846);
  }
  return nll;
}

ResidualGpModel TrainResidualGp(const IdmHuman& prior, const std::string& prior_file, const std::string& prior_profile,
                                const std::vector<HitlRun>& runs, const ResidualGpTrainOptions& o,
                                std::vector<std::string>* log) {
  const std::vector<ResidualSamples> data = ResidualSamplesOf(prior, runs, o);
  int samples = 0;
  for (const ResidualSamples& s : data) samples += static_cast<int>(s.y_mps2.size());
  if (samples < 10) throw std::invalid_argument("TrainResidualGp: fewer than 10 residual samples in the runs");
  std::vector<double> lo(kDim), hi(kDim);
  for (int d = 0; d < kDim; ++d) {
    lo[d] = std::log(kLo[d]);
    hi[d] = std::log(kHi[d]);
  }
  if (o.eta_from_prior) {  // NLopt holds a variable whose bounds are equal
    lo[4] = hi[4] = std::log(std::clamp(prior.ou.sigma_mps2, kLo[4], kHi[4]));
    lo[5] = hi[5] = std::log(std::clamp(prior.ou.theta_s, kLo[5], kHi[5]));
  }
  // Three starts: short, middle and long scales; the best optimum wins.
  const std::array<std::array<double, kDim>, 3> starts = {{{5.0, 3.0, 1.0, 0.3, 0.3, 1.0, 0.2},
                                                           {15.0, 10.0, 3.0, 0.5, 0.5, 3.0, 0.3},
                                                           {50.0, 30.0, 10.0, 1.0, 1.0, 10.0, 0.5}}};
  Problem pb{&data};
  std::vector<double> best;
  double best_f = std::numeric_limits<double>::infinity();
  for (const auto& s : starts) {
    std::vector<double> x(kDim);
    for (int d = 0; d < kDim; ++d) x[d] = std::clamp(std::log(s[d]), lo[d], hi[d]);
    nlopt::opt opt(nlopt::LN_BOBYQA, kDim);
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    opt.set_min_objective(Objective, &pb);
    opt.set_maxeval(o.max_evaluations);
    opt.set_xtol_rel(1e-6);
    double f = 0.0;
    try {
      opt.optimize(x, f);
    } catch (const std::exception&) {  // a roundoff stop keeps the best point so far
      f = ResidualNegLogLikelihood(FromLog(x), data);
    }
    if (log) log->push_back("start " + std::to_string(&s - &starts[0] + 1) + ": neg. log likelihood " + FormatShortest(f));
    if (f < best_f) {
      best_f = f;
      best = x;
    }
  }
  ResidualGpModel m;
  m.params = FromLog(best);
  if (o.eta_from_prior) {
    m.provenance.label_noise_std_mps2 = m.params.white_std_mps2;
    m.params.white_std_mps2 = o.online_white_std_mps2;
  }
  m.grid_gap_m = o.grid_gap_m;
  m.grid_v_mps = o.grid_v_mps;
  m.grid_rel_speed_mps = o.grid_rel_speed_mps;
  m.params.inducing = GridInputs(m.grid_gap_m, m.grid_v_mps, m.grid_rel_speed_mps);
  ResidualGpProvenance& q = m.provenance;
  q.prior_model = std::filesystem::path(prior_file).filename().string();
  q.prior_profile = prior_profile;
  for (const HitlRun& r : runs) q.runs.push_back(r.name);
  q.samples = samples;
  q.subsample = o.subsample;
  q.neg_log_likelihood = best_f;
  q.algorithm = "exact GP per run, NLopt LN_BOBYQA on the log hyperparameters from 3 starts, maxeval " +
                std::to_string(o.max_evaluations) + " each" +
                (o.eta_from_prior ? "; eta held at the prior's OU" : "");
  if (log) {
    for (int d = 0; d < kDim; ++d) {
      const double v = std::exp(best[d]);
      if ((d == 4 || d == 5) && o.eta_from_prior) continue;
      if (v <= kLo[d] * 1.001 || v >= kHi[d] * 0.999) {
        log->push_back("warning: hyperparameter " + std::to_string(d) + " = " + FormatShortest(v) + " at its bound");
      }
    }
  }
  return m;
}

}  // namespace mixsim
