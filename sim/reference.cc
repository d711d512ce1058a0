#include "sim/reference.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/csv.h"
#include "common/error.h"
#include "common/limits.h"

namespace mixsim {
namespace {

// MATLAB's sign(): -1, 0 or +1.
int Sign(double x) { return (x > 0.0) - (x < 0.0); }

// Samples handed to Linear() and Pchip() come from code (the CSV reader, the world
// loader), so a violation is a caller bug: std::invalid_argument, not ConfigError.
void CheckSamples(const char* who, const std::vector<double>& t_s,
                  const std::vector<double>& v_mps) {
  const std::string prefix = std::string("ReferenceProfile::") + who + ": ";
  if (t_s.size() != v_mps.size()) {
    throw std::invalid_argument(prefix + "expected as many speeds as times, got " +
                                std::to_string(v_mps.size()) + " and " +
                                std::to_string(t_s.size()));
  }
  if (t_s.empty()) throw std::invalid_argument(prefix + "expected at least 1 sample, got 0");
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    if (!std::isfinite(t_s[i]) || !std::isfinite(v_mps[i])) {
      throw std::invalid_argument(prefix + "expected finite samples, got a non-finite one at index " +
                                  std::to_string(i));
    }
    if (i > 0 && !(t_s[i] > t_s[i - 1])) {
      throw std::invalid_argument(prefix + "expected times to increase strictly, got " +
                                  std::to_string(t_s[i]) + " after " + std::to_string(t_s[i - 1]));
    }
  }
}

// The end slope of MATLAB's pchip: a three-point, non-centred formula, then clamped
// so the end piece keeps the shape of the data. h1, del1 belong to the end interval,
// h2, del2 to its neighbour.
double PchipEndSlope(double h1, double h2, double del1, double del2) {
  double d = ((2.0 * h1 + h2) * del1 - h1 * del2) / (h1 + h2);
  if (Sign(d) != Sign(del1)) {
    d = 0.0;
  } else if (Sign(del1) != Sign(del2) && std::abs(d) > std::abs(3.0 * del1)) {
    d = 3.0 * del1;
  }
  return d;
}

// Knot derivatives of the Fritsch-Carlson monotone cubic, computed as MATLAB's
// pchip does (Moler, Numerical Computing with MATLAB, Sec. 3.4).
std::vector<double> PchipSlopes(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n == 1) return {0.0};
  std::vector<double> h(n - 1), del(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    h[k] = x[k + 1] - x[k];
    del[k] = (y[k + 1] - y[k]) / h[k];
  }
  if (n == 2) return {del[0], del[0]};  // two points: the straight line

  std::vector<double> d(n, 0.0);
  // Interior knot k+1 between intervals k and k+1: a weighted harmonic mean of the
  // two secants when they have the same strict sign, else 0 (a local extremum or a
  // flat piece). w1 = 2h_{k+1}+h_k weighs 1/del_k and w2 = h_{k+1}+2h_k weighs
  // 1/del_{k+1}; written with dmin/dmax as MATLAB does, so that it cannot overflow.
  for (std::size_t k = 0; k + 2 < n; ++k) {
    if (Sign(del[k]) * Sign(del[k + 1]) <= 0) continue;
    const double hs = h[k] + h[k + 1];
    const double w1 = (h[k] + hs) / (3.0 * hs);
    const double w2 = (hs + h[k + 1]) / (3.0 * hs);
    const double dmax = std::max(std::abs(del[k]), std::abs(del[k + 1]));
    const double dmin = std::min(std::abs(del[k]), std::abs(del[k + 1]));
    d[k + 1] = dmin / (w1 * (del[k] / dmax) + w2 * (del[k + 1] / dmax));
  }
  d[0] = PchipEndSlope(h[0], h[1], del[0], del[1]);
  d[n - 1] = PchipEndSlope(h[n - 2], h[n - 3], del[n - 2], del[n - 3]);
  return d;
}

}  // namespace

// ---- ReferenceProfile -------------------------------------------------------------

