#include "render/scene_renderer.h"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/format.h"
#include "render/hud_font.h"
#include "render/road_mesh.h"
#include "render/scene_mesh.h"

namespace mixsim::render {
namespace {

using Mat4 = std::array<float, 16>;  // column-major, as GL expects

Mat4 Mul(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int c = 0; c < 4; ++c)
    for (int rr = 0; rr < 4; ++rr)
      for (int k = 0; k < 4; ++k) r[c * 4 + rr] += a[k * 4 + rr] * b[c * 4 + k];
  return r;
}

Mat4 Perspective(float fovy_rad, float aspect, float n, float f) {
  const float t = 1.0f / std::tan(fovy_rad / 2);
  Mat4 m{};
  m[0] = t / aspect;
  m[5] = t;
  m[10] = (f + n) / (n - f);
  m[11] = -1;
  m[14] = 2 * f * n / (n - f);
  return m;
}

Mat4 LookAt(Vec3 eye, Vec3 at, Vec3 up) {
  const Vec3 f = Norm(Sub(at, eye)), s = Norm(Cross(f, up)), u = Cross(s, f);
  return {s.x, u.x, -f.x, 0, s.y, u.y, -f.y, 0, s.z, u.z, -f.z, 0,
          -Dot(s, eye), -Dot(u, eye), Dot(f, eye), 1};
}

struct HudVertex {
  float x, y, u, v, r, g, b, a;  // u < 0: solid colour
};
const Rgba kAvColour{0.15f, 0.45f, 0.95f, 1}, kLeaderColour{0.10f, 0.30f, 0.75f, 1},
    kHvColour{0.95f, 0.50f, 0.10f, 1};

const char* kSceneVs = R"(#version 330 core
layout(location = 0) in vec3 pos;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 colour;
uniform mat4 mvp;
out vec3 n;
out vec4 c;
void main() { gl_Position = mvp * vec4(pos, 1.0); n = normal; c = colour; }
)";
const char* kSceneFs = R"(#version 330 core
in vec3 n;
in vec4 c;
out vec4 frag;
void main() {
  float lambert = max(dot(normalize(n), normalize(vec3(0.35, -0.5, 0.8))), 0.0);
  frag = vec4(c.rgb * (0.35 + 0.65 * lambert), c.a);
}
)";
const char* kHudVs = R"(#version 330 core
layout(location = 0) in vec2 pos;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 colour;
uniform vec2 screen;
out vec2 t;
out vec4 c;
void main() {
  gl_Position = vec4(2.0 * pos.x / screen.x - 1.0, 1.0 - 2.0 * pos.y / screen.y, 0.0, 1.0);
  t = uv; c = colour;
}
)";
const char* kHudFs = R"(#version 330 core
in vec2 t;
in vec4 c;
uniform sampler2D atlas;
out vec4 frag;
void main() { frag = t.x < 0.0 ? c : vec4(c.rgb, c.a * texture(atlas, t).r); }
)";

GLuint Compile(const char* vs, const char* fs) {
  auto stage = [](GLenum type, const char* src) {
    const GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[1024];
      glGetShaderInfoLog(s, sizeof log, nullptr, log);
      throw std::runtime_error(std::string("render: shader does not compile: ") + log);
    }
    return s;
  };
  const GLuint p = glCreateProgram();
  glAttachShader(p, stage(GL_VERTEX_SHADER, vs));
  glAttachShader(p, stage(GL_FRAGMENT_SHADER, fs));
  glLinkProgram(p);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("render: shader program does not link");
  return p;
}

// A HUD figure: FormatFixed, right-aligned in `width` characters.
std::string HudNumber(double v, int decimals, size_t width = 0) {
  const std::string s = FormatFixed(v, decimals);
  return s.size() < width ? std::string(width - s.size(), ' ') + s : s;
}

}  // namespace

