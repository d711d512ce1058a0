// The scene's geometry before it goes to GL: coloured, lit triangles in render
// coordinates (metres relative to a focus point near the platoon, z up).
#pragma once

#include <cmath>
#include <vector>

namespace mixsim::render {

struct Vec3 {
  float x, y, z;
};
inline Vec3 Sub(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 Cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline float Dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 Norm(Vec3 a) {
  const float l = std::sqrt(Dot(a, a));
  return {a.x / l, a.y / l, a.z / l};
}

struct Rgba {
  float r, g, b, a;
};
struct SceneVertex {
  float x, y, z, nx, ny, nz, r, g, b, a;
};

// A point and its axes: local (x, y, z) is o + x * forward + y * left + z * up.
struct Frame {
  Vec3 o, forward, left, up;
  Vec3 Dir(Vec3 d) const {
    return {forward.x * d.x + left.x * d.y + up.x * d.z, forward.y * d.x + left.y * d.y + up.y * d.z,
            forward.z * d.x + left.z * d.y + up.z * d.z};
  }
  Vec3 Point(Vec3 p) const {
    const Vec3 d = Dir(p);
    return {o.x + d.x, o.y + d.y, o.z + d.z};
  }
};

class Mesh {
 public:
  std::vector<SceneVertex> v;
  void Quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d, Vec3 n, Rgba col) {
    for (Vec3 p : {a, b, c, a, c, d}) v.push_back({p.x, p.y, p.z, n.x, n.y, n.z, col.r, col.g, col.b, col.a});
  }
  // A quad lit by its own orientation (a, b, c, d counter-clockwise seen from above).
  void Quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d, Rgba col) { Quad(a, b, c, d, Norm(Cross(Sub(b, a), Sub(d, a))), col); }
  // A flat rectangle on the road at height z.
  void Flat(float x0, float x1, float y0, float y1, float z, Rgba col) {
    Quad({x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}, {0, 0, 1}, col);
  }
  // An axis-aligned box without its bottom.
  void Box(float x0, float x1, float y0, float y1, float z0, float z1, Rgba c) {
    Box(x0, x1, y0, y1, z0, z1, c, [](Vec3 p) { return p; }, [](Vec3 n) { return n; });
  }
  // The same box in `f`'s axes.
  void Box(const Frame& f, float x0, float x1, float y0, float y1, float z0, float z1, Rgba c) {
    Box(x0, x1, y0, y1, z0, z1, c, [&f](Vec3 p) { return f.Point(p); }, [&f](Vec3 n) { return f.Dir(n); });
  }

 private:
  template <class Place, class Turn>
  void Box(float x0, float x1, float y0, float y1, float z0, float z1, Rgba c, Place P, Turn N) {
    Quad(P({x0, y0, z1}), P({x1, y0, z1}), P({x1, y1, z1}), P({x0, y1, z1}), N({0, 0, 1}), c);
    Quad(P({x0, y0, z0}), P({x1, y0, z0}), P({x1, y0, z1}), P({x0, y0, z1}), N({0, -1, 0}), c);
    Quad(P({x1, y1, z0}), P({x0, y1, z0}), P({x0, y1, z1}), P({x1, y1, z1}), N({0, 1, 0}), c);
    Quad(P({x1, y0, z0}), P({x1, y1, z0}), P({x1, y1, z1}), P({x1, y0, z1}), N({1, 0, 0}), c);
    Quad(P({x0, y1, z0}), P({x0, y0, z0}), P({x0, y0, z1}), P({x0, y1, z1}), N({-1, 0, 0}), c);
  }
};

}  // namespace mixsim::render
