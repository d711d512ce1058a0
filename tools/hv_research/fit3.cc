// Round 2: closed-loop fitting of IDM-family human drivers with actuation lag, jerk limit,
// leader-acceleration anticipation (additive, delay-compensating prediction, IDM+CAH "ACC"),
// a Helly + Gipps-safe-speed model, per-driver profiles (refit or joint pooled fit with
// per-driver offsets), loss variants and the OU stochastic calibration.
// Build: g++ -O2 -std=c++17 -o fit2 fit2.cc -lnlopt
// Usage: ./fit2 loo  <model> <driver-mode>   model = base[+lag][+jerk][+ka][+pred]
//                                              base  = idm | acc | hg
//                                              driver-mode = ts | joint | joint:T,s0,a ...
//        ./fit2 all  <model> <driver-mode>
//        ./fit2 stoch <model> [vscale]
// env: GAPW (gap weight, default 1), LOGGAP=1 (gap term on log scale), VW (speed weight, default 1)
#include <nlopt.hpp>

#include <chrono>
#include <cstring>
#include <map>
#include <set>

#include "hitl.h"

using namespace hr;

static const char* kFiles[] = {"scenario1_driverYN", "scenario1_driverZH", "scenario2_driverRZ",
                               "scenario2_driverZH", "scenario3_driverRZ", "scenario3_driverZH"};
static const char* kDrivers[] = {"RZ", "YN", "ZH"};
static std::vector<Run> g_runs;
static unsigned g_seed = 42;
static int g_maxeval = 4000;

static int DriverSlot(const std::string& d) {
  for (int i = 0; i < 3; ++i)
    if (d == kDrivers[i]) return i;
  return -1;
}

// ------------------------------------------------------------------ model
static double AMAXB() { return getenv("ABOUND") ? atof(getenv("ABOUND")) : 4.0; }
struct Mdl {
  std::string name;
  int base = 0;  // 0 IDM, 1 ACC (IDM + constant-acceleration heuristic), 2 Helly + Gipps safe speed
  bool lag = false, jerk = false, ka = false, pred = false, go = false, rbf = false;
  int rbf0 = -1;
  std::vector<std::string> pn;
  std::vector<double> lo, hi, x0;
  std::map<std::string, int> ix;
  void Add(const std::string& n, double l, double h, double x) {
    ix[n] = (int)pn.size(); pn.push_back(n); lo.push_back(l); hi.push_back(h); x0.push_back(x);
  }
  int I(const std::string& n) const { auto it = ix.find(n); return it == ix.end() ? -1 : it->second; }
};

static Mdl MakeModel(const std::string& s) {
  Mdl m;
  m.name = s;
  std::string b = s.substr(0, s.find('+'));
  m.base = b == "idm" ? 0 : b == "acc" ? 1 : b == "hg" ? 2 : -1;
  if (m.base < 0) throw std::runtime_error("bad model " + s);
  m.lag = s.find("+lag") != std::string::npos;
  m.jerk = s.find("+jerk") != std::string::npos;
  m.ka = s.find("+ka") != std::string::npos;
  m.pred = s.find("+pred") != std::string::npos;
  m.go = s.find("+go") != std::string::npos;
  if (m.base <= 1) {
    m.Add("v0", 10, 45, 25); m.Add("T", 0.1, 3.0, 1.2); m.Add("s0", 0, 25, 5);
    m.Add("a", 0.2, AMAXB(), 1.0); m.Add("b", 0.3, 8.0, 2.0); m.Add("tau", 0, 1.5, 0.5);
    if (m.base == 1) m.Add("c", 0, 1, 0.9);
  } else {
    m.Add("k_s", 0, 1, 0.05); m.Add("k_dv", 0, 3, 0.5); m.Add("k_al", 0, 1, 0); m.Add("s0", 0, 25, 5);
    m.Add("T", 0.1, 3, 1); m.Add("tau", 0, 1.5, 0.5); m.Add("v0", 10, 45, 30);
    m.Add("b", 0.5, 8, 3); m.Add("tau_s", 0.2, 3.0, 1.0);
  }
  if (m.lag) m.Add("tau_a", 0.02, 2.0, 0.3);
  if (m.jerk) m.Add("jmax", 1.0, 40.0, 10.0);
  if (m.ka) m.Add("ka", 0, 1.5, 0.2);
  if (m.pred) m.Add("kp", 0, 1.5, 0.5);
  if (m.go) m.Add("t_go", 0, 3.0, 1.0);
  m.rbf = s.find("+rbf") != std::string::npos;
  if (m.rbf) {
    m.rbf0 = (int)m.pn.size();
    const int nv = getenv("RBFV") ? 2 : 1;
    for (int q = 0; q < 9 * nv; ++q) m.Add("w" + std::to_string(q), -2, 2, 0);
  }
  return m;
}

struct Obs2 { double s, v, vl, al; };

