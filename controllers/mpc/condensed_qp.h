// The condensed form of a QP whose first `num_free` variables z are free and whose
// first num_vars - num_free rows are equalities that define the remaining
// variables y one by one (a lower-triangular system, as PlatoonQp builds it):
//   y = S z + y0,   S = -E_y^-1 E_z (fixed),   y0 = E_y^-1 e (per step).
// Varying entries (qp.h) sit in inequality rows and z columns, so they pass through:
// condensed value = full value + a fixed offset.
// Substituting gives a QP in z alone: H_c = T'HT with T = [I; S], the inequality
// rows A T, and the bounds of y as rows S z in [l - y0, u - y0]. The matrices are
// computed once; Update() only does sparse matrix-vector work.
#pragma once

#include <Eigen/Dense>

#include "controllers/mpc/qp.h"

namespace mixsim {

class CondensedQp {
 public:
  CondensedQp(const QpStructure& full, int num_free);

  const QpStructure& structure() const { return s_; }
  void Update(const QpData& full, QpData* condensed);

 private:
  int nz_ = 0, ny_ = 0, num_ineq_ = 0;
  SparseMatrix ey_;       // E_y, lower triangular
  SparseMatrix hy_;       // columns of H for y (all rows)
  SparseMatrix t_;        // [I; S]
  SparseMatrix ineq_y_;   // inequality rows, y columns
  std::vector<int> bounded_y_;  // y indices whose bounds become rows
  // Per varying entry: the condensed value minus the full one (the entry's row also
  // reaches its column through the condensed-out states, a fixed contribution).
  std::vector<double> varying_offset_;
  Eigen::VectorXd y0_, w_;
  QpStructure s_;
};

}  // namespace mixsim
