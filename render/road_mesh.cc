#include "render/road_mesh.h"

#include <algorithm>
#include <cmath>

namespace mixsim::render {
namespace {

constexpr float kRoadHalfWidth = 3.6f;  // the straight road's edge lines
const Rgba kGrass{0.32f, 0.45f, 0.28f, 1}, kAsphalt{0.22f, 0.22f, 0.24f, 1}, kWhite{0.92f, 0.92f, 0.90f, 1},
    kYellow{0.95f, 0.82f, 0.25f, 1};

// Body, cabin and wheels, with the front bumper at body x = xf and the centre at y;
// `box` places each axis-aligned body box.
template <class BoxFn>
void DrawCar(float xf, float y, Rgba c, BoxFn box) {
  const float xb = xf - kCarLength;
  box(xb, xf, y - kCarWidth / 2, y + kCarWidth / 2, 0.25f, 0.25f + 0.55f * kCarHeight, c);
  const Rgba cabin{c.r * 0.55f, c.g * 0.55f, c.b * 0.6f, 1};
  box(xb + 1.1f, xf - 1.4f, y - kCarWidth / 2 + 0.12f, y + kCarWidth / 2 - 0.12f, 0.25f + 0.55f * kCarHeight,
      0.25f + kCarHeight, cabin);
  for (float wx : {xb + 0.8f, xf - 0.8f})  // wheels, as dark blocks under the body
    box(wx - 0.33f, wx + 0.33f, y - kCarWidth / 2 - 0.02f, y + kCarWidth / 2 + 0.02f, 0.0f, 0.5f,
        {0.06f, 0.06f, 0.06f, 1});
}

class Straight final : public Road {
 public:
  explicit Straight(double focus_s) : x0_(focus_s) {}
  float EdgeY() const override { return kRoadHalfWidth; }
  bool Contains(double) const override { return true; }
  bool TwoLanes() const override { return true; }
  void Surface(Mesh* m) const override {
    const float r0 = static_cast<float>(-kViewRange_m), r1 = static_cast<float>(kViewRange_m);
    m->Flat(r0, r1, -400, 400, -0.03f, kGrass);
    m->Flat(r0, r1, -kRoadHalfWidth - 0.5f, kRoadHalfWidth + 0.5f, 0, kAsphalt);
    m->Flat(r0, r1, -kRoadHalfWidth, -kRoadHalfWidth + 0.15f, 0.01f, kWhite);
    m->Flat(r0, r1, kRoadHalfWidth - 0.15f, kRoadHalfWidth, 0.01f, kWhite);
  }
  void Band(Mesh* m, double s0, double s1, float y0, float y1, float z, Rgba c) const override {
    m->Flat(X(s0), X(s1), y0, y1, z, c);
  }
  void Patch(Mesh* m, double s, float from, float to, float pad, float y0, float y1, float z,
             Rgba c) const override {
    const float x = X(s);
    m->Flat(x + from - pad, x + to + pad, y0, y1, z, c);
  }
  void Car(Mesh* m, double s_front, float y, Rgba c) const override {
    DrawCar(X(s_front), y, c, [m](float x0, float x1, float y0, float y1, float z0, float z1, Rgba cc) {
      m->Box(x0, x1, y0, y1, z0, z1, cc);
    });
  }
  Vec3 Point(double s, float y, float z) const override { return {X(s), y, z}; }
  Frame FrameAt(double s, float y) const override { return {{X(s), y, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}; }

 private:
  float X(double s) const { return static_cast<float>(s - x0_); }
  double x0_;
};

class Curved final : public Road {
 public:
  Curved(const std::vector<TrackSample>& track, double focus_s)
      : t_(track), focus_(focus_s), half_width_(static_cast<float>(track.front().half_width_m)) {
    const TrackPose p = PoseAt(t_, focus_s);
    ox_ = p.x_m, oy_ = p.y_m, oz_ = p.z_m;
  }
  float EdgeY() const override { return half_width_ - 0.5f; }
  bool Contains(double s) const override { return s >= t_.front().s_m && s <= t_.back().s_m; }
  bool TwoLanes() const override { return false; }
  void Surface(Mesh* m) const override {
    const double s0 = focus_ - kViewRange_m, s1 = focus_ + kViewRange_m;
    // Flat ground under the lowest point in view; a grass verge follows the road.
    float low = 0;
    for (const TrackSample& t : t_)
      if (t.s_m >= s0 && t.s_m <= s1) low = std::min(low, static_cast<float>(t.z_m - oz_));
    m->Flat(-2000, 2000, -2000, 2000, low - 0.3f, kGrass);
    Band(m, s0, s1, -80, 80, -0.03f, kGrass);
    const float e = EdgeY();
    Band(m, s0, s1, -half_width_, half_width_, 0, kAsphalt);
    Band(m, s0, s1, -e, -e + 0.15f, 0.01f, kWhite);
    Band(m, s0, s1, e - 0.15f, e, 0.01f, kWhite);
  }
  // Split at every sample in between, so the band bends and climbs with the road.
  void Band(Mesh* m, double s0, double s1, float y0, float y1, float z, Rgba c) const override {
    s0 = std::max(s0, t_.front().s_m);
    s1 = std::min(s1, t_.back().s_m);
    if (!(s1 > s0)) return;
    auto it = std::upper_bound(t_.begin(), t_.end(), s0, [](double s, const TrackSample& t) { return s < t.s_m; });
    for (double a = s0; a < s1;) {
      const double b = it != t_.end() && it->s_m < s1 ? (it++)->s_m : s1;
      m->Quad(Point(a, y0, z), Point(b, y0, z), Point(b, y1, z), Point(a, y1, z), c);
      a = b;
    }
  }
  void Patch(Mesh* m, double s, float from, float to, float pad, float y0, float y1, float z,
             Rgba c) const override {
    Band(m, s + from - pad, s + to + pad, y0, y1, z, c);
  }
  // The body runs from the front bumper back along the chord to the rear bumper, so
  // it turns and pitches with the road under it.
  void Car(Mesh* m, double s_front, float y, Rgba c) const override {
    Frame f = FrameAt(s_front, y);
    const Vec3 rear = Point(s_front - kCarLength, y, 0);
    const Vec3 chord = Sub(f.o, rear);
    if (Dot(chord, chord) > 1.0f) {
      f.forward = Norm(chord);
      f.left = Norm(Cross({0, 0, 1}, f.forward));
      f.up = Cross(f.forward, f.left);
    }
    DrawCar(0, 0, c, [m, &f](float x0, float x1, float y0, float y1, float z0, float z1, Rgba cc) {
      m->Box(f, x0, x1, y0, y1, z0, z1, cc);
    });
  }
  Vec3 Point(double s, float y, float z) const override {
    const TrackPose p = PoseAt(t_, s);
    return {static_cast<float>(p.x_m - y * std::sin(p.heading_rad) - ox_),
            static_cast<float>(p.y_m + y * std::cos(p.heading_rad) - oy_), static_cast<float>(p.z_m + z - oz_)};
  }
  Frame FrameAt(double s, float y) const override {
    const double h = PoseAt(t_, s).heading_rad;
    const float c = static_cast<float>(std::cos(h)), sn = static_cast<float>(std::sin(h));
    return {Point(s, y, 0), {c, sn, 0}, {-sn, c, 0}, {0, 0, 1}};
  }

