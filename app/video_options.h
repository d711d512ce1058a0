// The clip options of `run --video` and `mixsim render`, and the clip of a run that
// has just finished. Everything here reads a run's files; nothing changes what the run
// logged.
#pragma once

#include <map>
#include <string>

#include <CLI/CLI.hpp>

#include "render/clip.h"
#include "sim/output.h"

namespace mixsim {

struct VideoArgs {
  std::string path;  // empty: no clip
  int fps = 30;
  std::string size = "1280x720";
  std::string camera = "chase";
};
// --video, --fps, --size, --camera; `required` makes --video mandatory, otherwise the
// others need --video.
void AddVideoOptions(CLI::App* cmd, VideoArgs* v, bool required);
render::ClipOptions ClipOptionsOf(const VideoArgs& v);

// Throws ConfigError "--video PATH: ..." unless PATH ends in .mp4 and can be written:
// for `render` (`in_run` false) and an absolute `run --video`, its directory exists and
// is writable and PATH is not a directory, nor an existing file without `force`; a
// relative `run --video` stays inside the run directory (no .., no leading /). Called
// before anything is run or rendered.
void CheckClipPath(const std::string& path, bool in_run, bool force);

// Renders the clip of a finished run (its files in memory) for `mixsim run --video`.
// A relative path is inside the output directory and is written with it (so a failed
// render leaves no run directory, and the manifest lists the clip); an absolute one is
// written there directly. Returns where the clip will be once `out` is committed.
std::string AddRunVideo(const VideoArgs& v, const std::map<std::string, std::string>& files,
                        OutputDirectory* out);

}  // namespace mixsim
