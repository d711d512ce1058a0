#include "controllers/mpc/ipopt_qp_solver.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>

#include <time.h>

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>
#include <coin/IpUtils.hpp>

// Ipopt 3.11.9 times every task it runs (each evaluation, each linear solve, each
// iteration, the convergence test) with CpuTime() and SysTime(), each one
// getrusage() system call, and has no option to turn that off (3.14's
// timing_statistics does not exist yet). On the paper's MPC that is about 150
// getrusage() calls per control step, 2.3 us each on this VM: a third to a half
// of a step (docs/performance.md).
// Ipopt calls both through its PLT, so these definitions take their place in any
// process that links this library, the plugins included: a plugin's own exported
// symbols come before its dependencies' in the lookup scope of its dlopen group.
// They feed only Ipopt's timing statistics (never printed or read here) and its
// max_cpu_time test (left at the default 1e6 s): CPU time becomes the monotonic
// wall clock (a vDSO read, no system call), system time zero. Nothing Ipopt
// computes depends on them. Where another copy of Ipopt's functions wins the lookup
// (an executable that itself links Ipopt and defines nothing), Ipopt simply keeps
// its own: slower, the same results. The IpoptClock test (tests/controllers/
// gp_mpc_test.cc) checks that both plugins export them.
namespace Ipopt {
__attribute__((visibility("default"))) Number CpuTime() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<Number>(ts.tv_sec) + 1e-9 * static_cast<Number>(ts.tv_nsec);
}
__attribute__((visibility("default"))) Number SysTime() { return 0.0; }
}  // namespace Ipopt

namespace mixsim {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// Ipopt reads |bound| >= 1e19 as "no bound" (nlp_{lower,upper}_bound_inf).
constexpr double kIpoptInf = 2e19;

double ToIpopt(double b) { return std::isinf(b) ? std::copysign(kIpoptInf, b) : b; }

struct Triplets {
  std::vector<Index> row, col;
  std::vector<Number> val;
};

// Lower triangle of H (Ipopt wants one triangle) or all of A.
Triplets ToTriplets(const SparseMatrix& m, bool lower_only) {
  Triplets t;
  for (int c = 0; c < m.outerSize(); ++c) {
    for (SparseMatrix::InnerIterator it(m, c); it; ++it) {
      if (lower_only && it.row() < it.col()) continue;
      t.row.push_back(static_cast<Index>(it.row()));
      t.col.push_back(static_cast<Index>(it.col()));
      t.val.push_back(it.value());
    }
  }
  return t;
}

class QpTnlp final : public Ipopt::TNLP {
 public:
  explicit QpTnlp(const QpStructure& s)
      : s_(s), h_(ToTriplets(s.hessian, true)), a_(ToTriplets(s.jacobian, false)), a_val_(a_.val) {
    for (const VaryingEntry& e : s.varying) {
      size_t k = 0;
      while (k < a_.val.size() && !(a_.row[k] == e.row && a_.col[k] == e.col)) ++k;
      if (k == a_.val.size()) throw std::logic_error("QpTnlp: a varying entry is not in the jacobian");
      varying_at_.push_back(k);
    }
  }