 private:
  const std::vector<TrackSample>& t_;
  double focus_, ox_ = 0, oy_ = 0, oz_ = 0;
  float half_width_;
};

}  // namespace

std::unique_ptr<Road> StraightRoad(double focus_s) { return std::make_unique<Straight>(focus_s); }
std::unique_ptr<Road> TrackRoad(const std::vector<TrackSample>& track, double focus_s) {
  return std::make_unique<Curved>(track, focus_s);
}

std::vector<double> RoadMarks(const Road& road, double focus_s, Mesh* m) {
  const float e = road.EdgeY();
  const double first = std::floor((focus_s - kViewRange_m) / 10.0) * 10.0;
  std::vector<double> labels;
  for (double x = first; x <= focus_s + kViewRange_m; x += 10.0) {
    const long k = std::lround(x);
    if (k % 20 == 0 && road.TwoLanes()) road.Patch(m, x, 0.0f, 6.0f, 0.0f, -0.07f, 0.07f, 0.01f, kWhite);
    if (k % 50 == 0) {
      road.Patch(m, x, -0.15f, 0.15f, 0.0f, -e - 0.5f, -e + 0.6f, 0.012f, kYellow);
      if (k % 100 == 0 && road.Contains(x)) labels.push_back(x);
    } else {
      road.Patch(m, x, -0.08f, 0.08f, 0.0f, -e - 0.45f, -e - 0.1f, 0.012f, kWhite);
    }
  }
  return labels;
}

}  // namespace mixsim::render