static double IdmA(double v0, double T, double s0, double a, double b, const Obs2& o) {
  double s = std::max(o.s, 0.1), dv = o.v - o.vl;
  double ss = s0 + std::max(0.0, o.v * T + o.v * dv / (2 * std::sqrt(a * b)));
  double vv = std::max(o.v, 0.0) / v0;
  return a * (1 - vv * vv * vv * vv - (ss / s) * (ss / s));
}

static double Cmd(const Mdl& m, const double* p, const Obs2& o) {
  if (m.base <= 1) {
    double v0 = p[0], T = p[1], s0 = p[2], a = p[3], b = p[4];
    double ai = IdmA(v0, T, s0, a, b, o);
    if (m.base == 1) {  // Treiber & Kesting ACC model (IDM + CAH), coolness c
      double c = p[6], s = std::max(o.s, 0.1), v = o.v, vl = o.vl;
      double alt = std::min(o.al, a);
      double cah;
      if (vl * (v - vl) <= -2 * s * alt) cah = v * v * alt / std::max(vl * vl - 2 * s * alt, 1e-6);
      else cah = alt - (v > vl ? (v - vl) * (v - vl) : 0.0) / (2 * s);
      if (ai < cah) ai = (1 - c) * ai + c * (cah + b * std::tanh((ai - cah) / b));
    }
    if (m.ka) ai += p[m.I("ka")] * o.al;
    if (m.rbf) {  // Gaussian RBF correction g(s, dv [, v]) on a 3x3 [x2] grid
      static const double cs[3] = {8, 20, 35}, cd[3] = {-3, 0, 3}, cv[2] = {8, 20};
      const int nv = (int)(m.pn.size() - m.rbf0) / 9;
      const double dv = o.v - o.vl;
      int q = 0;
      for (int iv = 0; iv < nv; ++iv) {
        const double fv = nv == 1 ? 1.0 : std::exp(-0.5 * std::pow((o.v - cv[iv]) / 7.0, 2));
        for (int is = 0; is < 3; ++is) {
          const double fs = std::exp(-0.5 * std::pow((o.s - cs[is]) / 8.0, 2));
          for (int id = 0; id < 3; ++id, ++q)
            ai += p[m.rbf0 + q] * fv * fs * std::exp(-0.5 * std::pow((dv - cd[id]) / 2.5, 2));
        }
      }
    }
    return ai;
  }
  // Helly linear + cruise cap + Gipps safe speed cap
  double k_s = p[0], k_dv = p[1], k_al = p[2], s0 = p[3], T = p[4], v0 = p[6], b = p[7], ts = p[8];
  double a = k_s * (o.s - s0 - T * o.v) + k_dv * (o.vl - o.v) + k_al * o.al;
  a = std::min(a, v0 - o.v);
  double sr = std::max(0.0, o.s - s0);
  double vsafe = -b * ts + std::sqrt(b * b * ts * ts + o.vl * o.vl + 2 * b * sr);
  a = std::min(a, (vsafe - o.v) / ts);
  if (m.ka) a += p[m.I("ka")] * o.al;
  return a;
}

struct Noise {  // OU on the commanded acceleration, sigma optionally scaled with speed
  double theta = 4, sigma = 0, vref = 0;  // vref > 0: sigma_eff = sigma * (0.25 + 0.75 * v / vref)
  std::mt19937_64 rng;
  std::normal_distribution<double> nd{0.0, 1.0};
  double x = 0;
  double Step(double dt, double v) {
    double e = std::exp(-dt / theta);
    x = x * e + std::sqrt(1 - e * e) * nd(rng);
    double sc = vref > 0 ? (0.25 + 0.75 * v / vref) : 1.0;
    return sigma * sc * x;
  }
};

