// mpc_bench: closed-loop solve times of the nominal MPC on the emergency-braking
// scenario of Sec. VI-B (v_ref 35 -> 20 m/s at 40 s -> 10 at 80 s -> 2 at 100 s ->
// 0 at 120 s, 130 s at T = 0.1 s, all at rest, leader at 0 m, AVs every 12 m,
// the HV 12 m behind the last AV). AVs move by (9), the HV by the ARX driver of (2).
//
//   build/dev/bin/mpc_bench [--formulation=full|condensed|both] [--cases=paper|grid|all]
//                           [--cold] [--param key=value ...]
//
// Prints one markdown table row per case: solve wall time per step (steady_clock
// around Controller::Step), Ipopt iterations, unsuccessful solves, fallbacks, and
// the smallest gaps as a sanity check that the timings are of a working controller.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "controllers/api/controller.h"
#include "controllers/mpc/nominal.h"
#include "models/driver_model.h"

namespace {

using namespace mixsim;

bool g_trace = false;  // --trace: one line per step on stderr

double Reference(double t_s) {
  if (t_s < 40.0) return 35.0;
  if (t_s < 80.0) return 20.0;
  if (t_s < 100.0) return 10.0;
  if (t_s < 120.0) return 2.0;
  return 0.0;
}

struct Case {
  int horizon;
  int num_avs;
  std::string formulation;
};

struct Result {
  double mean_ms = 0, std_ms = 0, p99_ms = 0, max_ms = 0, iters_mean = 0;
  int failures = 0, fallbacks = 0, steps = 0;
  double min_av_gap_m = 1e9, min_hv_gap_m = 1e9, max_slack_m = 0;
};

Params MakeParams(const Case& c, bool cold, const std::vector<std::pair<std::string, std::string>>& extra) {
  Params p;
  auto add = [&p](const std::string& k, const std::string& v) {
    ParamEntry e;
    e.key = k;
    e.values = {v};
    p.entries.push_back(e);
  };
  add("horizon_steps", std::to_string(c.horizon));
  add("formulation", c.formulation);
  if (cold) add("warm_start", "false");
  for (const auto& [k, v] : extra) add(k, v);
  return p;
}

Result Run(const Case& c, bool cold, const std::vector<std::pair<std::string, std::string>>& extra) {
  ControllerContext ctx;
  ctx.num_avs = c.num_avs;
  ctx.dt_s = 0.1;
  ctx.delta_m = 10.0;
  const std::unique_ptr<Controller> ctrl = CreateNominalMpc(ctx, MakeParams(c, cold, extra));
  const int na = c.num_avs, preview = ctrl->PreviewSteps();
  const double T = ctx.dt_s;

  std::vector<double> p(na), v(na, 0.0), a(na, 0.0);
  for (int n = 0; n < na; ++n) p[n] = -12.0 * n;
  double hp = p[na - 1] - 12.0, hv = 0.0;
  ArxDriver driver(ArxCoefficients::Paper());
  driver.Reset(0.0, 0.0);
  History4 hv_hist{}, last_hist{};

  const int steps = static_cast<int>(std::lround(130.0 / T));
  std::vector<double> times_ms;
  times_ms.reserve(steps);
  Result r;
  double iters = 0;
  Observation obs;
  Command cmd;
  Diagnostics diag;
  for (int k = 0; k < steps; ++k) {
    const double t = k * T;
    obs.step = k;
    obs.t_s = t;
    obs.av_p_m = p;
    obs.av_v_mps = v;
    obs.av_a_mps2 = a;
    obs.hv_p_m = hp;
    obs.hv_v_mps = hv;
    obs.hv_v_hist_mps = hv_hist;
    obs.last_av_v_hist_mps = last_hist;
    obs.v_ref_mps.resize(preview);
    for (int i = 0; i < preview; ++i) obs.v_ref_mps[i] = Reference(t + (i + 1) * T);

    const auto t0 = std::chrono::steady_clock::now();
    ctrl->Step(obs, &cmd, &diag);
    const auto t1 = std::chrono::steady_clock::now();
    times_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    iters += diag.iterations;
    if (!IsSuccess(diag.status)) ++r.failures;
    if (diag.fallback_used) ++r.fallbacks;
    r.max_slack_m = std::max(r.max_slack_m, diag.slack_max_m);
    if (g_trace) {
      std::fprintf(stderr, "t=%.1f ms=%.3f st=%s it=%d slack=%.3f a=", t, times_ms.back(), ToString(diag.status),
                   diag.iterations, diag.slack_max_m);
      for (double x : cmd.av_a_mps2) std::fprintf(stderr, "%.3f ", x);
      std::fprintf(stderr, "v=");
      for (double x : v) std::fprintf(stderr, "%.2f ", x);
      std::fprintf(stderr, "hv=%.2f gaps=", hv);
      for (int n = 1; n < na; ++n) std::fprintf(stderr, "%.2f ", p[n - 1] - p[n]);
      std::fprintf(stderr, "hgap=%.2f %s\n", p[na - 1] - hp, diag.message.c_str());
    }

    // Plant: (9) for the AVs, (2) and (10b) for the HV.
    const double hv_next = driver.Step(v[na - 1]);
    hp += T * hv;
    hv = hv_next;
    for (int n = 0; n < na; ++n) {
      a[n] = cmd.av_a_mps2[n];
      p[n] += T * v[n];
      v[n] = std::max(0.0, v[n] + T * a[n]);
    }
    PushHistory(&hv_hist, hv);
    PushHistory(&last_hist, v[na - 1]);
    for (int n = 1; n < na; ++n) r.min_av_gap_m = std::min(r.min_av_gap_m, p[n - 1] - p[n]);
    r.min_hv_gap_m = std::min(r.min_hv_gap_m, p[na - 1] - hp);
  }
  r.steps = steps;
  double sum = 0, sq = 0;
  for (double x : times_ms) sum += x;
  r.mean_ms = sum / steps;
  for (double x : times_ms) sq += (x - r.mean_ms) * (x - r.mean_ms);
  r.std_ms = std::sqrt(sq / steps);
  std::vector<double> sorted = times_ms;
  std::sort(sorted.begin(), sorted.end());
  r.p99_ms = sorted[static_cast<size_t>(std::ceil(0.99 * steps)) - 1];
  r.max_ms = sorted.back();
  r.iters_mean = iters / steps;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  std::string formulation = "default", cases = "all";
  bool cold = false;
  std::pair<int, int> single{0, 0};
  std::vector<std::pair<std::string, std::string>> extra;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--formulation=", 0) == 0) formulation = arg.substr(14);
    else if (arg.rfind("--cases=", 0) == 0) cases = arg.substr(8);
    else if (arg.rfind("--case=", 0) == 0) {
      const std::string nn = arg.substr(7);
      single = {std::atoi(nn.c_str()), std::atoi(nn.substr(nn.find(',') + 1).c_str())};
      cases = "single";
    }
    else if (arg == "--cold") cold = true;
    else if (arg == "--trace") g_trace = true;
    else if (arg == "--param" && i + 1 < argc) {
      const std::string kv = argv[++i];
      const size_t eq = kv.find('=');
      if (eq == std::string::npos) {
        std::fprintf(stderr, "mpc_bench: --param expects key=value, got '%s'\n", kv.c_str());
        return 2;
      }
      extra.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    } else {
      std::fprintf(stderr,
                   "usage: mpc_bench [--formulation=full|condensed|both] [--cases=paper|grid|all] "
                   "[--cold] [--param key=value]...\n");
      return 2;
    }
  }
  std::vector<std::string> forms;
  if (formulation == "both") forms = {"full", "condensed"};
  else if (formulation == "default") forms = {""};
  else forms = {formulation};

