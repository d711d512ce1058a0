// The lead AV's reference speed v_ref(t): piecewise-constant steps, a CSV profile,
// or the WLTP class 3 cycle compressed in time; and the leader's hard speed ceiling
// shaped from it by the braking limit.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace mixsim {

class ReferenceProfile {
 public:
  enum class Kind { kSteps, kLinear, kPchip };

  ReferenceProfile() = default;

  // v(t) = initial for t < steps[0].first; then the value of the last step whose
  // time is <= t. Steps must be sorted by time (checked by the world loader).
  static ReferenceProfile Steps(double initial_mps,
                                std::vector<std::pair<double, double>> steps_s_mps);
  // Linear interpolation between samples (t_s strictly increasing), held
  // constant before the first and after the last sample.
  static ReferenceProfile Linear(std::vector<double> t_s, std::vector<double> v_mps);
  // Monotone piecewise-cubic Hermite interpolation (PCHIP, Fritsch-Carlson), as
  // MATLAB's pchip: never overshoots the data, so no negative speeds between two
  // zero samples. Held constant outside the samples.
  static ReferenceProfile Pchip(std::vector<double> t_s, std::vector<double> v_mps);

  double At(double t_s) const;
  Kind kind() const { return kind_; }
  // v(t) is constant for every t >= this time (the last step or sample; -inf when
  // the profile is constant everywhere).
  double ConstantFromS() const;

 private:
  Kind kind_ = Kind::kSteps;
  double initial_mps_ = 0.0;
  std::vector<double> t_s_;
  std::vector<double> v_mps_;
  std::vector<double> slope_;  // PCHIP derivatives at the knots
};

// The leader's hard speed ceiling on the control grid t_k = k dt (reference.limit:
// ceiling; docs/worlds.md). A ceiling that jumps down cannot be obeyed, so it is
// shaped by the braking limit b = -a_min_mps2 > 0:
//   c_k = min over j >= k of ( v_ref(t_j) + b (t_j - t_k) ),
// by the backward pass c_k = min(v_ref(t_k), c_{k+1} + b dt). Then c_{k+1} >= c_k - b dt,
// so a leader with v_k <= c_k that brakes at a_min keeps v_{k+1} <= c_{k+1}: once below
// the ceiling it can always stay below. Exact on the grid for any profile; past the
// profile's last change both v_ref and c are constant, so every step k >= 0 has its
// value (any preview P, any run length) without knowing P when the world is loaded.
class SpeedCeiling {
 public:
  SpeedCeiling() = default;  // none: empty()

  // Throws std::invalid_argument unless dt_s > 0 and brake_mps2 >= 0 (both finite).
  static SpeedCeiling Shape(const ReferenceProfile& v_ref, double dt_s, double brake_mps2);

  bool empty() const { return c_mps_.empty(); }
  // c_k at step k >= 0 (time k dt); throws std::out_of_range for k < 0 or when empty().
  double AtStep(std::int64_t k) const;
  // The smallest c_k over all k >= 0, and the first step where it is reached.
  double MinMps() const { return min_mps_; }
  std::int64_t MinStep() const { return min_step_; }

 private:
  std::vector<double> c_mps_;  // steps 0 .. K, t_K past the profile's last change
  double tail_mps_ = 0.0;      // c_k = v_ref(t_k) = this constant for every k > K
  double min_mps_ = 0.0;
  std::int64_t min_step_ = 0;
};

// Reads a CSV profile with a header line naming a time column and a speed column.
// Accepted headers: "t_s" and one of "v_mps" (m/s) or "speed_kmh" (km/h, converted).
// Times must be strictly increasing. Errors are ConfigError with file:line:col.
struct ProfileSamples {
  std::vector<double> t_s;
  std::vector<double> v_mps;
};
ProfileSamples ReadProfileCsv(const std::string& path);

// The WLTP class 3 cycle (data/wltp_class3.csv, t_s and speed_kmh at 1 s), compressed
// by `time_scale` (10 turns the 1800 s cycle into 180 s) and interpolated with PCHIP,
// as Sec. VI-C of the paper does.
ReferenceProfile LoadWltpProfile(const std::string& path, double time_scale);

}  // namespace mixsim
