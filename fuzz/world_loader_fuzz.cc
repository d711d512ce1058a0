// World files through the loader (sim/world_loader.h), with --set overrides: the input
// is a world file; the lines after a line "#%set" are override assignments, one a line.
// The world is written to <temp>/w/worlds/world.yaml near links to the shipped models/
// and data/ (fuzz_util.h), so the shipped worlds' relative paths resolve.
#include <string>
#include <vector>

#include "common/error.h"
#include "fuzz/fuzz_util.h"
#include "sim/world_loader.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  mixsim::fuzz::TempDir(/*with_shipped_files=*/true);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = mixsim::fuzz::AsText(data, size);
  const std::size_t marker = text.find("\n#%set\n");
  std::vector<std::string> overrides;
  if (marker != std::string_view::npos) {
    std::string_view rest = text.substr(marker + 7);
    while (!rest.empty()) {
      const std::size_t nl = rest.find('\n');
      std::string_view line = rest.substr(0, nl);
      if (!line.empty()) overrides.emplace_back(line);
      rest.remove_prefix(nl == std::string_view::npos ? rest.size() : nl + 1);
    }
  }
  const std::string path = mixsim::fuzz::WriteTemp("w/worlds/world.yaml", text.substr(0, marker));
  MIXSIM_FUZZ_EXPECT_CONFIG_ERROR(mixsim::LoadWorld(path, overrides));
  return 0;
}
