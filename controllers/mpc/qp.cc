#include "controllers/mpc/qp.h"

#include <algorithm>

#include <Eigen/Dense>

namespace mixsim {
namespace {

void Shift(const std::vector<int>& next, std::vector<double>* v) {
  if (v->size() != next.size()) return;
  const std::vector<double> old = *v;
  for (size_t j = 0; j < next.size(); ++j) (*v)[j] = old[next[j]];
}

}  // namespace

double QpMerit(const QpStructure& s, const QpData& d, const std::vector<double>& x, double violation_weight) {
  const Eigen::Map<const Eigen::VectorXd> xv(x.data(), s.num_vars);
  const Eigen::VectorXd hx = s.hessian * xv;
  Eigen::VectorXd ax = s.jacobian * xv;
  for (size_t k = 0; k < s.varying.size() && k < d.varying_values.size(); ++k) {
    const VaryingEntry& e = s.varying[k];
    ax[e.row] += (d.varying_values[k] - e.base) * x[e.col];
  }
  double f = 0.0, viol = 0.0;
  for (int j = 0; j < s.num_vars; ++j) {
    f += (0.5 * hx[j] + d.gradient[j]) * x[j];
    viol += std::max(0.0, d.x_lower[j] - x[j]) + std::max(0.0, x[j] - d.x_upper[j]);
  }
  for (int r = 0; r < s.num_cons; ++r) {
    viol += std::max(0.0, d.c_lower[r] - ax[r]) + std::max(0.0, ax[r] - d.c_upper[r]);
  }
  return f + violation_weight * viol;
}

void ShiftIterate(const QpStructure& s, QpIterate* it) {
  Shift(s.var_next, &it->x);
  Shift(s.var_next, &it->z_lower);
  Shift(s.var_next, &it->z_upper);
  Shift(s.con_next, &it->lambda);
}

}  // namespace mixsim
