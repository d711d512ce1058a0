// The lead AV's reference speed v_ref(t): piecewise-constant steps, a CSV profile,
// or the WLTP class 3 cycle compressed in time.
#pragma once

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

 private:
  Kind kind_ = Kind::kSteps;
  double initial_mps_ = 0.0;
  std::vector<double> t_s_;
  std::vector<double> v_mps_;
  std::vector<double> slope_;  // PCHIP derivatives at the knots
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
