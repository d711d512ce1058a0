// Research code for mixsim issue 10: closed-loop (rollout) fitting of car-following
// human-driver models on the HITL logs. Self-contained (no project headers).
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace hr {

constexpr double kAMin = -8.0, kAMax = 4.0;  // vehicle limits [m/s^2]
constexpr double kCarLen = 5.0;              // logged gap - kCarLen = bumper gap [m]
constexpr double kCollideGap = 5.0;          // logged gap below which a collision is counted

struct Run {
  std::string name, driver;
  std::vector<double> t, av2p, av2v, av2a, hvv, hvp, hva;
  bool collided = false;
  int rows_in_file = 0;
  double cut_t = 0, cut_gap = 0;
  int n() const { return (int)t.size(); }
};

inline Run LoadRun(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  Run r;
  auto slash = path.find_last_of('/');
  r.name = path.substr(slash == std::string::npos ? 0 : slash + 1);
  r.name = r.name.substr(0, r.name.size() - 4);
  r.driver = r.name.substr(r.name.find("driver") + 6);
  std::string line;
  std::getline(in, line);
  std::vector<std::array<double, 11>> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::array<double, 11> v{};
    std::stringstream ss(line);
    std::string f;
    for (int i = 0; i < 11 && std::getline(ss, f, ','); ++i) v[i] = std::stod(f);
    rows.push_back(v);
  }
  r.rows_in_file = (int)rows.size();
  // Collision: as models/hitl_data.cc (window 3 samples, gap < 5.5 m, speed drop >= 4 m/s).
  int keep = (int)rows.size();
  for (int k = 1; k < (int)rows.size(); ++k) {
    double drop = 0, gap = rows[k][6] - rows[k][9];
    for (int j = 1; j <= 3 && k - j >= 0; ++j) {
      drop = std::max(drop, rows[k - j][7] - rows[k][7]);
      gap = std::min(gap, rows[k - j][6] - rows[k - j][9]);
    }
    if (gap < 5.5 && drop >= 4.0) {
      keep = k;
      r.collided = true;
      r.cut_t = rows[k][0];
      r.cut_gap = gap;
      break;
    }
  }
  for (int k = 0; k < keep; ++k) {
    r.t.push_back(rows[k][0]);
    r.av2v.push_back(rows[k][4]);
    r.av2a.push_back(rows[k][5]);
    r.av2p.push_back(rows[k][6]);
    r.hvv.push_back(rows[k][7]);
    r.hva.push_back(rows[k][8]);
    r.hvp.push_back(rows[k][9]);
  }
  return r;
}

// Linear interpolation of y(t) on the run's grid, clamped at the ends.
inline double Interp(const std::vector<double>& t, const std::vector<double>& y, double tq, int hi_limit) {
  if (tq <= t[0]) return y[0];
  if (tq >= t[hi_limit]) return y[hi_limit];
  int j = (int)(std::upper_bound(t.begin(), t.begin() + hi_limit + 1, tq) - t.begin());  // t[j-1] <= tq < t[j]
  double w = (tq - t[j - 1]) / (t[j] - t[j - 1]);
  return y[j - 1] + w * (y[j] - y[j - 1]);
}

// ---------------------------------------------------------------- models
enum class Kind { kIdm, kIdmDelta, kIdmLin, kHelly, kIdmRbf, kHellySafe };
inline bool g_own_delayed = true;

struct Obs {
  double s;   // bumper gap [m] (logged gap - kCarLen)
  double v;   // own speed [m/s]
  double vl;  // leader speed [m/s]
  double al;  // leader acceleration [m/s^2]
};

struct ModelSpec {
  Kind kind;
  std::string name;
  std::vector<std::string> pnames, units;
  std::vector<double> lo, hi, x0;
  int tau_index;  // index of the reaction delay in the parameter vector
};

// RBF grid for the correction (bumper gap s, relative speed dv = vl - v).
constexpr int kRbfS = 3, kRbfDv = 3;
inline const double* RbfS() { static const double c[kRbfS] = {8, 20, 35}; return c; }
inline const double* RbfDv() { static const double c[kRbfDv] = {-3, 0, 3}; return c; }
constexpr double kRbfLs = 10.0, kRbfLdv = 2.5;

