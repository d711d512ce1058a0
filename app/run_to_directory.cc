#include "app/run_to_directory.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "common/run_files.h"
#include "render/clip.h"
#include "sim/output.h"
#include "sim/plugin_loader.h"
#include "sim/runner.h"
#include "sim/world_loader.h"

namespace mixsim {
namespace {

// A progress bar on stderr, only on a terminal and only once a run has taken a second.
class ProgressBar {
 public:
  explicit ProgressBar(bool wanted) : enabled_(wanted && isatty(STDERR_FILENO) == 1), start_(Clock::now()) {}
  ~ProgressBar() {
    if (shown_) std::fputs("\r\033[K", stderr);
  }
  void operator()(double fraction) {
    if (!enabled_) return;
    const auto now = Clock::now();
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    shown_ = true;
    const int width = 40, filled = static_cast<int>(fraction * width);
    std::string bar(filled, '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r[%s] %5.1f%%", bar.c_str(), 100.0 * fraction);
    std::fflush(stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_ = false, shown_ = false;
  Clock::time_point start_, last_;
};

}  // namespace

RunOutcome RunToDirectory(const RunSpec& spec) {
  RunOutcome o;
  o.world = LoadWorld(spec.world_file, spec.overrides);
  if (!spec.controller.empty()) {
    o.world = o.world.WithController(spec.controller);
    o.world.controller.name_mark = spec.controller_mark;  // a bad name is the caller's argument
  }
  if (!spec.video.path.empty()) {
    CheckClipPath(spec.video.path, true, spec.force);
    render::CheckClipFrames(o.world.duration_s, spec.video.fps);
  }
  o.out_dir = spec.out_dir.empty() ? o.world.output.dir : spec.out_dir;
  OutputDirectory out(o.out_dir, spec.force);  // refuses an existing directory before the run
  RunResult result;
  {
    ProgressBar bar(spec.progress);
    result = RunWorld(o.world, PluginSearchPath(spec.plugin_dirs), [&](double f) { bar(f); });
  }
  for (const auto& [name, content] : result.files) {
    if (name != run_files::kManifestJson) out.Write(name, content);  // Commit writes it
  }
  if (!spec.video.path.empty()) o.clip = AddRunVideo(spec.video, result.files, &out);
  out.SetManifest(result.manifest);
  out.Commit();
  o.metrics = result.metrics;
  return o;
}

}  // namespace mixsim
