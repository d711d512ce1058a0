#include "controllers/mpc/terminal_set.h"

#include <algorithm>
#include <cmath>

namespace mixsim {

int StoppingPieceIndex(double v, double b, double T) {
  return static_cast<int>(std::floor(std::max(0.0, v) / (b * T)));
}

StoppingPiece StoppingPieceOf(int m, double b, double T) {
  return {T * (m + 1), -T * T * b * m * (m + 1) / 2.0};
}

double StoppingDistanceM(double v, double b, double T) {
  const StoppingPiece p = StoppingPieceOf(StoppingPieceIndex(v, b, T), b, T);
  return std::max(0.0, p.slope_s * std::max(0.0, v) + p.intercept_m);
}

bool CanStopBehind(double p_l, double v_l, double p_f, double v_f, double delta, double b, double T, double tol) {
  return p_l + StoppingDistanceM(v_l, b, T) - p_f - StoppingDistanceM(v_f, b, T) >= delta - tol;
}

}  // namespace mixsim
