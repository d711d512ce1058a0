// Shared by the fuzz targets (fuzz/README.md): a private temporary directory for the
// readers that take a path, and the one rule for what a reader may throw.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mixsim::fuzz {

// A directory of its own under $TMPDIR (or /tmp), made on first use and removed at exit.
// With `with_shipped_files`, it holds links to the source tree's `models` and `data`
// (read only) at <dir>/ and <dir>/w/, so a world at <dir>/w/worlds/ that names
// ../models/... or ../../data/... resolves as worlds/*.yaml and worlds/paper/*.yaml do.
// Nothing else is written anywhere.
const std::string& TempDir(bool with_shipped_files = false);

// Writes `text` to <TempDir()>/<name> (name may contain one directory level) and
// returns the path.
std::string WriteTemp(const std::string& name, std::string_view text);

std::string_view AsText(const std::uint8_t* data, std::size_t size);

// Splits `text` at lines that are exactly `marker` followed by a name; part 0 is what
// comes before the first marker (named ""). "==> trajectory.csv <==" style markers.
struct Part {
  std::string name;
  std::string text;
};
std::vector<Part> SplitParts(std::string_view text, std::string_view open, std::string_view close);

}  // namespace mixsim::fuzz

// The documented error for bad input is ConfigError; anything else escapes and
// libFuzzer reports it (an uncaught exception aborts).
#define MIXSIM_FUZZ_EXPECT_CONFIG_ERROR(...) \
  try {                                      \
    __VA_ARGS__;                             \
  } catch (const ::mixsim::ConfigError&) {   \
  }
