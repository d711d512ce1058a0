#include "sim/track.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mixsim {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kGradeStepM = 0.05;  // central difference for dz/ds

// Point and heading a distance ds into a piece that starts at (x0, y0, h0).
void Advance(double x0, double y0, double h0, double kappa, double ds, double* x, double* y,
             double* h) {
  *h = h0 + kappa * ds;
  if (kappa == 0.0) {
    *x = x0 + ds * std::cos(h0);
    *y = y0 + ds * std::sin(h0);
  } else {
    *x = x0 + (std::sin(*h) - std::sin(h0)) / kappa;
    *y = y0 - (std::cos(*h) - std::cos(h0)) / kappa;
  }
}
}  // namespace

double TrackSpec::LengthM() const {
  double l = 0.0;
  for (const TrackSegment& s : segments) l += s.length_m;
  return l;
}

Track::Track(const TrackSpec& spec)
    : start_s_(spec.start_s_m), end_s_(spec.start_s_m), half_width_m_(spec.half_width_m),
      bumps_(spec.bumps) {
  double x = 0.0, y = 0.0, h = 0.0;
  double lo_x = 0.0, hi_x = 0.0, lo_y = 0.0, hi_y = 0.0;
  for (const TrackSegment& seg : spec.segments) {
    pieces_.push_back({end_s_, seg.length_m, seg.curvature_1pm, x, y, h});
    // The bounding box from samples every metre (and the end point).
    const int n = static_cast<int>(std::ceil(seg.length_m));
    for (int i = 1; i <= n; ++i) {
      double px, py, ph;
      Advance(x, y, h, seg.curvature_1pm, std::min(seg.length_m, static_cast<double>(i)), &px, &py, &ph);
      lo_x = std::min(lo_x, px), hi_x = std::max(hi_x, px);
      lo_y = std::min(lo_y, py), hi_y = std::max(hi_y, py);
    }
    Advance(x, y, h, seg.curvature_1pm, seg.length_m, &x, &y, &h);
    end_s_ += seg.length_m;
  }
  // Rounded to whole metres so the shift itself is exact.
  const double cx = std::round(0.5 * (lo_x + hi_x)), cy = std::round(0.5 * (lo_y + hi_y));
  for (Piece& p : pieces_) {
    p.x0 -= cx;
    p.y0 -= cy;
  }
  if (!spec.elevation.empty()) {
    std::vector<double> s, z;
    for (const TrackElevationPoint& e : spec.elevation) {
      s.push_back(e.s_m);
      z.push_back(e.z_m);
    }
    if (s.size() == 1) {
      s.push_back(s[0] + 1.0);
      z.push_back(z[0]);
    }
    elevation_ = ReferenceProfile::Pchip(std::move(s), std::move(z));
    has_elevation_ = true;
  }
}

int Track::PieceAt(double s) const {
  const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s,
                                   [](double v, const Piece& p) { return v < p.s0; });
  return std::max(0, static_cast<int>(it - pieces_.begin()) - 1);
}

double Track::HeightM(double s) const {
  s = std::clamp(s, start_s_, end_s_);
  double z = has_elevation_ ? elevation_.At(s) : 0.0;
  for (const TrackBump& b : bumps_) {
    const double u = (s - b.s_m) / b.length_m;
    if (std::abs(u) < 0.5) z += b.height_m * 0.5 * (1.0 + std::cos(2.0 * kPi * u));
  }
  return z;
}

double Track::GradeRad(double s) const {
  return std::atan((HeightM(s + kGradeStepM) - HeightM(s - kGradeStepM)) / (2.0 * kGradeStepM));
}

TrackPose Track::At(double s) const {
  s = std::clamp(s, start_s_, end_s_);
  const Piece& p = pieces_[PieceAt(s)];
  TrackPose pose;
  Advance(p.x0, p.y0, p.h0, p.kappa, s - p.s0, &pose.x_m, &pose.y_m, &pose.heading_rad);
  pose.z_m = HeightM(s);
  pose.grade_rad = GradeRad(s);
  pose.curvature_1pm = p.kappa;
  return pose;
}

void Track::Project(double x, double y, double s_guess, double* s_out, double* lateral_out) const {
  int i = PieceAt(std::clamp(s_guess, start_s_, end_s_));
  int last_step = 0;
  for (int iter = 0; iter < static_cast<int>(pieces_.size()) + 2; ++iter) {
    const Piece& p = pieces_[i];
    double ds, lateral;
    if (p.kappa == 0.0) {
      const double c = std::cos(p.h0), sn = std::sin(p.h0);
      ds = (x - p.x0) * c + (y - p.y0) * sn;
      lateral = -(x - p.x0) * sn + (y - p.y0) * c;
    } else {
      const double r = 1.0 / p.kappa;  // signed: the centre is on the left when > 0
      const double cx = p.x0 - r * std::sin(p.h0), cy = p.y0 + r * std::cos(p.h0);
      const double ux = x - cx, uy = y - cy;
      const double h = r > 0 ? std::atan2(ux, -uy) : std::atan2(-ux, uy);
      // The turn from the piece's start, taken within half a turn of the piece's middle.
      const double mid = 0.5 * p.kappa * p.length;
      const double turn = std::remainder(h - p.h0 - mid, 2.0 * kPi) + mid;
      ds = turn / p.kappa;
      lateral = (r > 0 ? 1.0 : -1.0) * (std::abs(r) - std::hypot(ux, uy));
    }
    // Walk to the neighbour when the foot point is outside this piece, but never back
    // to where the walk came from (a point beside a kink belongs to this piece).
    if (ds < 0.0 && i > 0 && last_step != +1) {
      --i, last_step = -1;
      continue;
    }
    if (ds > p.length && i + 1 < static_cast<int>(pieces_.size()) && last_step != -1) {
      ++i, last_step = +1;
      continue;
    }
    *s_out = p.s0 + ds;
    *lateral_out = lateral;
    return;
  }
  *s_out = std::numeric_limits<double>::quiet_NaN();
  *lateral_out = std::numeric_limits<double>::quiet_NaN();
}

}  // namespace mixsim
