// comparison.json as plot and render read it (common/run_files.h, ComparisonControllers).
#include "common/error.h"
#include "common/run_files.h"
#include "fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  MIXSIM_FUZZ_EXPECT_CONFIG_ERROR(
      mixsim::run_files::ComparisonControllers(std::string(mixsim::fuzz::AsText(data, size))));
  return 0;
}
