#include "controllers/mpc/hv_predictor.h"

#include <algorithm>
#include <cmath>

#include "models/driver_factory.h"

namespace mixsim {
namespace {

// Finite-difference step on an acceleration: small against the driver's scales (m/s^2),
// large against rounding of positions of ~1e4 m.
constexpr double kEpsMps2 = 1e-3;

std::vector<double> DisturbanceVariance(const AccelDisturbance& d, double dt_s, int n) {
  std::vector<double> var(n, 0.0);
  if (!(d.sigma_mps2 > 0.0)) return var;
  const double rho = std::exp(-dt_s / d.theta_s);
  const double scale = d.sigma_mps2 * d.sigma_mps2 * std::pow(dt_s, 4);
  for (int i = 1; i <= n; ++i) {
    // p_i - p_bar_i = T^2 sum_{l=0}^{i-2} (i - 1 - l) sigma eta_l (p_1 is already decided).
    double s = 0.0;
    for (int l = 0; l <= i - 2; ++l) {
      for (int m = 0; m <= i - 2; ++m) s += (i - 1 - l) * (i - 1 - m) * std::pow(rho, std::abs(l - m));
    }
    var[i - 1] = scale * s;
  }
  return var;
}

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

HvPredictor::HvPredictor(const ControllerContext& ctx, int horizon_steps)
    : ctx_(ctx), n_(horizon_steps), driver_(MakeMeanDriver(ctx.hv.driver, ctx.seed)) {
  var_m2_ = DisturbanceVariance(DriverDisturbance(ctx.hv.driver), ctx.dt_s, n_);
  states_.resize(n_ + 1);
}

HvPredictor::~HvPredictor() = default;

void HvPredictor::Reset() {
  observed_ = DriverState{};
  started_ = false;
  first_v_mps_ = 0.0;
}

DriverInput HvPredictor::InputAt(int i, const Leader& lead, const std::vector<double>& u, double v_hv,
                                 double p_hv) const {
  DriverInput in;
  in.v_mps = v_hv;
  in.front_v_mps = lead.v_mps[i];
  in.front_a_mps2 = u[i - 1];
  const double len = ctx_.av_length_m.empty() ? 4.9 : ctx_.av_length_m.back();
  in.gap_m = lead.p_m[i] - len - p_hv;
  in.dt_s = ctx_.dt_s;
  return in;
}

void HvPredictor::Observe(const Observation& obs) {
  const int last = ctx_.num_avs - 1;
  DriverInput in;
  in.v_mps = obs.hv_v_mps;
  in.front_v_mps = obs.av_v_mps[last];
  in.front_a_mps2 = obs.av_a_mps2.empty() ? 0.0 : obs.av_a_mps2[last];
  const double len = ctx_.av_length_m.empty() ? 4.9 : ctx_.av_length_m.back();
  in.gap_m = obs.av_p_m[last] - len - obs.hv_p_m;
  in.dt_s = ctx_.dt_s;
  if (!started_) {
    driver_->Reset(in, &observed_);
    started_ = true;
  }
  const DesiredMotion m = driver_->Step(in, &observed_);
  const double a = std::clamp(m.a_mps2, ctx_.hv.a_min_mps2, ctx_.hv.a_max_mps2);
  first_v_mps_ = a == m.a_mps2 ? m.v_end_mps : std::max(0.0, in.v_mps + ctx_.dt_s * a);
}

void HvPredictor::Roll(int from, const Leader& lead, const std::vector<double>& u, std::vector<double>* v,
                       std::vector<double>* p, bool keep_states) {
  const double T = ctx_.dt_s;
  DriverState work = states_[from];
  for (int i = from; i <= n_ - 1; ++i) {
    (*p)[i + 1] = (*p)[i] + T * (*v)[i];  // (17d)
    if (i > n_ - 2) break;                // v^H_N is not needed
    if (keep_states) states_[i] = work;
    const DesiredMotion m = driver_->Step(InputAt(i, lead, u, (*v)[i], (*p)[i]), &work);
    const double a = std::clamp(m.a_mps2, ctx_.hv.a_min_mps2, ctx_.hv.a_max_mps2);
    (*v)[i + 1] = a == m.a_mps2 ? m.v_end_mps : std::max(0.0, (*v)[i] + T * a);
  }
}

void HvPredictor::Predict(const Observation& obs, const std::vector<double>& u_nominal, HvPrediction* out) {
  const int n = n_, last = ctx_.num_avs - 1;
  const double T = ctx_.dt_s;
  out->steps = n;
  out->u_nominal_mps2 = u_nominal;
  out->p_var_m2 = var_m2_;
  auto leader = [&](const std::vector<double>& u, Leader* l) {
    l->p_m.resize(n + 1);
    l->v_mps.resize(n + 1);
    l->p_m[0] = obs.av_p_m[last];
    l->v_mps[0] = obs.av_v_mps[last];
    for (int i = 1; i <= n; ++i) {  // (9)
      l->p_m[i] = l->p_m[i - 1] + T * l->v_mps[i - 1];
      l->v_mps[i] = l->v_mps[i - 1] + T * u[i - 1];
    }
  };
  leader(u_nominal, &lead_);
  std::vector<double> v(n + 1, 0.0), p(n + 1, 0.0);
  v[0] = obs.hv_v_mps;
  p[0] = obs.hv_p_m;
  p[1] = p[0] + T * v[0];
  if (n >= 2) {
    v[1] = first_v_mps_;
    states_[1] = observed_;
    Roll(1, lead_, u_nominal, &v, &p, /*keep_states=*/true);
  }
  out->v_mps.assign(v.begin(), v.begin() + n);
  out->p_m.assign(p.begin() + 1, p.end());
  out->dv_du.assign(static_cast<size_t>(n) * n, 0.0);
  out->dp_du.assign(static_cast<size_t>(n) * n, 0.0);
  // u_j first reaches the driver in the input of step j + 1 (the leader's speed at
  // t_{j+1} and its acceleration over [t_j, t_{j+1}]), so it moves v^H from j + 2 on.
  for (int j = 0; j + 1 <= n - 2; ++j) {
    u_eps_ = u_nominal;
    u_eps_[j] += kEpsMps2;
    leader(u_eps_, &lead_eps_);
    v_eps_ = v;
    p_eps_ = p;
    Roll(j + 1, lead_eps_, u_eps_, &v_eps_, &p_eps_, /*keep_states=*/false);
    for (int i = j + 2; i <= n - 1; ++i) out->dv_du[i * n + j] = (v_eps_[i] - v[i]) / kEpsMps2;
    for (int i = j + 3; i <= n; ++i) out->dp_du[(i - 1) * n + j] = (p_eps_[i] - p[i]) / kEpsMps2;
  }
}

}  // namespace mixsim
