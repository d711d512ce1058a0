// A run's clip: frames at the video rate from simulated time (log rows interpolated),
// so the clip plays in real time whatever the controller's speed.
#pragma once

#include <cstdint>
#include <string>

#include "render/run_log.h"
#include "render/scene_renderer.h"

namespace mixsim::render {

struct ClipOptions {
  int fps = 30;
  int width_px = 1280, height_px = 720;
  Camera camera = Camera::kChase;
};

struct ClipStats {
  std::int64_t frames = 0;
  // Wall clock spent in each; they overlap (encoding runs on its own thread).
  double render_s = 0.0, encode_s = 0.0;
};

// Frames at t = t_0 + k / fps for k = 0 .. floor((t_end - t_0) * fps): the first and the final state
// are both shown, so the clip lasts frames / fps seconds.
std::int64_t ClipFrames(const RunLog& log, int fps);
// The same for a run of `span_s` seconds.
std::int64_t ClipFrames(double span_s, int fps);
// Throws ConfigError "--fps N: ..." for a clip of more than limits::kMaxClipFrames.
void CheckClipFrames(double span_s, int fps);

// Writes the MP4 to a temporary name beside `path` and renames it into place, so a
// failed render leaves nothing behind. Throws std::runtime_error.
ClipStats RenderClip(const RunLog& log, const std::string& path, const ClipOptions& options);

// Parses "1280x720"; throws std::invalid_argument naming what was expected.
void ParseSize(const std::string& text, int* width_px, int* height_px);

}  // namespace mixsim::render
