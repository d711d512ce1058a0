// A run directory as render/ and plot read it back (render/run_log.h, ParseRunLog):
// trajectory.csv, plan.csv, timing.csv, manifest.json and track.csv. The input holds the
// files one after another, each after a line "==> NAME <==" (as `head *` prints them);
// text before the first such line is trajectory.csv. Then frames at, between and
// outside the logged times, as the renderer asks for them.
#include <map>
#include <string>

#include "common/error.h"
#include "fuzz/fuzz_util.h"
#include "render/run_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::map<std::string, std::string> files;
  for (auto& part : mixsim::fuzz::SplitParts(mixsim::fuzz::AsText(data, size), "==> ", " <==")) {
    files[part.name.empty() ? "trajectory.csv" : part.name] = std::move(part.text);
  }
  try {
    const mixsim::render::RunLog log = mixsim::render::ParseRunLog(files, "run");
    for (const auto& row : log.rows) {
      mixsim::render::FrameAt(log, row.t_s);
      mixsim::render::FrameAt(log, row.t_s + 0.05);
    }
    mixsim::render::FrameAt(log, -1.0);
    mixsim::render::FrameAt(log, log.EndTime() + 1.0);
  } catch (const mixsim::ConfigError&) {
  }
  return 0;
}