Camera ParseCamera(const std::string& name) {
  if (name == "chase") return Camera::kChase;
  if (name == "side") return Camera::kSide;
  throw std::invalid_argument("expected a camera chase or side, got '" + name + "'");
}

struct SceneRenderer::Gl {
  OSMesaContext ctx = nullptr;
  GLuint scene_prog = 0, hud_prog = 0, vao = 0, scene_vbo = 0, hud_vao = 0, hud_vbo = 0, atlas = 0;
  std::unique_ptr<HudFont> font;
  std::vector<HudVertex> hud;

  void Text(const HudFont& f, const std::string& s, float x, float y, Rgba c) {
    std::vector<GlyphQuad> q;
    f.Layout(s, x, y, &q);
    for (const GlyphQuad& g : q) {
      const HudVertex a{g.x0, g.y0, g.u0, g.v0, c.r, c.g, c.b, c.a}, b{g.x1, g.y0, g.u1, g.v0, c.r, c.g, c.b, c.a},
          cc{g.x1, g.y1, g.u1, g.v1, c.r, c.g, c.b, c.a}, d{g.x0, g.y1, g.u0, g.v1, c.r, c.g, c.b, c.a};
      hud.insert(hud.end(), {a, b, cc, a, cc, d});
    }
  }
  void Rect(float x0, float y0, float x1, float y1, Rgba c) {
    const HudVertex a{x0, y0, -1, 0, c.r, c.g, c.b, c.a}, b{x1, y0, -1, 0, c.r, c.g, c.b, c.a},
        cc{x1, y1, -1, 0, c.r, c.g, c.b, c.a}, d{x0, y1, -1, 0, c.r, c.g, c.b, c.a};
    hud.insert(hud.end(), {a, b, cc, a, cc, d});
  }
};

SceneRenderer::SceneRenderer(int width_px, int height_px, Camera camera)
    : width_(width_px), height_(height_px), camera_(camera), gl_(std::make_unique<Gl>()) {
  if (width_ < 16 || height_ < 16 || width_ > 8192 || height_ > 8192) {
    throw std::invalid_argument("expected a frame size between 16x16 and 8192x8192, got " +
                                std::to_string(width_) + "x" + std::to_string(height_));
  }
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  gl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!gl_->ctx) throw std::runtime_error("render: OSMesa cannot create a 3.3 core context");
  pixels_.resize(static_cast<size_t>(width_) * height_ * 4);
  if (!OSMesaMakeCurrent(gl_->ctx, pixels_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    OSMesaDestroyContext(gl_->ctx);
    throw std::runtime_error("render: OSMesaMakeCurrent failed");
  }
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 at the top, as video frames and PNGs want

  gl_->scene_prog = Compile(kSceneVs, kSceneFs);
  gl_->hud_prog = Compile(kHudVs, kHudFs);
  glGenVertexArrays(1, &gl_->vao);
  glGenBuffers(1, &gl_->scene_vbo);
  glBindVertexArray(gl_->vao);
  glBindBuffer(GL_ARRAY_BUFFER, gl_->scene_vbo);
  const auto sv = static_cast<GLsizei>(sizeof(SceneVertex));
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sv, reinterpret_cast<void*>(0));
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sv, reinterpret_cast<void*>(3 * sizeof(float)));
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sv, reinterpret_cast<void*>(6 * sizeof(float)));
  for (GLuint i = 0; i < 3; ++i) glEnableVertexAttribArray(i);
  glGenVertexArrays(1, &gl_->hud_vao);
  glGenBuffers(1, &gl_->hud_vbo);
  glBindVertexArray(gl_->hud_vao);
  glBindBuffer(GL_ARRAY_BUFFER, gl_->hud_vbo);
  const auto hv = static_cast<GLsizei>(sizeof(HudVertex));
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, hv, reinterpret_cast<void*>(0));
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, hv, reinterpret_cast<void*>(2 * sizeof(float)));
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, hv, reinterpret_cast<void*>(4 * sizeof(float)));
  for (GLuint i = 0; i < 3; ++i) glEnableVertexAttribArray(i);

  // One atlas for both sizes would blur one of them; two bakes side by side would
  // need a packer: the HUD uses one size and the distance labels the same font.
  const float px = std::max(11.0f, std::round(20.0f * static_cast<float>(height_) / 720.0f));
  gl_->font = std::make_unique<HudFont>(MIXSIM_FONT_FILE, px);
  glGenTextures(1, &gl_->atlas);
  glBindTexture(GL_TEXTURE_2D, gl_->atlas);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, HudFont::kAtlasSize, HudFont::kAtlasSize, 0, GL_RED,
               GL_UNSIGNED_BYTE, gl_->font->atlas().data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glViewport(0, 0, width_, height_);
}

