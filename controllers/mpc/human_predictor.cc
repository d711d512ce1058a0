#include "controllers/mpc/human_predictor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>

namespace mixsim {
namespace {

// The rules' constants, as models/idm/idm_driver.cc has them.
constexpr double kStartedMps = 0.1;

AccelJet Zero() { return AccelJet{}; }

}  // namespace

double HvPrediction::PositionAt(int i, const double* u) const {
  double p = p_m[i - 1];
  const double* row = &dp_du[(i - 1) * steps];
  for (int j = 0; j < steps; ++j) p += row[j] * (u[j] - u_nominal_mps2[j]);
  return p;
}

double HvPrediction::SpeedAt(int i, const double* u) const {
  double v = v_mps[i];
  const double* row = &dv_du[i * steps];
  for (int j = 0; j < steps; ++j) v += row[j] * (u[j] - u_nominal_mps2[j]);
  return v;
}

HumanPredictor::HumanPredictor(const ControllerContext& ctx, int horizon_steps, std::shared_ptr<const IdmHuman> human)
    : ctx_(ctx), n_(horizon_steps), human_(std::move(human)) {
  if (!human_) throw std::invalid_argument("HumanPredictor: needs a model of the human");
  length_m_ = ctx.av_length_m.empty() ? 4.9 : ctx.av_length_m.back();
  lin_.resize(n_);
  lead_p_.resize(n_ + 1);
  lead_v_.resize(n_ + 1);
  dp_.resize(n_ + 1);
  dv_.resize(n_ + 1);
  impulse_p_.assign(static_cast<std::size_t>(n_) * n_, 0.0);
  Reset();
}

void HumanPredictor::Reset() {
  observed_ = Memory{};
  started_ = false;
  now_ = Linearisation{};
  a_now_ = 0.0;
}

double HumanPredictor::ModelStep(double v, double lead_v, double gap, Memory* m, Linearisation* lin) const {
  const IdmParams& p = human_->params;
  const double t = m->t_s, dt = ctx_.dt_s;
  if (lead_v > kStartedMps && !(m->prev_lead_v_mps > kStartedMps)) m->leader_start_s = t;
  m->prev_lead_v_mps = lead_v;
  m->samples.push_back(Sample{t, gap, lead_v});
  // What the driver perceives of the car ahead: the state reaction_s ago (IdmDriver).
  const double tq = t - p.reaction_s;
  const std::vector<Sample>& s = m->samples;
  const int count = static_cast<int>(s.size());
  int j = -1;
  while (j + 1 < count && s[j + 1].t_s <= tq) ++j;
  double g = 0.0, l = 0.0;
  if (j < 0 || j == count - 1) {
    lin->a = lin->b = j < 0 ? 0 : j;
    lin->w = 0.0;
    g = s[lin->a].gap_m;
    l = s[lin->a].lead_v_mps;
  } else {
    lin->a = j;
    lin->b = j + 1;
    lin->w = (tq - s[j].t_s) / (s[j + 1].t_s - s[j].t_s);
    g = s[j].gap_m + lin->w * (s[j + 1].gap_m - s[j].gap_m);
    l = s[j].lead_v_mps + lin->w * (s[j + 1].lead_v_mps - s[j].lead_v_mps);
  }
  AccelJet cmd = IdmAccelerationJet(p, g, v, l);
  if (human_->correction) {
    const AccelJet c = human_->correction->MeanJet(g, v, l);
    cmd.a_mps2 += c.a_mps2;
    cmd.d_gap += c.d_gap;
    cmd.d_v += c.d_v;
    cmd.d_lead_v += c.d_lead_v;
  }
  lin->hold = v <= 0.0 && (std::isnan(m->leader_start_s) || t < m->leader_start_s + p.departure_s);
  if (lin->hold) {
    cmd = Zero();
    m->lag_mps2 = 0.0;
  }
  if (!std::isfinite(cmd.a_mps2)) cmd = AccelJet{human_->limits.a_min_mps2, 0.0, 0.0, 0.0};
  lin->cmd = cmd;
  const double a_act = m->lag_mps2 + (cmd.a_mps2 - m->lag_mps2) * std::min(1.0, dt / p.lag_s);
  double a = std::clamp(a_act, human_->limits.a_min_mps2, human_->limits.a_max_mps2);
  lin->model_clamped = a != a_act;
  lin->model_stopped = v + a * dt < 0.0;
  if (lin->model_stopped) a = -v / dt;
  m->lag_mps2 = a;
  m->t_s = t + dt;
  return a;
}

double HumanPredictor::Observe(const Observation& obs, double p_hv, double v_hv, ResidualInput* x) {
  const int last = ctx_.num_avs - 1;
  const double lead_v = obs.av_v_mps[last];
  const double gap = obs.av_p_m[last] - length_m_ - p_hv;
  if (!started_) {  // IdmDriver::Reset on the first perception
    observed_.leader_start_s = lead_v > kStartedMps ? 0.0 : std::numeric_limits<double>::quiet_NaN();
    observed_.prev_lead_v_mps = lead_v;
    started_ = true;
  }
  a_now_ = ModelStep(v_hv, lead_v, gap, &observed_, &now_);
  // Samples older than the one the perception started from are never needed again.
  std::vector<Sample>& s = observed_.samples;
  if (now_.a > 0) {
    s.erase(s.begin(), s.begin() + now_.a);
    now_.b -= now_.a;
    now_.a = 0;
  }
  const Sample& a = s[now_.a];
  const Sample& b = s[now_.b];
  *x = MakeResidualInput(a.gap_m + now_.w * (b.gap_m - a.gap_m), v_hv,
                         a.lead_v_mps + now_.w * (b.lead_v_mps - a.lead_v_mps));
  return a_now_;
}

void HumanPredictor::Tangent(double dp0, double dv0, int u_index, int impulse_step, double* dp, double* dv) {
  const double T = ctx_.dt_s;
  const double c = std::min(1.0, T / human_->params.lag_s);
  const int ns = static_cast<int>(work_.samples.size());
  // Tangents of every sample's gap and leader speed (measured ones: 0).
  std::vector<double>& dgap = dgap_;
  std::vector<double>& dlead = dlead_;
  dgap.assign(ns, 0.0);
  dlead.assign(ns, 0.0);
  dp[0] = dp0;
  dv[0] = dv0;
  double dlag = 0.0;
  int next_sample = static_cast<int>(observed_.samples.size());  // roll samples after the measured ones
  for (int i = 0; i < n_; ++i) {
    const Linearisation& L = i == 0 ? now_ : lin_[i];
    if (i > 0) {
      // The sample pushed at step i: the gap to the leader as perturbed, and its speed.
      const int k = next_sample++;
      double dlp = 0.0, dlv = 0.0;
      if (u_index >= 0) {
        dlv = i >= u_index + 1 ? T : 0.0;
        dlp = i >= u_index + 2 ? T * T * (i - 1 - u_index) : 0.0;
      }
      dgap[k] = dlp - dp[i];
      dlead[k] = dlv;
    }
    const double dg = (1.0 - L.w) * dgap[L.a] + L.w * dgap[L.b];
    const double dl = (1.0 - L.w) * dlead[L.a] + L.w * dlead[L.b];
    double da_model = 0.0;
    if (L.hold) {
      dlag = 0.0;
    } else {
      const double da_cmd = L.cmd.d_gap * dg + L.cmd.d_v * dv[i] + L.cmd.d_lead_v * dl;
      da_model = dlag + (da_cmd - dlag) * c;
    }
    if (L.model_clamped) da_model = 0.0;
    if (L.model_stopped) da_model = -dv[i] / T;
    dlag = da_model;
    double dr = L.residual.d_gap * dg + L.residual.d_v * dv[i] + L.residual.d_lead_v * dl;
    if (i == impulse_step) dr += 1.0;
    const double da = L.total_clamped ? 0.0 : da_model + dr;
    dp[i + 1] = dp[i] + T * dv[i];
    dv[i + 1] = L.total_stopped ? 0.0 : dv[i] + T * da;
  }
}

void HumanPredictor::Predict(const Observation& obs, double p0, double v0, const std::vector<double>& u_nominal,
                             const OnlineResidual* learner, HvPrediction* out) {
  const int n = n_, last = ctx_.num_avs - 1;
  const double T = ctx_.dt_s;
  const int m = learner ? learner->gp().num_inducing() : 0;
  out->steps = n;
  out->u_nominal_mps2 = u_nominal;
  // The last AV along u_bar (9).
  lead_p_[0] = obs.av_p_m[last];
  lead_v_[0] = obs.av_v_mps[last];
  for (int i = 1; i <= n; ++i) {
    lead_p_[i] = lead_p_[i - 1] + T * lead_v_[i - 1];
    lead_v_[i] = lead_v_[i - 1] + T * u_nominal[i - 1];
  }
  // The residual's mean at step i: a(x)^T u_hat + rho^i eta_hat, with its partials.
  a_.resize(m);
  da_.resize(3 * static_cast<std::size_t>(m));
  loadings_.resize(static_cast<std::size_t>(n) * m);
  lambda_.assign(n, 0.0);
  rho_pow_.resize(n);
  for (int i = 0; i < n; ++i) rho_pow_[i] = learner ? (i == 0 ? 1.0 : rho_pow_[i - 1] * learner->rho()) : 0.0;
  std::vector<double>& a = a_;
  std::vector<double>& da = da_;
  std::vector<double>& loadings = loadings_;
  auto residual = [&](int i, const ResidualInput& x, Linearisation* L) {
    L->residual = Zero();
    if (!learner) return;
    const Eigen::VectorXd& z = learner->mean();
    lambda_[i] = learner->gp().Weights(x, a.data(), da.data());
    double mean = rho_pow_[i] * z[OnlineResidual::kEta];
    double d0 = 0.0, d1 = 0.0, d2 = 0.0;
    for (int q = 0; q < m; ++q) {
      const double uq = z[OnlineResidual::kU + q];
      mean += a[q] * uq;
      d0 += da[q] * uq;
      d1 += da[m + q] * uq;
      d2 += da[2 * m + q] * uq;
      loadings[static_cast<std::size_t>(i) * m + q] = a[q];
    }
    // x = (gap, v, v - v_lead): chain rule to (gap, v, v_lead).
    L->residual = AccelJet{mean, d0, d1 + d2, -d2};
  };
  // The nominal roll. work_.samples starts as the measured samples, and each model step
  // appends its own (never dropping any): the indices a linearisation keeps stay valid.
  work_ = observed_;
  std::vector<double>& v = v_;
  std::vector<double>& p = p_;
  v.assign(n + 1, 0.0);
  p.assign(n + 1, 0.0);
  v[0] = v0;
  p[0] = p0;
  for (int i = 0; i < n; ++i) {
    Linearisation& L = i == 0 ? now_ : lin_[i];
    const double a_model =
        i == 0 ? a_now_ : ModelStep(v[i], lead_v_[i], lead_p_[i] - length_m_ - p[i], &work_, &L);
    const Sample& sa = work_.samples[L.a];
    const Sample& sb = work_.samples[L.b];
    residual(i, MakeResidualInput(sa.gap_m + L.w * (sb.gap_m - sa.gap_m), v[i],
                                  sa.lead_v_mps + L.w * (sb.lead_v_mps - sa.lead_v_mps)),
             &L);
    const double a_total = std::clamp(a_model + L.residual.a_mps2, human_->limits.a_min_mps2, human_->limits.a_max_mps2);
    L.total_clamped = a_total != a_model + L.residual.a_mps2;
    double v_next = v[i] + T * a_total;
    L.total_stopped = v_next < 0.0 || (L.model_stopped && a_total == a_model);
    if (L.total_stopped) v_next = 0.0;
    p[i + 1] = p[i] + T * v[i];
    v[i + 1] = v_next;
  }
  out->v_mps.assign(v.begin(), v.begin() + n);
  out->p_m.assign(p.begin() + 1, p.end());

  // Sensitivities to the plan: only u_j with j + 1 <= N - 2 can reach a predicted speed.
  out->dv_du.assign(static_cast<std::size_t>(n) * n, 0.0);
  out->dp_du.assign(static_cast<std::size_t>(n) * n, 0.0);
  for (int j = 0; j + 1 <= n - 2; ++j) {
    Tangent(0.0, 0.0, j, -1, dp_.data(), dv_.data());
    for (int i = 0; i < n; ++i) out->dv_du[static_cast<std::size_t>(i) * n + j] = dv_[i];
    for (int i = 1; i <= n; ++i) out->dp_du[static_cast<std::size_t>(i - 1) * n + j] = dp_[i];
  }

  out->p_var_m2.assign(n, 0.0);
  out->p_var_epistemic_m2.assign(n, 0.0);
  if (!learner) return;
  // Responses to the state estimate and to a unit residual impulse at each step l.
  Tangent(1.0, 0.0, -1, -1, dp_.data(), dv_.data());
  resp_p_ = dp_;
  Tangent(0.0, 1.0, -1, -1, dp_.data(), dv_.data());
  resp_v_ = dp_;
  for (int l = 0; l < n; ++l) {
    Tangent(0.0, 0.0, -1, l, dp_.data(), dv_.data());
    for (int i = 1; i <= n; ++i) impulse_p_[static_cast<std::size_t>(i - 1) * n + l] = dp_[i];
  }
  const Eigen::MatrixXd& P = learner->cov();
  const double eta_step = learner->eta_step_std();
  const double white_var = learner->white_var_m2ps4();
  jac_.resize(3 + m);
  pj_.resize(3 + m);
  // A local (a default-constructed LDLT member leaves its status unset, which a copy reads).
  const Eigen::LDLT<Eigen::MatrixXd> puu(P.bottomRightCorner(m, m));
  for (int i = 1; i <= n; ++i) {
    const double* g = &impulse_p_[static_cast<std::size_t>(i - 1) * n];
    // d p_i / d(p, v, eta, u) at t_k, through the residual's loadings.
    Eigen::VectorXd& j = jac_;
    j.setZero();
    j[OnlineResidual::kP] = resp_p_[i];
    j[OnlineResidual::kV] = resp_v_[i];
    for (int l = 0; l < n; ++l) {
      j[OnlineResidual::kEta] += g[l] * rho_pow_[l];
      for (int q = 0; q < m; ++q) j[OnlineResidual::kU + q] += g[l] * loadings[static_cast<std::size_t>(l) * m + q];
    }
    pj_.noalias() = P * j;
    double var = j.dot(pj_);
    // The epistemic part is what knowing f would remove, Var(E[p_i | u]) by the law of
    // total variance: with the state part s = (p, v, eta), E[p_i | u] has the slope
    // g = j_u + P_uu^-1 P_us j_s, so Var = j_u' P_uu j_u + 2 j_u' w + w' P_uu^-1 w with
    // w = P_us j_s. It is at most var (a Schur complement is >= 0; rounding is clamped).
    // (j_u' P_uu j_u alone can exceed var: the posterior of f and eta is anticorrelated.)
    const auto ju = j.tail(m);
    const Eigen::VectorXd w = P.bottomLeftCorner(m, 3) * j.head(3);
    double epistemic = ju.dot(P.bottomRightCorner(m, m) * ju) + 2.0 * ju.dot(w) + w.dot(puu.solve(w));
    epistemic = std::clamp(epistemic, 0.0, var);
    // eta's innovations after t_k, and the per-step FITC and white noise (at their learned sizes).
    for (int s = 0; s + 1 < n; ++s) {
      double r = 0.0;
      for (int l = s + 1; l < n; ++l) r += g[l] * eta_step * rho_pow_[l - 1 - s];
      var += r * r;
    }
    for (int l = 0; l < n; ++l) {
      var += g[l] * g[l] * (lambda_[l] + white_var);
      epistemic += g[l] * g[l] * lambda_[l];
    }
    out->p_var_m2[i - 1] = var;
    out->p_var_epistemic_m2[i - 1] = epistemic;
  }
}

}  // namespace mixsim
