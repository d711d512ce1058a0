#include "app/video_options.h"

#include <filesystem>

#include "render/run_log.h"

namespace mixsim {

namespace fs = std::filesystem;

void AddVideoOptions(CLI::App* cmd, VideoArgs* v, bool required) {
  auto* video = cmd->add_option("--video", v->path, "Write an H.264 MP4 clip of the run");
  if (required) video->required();
  cmd->add_option("--fps", v->fps, "Clip frame rate")->capture_default_str()->check(CLI::Range(1, 240));
  cmd->add_option("--size", v->size, "Clip size WIDTHxHEIGHT (even numbers)")
      ->capture_default_str()
      ->check([](const std::string& s) {
        try {
          int w = 0, h = 0;
          render::ParseSize(s, &w, &h);
          return std::string();
        } catch (const std::exception& e) {
          return std::string(e.what());
        }
      });
  cmd->add_option("--camera", v->camera, "Camera: chase or side")
      ->capture_default_str()
      ->check(CLI::IsMember({"chase", "side"}));
}

render::ClipOptions ClipOptionsOf(const VideoArgs& v) {
  render::ClipOptions o;
  o.fps = v.fps;
  render::ParseSize(v.size, &o.width_px, &o.height_px);
  o.camera = render::ParseCamera(v.camera);
  return o;
}

std::string AddRunVideo(const VideoArgs& v, const std::map<std::string, std::string>& files, OutputDirectory* out) {
  const render::RunLog log = render::ParseRunLog(files);
  const fs::path target(v.path);
  if (target.is_absolute()) {
    render::RenderClip(log, target.string(), ClipOptionsOf(v));
    return target.string();
  }
  // Straight into the staging directory: committed with (and only with) the rest of
  // the run, and listed in its manifest.
  const fs::path staged = fs::path(out->staging_dir()) / target;
  fs::create_directories(staged.parent_path());
  render::RenderClip(log, staged.string(), ClipOptionsOf(v));
  return (fs::path(out->dir()) / target).string();
}

}  // namespace mixsim