  void Prepare(const QpData* data, const QpIterate* start, QpResult* result) {
    data_ = data;
    start_ = start;
    result_ = result;
    if (data == nullptr) return;
    for (size_t k = 0; k < varying_at_.size() && k < data->varying_values.size(); ++k) {
      a_val_[varying_at_[k]] = data->varying_values[k];
    }
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = s_.num_vars;
    m = s_.num_cons;
    nnz_jac_g = static_cast<Index>(a_.val.size());
    nnz_h_lag = static_cast<Index>(h_.val.size());
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index j = 0; j < n; ++j) {
      x_l[j] = ToIpopt(data_->x_lower[j]);
      x_u[j] = ToIpopt(data_->x_upper[j]);
    }
    for (Index r = 0; r < m; ++r) {
      g_l[r] = ToIpopt(data_->c_lower[r]);
      g_u[r] = ToIpopt(data_->c_upper[r]);
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L,
                          Number* z_U, Index m, bool init_lambda, Number* lambda) override {
    const bool have_x = start_ && static_cast<Index>(start_->x.size()) == n;
    if (init_x) {
      for (Index j = 0; j < n; ++j) {
        // Ipopt pushes the point inside the bounds itself; clamping keeps a cold
        // start from beginning far outside them.
        const double x0 = have_x ? start_->x[j] : 0.0;
        x[j] = std::clamp(x0, data_->x_lower[j], data_->x_upper[j]);
      }
    }
    if (init_z) {
      if (!start_ || static_cast<Index>(start_->z_lower.size()) != n) return false;
      std::copy(start_->z_lower.begin(), start_->z_lower.end(), z_L);
      std::copy(start_->z_upper.begin(), start_->z_upper.end(), z_U);
    }
    if (init_lambda) {
      if (!start_ || static_cast<Index>(start_->lambda.size()) != m) return false;
      std::copy(start_->lambda.begin(), start_->lambda.end(), lambda);
    }
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& obj_value) override {
    HessianTimes(x);
    double f = 0.0;
    for (Index j = 0; j < n; ++j) f += (0.5 * hx_[j] + data_->gradient[j]) * x[j];
    obj_value = f;
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    HessianTimes(x);
    for (Index j = 0; j < n; ++j) grad_f[j] = hx_[j] + data_->gradient[j];
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    std::fill(g, g + m, 0.0);
    for (size_t k = 0; k < a_val_.size(); ++k) g[a_.row[k]] += a_val_[k] * x[a_.col[k]];
    return true;
  }

  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    if (values == nullptr) {
      std::copy(a_.row.begin(), a_.row.end(), iRow);
      std::copy(a_.col.begin(), a_.col.end(), jCol);
    } else {
      std::copy(a_val_.begin(), a_val_.end(), values);
    }
    return true;
  }

  // Linear constraints: the Lagrangian's Hessian is obj_factor * H, whatever lambda is.
  bool eval_h(Index, const Number*, bool, Number obj_factor, Index, const Number*, bool,
              Index, Index* iRow, Index* jCol, Number* values) override {
    if (values == nullptr) {
      std::copy(h_.row.begin(), h_.row.end(), iRow);
      std::copy(h_.col.begin(), h_.col.end(), jCol);
    } else {
      for (size_t k = 0; k < h_.val.size(); ++k) values[k] = obj_factor * h_.val[k];
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number*, const Number* lambda,
                         Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    QpIterate& it = result_->iterate;
    it.x.assign(x, x + n);
    it.z_lower.assign(z_L, z_L + n);
    it.z_upper.assign(z_U, z_U + n);
    it.lambda.assign(lambda, lambda + m);
  }

 private:
  void HessianTimes(const Number* x) {
    hx_.assign(s_.num_vars, 0.0);
    for (size_t k = 0; k < h_.val.size(); ++k) {
      const Index r = h_.row[k], c = h_.col[k];
      hx_[r] += h_.val[k] * x[c];
      if (r != c) hx_[c] += h_.val[k] * x[r];
    }
  }

  const QpStructure& s_;
  const Triplets h_;
  const Triplets a_;
  std::vector<double> a_val_;        // a_'s values with this solve's varying entries
  std::vector<size_t> varying_at_;   // where each QpStructure::varying entry sits in a_
  std::vector<double> hx_;
  const QpData* data_ = nullptr;
  const QpIterate* start_ = nullptr;
  QpResult* result_ = nullptr;
};

SolveStatus ToSolveStatus(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return SolveStatus::kOptimal;
    case Ipopt::Solved_To_Acceptable_Level: return SolveStatus::kAcceptable;
    case Ipopt::Infeasible_Problem_Detected: return SolveStatus::kInfeasible;
    case Ipopt::Maximum_Iterations_Exceeded: return SolveStatus::kMaxIterations;
    default: return SolveStatus::kFailed;
  }
}

const char* IpoptStatusName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    default: return "Ipopt error";
  }
}

}  // namespace

struct IpoptQpSolver::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<QpTnlp> tnlp;
  QpSolverOptions options;
  bool initialized = false;
  bool solved_once = false;
};

