// The CLI's rendering side: `run --video`, `mixsim render`, `mixsim plot`, and the
// plots and report.html of `mixsim compare`. Everything here reads a run's files;
// nothing changes what the run logged.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "sim/output.h"

namespace mixsim {

struct VideoArgs {
  std::string path;  // empty: no clip
  int fps = 30;
  std::string size = "1280x720";
  std::string camera = "chase";
};
// --video, --fps, --size, --camera; `required` makes --video mandatory.
void AddVideoOptions(CLI::App* cmd, VideoArgs* v, bool required);

// Renders the clip of a finished run (its files in memory) for `mixsim run --video`.
// A relative path is inside the output directory and is written with it (so a failed
// render leaves no run directory); an absolute one is written there, through a
// temporary name. Returns where the clip will be once `out` is committed.
std::string AddRunVideo(const VideoArgs& v, const std::map<std::string, std::string>& files,
                        OutputDirectory* out);

// `mixsim render RUN_DIR --video clip.mp4`: the clip of an existing run, path
// relative to the working directory.
int RenderCommand(const std::string& run_dir, const VideoArgs& v, bool quiet);

// `mixsim plot DIR`: DIR/plots/*.png for a run or a comparison directory.
int PlotCommand(const std::string& dir, bool quiet);

// For `mixsim compare`: plots/*.png and report.html, written into `out` with the rest.
void AddComparisonFigures(const std::vector<std::pair<std::string, std::map<std::string, std::string>>>& runs,
                          const std::string& comparison_json, const std::string& report_md,
                          OutputDirectory* out);

}  // namespace mixsim
