// A convex QP in the form the solver takes:
//   min 0.5 x'Hx + g'x   s.t.  c_lower <= A x <= c_upper,  x_lower <= x <= x_upper.
// The matrices are fixed for a controller's life (QpStructure); only vectors change
// from one control step to the next (QpData). That split is what lets Ipopt be told
// the problem is a QP and lets a condensed form be precomputed once. The one
// exception is a declared set of inequality-row entries whose values a step may set
// (QpStructure::varying): the HV's sensitivity to the last AV's accelerations when the
// MPC predicts the human with a driver model (platoon_qp.h). Their pattern is fixed.
#pragma once

#include <limits>
#include <vector>

#include <Eigen/SparseCore>

namespace mixsim {

inline constexpr double kQpInf = std::numeric_limits<double>::infinity();

using SparseMatrix = Eigen::SparseMatrix<double>;  // column-major

// An entry of the constraint matrix whose value QpData::varying_values sets per step.
// It lies in an inequality row and a free (never condensed-out) column, and is stored
// in `jacobian` with the placeholder value `base` (nonzero, so no product drops it).
struct VaryingEntry {
  int row = 0;
  int col = 0;
  double base = 0.0;
};

struct QpStructure {
  int num_vars = 0;
  int num_cons = 0;
  SparseMatrix hessian;   // H, symmetric, both triangles stored
  SparseMatrix jacobian;  // A, num_cons x num_vars
  // 1 where a variable has a finite bound at every step (its values are in QpData).
  std::vector<char> var_bounded;
  // For warm starts: the index of the same quantity one prediction step later,
  // or the index itself for the last step and for quantities without a time index.
  std::vector<int> var_next;
  std::vector<int> con_next;
  std::vector<VaryingEntry> varying;
};

struct QpData {
  std::vector<double> gradient;
  std::vector<double> x_lower, x_upper;
  std::vector<double> c_lower, c_upper;
  std::vector<double> varying_values;  // one per QpStructure::varying entry
};

// A primal-dual point (Ipopt's x, z_L, z_U, lambda).
struct QpIterate {
  std::vector<double> x, z_lower, z_upper, lambda;
  bool empty() const { return x.empty(); }
};

// The objective at x plus `violation_weight` times the total violation of the rows
// and bounds: a cheap score to choose between start points.
double QpMerit(const QpStructure& s, const QpData& d, const std::vector<double>& x, double violation_weight);

// Moves an iterate one prediction step forward for a warm start; the last step
// keeps its value.
void ShiftIterate(const QpStructure& s, QpIterate* it);

}  // namespace mixsim
