#include "controllers/mpc/condensed_qp.h"

#include <cmath>
#include <stdexcept>

namespace mixsim {
namespace {

using RowMajor = Eigen::SparseMatrix<double, Eigen::RowMajor>;

SparseMatrix Block(const RowMajor& m, int row, int col, int rows, int cols) {
  return SparseMatrix(m.block(row, col, rows, cols));
}

}  // namespace

CondensedQp::CondensedQp(const QpStructure& full, int num_free)
    : nz_(num_free), ny_(full.num_vars - num_free), num_ineq_(full.num_cons - ny_) {
  if (ny_ < 0 || num_ineq_ < 0) throw std::logic_error("CondensedQp: more states than rows");
  const RowMajor a(full.jacobian);
  ey_ = Block(a, 0, nz_, ny_, ny_);
  const SparseMatrix ez = Block(a, 0, 0, ny_, nz_);
  // S is dense-ish only within each vehicle's lower-triangular time blocks; a dense
  // solve once, then sparseView, keeps exactly the entries that are not zero.
  const Eigen::MatrixXd s_dense =
      -(ey_.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd(ez)));
  const SparseMatrix s = s_dense.sparseView();

  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < nz_; ++j) t.emplace_back(j, j, 1.0);
  for (int c = 0; c < s.outerSize(); ++c) {
    for (SparseMatrix::InnerIterator it(s, c); it; ++it) t.emplace_back(nz_ + it.row(), c, it.value());
  }
  t_.resize(full.num_vars, nz_);
  t_.setFromTriplets(t.begin(), t.end());

  hy_ = Block(RowMajor(full.hessian), 0, nz_, full.num_vars, ny_);
  const SparseMatrix ineq = Block(a, ny_, 0, num_ineq_, full.num_vars);
  ineq_y_ = Block(a, ny_, nz_, num_ineq_, ny_);

  for (int j = 0; j < ny_; ++j) {
    if (full.var_bounded[nz_ + j]) bounded_y_.push_back(j);
  }
  const int nb = static_cast<int>(bounded_y_.size());

  s_.num_vars = nz_;
  s_.num_cons = num_ineq_ + nb;
  const SparseMatrix hc = SparseMatrix(t_.transpose()) * full.hessian * t_;
  s_.hessian = hc;
  const SparseMatrix ineq_c = ineq * t_;
  RowMajor sb(nb, nz_);
  {
    const RowMajor s_rows(s);
    std::vector<Eigen::Triplet<double>> tb;
    for (int k = 0; k < nb; ++k) {
      for (RowMajor::InnerIterator it(s_rows, bounded_y_[k]); it; ++it) tb.emplace_back(k, it.col(), it.value());
    }
    sb.setFromTriplets(tb.begin(), tb.end());
  }
  std::vector<Eigen::Triplet<double>> tj;
  for (int c = 0; c < ineq_c.outerSize(); ++c) {
    for (SparseMatrix::InnerIterator it(ineq_c, c); it; ++it) tj.emplace_back(it.row(), c, it.value());
  }
  for (int k = 0; k < nb; ++k) {
    for (RowMajor::InnerIterator it(sb, k); it; ++it) tj.emplace_back(num_ineq_ + k, it.col(), it.value());
  }
  s_.jacobian.resize(s_.num_cons, nz_);
  s_.jacobian.setFromTriplets(tj.begin(), tj.end());

  s_.var_bounded.assign(full.var_bounded.begin(), full.var_bounded.begin() + nz_);
  s_.var_next.assign(full.var_next.begin(), full.var_next.begin() + nz_);
  std::vector<int> row_of_y(ny_, -1);
  for (int k = 0; k < nb; ++k) row_of_y[bounded_y_[k]] = num_ineq_ + k;
  s_.con_next.resize(s_.num_cons);
  for (int r = 0; r < num_ineq_; ++r) s_.con_next[r] = full.con_next[ny_ + r] - ny_;
  for (int k = 0; k < nb; ++k) {
    const int next = row_of_y[full.var_next[nz_ + bounded_y_[k]] - nz_];
    s_.con_next[num_ineq_ + k] = next >= 0 ? next : num_ineq_ + k;
  }
  const RowMajor jc(s_.jacobian);
  for (const VaryingEntry& e : full.varying) {
    if (e.row < ny_ || e.col >= nz_) throw std::logic_error("CondensedQp: a varying entry outside the inequality rows or free columns");
    const double condensed = jc.coeff(e.row - ny_, e.col);
    s_.varying.push_back(VaryingEntry{e.row - ny_, e.col, condensed});
    varying_offset_.push_back(condensed - e.base);
  }
  y0_.resize(ny_);
  w_.resize(full.num_vars);
}

void CondensedQp::Update(const QpData& full, QpData* c) {
  using Map = Eigen::Map<const Eigen::VectorXd>;
  const int nb = static_cast<int>(bounded_y_.size());
  y0_ = Map(full.c_lower.data(), ny_);
  ey_.triangularView<Eigen::Lower>().solveInPlace(y0_);
  w_ = hy_ * y0_ + Map(full.gradient.data(), full.gradient.size());
  c->gradient.resize(nz_);
  Eigen::Map<Eigen::VectorXd>(c->gradient.data(), nz_) = t_.transpose() * w_;
  c->x_lower.assign(full.x_lower.begin(), full.x_lower.begin() + nz_);
  c->x_upper.assign(full.x_upper.begin(), full.x_upper.begin() + nz_);
  c->c_lower.resize(s_.num_cons);
  c->c_upper.resize(s_.num_cons);
  const Eigen::VectorXd shift = ineq_y_ * y0_;
  for (int r = 0; r < num_ineq_; ++r) {
    // inf - finite stays inf, which is what an absent bound must remain.
    c->c_lower[r] = full.c_lower[ny_ + r] - shift[r];
    c->c_upper[r] = full.c_upper[ny_ + r] - shift[r];
  }
  for (int k = 0; k < nb; ++k) {
    const int j = bounded_y_[k];
    c->c_lower[num_ineq_ + k] = full.x_lower[nz_ + j] - y0_[j];
    c->c_upper[num_ineq_ + k] = full.x_upper[nz_ + j] - y0_[j];
  }
  c->varying_values.resize(varying_offset_.size());
  for (size_t k = 0; k < varying_offset_.size() && k < full.varying_values.size(); ++k) {
    c->varying_values[k] = full.varying_values[k] + varying_offset_[k];
  }
}

}  // namespace mixsim
