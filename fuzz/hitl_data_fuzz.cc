// Driving logs (models/hitl_data.h, ParseHitlRun), and the GP residuals built from them.
#include "common/error.h"
#include "fuzz/fuzz_util.h"
#include "models/arx.h"
#include "models/hitl_data.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const mixsim::HitlRun run = mixsim::ParseHitlRun(mixsim::fuzz::AsText(data, size), "run.csv");
    mixsim::BuildResiduals(mixsim::ArxCoefficients::Paper(), run);
  } catch (const mixsim::ConfigError&) {
  }
  return 0;
}