static void Roll(const Mdl& m, const double* p, const Run& r, Traj* tr, Noise* nz = nullptr) {
  const int n = r.n();
  tr->v.assign(n, 0); tr->p.assign(n, 0); tr->a.assign(n, 0); tr->clipped = 0;
  tr->v[0] = r.hvv[0]; tr->p[0] = r.hvp[0];
  const double tau = p[m.I("tau")];
  const int ita = m.I("tau_a"), ij = m.I("jmax"), ikp = m.I("kp");
  if (nz) nz->x = 0;
  double aact = 0;
  // departure reaction: while at standstill, the HV holds until t_go after the leader started moving
  const int igo = m.I("t_go");
  double t_release = -1e9;
  if (igo >= 0) {
    int kl = 0;
    while (kl < n && r.av2v[kl] <= 0.1) ++kl;
    t_release = (kl < n ? r.t[kl] : r.t[0]) + p[igo];
  }
  int j = -1;
  for (int k = 0; k + 1 < n; ++k) {
    const double dt = r.t[k + 1] - r.t[k];
    const double tq = r.t[k] - tau;
    while (j + 1 <= k && r.t[j + 1] <= tq) ++j;
    double lp, lv, la, op;
    if (j < 0) { lp = r.av2p[0]; lv = r.av2v[0]; la = r.av2a[0]; op = tr->p[0]; }
    else if (j >= k) { lp = r.av2p[k]; lv = r.av2v[k]; la = r.av2a[k]; op = tr->p[k]; }
    else {
      const double w = (tq - r.t[j]) / (r.t[j + 1] - r.t[j]);
      auto L = [&](const std::vector<double>& y) { return y[j] + w * (y[j + 1] - y[j]); };
      lp = L(r.av2p); lv = L(r.av2v); la = L(r.av2a); op = L(tr->p);
    }
    la = std::clamp(la, kAMin, kAMax);
    Obs2 o{lp - op - kCarLen, tr->v[k], lv, la};
    if (ikp >= 0) {  // delay compensation: constant-acceleration prediction of the leader over tau
      double kp = p[ikp];
      double dl = lv * tau + 0.5 * la * tau * tau;
      // s_hat = (1-kp)*s(t-tau) + kp*(leader position extrapolated by tau - own position now)
      o.s = (1 - kp) * (lp - op - kCarLen) + kp * (lp + dl - tr->p[k] - kCarLen);
      o.vl = std::max(0.0, lv + kp * la * tau);
    }
    double a = Cmd(m, p, o);
    if (nz) a += nz->Step(dt, tr->v[k]);
    if (tr->v[k] <= 0 && r.t[k] < t_release) { a = 0; aact = 0; }
    if (!std::isfinite(a)) a = kAMin;
    if (ita >= 0) aact += (a - aact) * std::min(1.0, dt / p[ita]);
    else aact = a;
    if (ij >= 0 && k > 0) aact = std::clamp(aact, tr->a[k - 1] - p[ij] * dt, tr->a[k - 1] + p[ij] * dt);
    double ac = std::clamp(aact, kAMin, kAMax);
    if (ac != aact) tr->clipped++;
    double vn = tr->v[k] + ac * dt;
    if (vn < 0) { vn = 0; ac = -tr->v[k] / dt; }
    aact = ac;
    tr->a[k] = ac; tr->v[k + 1] = vn; tr->p[k + 1] = tr->p[k] + vn * dt;
  }
  tr->a[n - 1] = tr->a[n - 2];
}

// ------------------------------------------------------------------ fitting
// Full vector: model params (np) then per-driver slots [3 drivers x K per-driver names].
struct Prob {
  const Mdl* m;
  std::vector<const Run*> runs;
  std::vector<int> slot;          // per run: driver slot or -1 (use the shared values)
  std::vector<int> dix;           // model indices overridden per driver
  std::vector<double> full;       // current full vector
  std::vector<int> free;          // indices into full
  double gw = 1, vw = 1;
  bool loggap = false;
  std::vector<Traj> tr;
  std::vector<double> rw;          // per-run sample weight (empty: 1)
  double ridge = 0;                // lambda: ridge on (x - ref) / (hi - lo) over `free`
  std::vector<double> ref, scale;  // per free index
};

static void ParamsFor(const Prob& pb, const std::vector<double>& full, int slot, std::vector<double>* p) {
  const int np = (int)pb.m->pn.size();
  p->assign(full.begin(), full.begin() + np);
  if (slot >= 0)
    for (size_t q = 0; q < pb.dix.size(); ++q) (*p)[pb.dix[q]] = full[np + slot * pb.dix.size() + q];
}

static double Loss(const std::vector<double>& full, Prob* pb) {
  double sv = 0, sg = 0, pen = 0;
  double n = 0;
  pb->tr.resize(pb->runs.size());
  std::vector<double> p;
  for (size_t i = 0; i < pb->runs.size(); ++i) {
    const Run& r = *pb->runs[i];
    const double w = pb->rw.empty() ? 1.0 : pb->rw[i];
    if (w <= 0) continue;
    ParamsFor(*pb, full, pb->slot[i], &p);
    Traj& t = pb->tr[i];
    Roll(*pb->m, p.data(), r, &t);
    double a = 0, b = 0, c = 0;
    for (int k = 0; k < r.n(); ++k) {
      double ev = t.v[k] - r.hvv[k];
      double gs = r.av2p[k] - t.p[k], gh = r.av2p[k] - r.hvp[k];
      a += ev * ev;
      if (pb->loggap) { double e = std::log(std::max(gs, 1.0) / gh) * 20.0; b += e * e; }  // ~ metres at 20 m
      else b += (gs - gh) * (gs - gh);
      if (gs < 6.0) c += (6.0 - gs) * (6.0 - gs);
    }
    sv += w * a; sg += w * b; pen += w * c;
    n += w * r.n();
  }
  double rp = 0;
  for (size_t q = 0; q < pb->ref.size(); ++q) {
    double d = (full[pb->free[q]] - pb->ref[q]) / pb->scale[q];
    rp += d * d;
  }
  return pb->vw * sv / n / (1.8 * 1.8) + pb->gw * sg / n / (11.5 * 11.5) + 10.0 * pen / n + pb->ridge * rp;
}

