// The gap_learned driver's model file (models/gap_learned/model_file.h).
#include "common/error.h"
#include "fuzz/fuzz_util.h"
#include "models/gap_learned/model_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  MIXSIM_FUZZ_EXPECT_CONFIG_ERROR(
      mixsim::GapLearnedModelFromYaml(mixsim::fuzz::AsText(data, size), "model.yaml"));
  return 0;
}
