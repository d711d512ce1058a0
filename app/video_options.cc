#include "app/video_options.h"

#include <unistd.h>

#include <filesystem>

#include "common/error.h"

#include "render/run_log.h"

namespace mixsim {

namespace fs = std::filesystem;

void AddVideoOptions(CLI::App* cmd, VideoArgs* v, bool required) {
  auto* video = cmd->add_option("--video", v->path, "Write an H.264 MP4 clip of the run");
  if (required) video->required();
  auto* fps = cmd->add_option("--fps", v->fps, "Clip frame rate")->capture_default_str()->check(CLI::Range(1, 240));
  auto* size = cmd->add_option("--size", v->size, "Clip size WIDTHxHEIGHT (even numbers)")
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
  auto* camera = cmd->add_option("--camera", v->camera, "Camera: chase or side")
      ->capture_default_str()
      ->check(CLI::IsMember({"chase", "side"}));
  if (!required) {
    for (CLI::Option* o : {fps, size, camera}) o->needs(video);
  }
}

void CheckClipPath(const std::string& path, bool in_run, bool force) {
  const SourceMark at{"--video " + path, 0, 0};
  const fs::path p(path);
  if (p.extension() != ".mp4" || p.stem().empty()) {
    throw ConfigError(at, "", "expected a file name ending in .mp4 (the clip is H.264 in MP4), got '" + path + "'");
  }
  if (in_run && p.is_relative()) {
    const fs::path n = p.lexically_normal();
    if (n.empty() || *n.begin() == "..") {
      throw ConfigError(at, "", "expected a path inside the run directory (or an absolute path), got one outside it");
    }
    return;
  }
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw ConfigError(at, "", "expected a clip in an existing directory, got " +
                                  std::string(fs::exists(dir, ec) ? "a parent that is not a directory"
                                                                  : "no directory " + dir.string()));
  }
  if (access(dir.c_str(), W_OK) != 0) {
    throw ConfigError(at, "", "expected a clip in a writable directory, got the read-only " + dir.string());
  }
  if (fs::is_directory(p, ec)) throw ConfigError(at, "", "expected a clip file, got a directory");
  if (fs::exists(p, ec) && !force) {
    throw ConfigError(at, "", "clip exists; expected a new file, got an existing one (pass --force to replace it)");
  }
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