IpoptQpSolver::IpoptQpSolver(const QpStructure& structure, const QpSolverOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  // No console journal: a controller never writes to stdout.
  impl_->app = new Ipopt::IpoptApplication(/*create_console_out=*/false);
  impl_->tnlp = new QpTnlp(structure);
  Ipopt::OptionsList& o = *impl_->app->Options();
  o.SetStringValue("sb", "yes");
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("linear_solver", "mumps");
  o.SetNumericValue("tol", options.tol);
  o.SetIntegerValue("max_iter", options.max_iter);
  // A QP: Ipopt evaluates H and A once per solve and skips its nonlinear safeguards.
  o.SetStringValue("hessian_constant", "yes");
  o.SetStringValue("jac_c_constant", "yes");
  // Inequality rows with per-step values (qp.h, VaryingEntry) are constant within a
  // solve but not across solves; Ipopt is not told they are constant then.
  o.SetStringValue("jac_d_constant", structure.varying.empty() ? "yes" : "no");
  o.SetStringValue("mehrotra_algorithm", "no");  // crashes in 3.11.9's restoration phase
  // MUMPS 5.5 costs ~70 us per call whatever the size (it recomputes its memory
  // needs on every call), so the solve count is the price: skip the one
  // refinement solve per iteration Ipopt makes by default; it still refines when
  // the residual asks for it.
  o.SetIntegerValue("min_refinement_steps", 0);
  // Ipopt relaxes every bound by this factor times max(1, |bound|). A gap at step 2
  // moves by T^2 = 0.01 m per m/s^2, so the default 1e-8 on a 10 m bound already
  // shifts the accelerations by 1e-5: keep the relaxation well below tol.
  o.SetNumericValue("bound_relax_factor", 1e-10);
  // Ipopt stops once a row is violated by at most 1e-4 (its default): a plan keeping the
  // AV-AV gap at Delta could then take a realised gap 1e-5 below it, and at a standstill
  // that cannot be undone. The rows are held to 1e-8.
  o.SetNumericValue("constr_viol_tol", 1e-8);
  // QAMD ordering: ~20 % faster than MUMPS' automatic choice at N = 50, N_a = 10,
  // no different at N = 6 (mpc_bench).
  o.SetIntegerValue("mumps_pivot_order", 6);
  // Skip reading ./ipopt.opt: a stray file in the working directory must not change results.
  impl_->initialized = impl_->app->Initialize("") == Ipopt::Solve_Succeeded;
}

IpoptQpSolver::~IpoptQpSolver() = default;

void IpoptQpSolver::Solve(const QpData& data, const QpIterate* start, QpResult* result) {
  result->status = SolveStatus::kFailed;
  result->iterations = 0;
  result->message.clear();
  if (!impl_->initialized) {
    result->message = "ipopt initialisation failed";
    return;
  }
  const bool warm = start && !start->z_lower.empty();
  try {
    Ipopt::OptionsList& o = *impl_->app->Options();
    o.SetStringValue("warm_start_init_point", warm ? "yes" : "no");
    if (warm) {
      o.SetNumericValue("mu_init", impl_->options.warm_mu_init);
      o.SetNumericValue("warm_start_bound_push", impl_->options.warm_bound_push);
      o.SetNumericValue("warm_start_mult_bound_push", impl_->options.warm_bound_push);
      o.SetNumericValue("warm_start_slack_bound_push", impl_->options.warm_bound_push);
    } else {
      o.SetNumericValue("mu_init", 0.1);
    }
    impl_->tnlp->Prepare(&data, start, result);
    // The structure never changes, so after the first solve Ipopt keeps its
    // algorithm objects and MUMPS instance: creating and ending a MUMPS instance
    // cost about as much as the few iterations of a warm-started solve.
    const Ipopt::ApplicationReturnStatus s = impl_->solved_once
                                                 ? impl_->app->ReOptimizeTNLP(impl_->tnlp)
                                                 : impl_->app->OptimizeTNLP(impl_->tnlp);
    impl_->solved_once = true;
    result->status = ToSolveStatus(s);
    if (result->status != SolveStatus::kOptimal) result->message = IpoptStatusName(s);
    if (Ipopt::IsValid(impl_->app->Statistics())) {
      result->iterations = impl_->app->Statistics()->IterationCount();
    }
  } catch (const std::exception& e) {
    result->status = SolveStatus::kFailed;
    result->message = std::string("ipopt exception: ") + e.what();
  } catch (...) {
    result->status = SolveStatus::kFailed;
    result->message = "ipopt exception";
  }
  impl_->tnlp->Prepare(nullptr, nullptr, nullptr);
}

}  // namespace mixsim