inline ModelSpec Spec(Kind k) {
  ModelSpec m;
  m.kind = k;
  auto add = [&](const char* n, const char* u, double lo, double hi, double x0) {
    m.pnames.push_back(n); m.units.push_back(u); m.lo.push_back(lo); m.hi.push_back(hi); m.x0.push_back(x0);
  };
  switch (k) {
    case Kind::kIdm:
    case Kind::kIdmDelta:
    case Kind::kIdmLin:
    case Kind::kIdmRbf:
      add("v0", "m/s", 10, 45, 25);
      add("T", "s", 0.1, 3.0, 1.2);
      add("s0", "m", 0.0, 25.0, 5.0);
      add("a", "m/s^2", 0.2, 4.0, 1.0);
      add("b", "m/s^2", 0.3, 8.0, 2.0);
      add("tau", "s", 0.0, 1.5, 0.5);
      m.tau_index = 5;
      if (k == Kind::kIdmDelta) { add("delta", "-", 1.0, 10.0, 4.0); m.name = "idm_delta"; }
      else if (k == Kind::kIdmLin) {
        m.name = "idm_lin";
        add("w0", "m/s^2", -1, 1, 0);
        add("w_s", "m/s^2 per 10 m", -1, 1, 0);
        add("w_dv", "1/s", -1, 1, 0);
        add("w_v", "m/s^2 per 10 m/s", -1, 1, 0);
        add("w_al", "-", -1, 1, 0);
      } else if (k == Kind::kIdmRbf) {
        m.name = "idm_rbf";
        for (int i = 0; i < kRbfS * kRbfDv; ++i) add(("w" + std::to_string(i)).c_str(), "m/s^2", -1.5, 1.5, 0);
      } else m.name = "idm";
      break;
    case Kind::kHelly:
    case Kind::kHellySafe:
      m.name = k == Kind::kHelly ? "helly" : "helly_safe";
      add("k_s", "1/s^2", 0.0, 1.0, 0.05);
      add("k_dv", "1/s", 0.0, 3.0, 0.5);
      add("k_al", "-", 0.0, 1.0, 0.0);
      add("s0", "m", 0.0, 25.0, 5.0);
      add("T", "s", 0.1, 3.0, 1.0);
      add("tau", "s", 0.0, 1.5, 0.5);
      add("v0", "m/s", 10, 45, 30);
      m.tau_index = 5;
      if (k == Kind::kHellySafe) add("kappa", "-", 0.0, 3.0, 1.0);
      break;
  }
  return m;
}

inline double IdmAcc(double v0, double T, double s0, double a, double b, double delta, const Obs& o) {
  double s = std::max(o.s, 0.1);
  double dv = o.v - o.vl;  // approach rate
  double ss = s0 + std::max(0.0, o.v * T + o.v * dv / (2.0 * std::sqrt(a * b)));
  double vv = std::max(o.v, 0.0) / v0;
  return a * (1.0 - std::pow(vv, delta) - (ss / s) * (ss / s));
}

inline double Accel(const ModelSpec& m, const std::vector<double>& p, const Obs& o) {
  switch (m.kind) {
    case Kind::kIdm: return IdmAcc(p[0], p[1], p[2], p[3], p[4], 4.0, o);
    case Kind::kIdmDelta: return IdmAcc(p[0], p[1], p[2], p[3], p[4], p[6], o);
    case Kind::kIdmLin:
      return IdmAcc(p[0], p[1], p[2], p[3], p[4], 4.0, o) + p[6] + p[7] * (o.s - 20.0) / 10.0 +
             p[8] * (o.vl - o.v) + p[9] * (o.v - 15.0) / 10.0 + p[10] * o.al;
    case Kind::kIdmRbf: {
      double a = IdmAcc(p[0], p[1], p[2], p[3], p[4], 4.0, o);
      double dv = o.vl - o.v;
      int j = 6;
      for (int i = 0; i < kRbfS; ++i)
        for (int l = 0; l < kRbfDv; ++l, ++j) {
          double zs = (o.s - RbfS()[i]) / kRbfLs, zd = (dv - RbfDv()[l]) / kRbfLdv;
          a += p[j] * std::exp(-0.5 * (zs * zs + zd * zd));
        }
      return a;
    }
    case Kind::kHelly:
    case Kind::kHellySafe: {
      double a = p[0] * (o.s - p[3] - p[4] * o.v) + p[1] * (o.vl - o.v) + p[2] * o.al;
      double afree = 1.0 * (p[6] - o.v);  // cruise: relax to v0 at 1/s when the road is free
      a = std::min(a, afree);
      if (m.kind == Kind::kHellySafe && o.v > o.vl) a = std::min(a, -p[7] * (o.v - o.vl) * (o.v - o.vl) / (2.0 * std::max(o.s, 0.5)));
      return a;
    }
  }
  return 0;
}

// ---------------------------------------------------------------- rollout
struct Traj {
  std::vector<double> v, p, a;
  int clipped = 0;
};

// OU disturbance generator (exact discretisation), optional.
struct Ou {
  double theta = 1, sigma = 0;
  std::mt19937_64 rng;
  std::normal_distribution<double> nd{0.0, 1.0};
  double x = 0;
  bool on = false;
  double Step(double dt) {
    double e = std::exp(-dt / theta);
    x = x * e + sigma * std::sqrt(1.0 - e * e) * nd(rng);
    return x;
  }
};

