// The terminal safe set of the platoon MPC (terminal_set: braking; controllers/README.md,
// "Recursive feasibility"): a follower at the horizon's end must be able to stop behind
// the AV in front if both brake at the limit from there on. With the stopping distance D
// of the discrete dynamics (9) under full braking,
//   p_{n-1,N} + D(v_{n-1,N}) - p_{n,N} - D(v_{n,N}) >= Delta,
// and D is exact, piecewise linear and convex in the speed: braking one step keeps
// p + D(v) unchanged (D(v) = T v + D(v - b T)), which is what makes the set invariant.
#pragma once

namespace mixsim {

// D(v) = T sum_{i >= 0} max(0, v - i b T): the distance (9) covers from speed v >= 0 when
// every step brakes by b T > 0 until the speed is 0.
double StoppingDistanceM(double v_mps, double b_mps2, double dt_s);

// The piece m = floor(v / (b T)) of D that holds at v: D(v) = slope v + intercept on
// [m b T, (m + 1) b T], and every piece is below D elsewhere (D is their maximum).
struct StoppingPiece {
  double slope_s = 0.0;      // T (m + 1)
  double intercept_m = 0.0;  // -T^2 b m (m + 1) / 2
};
int StoppingPieceIndex(double v_mps, double b_mps2, double dt_s);
StoppingPiece StoppingPieceOf(int m, double b_mps2, double dt_s);

// Whether the follower at (p_f, v_f) can stop at least Delta behind the AV in front at
// (p_l, v_l) when both brake at b (within tol).
bool CanStopBehind(double p_l_m, double v_l_mps, double p_f_m, double v_f_mps, double delta_m, double b_mps2,
                   double dt_s, double tol_m);

}  // namespace mixsim
