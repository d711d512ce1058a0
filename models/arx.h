// The first-principles human-driver model: the ARX difference equation of eq. (2),
//   v^H_k = -sum_i c_i v^H_{k-i} + sum_i b_i v^{N_a}_{k-i},   i = 1..4,
// with the coefficients identified in Sec. IV-A of the paper. Shared by the arx and
// arx_gp driver types, the data protocol (hitl_data.h) and the MPC's prediction.
#pragma once

#include <array>

namespace mixsim {

// Newest first: h[0] is step k-1, h[3] is step k-4.
using History4 = std::array<double, 4>;

struct ArxCoefficients {
  std::array<double, 4> c{};  // output (HV speed) coefficients c_1..c_4
  std::array<double, 4> b{};  // input (last-AV speed) coefficients b_1..b_4

  // Sec. IV-A: c = (-3.0227, 3.3543, -1.6329, 0.3014), b = (0.0063, -0.0303, 0.0495, -0.0254).
  static ArxCoefficients Paper();

  // Steady-state gain sum(b) / (1 + sum(c)).
  double DcGain() const;
};

// (2): one step of the ARX. y_hist = v^H_{k-1..k-4}, u_hist = v^{N_a}_{k-1..k-4}.
double ArxPredict(const ArxCoefficients& arx, const History4& y_hist, const History4& u_hist);

// Shifts `value` into the newest slot of a history.
inline void PushHistory(History4* h, double value) {
  (*h)[3] = (*h)[2];
  (*h)[2] = (*h)[1];
  (*h)[1] = (*h)[0];
  (*h)[0] = value;
}

}  // namespace mixsim
