// render_bench: the clip of a whole run, rendered and encoded, timed, with peak memory.
//
//   render_bench [WORLD] [--camera chase|side] [--fps 30] [--size 1280x720] [--out clip.mp4]
//   (default worlds/emergency_braking.yaml: 130 s, 3901 frames at 30 fps)
//
// The world is simulated first (with plan.csv, so the HV band and planned markers are
// drawn) and not timed; then the clip is rendered from the in-memory logs as
// `mixsim run --video` does. Targets (issue 5): <= 60 s wall, <= 500 MB peak RSS.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "render/clip.h"
#include "render/run_log.h"
#include "sim/plugin_loader.h"
#include "sim/runner.h"
#include "sim/world_loader.h"

int main(int argc, char** argv) {
  using namespace mixsim;
  std::string world_file = std::string(MIXSIM_SOURCE_DIR) + "/worlds/emergency_braking.yaml";
  std::string out = (std::filesystem::temp_directory_path() / "mixsim_render_bench.mp4").string();
  render::ClipOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--camera" && has_value) {
      o.camera = render::ParseCamera(argv[++i]);
    } else if (a == "--fps" && has_value) {
      o.fps = std::atoi(argv[++i]);
    } else if (a == "--size" && has_value) {
      render::ParseSize(argv[++i], &o.width_px, &o.height_px);
    } else if (a == "--out" && has_value) {
      out = argv[++i];
    } else if (a[0] != '-') {
      world_file = a;
    } else {
      std::fprintf(stderr, "usage: render_bench [WORLD] [--camera chase|side] [--fps N] [--size WxH] [--out F]\n");
      return 2;
    }
  }
  const WorldSpec world = LoadWorld(world_file, {"output.write_plan=true"});
  const RunResult run = RunWorld(world, PluginSearchPath({MIXSIM_PLUGIN_DIR}));
  const render::RunLog log = render::ParseRunLog(run.files);

  const auto t0 = std::chrono::steady_clock::now();
  const render::ClipStats st = render::RenderClip(log, out, o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("world %s, %.0f s simulated, camera %s, %dx%d at %d fps\n", world.name.c_str(), log.EndTime(),
              o.camera == render::Camera::kChase ? "chase" : "side", o.width_px, o.height_px, o.fps);
  std::printf("frames            %lld (%.2f s of video)\n", static_cast<long long>(st.frames),
              static_cast<double>(st.frames) / o.fps);
  std::printf("render + encode   %.1f s wall (target <= 60 s)   %.1f ms/frame\n", wall,
              1e3 * wall / static_cast<double>(st.frames));
  std::printf("  rendering       %.1f s (main thread)\n", st.render_s);
  std::printf("  encoding        %.1f s (encoder thread, overlapping)\n", st.encode_s);
  std::printf("peak memory       %.0f MB ru_maxrss (target <= 500 MB)\n", ru.ru_maxrss / 1024.0);
  std::printf("clip              %s, %.1f MB\n", out.c_str(), std::filesystem::file_size(out) / 1e6);
  return 0;
}
