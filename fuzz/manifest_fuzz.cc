// manifest.json (common/run_files.h, ParseManifest), and its round trip: what was read
// is written and read again to the same record.
#include <cstdlib>

#include "common/error.h"
#include "common/run_files.h"
#include "fuzz/fuzz_util.h"

namespace rf = mixsim::run_files;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const rf::Manifest m = rf::ParseManifest(std::string(mixsim::fuzz::AsText(data, size)));
    const std::string again = rf::ManifestToJson(m);
    if (rf::ManifestToJson(rf::ParseManifest(again)) != again) std::abort();
  } catch (const mixsim::ConfigError&) {
  }
  return 0;
}
