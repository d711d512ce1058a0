// How large the followed human's unexplained acceleration is, learned from the same
// measurements as its value (online_residual.h). The prior's eta has the stationary std
// sigma of the population it was fitted to; a human drawn from elsewhere varies more or
// less, and part of what varies may be fast (within a control step) rather than eta's slow
// drift. Both sizes get a grid posterior: the scale s of eta (this human's sigma_eta =
// s sigma; log-normal prior, ln s ~ N(0, kLogScalePriorStd^2), kScales points spaced by
// 2^(1/8) over [1/8, 4]) and the std w of a white acceleration noise on top of the model's
// own (log-uniform over kWhites points spaced by 2^(1/2) over [0.01, 0.64] m/s^2). Each
// grid point is a Kalman filter over (p, v, eta) whose log likelihood accumulates the
// innovations of the gap and speed measurements (Magill's multiple-model estimator, one
// model per pair). The acceleration's known part (the model's and f's mean) and its own
// variance (f's epistemic and FITC variance, sigma_eps^2) come from the main filter, so the
// posterior is over the two noise sizes alone. O(kScales kWhites) per step, 3 x 3 each.
//
// A prediction needs the posterior second moments E[s^2] and E[w^2]: wide while little is
// watched, and settling on this human's.
#pragma once

#include <array>
#include <vector>

namespace mixsim {

class NoiseScalePosterior {
 public:
  static constexpr int kScales = 41;
  static constexpr int kWhites = 13;
  static constexpr double kLogScalePriorStd = 0.5;

  // sigma_mps2: the prior's stationary std of eta (> 0); rho = exp(-T / theta) in (0, 1].
  NoiseScalePosterior(double sigma_mps2, double rho);

  void Reset();
  // The first measurement starts every filter; later ones update and score them.
  void Measure(double p_m, double v_mps, double sigma_p_m, double sigma_v_mps);
  // One step of T: the known acceleration and its own variance, and whether the human stays
  // stopped (its speed is then 0 up to a_var, and eta is decoupled from it).
  void Advance(double T, double a_known_mps2, double a_var_m2ps4, bool stopped);

  // Posterior E[s^2] and E[w^2] (the prior's before any measurement).
  double scale_second_moment() const { return s2_; }
  double white_var_m2ps4() const { return w2_; }
  // Posterior means of ln s and of w.
  double log_scale_mean() const { return log_s_; }
  double white_std_mean_mps2() const { return w_mean_; }

 private:
  struct Filter {
    std::array<double, 3> z{};  // p, v, eta
    std::array<std::array<double, 3>, 3> P{};
    double eta_var = 0.0;    // s^2 sigma^2
    double white_var = 0.0;  // w^2
    double log_lik = 0.0;
  };
  static void Update(Filter* f, int row, double y, double var);
  void Summarise();

  double sigma_ = 1.0, rho_ = 1.0;
  bool started_ = false;
  std::vector<double> log_s_grid_, w_grid_, log_prior_, weight_;
  std::vector<Filter> f_;  // scale-major: f_[i * kWhites + j] has s_i and w_j
  double s2_ = 1.0, w2_ = 0.0, log_s_ = 0.0, w_mean_ = 0.0;
};

}  // namespace mixsim