// Closed loop: HV driven by the model against the logged AV2 at the log's time stamps,
// v += a dt, then p += v dt. Perception delayed by tau (leader from the log, own state
// from the simulated history, both linearly interpolated).
inline void Rollout(const ModelSpec& m, const std::vector<double>& p, const Run& r, Traj* tr, Ou* ou = nullptr,
                    bool own_delayed_arg = true) {
  const int n = r.n();
  tr->v.assign(n, 0);
  tr->p.assign(n, 0);
  tr->a.assign(n, 0);
  tr->clipped = 0;
  tr->v[0] = r.hvv[0];
  tr->p[0] = r.hvp[0];
  const double tau = p[m.tau_index];
  if (ou) ou->x = 0;
  int j = -1;
  for (int k = 0; k + 1 < n; ++k) {
    const double dt = r.t[k + 1] - r.t[k];
    const double tq = r.t[k] - tau;
    Obs o;
    // cursor: t[j] <= tq < t[j+1] (j = -1 before the start), monotone in k
    while (j + 1 <= k && r.t[j + 1] <= tq) ++j;
    double lp, lv, la, op, ov;
    if (j < 0) { lp = r.av2p[0]; lv = r.av2v[0]; la = r.av2a[0]; op = tr->p[0]; ov = tr->v[0]; }
    else if (j >= k) { lp = r.av2p[k]; lv = r.av2v[k]; la = r.av2a[k]; op = tr->p[k]; ov = tr->v[k]; }
    else {
      const double w = (tq - r.t[j]) / (r.t[j + 1] - r.t[j]);
      auto L = [&](const std::vector<double>& y) { return y[j] + w * (y[j + 1] - y[j]); };
      lp = L(r.av2p); lv = L(r.av2v); la = L(r.av2a); op = L(tr->p); ov = L(tr->v);
    }
    o.s = lp - op - kCarLen;
    o.v = (own_delayed_arg && g_own_delayed) ? ov : tr->v[k];
    o.vl = lv;
    o.al = std::clamp(la, kAMin, kAMax);  // leader's logged start-up spikes are clamped
    double a = Accel(m, p, o);
    if (ou && ou->on) a += ou->Step(dt);
    if (!std::isfinite(a)) a = kAMin;
    double ac = std::clamp(a, kAMin, kAMax);
    if (ac != a) tr->clipped++;
    double vn = tr->v[k] + ac * dt;
    if (vn < 0) { vn = 0; ac = -tr->v[k] / dt; }
    tr->a[k] = ac;
    tr->v[k + 1] = vn;
    tr->p[k + 1] = tr->p[k] + vn * dt;
  }
  tr->a[n - 1] = tr->a[n - 2];
}

// The paper's ARX (eq. 2, Sec. IV-A) on its own outputs from zero history, input av2_v,
// one ARX step per log sample; position integrated p += v dt with the log's dt.
inline void RolloutArx(const Run& r, Traj* tr) {
  const double c[4] = {-3.0227, 3.3543, -1.6329, 0.3014}, b[4] = {0.0063, -0.0303, 0.0495, -0.0254};
  const int n = r.n();
  tr->v.assign(n, 0); tr->p.assign(n, 0); tr->a.assign(n, 0); tr->clipped = 0;
  std::array<double, 4> yh{}, uh{};
  for (int k = 0; k < n; ++k) {
    double v = 0;
    for (int i = 0; i < 4; ++i) v += -c[i] * yh[i] + b[i] * uh[i];
    tr->v[k] = v;
    for (int i = 3; i > 0; --i) { yh[i] = yh[i - 1]; uh[i] = uh[i - 1]; }
    yh[0] = v; uh[0] = r.av2v[k];
  }
  tr->p[0] = r.hvp[0];
  for (int k = 0; k + 1 < n; ++k) {
    double dt = r.t[k + 1] - r.t[k];
    tr->p[k + 1] = tr->p[k] + tr->v[k + 1] * dt;
    tr->a[k] = (tr->v[k + 1] - tr->v[k]) / dt;
  }
}

// ---------------------------------------------------------------- scores
struct Score {
  double sev = 0, seg = 0;
  long n = 0;
  double min_gap = 1e9, max_abs_a = 0;
  int false_coll = 0;  // episodes of simulated logged-convention gap < 5 m (every kept sample is pre-collision)
  void Add(const Run& r, const Traj& tr, int first = 0) {
    bool in = false;
    for (int k = first; k < r.n(); ++k) {
      double ev = tr.v[k] - r.hvv[k];
      double gs = r.av2p[k] - tr.p[k], gh = r.av2p[k] - r.hvp[k];
      sev += ev * ev; seg += (gs - gh) * (gs - gh); ++n;
      min_gap = std::min(min_gap, gs);
      max_abs_a = std::max(max_abs_a, std::abs(tr.a[k]));
      bool c = gs < kCollideGap;
      if (c && !in) false_coll++;
      in = c;
    }
  }
  void Add(const Score& o) {
    sev += o.sev; seg += o.seg; n += o.n; min_gap = std::min(min_gap, o.min_gap);
    max_abs_a = std::max(max_abs_a, o.max_abs_a); false_coll += o.false_coll;
  }
  double rv() const { return n ? std::sqrt(sev / n) : 0; }
  double rg() const { return n ? std::sqrt(seg / n) : 0; }
};

}  // namespace hr
