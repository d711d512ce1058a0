#include "controllers/mpc/qp.h"

namespace mixsim {
namespace {

void Shift(const std::vector<int>& next, std::vector<double>* v) {
  if (v->size() != next.size()) return;
  const std::vector<double> old = *v;
  for (size_t j = 0; j < next.size(); ++j) (*v)[j] = old[next[j]];
}

}  // namespace

void ShiftIterate(const QpStructure& s, QpIterate* it) {
  Shift(s.var_next, &it->x);
  Shift(s.var_next, &it->z_lower);
  Shift(s.var_next, &it->z_upper);
  Shift(s.con_next, &it->lambda);
}

}  // namespace mixsim