SceneRenderer::~SceneRenderer() {
  if (gl_ && gl_->ctx) OSMesaDestroyContext(gl_->ctx);
}

const std::vector<std::uint8_t>& SceneRenderer::Render(const FrameState& f) {
  Gl& g = *gl_;
  if (OSMesaGetCurrentContext() != g.ctx) OSMesaMakeCurrent(g.ctx, pixels_.data(), GL_UNSIGNED_BYTE, width_, height_);
  const size_t n = f.p_m.size();
  const double front = n ? f.p_m.front() : 0.0, back = n ? f.p_m.back() - kCarLength : 0.0;
  // Everything is drawn relative to a focus point near the platoon: floats lose
  // centimetres at kilometres.
  const float aspect = static_cast<float>(width_) / static_cast<float>(height_);
  // The side view frames the whole platoon while it is compact; once it stretches out
  // it frames the HV and the AV ahead of it, where the uncertain interaction is.
  auto side_distance = [aspect](double span_m) {
    return std::max(22.0f, 1.05f * static_cast<float>(span_m) / aspect / 0.63f);
  };
  double side_front = front;
  if (n >= 2 && side_distance(front - back) > 70.0f) side_front = f.p_m[n - 2];
  const double x0 = camera_ == Camera::kChase ? back : 0.5 * (side_front + back);
  const std::unique_ptr<Road> road = f.track ? TrackRoad(*f.track, x0) : StraightRoad(x0);
  // Vehicles keep to the right-hand lane of the straight road; on a track they drive
  // its centreline, at their logged offset when the run has one.
  const float default_lane = road->TwoLanes() ? kLaneY : 0.0f;
  auto lane = [&f, default_lane](size_t v) {
    const bool logged = f.track && v < f.lateral_m.size() && !std::isnan(f.lateral_m[v]);
    return logged ? static_cast<float>(f.lateral_m[v]) : default_lane;
  };

  // Behind and above the HV along its heading, or beside the platoon, square to the road.
  Mat4 view;
  if (camera_ == Camera::kChase) {
    const Frame hv = road->FrameAt(x0, n ? lane(n - 1) : default_lane);
    view = LookAt(hv.Point({-17.0f, 2.0f, 7.5f}), hv.Point({30.0f, 0.0f, 0.0f}), {0, 0, 1});
  } else {
    const float dist = std::min(70.0f, side_distance(side_front - back));
    const Frame mid = road->FrameAt(x0, n ? lane(n - 1) : default_lane);
    view = LookAt(mid.Point({0, -dist, 0.2f * dist + 1.5f}), mid.Point({0, 0, 0.5f}), {0, 0, 1});
  }
  const Mat4 mvp = Mul(Perspective(0.61f, aspect, 0.5f, 3000.0f), view);

  Mesh opaque, translucent;
  road->Surface(&opaque);
  const std::vector<double> labels = RoadMarks(*road, x0, &opaque);
  for (size_t v = 0; v < n; ++v) {
    const bool hv = v + 1 == n;
    road->Car(&opaque, f.p_m[v], lane(v), hv ? kHvColour : v == 0 ? kLeaderColour : kAvColour);
  }
  if (f.plan) {
    for (size_t v = 0; v < f.plan->size() && v < n; ++v) {
      const PlanTrack& tr = (*f.plan)[v];
      const bool hv = v + 1 == n;
      const float y = lane(v);
      if (hv && !tr.p_m.empty()) {  // the whole envelope over the horizon, faintly
        double lo = tr.p_m[0], hi = tr.p_m[0];
        for (size_t i = 0; i < tr.p_m.size(); ++i) {
          lo = std::min(lo, tr.p_m[i] - 2.0 * tr.std_m[i]);
          hi = std::max(hi, tr.p_m[i] + 2.0 * tr.std_m[i]);
        }
        road->Band(&translucent, lo, hi, y - 1.6f, y + 1.6f, 0.015f, {1.0f, 0.55f, 0.1f, 0.18f});
      }
      for (size_t i = 0; i < tr.p_m.size(); ++i) {
        const double p = tr.p_m[i];
        if (hv) {
          // Mean ± 2σ, one translucent slab per step: overlaps darken where the steps agree.
          const float s2 = static_cast<float>(2.0 * tr.std_m[i]);
          road->Patch(&translucent, p, -s2, s2, 0.1f, y - 1.6f, y + 1.6f, 0.02f + 0.001f * i,
                      {1.0f, 0.55f, 0.1f, 0.2f});
          // Its epistemic part (what the controller has not yet learned), in violet inside.
          if (i < tr.epistemic_std_m.size() && tr.epistemic_std_m[i] > 0.0) {
            const float e2 = static_cast<float>(2.0 * tr.epistemic_std_m[i]);
            road->Patch(&translucent, p, -e2, e2, 0.1f, y - 0.8f, y + 0.8f, 0.025f + 0.001f * i,
                        {0.45f, 0.25f, 0.75f, 0.3f});
          }
          road->Patch(&translucent, p, -0.12f, 0.12f, 0.0f, y - 1.6f, y + 1.6f, 0.03f, {1.0f, 0.7f, 0.2f, 0.55f});
        } else {
          const Rgba c = v == 0 ? kLeaderColour : kAvColour;
          road->Patch(&translucent, p, -0.25f, 0.25f, 0.0f, y - 0.9f, y + 0.9f, 0.04f, {c.r, c.g, c.b, 0.35f});
        }
      }
    }
  }

  glClearColor(0.62f, 0.75f, 0.90f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glUseProgram(g.scene_prog);
  glUniformMatrix4fv(glGetUniformLocation(g.scene_prog, "mvp"), 1, GL_FALSE, mvp.data());
  glBindVertexArray(g.vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.scene_vbo);
  // Road markings are coplanar with the asphalt: a polygon offset keeps them on top.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-1.0f, -1.0f);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(opaque.v.size() * sizeof(SceneVertex)), opaque.v.data(),
               GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(opaque.v.size()));
  glDisable(GL_POLYGON_OFFSET_FILL);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  if (!translucent.v.empty()) {
    glDepthMask(GL_FALSE);
    // Further forward than the markings: at grazing angles the road's own offset
    // would otherwise hide overlays a few centimetres above it.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-4.0f, -4.0f);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(translucent.v.size() * sizeof(SceneVertex)),
                 translucent.v.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(translucent.v.size()));
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDepthMask(GL_TRUE);
  }

  // HUD.
  g.hud.clear();
  const HudFont& font = *g.font;
  const float lh = font.pixel_height() * 1.25f, pad = font.pixel_height() * 0.6f;
  const float w = static_cast<float>(width_), h = static_cast<float>(height_);
  for (double x : labels) {  // distance labels, projected beside the road
    const Vec3 at = road->Point(x, -road->EdgeY() - 1.6f, 0.0f);
    const float p[4] = {at.x, at.y, at.z, 1.0f};
    float c[4] = {0, 0, 0, 0};
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) c[r] += mvp[k * 4 + r] * p[k];
    if (c[3] <= 0.5f || c[3] > 250.0f) continue;  // far labels pile up at the horizon
    const float sx = (c[0] / c[3] * 0.5f + 0.5f) * w, sy = (0.5f - c[1] / c[3] * 0.5f) * h;
    if (sx < -100 || sx > w + 100 || sy < 0 || sy > h) continue;
    const std::string s = std::to_string(std::lround(x)) + " m";
    g.Text(font, s, sx - font.Width(s) / 2, sy, {1, 1, 0.85f, 0.9f});
  }
  std::vector<std::pair<std::string, Rgba>> lines;
  const Rgba text{1, 1, 1, 1}, warn{1.0f, 0.45f, 0.4f, 1};
  lines.push_back({"t = " + HudNumber(f.t_s, 1) + " s", text});
  for (size_t v = 0; v < n; ++v) {
    lines.push_back({f.vehicles[v] + "  " + HudNumber(f.v_mps[v], 2, 5) + " m/s", v + 1 == n ? Rgba{1, 0.75f, 0.45f, 1}
                                                                                       : Rgba{0.7f, 0.85f, 1, 1}});
  }
  for (size_t i = 0; i < f.gap_m.size() && i + 1 < n; ++i) {
    const bool below = f.delta_m > 0 && f.gap_m[i] < f.delta_m;
    lines.push_back({"gap " + f.vehicles[i] + "-" + f.vehicles[i + 1] + "  " + HudNumber(f.gap_m[i], 2, 5) + " m",
                     below ? warn : text});
  }
  lines.push_back({(f.controller.empty() ? std::string("controller") : f.controller) + "  solve " +
                       (std::isnan(f.controller_time_s) ? std::string("-") : HudNumber(1e3 * f.controller_time_s, 2)) +
                       " ms",
                   text});
  float panel_w = 0;
  for (const auto& l : lines) panel_w = std::max(panel_w, font.Width(l.first));
  g.Rect(pad * 0.5f, pad * 0.5f, pad * 1.5f + panel_w, pad + lh * static_cast<float>(lines.size()), {0, 0, 0, 0.5f});
  for (size_t i = 0; i < lines.size(); ++i) {
    g.Text(font, lines[i].first, pad, pad + font.pixel_height() * 0.8f + lh * static_cast<float>(i), lines[i].second);
  }
  // Legend, bottom right.
  const std::string legend = f.delta_m > 0 ? "Δ = " + HudNumber(f.delta_m, 0) + " m   HV prediction ±2σ" : "HV prediction ±2σ";
  const float lw = font.Width(legend);
  g.Rect(w - lw - 2.5f * pad, h - lh - pad, w - 0.5f * pad, h - 0.5f * pad, {0, 0, 0, 0.5f});
  g.Rect(w - lw - 2.1f * pad, h - lh * 0.85f - 0.5f * pad, w - lw - 1.4f * pad, h - 0.9f * pad,
         {1.0f, 0.55f, 0.1f, 0.7f});
  g.Text(font, legend, w - lw - pad, h - 0.5f * pad - lh * 0.3f, text);

  glDisable(GL_DEPTH_TEST);
  glUseProgram(g.hud_prog);
  glUniform2f(glGetUniformLocation(g.hud_prog, "screen"), w, h);
  glUniform1i(glGetUniformLocation(g.hud_prog, "atlas"), 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, g.atlas);
  glBindVertexArray(g.hud_vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.hud_vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.hud.size() * sizeof(HudVertex)), g.hud.data(),
               GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(g.hud.size()));
  glDisable(GL_BLEND);
  glFinish();  // the pixels are only complete once llvmpipe's threads are done
  return pixels_;
}

}  // namespace mixsim::render
