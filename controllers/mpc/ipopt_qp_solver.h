// Solves a QpStructure/QpData with Ipopt through its C++ TNLP interface, exact
// derivatives, and the problem declared a QP. One IpoptApplication lives as long
// as the solver, so options and the journalist are set up once per controller.
#pragma once

#include <memory>
#include <string>

#include "controllers/api/controller.h"
#include "controllers/mpc/qp.h"

namespace mixsim {

struct QpSolverOptions {
  double tol = 1e-6;
  int max_iter = 100;
  // Barrier parameter when starting from a previous solution: its multipliers are
  // already complementary to ~tol, and a larger mu only walks away from them first.
  // Measured on the emergency-braking loop (mpc_bench): 1e-8 needs 1.5 iterations
  // per step at N = 6, 1e-6 2.4, 1e-4 4.3.
  double warm_mu_init = 1e-8;
  double warm_bound_push = 1e-6;
};

struct QpResult {
  SolveStatus status = SolveStatus::kFailed;
  int iterations = 0;
  QpIterate iterate;    // Ipopt's final point (meaningful only on success)
  std::string message;  // Ipopt's status name when not optimal
};

class IpoptQpSolver {
 public:
  // Keeps a reference to `structure`, which must outlive the solver.
  IpoptQpSolver(const QpStructure& structure, const QpSolverOptions& options);
  ~IpoptQpSolver();
  IpoptQpSolver(const IpoptQpSolver&) = delete;
  IpoptQpSolver& operator=(const IpoptQpSolver&) = delete;

  // `start` may be null (cold start), primal only (x), or a full primal-dual
  // point (warm start). Never throws; trouble is a status in `result`.
  void Solve(const QpData& data, const QpIterate* start, QpResult* result);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mixsim