  std::vector<std::pair<int, int>> sizes;
  if (cases == "single") sizes.push_back(single);
  if (cases == "paper" || cases == "all") sizes.emplace_back(6, 2);
  if (cases == "grid" || cases == "all") {
    for (int n : {6, 20, 50}) {
      for (int na : {2, 5, 10}) sizes.emplace_back(n, na);
    }
  }

  std::printf("| N | N_a | formulation | mean ms | std ms | p99 ms | max ms | iters mean | failures | fallbacks "
              "| min AV gap m | min HV gap m | max slack m |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& [n, na] : sizes) {
    for (const std::string& f : forms) {
      Case c{n, na, f};
      auto params = extra;
      if (f.empty()) c.formulation = "condensed";  // replaced below when default
      try {
        Result r = Run(c, cold, params);
        std::printf("| %d | %d | %s | %.3f | %.3f | %.3f | %.3f | %.1f | %d | %d | %.2f | %.2f | %.3f |\n", n, na,
                    c.formulation.c_str(), r.mean_ms, r.std_ms, r.p99_ms, r.max_ms, r.iters_mean, r.failures,
                    r.fallbacks, na > 1 ? r.min_av_gap_m : NAN, r.min_hv_gap_m, r.max_slack_m);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "mpc_bench: %s\n", e.what());
        return 1;
      }
      std::fflush(stdout);
    }
  }
  return 0;
}
