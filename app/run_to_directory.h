// One run of a world into a run directory: the world loaded with its overrides, the
// controller run to the end, every file written (the clip too, when asked for) and
// committed with its manifest. `mixsim run` and `mixsim compare` (one call per
// controller) both go through here, and so will the sweeps.
#pragma once

#include <string>
#include <vector>

#include "app/video_options.h"
#include "common/error.h"
#include "sim/metrics.h"
#include "sim/world_spec.h"

namespace mixsim {

struct RunSpec {
  std::string world_file;
  std::vector<std::string> overrides;    // --set key.path=value
  std::string controller;                // empty: the world's own
  SourceMark controller_mark;            // where `controller` was given, for its errors
  std::vector<std::string> plugin_dirs;  // searched before the default plugin path
  std::string out_dir;                   // empty: the world's output.dir
  bool force = false;                    // replace an existing directory
  VideoArgs video;                       // video.path empty: no clip
  bool progress = true;                  // a progress bar on a terminal
};

struct RunOutcome {
  WorldSpec world;  // as run (with the controller of the spec)
  RunMetrics metrics;
  std::string out_dir;
  std::string clip;  // where the clip is; empty without one
};

// Throws ConfigError for bad input (the world, a parameter, the plugin, an existing
// output directory without `force`, the clip's path) before anything is written; a
// failed run leaves no directory behind. A run stopped at an invalid state is written
// and committed like any other: its metrics say so (RunMetrics::invalid_state).
RunOutcome RunToDirectory(const RunSpec& spec);

}  // namespace mixsim