static double Obj(const std::vector<double>& x, std::vector<double>&, void* d) {
  Prob* pb = (Prob*)d;
  std::vector<double> full = pb->full;
  for (size_t i = 0; i < pb->free.size(); ++i) full[pb->free[i]] = x[i];
  return Loss(full, pb);
}

static std::vector<double> Optimize1(Prob& pb, const std::vector<double>& lo, const std::vector<double>& hi,
                                     bool global, double* fout, unsigned seed);
// Multi-start: NSTART (env, default 1) CRS2 runs with seeds 42, 43, ... each polished; best loss kept.
static std::vector<double> Optimize(Prob& pb, const std::vector<double>& lo, const std::vector<double>& hi,
                                    bool global = true, double* fout = nullptr) {
  int ns = getenv("NSTART") ? atoi(getenv("NSTART")) : 1;
  if (!global) ns = 1;
  std::vector<double> best;
  double bf = 1e300;
  for (int s = 0; s < ns; ++s) {
    double f;
    std::vector<double> x = Optimize1(pb, lo, hi, global, &f, g_seed + s);
    if (f < bf) { bf = f; best = x; }
  }
  if (fout) *fout = bf;
  return best;
}
static std::vector<double> Optimize1(Prob& pb, const std::vector<double>& lo, const std::vector<double>& hi,
                                     bool global, double* fout, unsigned seed) {
  const int d = (int)pb.free.size();
  std::vector<double> x(d);
  for (int i = 0; i < d; ++i) x[i] = std::clamp(pb.full[pb.free[i]], lo[i], hi[i]);
  double f = 0;
  nlopt::srand(seed);
  if (global) {
    nlopt::opt g(nlopt::GN_CRS2_LM, d);
    g.set_lower_bounds(lo); g.set_upper_bounds(hi);
    g.set_min_objective(Obj, &pb);
    g.set_maxeval(g_maxeval * std::max(1, d / 6));
    g.set_ftol_rel(1e-9);
    g.set_population(std::max(10 * (d + 1), 60));
    try { g.optimize(x, f); } catch (const std::exception&) {}
  }
  {
    nlopt::opt l(nlopt::LN_BOBYQA, d);
    l.set_lower_bounds(lo); l.set_upper_bounds(hi);
    l.set_min_objective(Obj, &pb);
    l.set_maxeval(3000); l.set_xtol_rel(1e-7);
    try { l.optimize(x, f); } catch (const std::exception&) {}
  }
  std::vector<double> full = pb.full;
  for (int i = 0; i < d; ++i) full[pb.free[i]] = x[i];
  if (fout) *fout = f;
  return full;
}

static void SetLoss(Prob& pb) {
  if (getenv("GAPW")) pb.gw = atof(getenv("GAPW"));
  if (getenv("VW")) pb.vw = atof(getenv("VW"));
  if (getenv("LOGGAP")) pb.loggap = atoi(getenv("LOGGAP")) != 0;
}

// Pooled fit: all model params free, no driver slots.
static std::vector<double> FitPooled(const Mdl& m, const std::vector<const Run*>& runs, double* f = nullptr) {
  Prob pb{&m, runs, std::vector<int>(runs.size(), -1), {}, m.x0, {}};
  SetLoss(pb);
  const int nn = m.rbf ? m.rbf0 : (int)m.pn.size();
  for (int i = 0; i < nn; ++i) pb.free.push_back(i);
  std::vector<double> lo(m.lo.begin(), m.lo.begin() + nn), hi(m.hi.begin(), m.hi.begin() + nn);
  std::vector<double> x = Optimize(pb, lo, hi, true, f);
  if (!m.rbf) return x;
  // stage 2: the correction's weights alone, local from 0, ridge RBFL * sum w^2, on the rollout loss
  Prob p2{&m, runs, std::vector<int>(runs.size(), -1), {}, x, {}};
  SetLoss(p2);
  p2.ridge = getenv("RBFL") ? atof(getenv("RBFL")) : 0.01;
  std::vector<double> l2, h2;
  for (int i = m.rbf0; i < (int)m.pn.size(); ++i) {
    p2.free.push_back(i); l2.push_back(m.lo[i]); h2.push_back(m.hi[i]); p2.ref.push_back(0); p2.scale.push_back(1);
  }
  return Optimize(p2, l2, h2, false, f);
}