ReferenceProfile ReferenceProfile::Steps(double initial_mps,
                                         std::vector<std::pair<double, double>> steps_s_mps) {
  if (!std::isfinite(initial_mps)) {
    throw std::invalid_argument("ReferenceProfile::Steps: expected a finite initial speed");
  }
  ReferenceProfile p;
  p.kind_ = Kind::kSteps;
  p.initial_mps_ = initial_mps;
  p.t_s_.reserve(steps_s_mps.size());
  p.v_mps_.reserve(steps_s_mps.size());
  for (const auto& [t, v] : steps_s_mps) {
    if (!std::isfinite(t) || !std::isfinite(v)) {
      throw std::invalid_argument("ReferenceProfile::Steps: expected finite step times and speeds");
    }
    if (!p.t_s_.empty() && t < p.t_s_.back()) {
      throw std::invalid_argument("ReferenceProfile::Steps: expected steps sorted by time, got " +
                                  std::to_string(t) + " after " + std::to_string(p.t_s_.back()));
    }
    p.t_s_.push_back(t);
    p.v_mps_.push_back(v);
  }
  return p;
}

ReferenceProfile ReferenceProfile::Linear(std::vector<double> t_s, std::vector<double> v_mps) {
  CheckSamples("Linear", t_s, v_mps);
  ReferenceProfile p;
  p.kind_ = Kind::kLinear;
  p.t_s_ = std::move(t_s);
  p.v_mps_ = std::move(v_mps);
  return p;
}

ReferenceProfile ReferenceProfile::Pchip(std::vector<double> t_s, std::vector<double> v_mps) {
  CheckSamples("Pchip", t_s, v_mps);
  ReferenceProfile p;
  p.kind_ = Kind::kPchip;
  p.slope_ = PchipSlopes(t_s, v_mps);
  p.t_s_ = std::move(t_s);
  p.v_mps_ = std::move(v_mps);
  return p;
}

double ReferenceProfile::At(double t_s) const {
  if (std::isnan(t_s)) return std::numeric_limits<double>::quiet_NaN();
  // Index of the first sample strictly after t: samples [0, i) are at or before t.
  const auto i = static_cast<std::size_t>(
      std::upper_bound(t_s_.begin(), t_s_.end(), t_s) - t_s_.begin());
  if (kind_ == Kind::kSteps) return i == 0 ? initial_mps_ : v_mps_[i - 1];

  if (t_s_.empty()) return 0.0;  // default-constructed
  if (i == 0) return v_mps_.front();
  if (i == t_s_.size()) return v_mps_.back();
  const std::size_t k = i - 1;  // t_s_[k] <= t < t_s_[k+1]
  const double h = t_s_[k + 1] - t_s_[k];
  const double s = t_s - t_s_[k];
  const double del = (v_mps_[k + 1] - v_mps_[k]) / h;
  if (kind_ == Kind::kLinear) return v_mps_[k] + s * del;

  // Cubic Hermite piece in MATLAB's pwch form: exact at s = 0, and identically
  // v_k when both slopes and the secant are zero (flat data stays flat).
  const double d0 = slope_[k];
  const double d1 = slope_[k + 1];
  const double c = (3.0 * del - 2.0 * d0 - d1) / h;
  const double b = (d0 - 2.0 * del + d1) / (h * h);
  return v_mps_[k] + s * (d0 + s * (c + s * b));
}

double ReferenceProfile::ConstantFromS() const {
  if (t_s_.empty()) return -std::numeric_limits<double>::infinity();
  return t_s_.back();
}

// ---- SpeedCeiling -----------------------------------------------------------------

SpeedCeiling SpeedCeiling::Shape(const ReferenceProfile& v_ref, double dt_s, double brake_mps2) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw std::invalid_argument("SpeedCeiling::Shape: expected dt_s > 0, got " + std::to_string(dt_s));
  }
  if (!(brake_mps2 >= 0.0) || !std::isfinite(brake_mps2)) {
    throw std::invalid_argument("SpeedCeiling::Shape: expected brake_mps2 >= 0, got " +
                                std::to_string(brake_mps2));
  }
  // K: the first grid step one whole step past the profile's last change (k dt may
  // round below the change time itself), so v_ref(t_k) is the same for all k >= K.
  const double from_s = std::max(0.0, v_ref.ConstantFromS());
  if (!(from_s / dt_s <= static_cast<double>(limits::kMaxSteps))) {  // the loader's located error comes first
    throw std::invalid_argument("SpeedCeiling::Shape: expected a profile constant after at most " +
                                std::to_string(limits::kMaxSteps) + " steps, got one changing at " +
                                std::to_string(from_s) + " s");
  }
  const auto last = static_cast<std::int64_t>(std::ceil(from_s / dt_s)) + 1;
  SpeedCeiling c;
  c.c_mps_.resize(static_cast<std::size_t>(last) + 1);
  // Time from the step index, never accumulated, as Simulation::Observe reads v_ref.
  c.tail_mps_ = v_ref.At(static_cast<double>(last) * dt_s);
  c.c_mps_[static_cast<std::size_t>(last)] = c.tail_mps_;
  const double per_step_mps = brake_mps2 * dt_s;
  for (std::int64_t k = last - 1; k >= 0; --k) {
    const auto i = static_cast<std::size_t>(k);
    c.c_mps_[i] = std::min(v_ref.At(static_cast<double>(k) * dt_s), c.c_mps_[i + 1] + per_step_mps);
  }
  const auto it = std::min_element(c.c_mps_.begin(), c.c_mps_.end());
  c.min_mps_ = *it;
  c.min_step_ = it - c.c_mps_.begin();
  return c;
}

