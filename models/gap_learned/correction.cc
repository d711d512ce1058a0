#include "models/gap_learned/correction.h"

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <stdexcept>

namespace mixsim {
namespace {

// exp(-(x - c)^2 / (2 w^2)) for each centre.
void Bumps(double x, const std::vector<double>& centres, double width, double* out) {
  const double k = -0.5 / (width * width);
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const double d = x - centres[i];
    out[i] = std::exp(k * d * d);
  }
}

}  // namespace

int CorrectionBasis::FeatureCount() const {
  return 1 + static_cast<int>(gap_centres_m.size() * rel_speed_centres_mps.size() * speed_centres_mps.size());
}

Correction::Correction(CorrectionBasis basis, std::vector<double> weights, std::vector<double> covariance,
                       double noise_var)
    : basis_(std::move(basis)), weights_(std::move(weights)), covariance_(std::move(covariance)),
      noise_var_(noise_var) {
  const int d = basis_.FeatureCount();
  if (d > kMaxCorrectionFeatures) throw std::invalid_argument("Correction: more than 64 features");
  if (static_cast<int>(weights_.size()) != d || static_cast<int>(covariance_.size()) != d * d) {
    throw std::invalid_argument("Correction: weights or covariance do not match the basis");
  }
  if (!(basis_.gap_width_m > 0 && basis_.rel_speed_width_mps > 0 && basis_.speed_width_mps > 0)) {
    throw std::invalid_argument("Correction: widths must be positive");
  }
}

Correction Correction::Zero(const CorrectionBasis& basis) {
  const auto d = static_cast<std::size_t>(basis.FeatureCount());
  return Correction(basis, std::vector<double>(d, 0.0), std::vector<double>(d * d, 0.0), 0.0);
}

void Correction::Features(const CorrectionFeatures& x, double* phi) const {
  const CorrectionBasis& b = basis_;
  std::array<double, kMaxCorrectionFeatures> gs{}, rs{}, vs{};
  Bumps(x.gap_m, b.gap_centres_m, b.gap_width_m, gs.data());
  Bumps(x.rel_speed_mps, b.rel_speed_centres_mps, b.rel_speed_width_mps, rs.data());
  Bumps(x.v_mps, b.speed_centres_mps, b.speed_width_mps, vs.data());
  phi[0] = 1.0;
  int k = 1;
  for (std::size_t i = 0; i < b.gap_centres_m.size(); ++i) {
    for (std::size_t j = 0; j < b.rel_speed_centres_mps.size(); ++j) {
      for (std::size_t l = 0; l < b.speed_centres_mps.size(); ++l) phi[k++] = gs[i] * rs[j] * vs[l];
    }
  }
}

double Correction::Mean(const CorrectionFeatures& x) const {
  if (weights_.empty()) return 0.0;
  std::array<double, kMaxCorrectionFeatures> phi;
  Features(x, phi.data());
  double m = 0.0;
  for (std::size_t i = 0; i < weights_.size(); ++i) m += phi[i] * weights_[i];
  return m;
}

CorrectionPrediction Correction::Predict(const CorrectionFeatures& x) const {
  if (weights_.empty()) return {};
  std::array<double, kMaxCorrectionFeatures> phi;
  Features(x, phi.data());
  const std::size_t d = weights_.size();
  CorrectionPrediction p;
  for (std::size_t i = 0; i < d; ++i) {
    p.mean_mps2 += phi[i] * weights_[i];
    double row = 0.0;
    for (std::size_t j = 0; j < d; ++j) row += covariance_[i * d + j] * phi[j];
    p.var_mps4 += phi[i] * row;
  }
  return p;
}

double Correction::MeanMps2(double gap_m, double v_mps, double lead_v_mps) const {
  return Mean(CorrectionFeatures{gap_m, v_mps - lead_v_mps, v_mps});
}

Correction FitCorrection(const CorrectionBasis& basis, const std::vector<CorrectionFeatures>& x,
                         const std::vector<double>& y, double ridge) {
  if (x.size() != y.size()) throw std::invalid_argument("FitCorrection: features and labels differ in number");
  if (!(ridge > 0)) throw std::invalid_argument("FitCorrection: the ridge must be positive");
  const int d = basis.FeatureCount();
  const Correction shape = Correction::Zero(basis);
  Eigen::MatrixXd a = ridge * Eigen::MatrixXd::Identity(d, d);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(d);
  Eigen::VectorXd phi(d);
  for (std::size_t n = 0; n < x.size(); ++n) {
    shape.Features(x[n], phi.data());
    a.selfadjointView<Eigen::Lower>().rankUpdate(phi);
    b += y[n] * phi;
  }
  a = a.selfadjointView<Eigen::Lower>();
  const Eigen::LLT<Eigen::MatrixXd> llt(a);
  const Eigen::VectorXd w = llt.solve(b);
  double sse = 0.0;
  for (std::size_t n = 0; n < x.size(); ++n) {
    shape.Features(x[n], phi.data());
    const double e = y[n] - phi.dot(w);
    sse += e * e;
  }
  const double sigma2 = sse / std::max(1.0, static_cast<double>(x.size()) - d);
  const Eigen::MatrixXd cov = sigma2 * llt.solve(Eigen::MatrixXd::Identity(d, d));
  std::vector<double> wv(w.data(), w.data() + d), cv(static_cast<std::size_t>(d * d));
  for (int i = 0; i < d; ++i) {
    for (int j = 0; j < d; ++j) cv[static_cast<std::size_t>(i * d + j)] = 0.5 * (cov(i, j) + cov(j, i));
  }
  return Correction(basis, std::move(wv), std::move(cv), sigma2);
}

}  // namespace mixsim
