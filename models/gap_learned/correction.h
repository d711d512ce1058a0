// The learned part of driver type gap_learned: an additive correction of the IDM
// command, a Bayesian linear model on Gaussian RBF features of what the driver perceives
// (docs/hv_model.md):
//   phi(x) = [1, exp(-((s - c_i)^2 / (2 w_s^2) + (dv - c_j)^2 / (2 w_dv^2) + (v - c_l)^2 / (2 w_v^2)))]
// over the grid of centres, x = (gap s, relative speed dv = v - v_l, own speed v);
//   mean = phi^T w,  var = phi^T Sigma phi  (the posterior variance of the mean),
// with w and Sigma the ridge posterior of FitCorrection. The GP-MPC calls Predict, so it
// is allocation-free and O(d^2) for d = 1 + |c_s| |c_dv| |c_v| features (19 as trained).
#pragma once

#include <vector>

#include "models/idm/idm_driver.h"

namespace mixsim {

struct CorrectionFeatures {
  double gap_m = 0.0;          // bumper to bumper, as the driver perceives it
  double rel_speed_mps = 0.0;  // own speed minus the perceived leader speed
  double v_mps = 0.0;          // own speed
};

struct CorrectionPrediction {
  double mean_mps2 = 0.0;
  double var_mps4 = 0.0;  // of the mean (epistemic); the label noise is Correction::noise_var_mps4
};

// The RBF grid: centres per input and one width per input.
struct CorrectionBasis {
  std::vector<double> gap_centres_m = {8.0, 20.0, 35.0};
  double gap_width_m = 8.0;
  std::vector<double> rel_speed_centres_mps = {-3.0, 0.0, 3.0};
  double rel_speed_width_mps = 2.5;
  std::vector<double> speed_centres_mps = {8.0, 20.0};
  double speed_width_mps = 7.0;

  int FeatureCount() const;  // 1 (the constant) + the grid
};

inline constexpr int kMaxCorrectionFeatures = 64;

class Correction final : public AccelerationCorrection {
 public:
  Correction() = default;  // zero: no features, mean and variance 0
  // Zero on `basis`: zero weights and covariance (what a model file holds when no
  // correction helped).
  static Correction Zero(const CorrectionBasis& basis);
  // weights: FeatureCount() values; covariance: FeatureCount()^2, row-major, symmetric.
  Correction(CorrectionBasis basis, std::vector<double> weights_mps2, std::vector<double> covariance_mps4,
             double noise_var_mps4);

  CorrectionPrediction Predict(const CorrectionFeatures& x) const;
  double Mean(const CorrectionFeatures& x) const;
  double MeanMps2(double gap_m, double v_mps, double lead_v_mps) const override;
  // phi(x) into `phi` (FeatureCount() values).
  void Features(const CorrectionFeatures& x, double* phi) const;

  bool IsZero() const { return weights_.empty(); }  // no features (not: zero weights)
  const CorrectionBasis& basis() const { return basis_; }
  const std::vector<double>& weights_mps2() const { return weights_; }
  const std::vector<double>& covariance_mps4() const { return covariance_; }
  double noise_var_mps4() const { return noise_var_; }

 private:
  CorrectionBasis basis_;
  std::vector<double> weights_, covariance_;
  double noise_var_ = 0.0;
};

// The ridge posterior of labels y at features x (Bayesian linear regression with the
// prior w ~ N(0, sigma^2 / ridge I)): A = Phi^T Phi + ridge I, w = A^-1 Phi^T y,
// sigma^2 = |y - Phi w|^2 / max(1, n - d), Sigma = sigma^2 A^-1.
Correction FitCorrection(const CorrectionBasis& basis, const std::vector<CorrectionFeatures>& x,
                         const std::vector<double>& y_mps2, double ridge);

}  // namespace mixsim
