// Draws one frame of a run off-screen with OSMesa (llvmpipe; no display, no GPU):
// the road, the vehicles, the HV's predicted band and the AVs' planned positions,
// and a HUD. One renderer owns one GL context; frames come out as top-down RGBA.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/run_log.h"

namespace mixsim::render {

enum class Camera { kChase, kSide };
// "chase" or "side"; throws std::invalid_argument otherwise.
Camera ParseCamera(const std::string& name);

class SceneRenderer {
 public:
  // Throws std::runtime_error when OSMesa cannot give a 3.3 core context.
  SceneRenderer(int width_px, int height_px, Camera camera);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Renders `frame`; the returned pixels (width*height*4, row 0 at the top) stay valid
  // until the next call.
  const std::vector<std::uint8_t>& Render(const FrameState& frame);
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Gl;
  int width_, height_;
  Camera camera_;
  std::vector<std::uint8_t> pixels_;
  std::unique_ptr<Gl> gl_;
};

}  // namespace mixsim::render
