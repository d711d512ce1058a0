// track.csv as render/ reads it (render/run_log.h, ParseTrackCsv), and poses along it.
#include "common/error.h"
#include "fuzz/fuzz_util.h"
#include "render/run_log.h"
#include "render/track.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto track = mixsim::render::ParseTrackCsv(std::string(mixsim::fuzz::AsText(data, size)));
    for (const auto& s : track) {
      mixsim::render::PoseAt(track, s.s_m);
      mixsim::render::PoseAt(track, s.s_m + 0.5);
    }
    mixsim::render::PoseAt(track, -1e9);
    mixsim::render::PoseAt(track, 1e9);
  } catch (const mixsim::ConfigError&) {
  }
  return 0;
}
