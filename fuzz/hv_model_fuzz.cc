// The ARX+GP model file (models/arx_gp/model_file.h), and a prediction from what it read.
#include "common/error.h"
#include "fuzz/fuzz_util.h"
#include "models/arx_gp/model_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  MIXSIM_FUZZ_EXPECT_CONFIG_ERROR(mixsim::HvModelFromYaml(mixsim::fuzz::AsText(data, size), "model.yaml"));
  return 0;
}