double SpeedCeiling::AtStep(std::int64_t k) const {
  if (k < 0 || c_mps_.empty()) {
    throw std::out_of_range("SpeedCeiling::AtStep: expected a step >= 0 of a shaped ceiling, got " +
                            std::to_string(k) + (c_mps_.empty() ? " of an empty one" : ""));
  }
  const auto i = static_cast<std::size_t>(k);
  return i < c_mps_.size() ? c_mps_[i] : tail_mps_;
}

// ---- CSV profiles -----------------------------------------------------------------

ProfileSamples ReadProfileCsv(const std::string& path) {
  const CsvTable csv = CsvTable::Read(path);
  int t_col = -1, v_col = -1;
  bool kmh = false;
  for (std::size_t i = 0; i < csv.num_columns(); ++i) {
    const std::string& name = csv.header()[i];
    const bool is_t = name == "t_s";
    const bool is_v = name == "v_mps" || name == "speed_kmh";
    if (!is_t && !is_v) continue;  // other columns are allowed and ignored
    int& slot = is_t ? t_col : v_col;
    if (slot >= 0) {
      csv.Fail(CsvTable::kHeader, static_cast<int>(i),
               "expected one " + std::string(is_t ? "time column t_s" : "speed column (v_mps or speed_kmh)") +
                   ", got a second one '" + name + "'");
    }
    slot = static_cast<int>(i);
    if (name == "speed_kmh") kmh = true;
  }
  if (t_col < 0 || v_col < 0) {
    std::string header;
    for (const std::string& h : csv.header()) header.append(header.empty() ? "" : ",").append(h);
    csv.Fail(CsvTable::kHeader, 0,
             "expected a header with columns t_s and v_mps (or speed_kmh), got '" + header + "'");
  }

  ProfileSamples out;
  out.t_s.reserve(csv.num_rows());
  out.v_mps.reserve(csv.num_rows());
  for (std::size_t r = 0; r < csv.num_rows(); ++r) {
    const double t = csv.Number(r, t_col);
    const double v = csv.Number(r, v_col);
    if (!out.t_s.empty() && !(t > out.t_s.back())) {
      csv.Fail(r, t_col, "expected t_s to increase strictly, got " + std::string(csv.Text(r, t_col)) +
                             " after " + std::string(csv.Text(r - 1, t_col)));
    }
    if (v < 0.0) csv.Fail(r, v_col, "expected a speed >= 0, got " + std::string(csv.Text(r, v_col)));
    out.t_s.push_back(t);
    out.v_mps.push_back(kmh ? v / 3.6 : v);
  }
  if (out.t_s.size() < 2) {
    throw ConfigError(SourceMark{path, 0, 0}, "",
                      "expected at least 2 data rows after the header, got " +
                          std::to_string(out.t_s.size()));
  }
  return out;
}

ReferenceProfile LoadWltpProfile(const std::string& path, double time_scale) {
  if (!(time_scale > 0.0) || !std::isfinite(time_scale)) {
    throw std::invalid_argument("LoadWltpProfile: expected time_scale > 0, got " +
                                std::to_string(time_scale));
  }
  ProfileSamples samples = ReadProfileCsv(path);
  for (double& t : samples.t_s) t /= time_scale;
  return ReferenceProfile::Pchip(std::move(samples.t_s), std::move(samples.v_mps));
}

}  // namespace mixsim