// Per-driver refit ("ts"-style): only `names` free, on the driver's runs, others fixed.
// env PGAPW: gap weight of this stage; PRIDGE: lambda of the ridge towards pooled;
// PMIX: sample weight of the other drivers' training runs (`others`).
static double EnvD(const char* k, double d) { return getenv(k) ? atof(getenv(k)) : d; }
static std::vector<double> FitDriverRefit(const Mdl& m, const std::vector<const Run*>& runs,
                                          const std::vector<double>& pooled, const std::vector<int>& dix,
                                          const std::vector<const Run*>& others = {}) {
  std::vector<const Run*> all = runs;
  std::vector<double> rw(runs.size(), 1.0);
  const double mix = EnvD("PMIX", 0);
  if (mix > 0) for (auto r : others) { all.push_back(r); rw.push_back(mix); }
  Prob pb{&m, all, std::vector<int>(all.size(), -1), {}, pooled, dix};
  SetLoss(pb);
  pb.rw = rw;
  if (getenv("PGAPW")) pb.gw = atof(getenv("PGAPW"));
  pb.ridge = EnvD("PRIDGE", 0);
  std::vector<double> lo, hi;
  for (int i : dix) { lo.push_back(m.lo[i]); hi.push_back(m.hi[i]); pb.ref.push_back(pooled[i]); pb.scale.push_back(m.hi[i] - m.lo[i]); }
  return Optimize(pb, lo, hi, true);
}
static std::vector<const Run*> OthersOf(const std::vector<const Run*>& train, const std::string& d) {
  std::vector<const Run*> v;
  for (auto r : train) if (r->driver != d) v.push_back(r);
  return v;
}

// Joint fit: shared params + per-driver slots for the drivers present in `runs`.
// Returns the full vector (np + 3*K); absent drivers' slots hold the pooled values.
static std::vector<double> FitJoint(const Mdl& m, const std::vector<const Run*>& runs, const std::vector<double>& pooled,
                                    const std::vector<int>& dix, double* f = nullptr) {
  const int np = (int)m.pn.size(), K = (int)dix.size();
  Prob pb{&m, runs, {}, dix, pooled, {}};
  SetLoss(pb);
  std::set<int> present;
  for (auto r : runs) { pb.slot.push_back(DriverSlot(r->driver)); present.insert(DriverSlot(r->driver)); }
  pb.full.resize(np + 3 * K);
  for (int s = 0; s < 3; ++s)
    for (int q = 0; q < K; ++q) pb.full[np + s * K + q] = pooled[dix[q]];
  std::vector<double> lo, hi;
  std::set<int> dset(dix.begin(), dix.end());
  for (int i = 0; i < np; ++i)
    if (!dset.count(i) || present.size() < 1) { pb.free.push_back(i); lo.push_back(m.lo[i]); hi.push_back(m.hi[i]); }
  for (int s : present)
    for (int q = 0; q < K; ++q) {
      pb.free.push_back(np + s * K + q); lo.push_back(m.lo[dix[q]]); hi.push_back(m.hi[dix[q]]);
    }
  return Optimize(pb, lo, hi, getenv("JOINTLOCAL") == nullptr, f);
}

static std::vector<int> ParseDix(const Mdl& m, const std::string& names) {
  std::vector<int> v;
  std::stringstream ss(names);
  std::string t;
  while (std::getline(ss, t, ',')) if (m.I(t) >= 0) v.push_back(m.I(t));
  return v;
}

static std::vector<const Run*> Except(int skip, const std::string& driver = "") {
  std::vector<const Run*> v;
  for (int i = 0; i < (int)g_runs.size(); ++i)
    if (i != skip && (driver.empty() || g_runs[i].driver == driver)) v.push_back(&g_runs[i]);
  return v;
}

static Score ScoreRun(const Mdl& m, const std::vector<double>& p, const Run& r) {
  Traj t; Roll(m, p.data(), r, &t); Score s; s.Add(r, t); return s;
}

static void PrintP(const Mdl& m, const std::vector<double>& p, const char* lab) {
  std::printf("%s:", lab);
  for (size_t i = 0; i < m.pn.size(); ++i) std::printf(" %s=%.4g", m.pn[i].c_str(), p[i]);
  std::printf("\n");
}

