// mpc_bench: closed-loop solve times of the nominal MPC on the emergency-braking
// scenario of Sec. VI-B: v_ref 35 -> 20 m/s at 40 s -> 10 at 80 s -> 2 at 100 s ->
// 0 at 120 s, 130 s at T = 0.1 s, everyone at rest, the leader at 0 m, AVs every
// 12 m, the HV 12 m behind the last AV. AVs move by (9), the HV by the ARX driver
// of (2) and (10b).
//
//   mpc_bench [--cases=paper|grid|all] [--case=N,NA] [--formulation=auto|full|condensed|both]
//             [--cold] [--trace] [--param key=value]...
//
// One markdown table row per case: wall time of Controller::Step (steady_clock;
// mean and max CPU ms are the steps' thread CPU time),
// Ipopt iterations, unsuccessful solves, fallbacks, steps whose plan needed the
// (17g) slack, and the smallest gaps, so that the times are known to come from a
// controller that works. --trace prints one line per step on stderr.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/allocator.h"
#include "controllers/api/controller.h"
#include "controllers/mpc/mpc_config.h"
#include "controllers/mpc/nominal.h"
#include "models/arx/arx_driver.h"

namespace {

using namespace mixsim;
using KeyValues = std::vector<std::pair<std::string, std::string>>;

double Reference(double t_s) {
  if (t_s < 40.0) return 35.0;
  if (t_s < 80.0) return 20.0;
  if (t_s < 100.0) return 10.0;
  if (t_s < 120.0) return 2.0;
  return 0.0;
}

struct Case {
  int horizon = 6;
  int num_avs = 2;
  std::string formulation = "auto";
};

// CPU time of this thread: unlike wall time it does not count the steps the host
// preempts us, which is what makes single wall-time maxima jump between runs here.
double ThreadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

struct Result {
  double mean_ms = 0, std_ms = 0, p99_ms = 0, max_ms = 0, mean_cpu_ms = 0, max_cpu_ms = 0, iters_mean = 0;
  int failures = 0, fallbacks = 0, slack_steps = 0;
  double min_av_gap_m = INFINITY, min_hv_gap_m = INFINITY, max_slack_m = 0;
};

Params MakeParams(const Case& c, const KeyValues& extra) {
  Params p;
  auto add = [&p](const std::string& k, const std::string& v) {
    ParamEntry e;
    e.key = k;
    e.values = {v};
    p.entries.push_back(e);
  };
  add("horizon_steps", std::to_string(c.horizon));
  add("formulation", c.formulation);
  for (const auto& [k, v] : extra) add(k, v);
  return p;
}

Result Run(const Case& c, const KeyValues& extra, bool trace) {
  ControllerContext ctx;
  ctx.num_avs = c.num_avs;
  ctx.dt_s = 0.1;
  ctx.delta_m = 10.0;
  const std::unique_ptr<Controller> ctrl = CreateNominalMpc(ctx, MakeParams(c, extra));
  const int na = c.num_avs, preview = ctrl->PreviewSteps();
  const double T = ctx.dt_s;

  std::vector<double> p(na), v(na, 0.0), a(na, 0.0);
  for (int n = 0; n < na; ++n) p[n] = -12.0 * n;
  double hp = p[na - 1] - 12.0, hv = 0.0;
  const ArxDriver driver(ArxCoefficients::Paper());
  DriverState driver_state;
  DriverInput driver_in;  // at rest; the ARX reads only the last AV's speed
  driver.Reset(driver_in, &driver_state);
  History4 hv_hist{}, last_hist{};  // v_k .. v_{k-3}, at rest before t = 0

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

    const double c0 = ThreadCpuMs();
    const auto t0 = std::chrono::steady_clock::now();
    ctrl->Step(obs, &cmd, &diag);
    const auto t1 = std::chrono::steady_clock::now();
    const double cpu_ms = ThreadCpuMs() - c0;
    r.mean_cpu_ms += cpu_ms / steps;
    r.max_cpu_ms = std::max(r.max_cpu_ms, cpu_ms);
    times_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    iters += diag.iterations;
    if (!IsSuccess(diag.status)) ++r.failures;
    if (diag.fallback_used) ++r.fallbacks;
    if (diag.slack_max_m > 1e-6) ++r.slack_steps;
    r.max_slack_m = std::max(r.max_slack_m, diag.slack_max_m);
    if (trace) {
      std::fprintf(stderr, "t=%.1f ms=%.3f st=%s it=%d slack=%.3f a=", t, times_ms.back(), ToString(diag.status),
                   diag.iterations, diag.slack_max_m);
      for (double x : cmd.av_a_mps2) std::fprintf(stderr, "%.3f ", x);
      std::fprintf(stderr, "v=");
      for (double x : v) std::fprintf(stderr, "%.2f ", x);
      std::fprintf(stderr, "hv=%.2f gaps=", hv);
      for (int n = 1; n < na; ++n) std::fprintf(stderr, "%.2f ", p[n - 1] - p[n]);
      std::fprintf(stderr, "hgap=%.2f %s\n", p[na - 1] - hp, diag.message.c_str());
    }

    // Plant: (9) for the AVs; (2) and (10b) for the HV.
    driver_in.front_v_mps = v[na - 1];
    const double hv_next = driver.Step(driver_in, &driver_state).v_end_mps;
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
  double sum = 0, sq = 0;
  for (double x : times_ms) sum += x;
  r.mean_ms = sum / steps;
  for (double x : times_ms) sq += (x - r.mean_ms) * (x - r.mean_ms);
  r.std_ms = std::sqrt(sq / steps);
  std::sort(times_ms.begin(), times_ms.end());
  r.p99_ms = times_ms[static_cast<size_t>(std::ceil(0.99 * steps)) - 1];
  r.max_ms = times_ms.back();
  r.iters_mean = iters / steps;
  return r;
}

const char* Resolved(const Case& c) {
  MpcConfig cfg;
  cfg.horizon_steps = c.horizon;
  if (c.formulation == "full") cfg.formulation = QpFormulation::kFull;
  if (c.formulation == "condensed") cfg.formulation = QpFormulation::kCondensed;
  return ToString(cfg.ResolvedFormulation());
}

int Usage() {
  std::fprintf(stderr,
               "usage: mpc_bench [--cases=paper|grid|all] [--case=N,NA] "
               "[--formulation=auto|full|condensed|both] [--cold] [--trace] [--param key=value]...\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  mixsim::TuneAllocatorForRepeatedSolves();  // as the CLI runs a controller
  std::string formulation = "auto", cases = "all";
  bool trace = false;
  KeyValues extra;
  std::vector<std::pair<int, int>> sizes;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--formulation=", 0) == 0) {
      formulation = arg.substr(14);
    } else if (arg.rfind("--cases=", 0) == 0) {
      cases = arg.substr(8);
    } else if (arg.rfind("--case=", 0) == 0) {
      const std::string nn = arg.substr(7);
      const size_t comma = nn.find(',');
      if (comma == std::string::npos) return Usage();
      sizes.emplace_back(std::atoi(nn.c_str()), std::atoi(nn.c_str() + comma + 1));
      cases = "";
    } else if (arg == "--cold") {
      extra.emplace_back("warm_start", "false");
    } else if (arg == "--trace") {
      trace = true;
    } else if (arg == "--param" && i + 1 < argc) {
      const std::string kv = argv[++i];
      const size_t eq = kv.find('=');
      if (eq == std::string::npos) return Usage();
      extra.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    } else {
      return Usage();
    }
  }
  if (cases == "paper") sizes.emplace_back(6, 2);  // "all": the grid holds it
  if (cases == "grid" || cases == "all") {
    for (int n : {6, 20, 50}) {
      for (int na : {2, 5, 10}) sizes.emplace_back(n, na);
    }
  }
  if (sizes.empty()) return Usage();
  std::vector<std::string> forms = {formulation};
  if (formulation == "both") forms = {"full", "condensed"};

  std::printf("| N | N_a | QP | mean ms | std ms | p99 ms | max ms | mean CPU ms | max CPU ms | iters | failures | fallbacks "
              "| slack steps | max slack m | min AV gap m | min HV gap m |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& [n, na] : sizes) {
    for (const std::string& f : forms) {
      const Case c{n, na, f};
      try {
        const Result r = Run(c, extra, trace);
        std::printf("| %d | %d | %s | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.1f | %d | %d | %d | %.2f | %.2f | %.2f |\n",
                    n, na, Resolved(c), r.mean_ms, r.std_ms, r.p99_ms, r.max_ms, r.mean_cpu_ms, r.max_cpu_ms, r.iters_mean, r.failures,
                    r.fallbacks, r.slack_steps, r.max_slack_m, na > 1 ? r.min_av_gap_m : NAN, r.min_hv_gap_m);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "mpc_bench: %s\n", e.what());
        return 1;
      }
      std::fflush(stdout);
    }
  }
  return 0;
}