// dmode: "ts" (refit T,s0 on the driver's other runs), "ref:NAMES", "joint" (= joint:T,s0), "joint:NAMES"
static void Loo(const Mdl& m, const std::string& dmode) {
  auto t0 = std::chrono::steady_clock::now();
  bool joint = dmode.rfind("joint", 0) == 0;
  std::string names = "T,s0";
  auto c = dmode.find(':');
  if (c != std::string::npos) names = dmode.substr(c + 1);
  std::vector<int> dix = ParseDix(m, names);
  const int np = (int)m.pn.size(), K = (int)dix.size();
  Score pool, pdrv, pmulti;
  std::printf("### %s, leave-one-run-out, driver mode %s (loss GAPW=%s LOGGAP=%s VW=%s)\n\n", m.name.c_str(),
              dmode.c_str(), getenv("GAPW") ? getenv("GAPW") : "1", getenv("LOGGAP") ? getenv("LOGGAP") : "0",
              getenv("VW") ? getenv("VW") : "1");
  std::printf("| held-out run | profile | speed RMSE [m/s] | gap RMSE [m] | min gap [m] | false coll. | max abs a [m/s²] |\n|---|---|---:|---:|---:|---:|---:|\n");
  for (int i = 0; i < (int)g_runs.size(); ++i) {
    const Run& r = g_runs[i];
    auto train = Except(i);
    std::vector<double> pp = FitPooled(m, train);
    Score sp = ScoreRun(m, pp, r);
    pool.Add(sp);
    std::printf("| %s | pooled | %.3f | %.2f | %.2f | %d | %.2f |\n", r.name.c_str(), sp.rv(), sp.rg(), sp.min_gap,
                sp.false_coll, sp.max_abs_a);
    std::vector<double> pd = pp;
    std::string tag = "driver " + r.driver;
    bool has_other = !Except(i, r.driver).empty();
    if (!has_other) tag += " (pooled fallback)";
    else if (joint) {
      std::vector<double> full = FitJoint(m, train, pp, dix);
      pd.assign(full.begin(), full.begin() + np);
      int s = DriverSlot(r.driver);
      for (int q = 0; q < K; ++q) pd[dix[q]] = full[np + s * K + q];
    } else pd = FitDriverRefit(m, Except(i, r.driver), pp, dix, OthersOf(train, r.driver));
    Score sd = ScoreRun(m, pd, r);
    pdrv.Add(sd);
    if (has_other) pmulti.Add(sd);
    std::printf("| %s | %s | %.3f | %.2f | %.2f | %d | %.2f |\n", r.name.c_str(), tag.c_str(), sd.rv(), sd.rg(),
                sd.min_gap, sd.false_coll, sd.max_abs_a);
    char b[64];
    std::snprintf(b, sizeof b, "fold %d pooled", i); PrintP(m, pp, b);
    std::snprintf(b, sizeof b, "fold %d driver", i); PrintP(m, pd, b);
    std::fflush(stdout);
  }
  std::printf("| **pooled over held-out** | pooled | **%.3f** | **%.2f** | %.2f | %d | %.2f |\n", pool.rv(), pool.rg(),
              pool.min_gap, pool.false_coll, pool.max_abs_a);
  std::printf("| **pooled over held-out** | per driver | **%.3f** | **%.2f** | %.2f | %d | %.2f |\n", pdrv.rv(),
              pdrv.rg(), pdrv.min_gap, pdrv.false_coll, pdrv.max_abs_a);
  std::printf("| **held-out, drivers with other runs** | per driver | **%.3f** | **%.2f** | %.2f | %d | %.2f |\n", pmulti.rv(),
              pmulti.rg(), pmulti.min_gap, pmulti.false_coll, pmulti.max_abs_a);
  std::printf("SUMMARY2 PGAPW=%s PRIDGE=%s PMIX=%s | driver %.3f %.2f | multi %.3f %.2f %.2f %d\n", getenv("PGAPW") ? getenv("PGAPW") : "-",
              getenv("PRIDGE") ? getenv("PRIDGE") : "0", getenv("PMIX") ? getenv("PMIX") : "0", pdrv.rv(), pdrv.rg(),
              pmulti.rv(), pmulti.rg(), pmulti.min_gap, pmulti.false_coll);
  std::printf("SUMMARY %s %s GAPW=%s LOGGAP=%s | pooled %.3f %.2f %.2f %d %.2f | driver %.3f %.2f %.2f %d %.2f | %.0f s\n\n",
              m.name.c_str(), dmode.c_str(), getenv("GAPW") ? getenv("GAPW") : "1",
              getenv("LOGGAP") ? getenv("LOGGAP") : "0", pool.rv(), pool.rg(), pool.min_gap, pool.false_coll,
              pool.max_abs_a, pdrv.rv(), pdrv.rg(), pdrv.min_gap, pdrv.false_coll, pdrv.max_abs_a,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

static void All(const Mdl& m, const std::string& dmode) {
  bool joint = dmode.rfind("joint", 0) == 0;
  std::string names = "T,s0";
  auto c = dmode.find(':');
  if (c != std::string::npos) names = dmode.substr(c + 1);
  std::vector<int> dix = ParseDix(m, names);
  const int np = (int)m.pn.size(), K = (int)dix.size();
  double f;
  std::vector<double> pp = FitPooled(m, Except(-1), &f);
  std::printf("### %s fitted on all six runs (pooled loss %.5f), driver mode %s\n\n", m.name.c_str(), f, dmode.c_str());
  PrintP(m, pp, "pooled");
  std::vector<double> full;
  if (joint) full = FitJoint(m, Except(-1), pp, dix);
  for (std::string d : {"RZ", "YN", "ZH"}) {
    std::vector<double> pd;
    if (joint) {
      pd.assign(full.begin(), full.begin() + np);
      for (int q = 0; q < K; ++q) pd[dix[q]] = full[np + DriverSlot(d) * K + q];
    } else pd = FitDriverRefit(m, Except(-1, d), pp, dix, OthersOf(Except(-1), d));
    PrintP(m, pd, ("driver " + d).c_str());
    for (const Run& r : g_runs)
      if (r.driver == d) {
        Score a = ScoreRun(m, pp, r), b = ScoreRun(m, pd, r);
        std::printf("  in-sample %s: pooled %.3f m/s %.2f m (min gap %.2f, max|a| %.2f); driver %.3f m/s %.2f m (min gap %.2f, max|a| %.2f)\n",
                    r.name.c_str(), a.rv(), a.rg(), a.min_gap, a.max_abs_a, b.rv(), b.rg(), b.min_gap, b.max_abs_a);
      }
  }
  std::printf("\n");
}

// ------------------------------------------------------------------ stochastic
struct Ens { long n = 0, in = 0, steps = 0, clip = 0, mem = 0, memc = 0; double hw = 0, maxa = 0;
  double cov() const { return n ? (double)in / n : 0; } };

static void Ensemble(const Mdl& m, const std::vector<double>& p, const Run& r, double th, double sg, double vref,
                     int seeds, unsigned bs, Ens* st) {
  const int n = r.n();
  std::vector<double> m1(n, 0), m2(n, 0);
  Traj t;
  Noise nz; nz.theta = th; nz.sigma = sg; nz.vref = vref;
  for (int e = 0; e < seeds; ++e) {
    nz.rng.seed(bs * 1000003ull + e);
    Roll(m, p.data(), r, &t, &nz);
    bool coll = false;
    for (int k = 0; k < n; ++k) {
      m1[k] += t.v[k]; m2[k] += t.v[k] * t.v[k];
      st->maxa = std::max(st->maxa, std::abs(t.a[k]));
      if (r.av2p[k] - t.p[k] < kCollideGap) coll = true;
    }
    st->steps += n - 1; st->clip += t.clipped; st->mem++; st->memc += coll;
  }
  for (int k = 0; k < n; ++k) {
    double mu = m1[k] / seeds, sd = std::sqrt(std::max(0.0, m2[k] / seeds - mu * mu));
    st->n++; st->hw += 2 * sd;
    if (std::abs(r.hvv[k] - mu) <= 2 * sd) st->in++;
  }
}

static Ens EnsRuns(const Mdl& m, const std::vector<double>& p, const std::vector<const Run*>& runs, double th,
                   double sg, double vref, int seeds) {
  Ens st;
  for (size_t i = 0; i < runs.size(); ++i) Ensemble(m, p, *runs[i], th, sg, vref, seeds, 7 + i, &st);
  return st;
}

static void Calib(const Mdl& m, const std::vector<double>& p, const std::vector<const Run*>& runs, double vref,
                  double* tho, double* sgo, bool verbose) {
  double best = 1e9;
  for (double th : {1.0, 2.0, 4.0, 8.0}) {
    double lo = 0, hi = 3;
    for (int it = 0; it < 11; ++it) {
      double mid = 0.5 * (lo + hi);
      if (EnsRuns(m, p, runs, th, mid, vref, 60).cov() < 0.94) lo = mid; else hi = mid;
    }
    Ens st = EnsRuns(m, p, runs, th, hi, vref, 100);
    double w = st.hw / st.n;
    if (verbose) std::printf("  theta=%.1f s: sigma=%.3f -> train cov %.3f, half-width %.2f m/s, clip %.2f %%\n", th, hi,
                             st.cov(), w, 100.0 * st.clip / st.steps);
    if (w < best) { best = w; *tho = th; *sgo = hi; }
  }
}

static void Stoch(const Mdl& m, double vref) {
  std::printf("### stochastic %s (OU on the commanded acceleration, vref=%.1f), leave-one-run-out, 100 seeds\n\n",
              m.name.c_str(), vref);
  std::printf("| held-out run | theta [s] | sigma [m/s²] | ±2σ coverage | clipped steps | max abs a [m/s²] | members with gap < 5 m |\n|---|---:|---:|---:|---:|---:|---:|\n");
  Ens tot;
  for (int i = 0; i < (int)g_runs.size(); ++i) {
    auto train = Except(i);
    std::vector<double> pp = FitPooled(m, train);
    double th = 4, sg = 1;
    Calib(m, pp, train, vref, &th, &sg, false);
    Ens st;
    Ensemble(m, pp, g_runs[i], th, sg, vref, 100, 1234 + i, &st);
    std::printf("| %s | %.1f | %.3f | %.3f | %.3f %% | %.2f | %ld / %ld |\n", g_runs[i].name.c_str(), th, sg, st.cov(),
                100.0 * st.clip / st.steps, st.maxa, st.memc, st.mem);
    std::fflush(stdout);
    tot.n += st.n; tot.in += st.in; tot.steps += st.steps; tot.clip += st.clip; tot.mem += st.mem; tot.memc += st.memc;
    tot.maxa = std::max(tot.maxa, st.maxa);
  }
  std::printf("| **pooled** | | | **%.3f** | %.3f %% | %.2f | %ld / %ld |\n\n", tot.cov(), 100.0 * tot.clip / tot.steps,
              tot.maxa, tot.memc, tot.mem);
  std::vector<double> pp = FitPooled(m, Except(-1));
  double th, sg;
  std::printf("Calibration on all six runs:\n");
  Calib(m, pp, Except(-1), vref, &th, &sg, true);
  std::printf("chosen: theta=%.1f s sigma=%.3f m/s^2\n", th, sg);
}

// Nested leave-one-run-out for the ridge lambda of the per-driver refit (names T,s0,a).
static void Nested(const Mdl& m, const std::string& names) {
  std::vector<int> dix = ParseDix(m, names);
  const std::vector<double> grid = {0, 0.1, 0.3, 1, 2, 4, 8};
  Score pdrv, pmulti;
  std::vector<double> inner_all(grid.size(), 0.0);  // the plain LOO choice over all six (for shipping)
  std::printf("### nested LOO for PRIDGE, names %s\n\n| held-out run | chosen lambda | inner gap RMSE per lambda | speed | gap | min gap | false coll |\n|---|---:|---|---:|---:|---:|---:|\n", names.c_str());
  for (int i = 0; i < (int)g_runs.size(); ++i) {
    const Run& r = g_runs[i];
    auto train = Except(i);
    std::vector<double> pp = FitPooled(m, train);
    if (Except(i, r.driver).empty()) {
      Score sd = ScoreRun(m, pp, r); pdrv.Add(sd);
      std::printf("| %s | (pooled fallback) | | %.3f | %.2f | %.2f | %d |\n", r.name.c_str(), sd.rv(), sd.rg(), sd.min_gap, sd.false_coll);
      continue;
    }
    // inner folds
    std::vector<Score> inner(grid.size());
    for (auto rj : train) {
      std::vector<const Run*> tr2, same;
      for (auto q : train) if (q != rj) { tr2.push_back(q); if (q->driver == rj->driver) same.push_back(q); }
      if (same.empty()) continue;
      std::vector<double> pp2 = FitPooled(m, tr2);
      for (size_t g = 0; g < grid.size(); ++g) {
        setenv("PRIDGE", std::to_string(grid[g]).c_str(), 1);
        std::vector<double> pd2 = FitDriverRefit(m, same, pp2, dix, OthersOf(tr2, rj->driver));
        inner[g].Add(ScoreRun(m, pd2, *rj));
      }
    }
    size_t best = 0;
    std::string list;
    for (size_t g = 0; g < grid.size(); ++g) {
      char b[40]; std::snprintf(b, sizeof b, "%s%g:%.2f", g ? ", " : "", grid[g], inner[g].rg()); list += b;
      if (inner[g].rg() < inner[best].rg()) best = g;
    }
    setenv("PRIDGE", std::to_string(grid[best]).c_str(), 1);
    std::vector<double> pd = FitDriverRefit(m, Except(i, r.driver), pp, dix, OthersOf(train, r.driver));
    Score sd = ScoreRun(m, pd, r); pdrv.Add(sd); pmulti.Add(sd);
    std::printf("| %s | %g | %s | %.3f | %.2f | %.2f | %d |\n", r.name.c_str(), grid[best], list.c_str(), sd.rv(), sd.rg(), sd.min_gap, sd.false_coll);
    std::fflush(stdout);
  }
  std::printf("| **all runs** | | | **%.3f** | **%.2f** | %.2f | %d |\n", pdrv.rv(), pdrv.rg(), pdrv.min_gap, pdrv.false_coll);
  std::printf("| **drivers with other runs** | | | **%.3f** | **%.2f** | %.2f | %d |\n", pmulti.rv(), pmulti.rg(), pmulti.min_gap, pmulti.false_coll);
}

int main(int argc, char** argv) {
  for (auto f : kFiles) g_runs.push_back(LoadRun(std::string(getenv("HITL_DIR") ? getenv("HITL_DIR") : "data/hitl") + "/" + f + ".csv"));
  std::string cmd = argc > 1 ? argv[1] : "loo";
  Mdl m = MakeModel(argc > 2 ? argv[2] : "idm");
  if (getenv("MAXEVAL")) g_maxeval = atoi(getenv("MAXEVAL"));
  if (cmd == "loo") Loo(m, argc > 3 ? argv[3] : "ts");
  else if (cmd == "all") All(m, argc > 3 ? argv[3] : "ts");
  else if (cmd == "nested") Nested(m, argc > 3 ? argv[3] : "T,s0,a");
  else if (cmd == "stoch") Stoch(m, argc > 3 ? atof(argv[3]) : 0.0);
  return 0;
}
