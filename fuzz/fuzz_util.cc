#include "fuzz/fuzz_util.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#ifndef MIXSIM_SOURCE_DIR
#error "MIXSIM_SOURCE_DIR must name the source tree"
#endif

namespace mixsim::fuzz {
namespace fs = std::filesystem;
namespace {

std::string g_dir;

void RemoveDir() {
  std::error_code ec;
  if (!g_dir.empty()) fs::remove_all(g_dir, ec);
}

}  // namespace

const std::string& TempDir(bool with_shipped_files) {
  if (!g_dir.empty()) return g_dir;
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/mixsim-fuzz-XXXXXX";
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed: " + pattern);
  g_dir = pattern;
  std::atexit(RemoveDir);
  if (with_shipped_files) {
    // w/worlds/ holds the world; ../ and ../../ both reach a models/ and a data/, as
    // from worlds/ and worlds/paper/ of the source tree.
    fs::create_directories(fs::path(g_dir) / "w" / "worlds");
    for (const char* d : {"models", "data"}) {
      fs::create_directory_symlink(fs::path(MIXSIM_SOURCE_DIR) / d, fs::path(g_dir) / d);
      fs::create_directory_symlink(fs::path(MIXSIM_SOURCE_DIR) / d, fs::path(g_dir) / "w" / d);
    }
    // The small ARX+GP model of the hv_model corpus: the paper worlds' seeds name it
    // instead of models/hv_hitl.yaml, whose exact GP (1633 points) takes seconds to load.
    fs::create_directory_symlink(fs::path(MIXSIM_SOURCE_DIR) / "fuzz" / "corpus" / "hv_model",
                                 fs::path(g_dir) / "fuzz_models");
  }
  return g_dir;
}

std::string WriteTemp(const std::string& name, std::string_view text) {
  const std::string path = (fs::path(TempDir()) / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) throw std::runtime_error("cannot write " + path);
  return path;
}

std::string_view AsText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

std::vector<Part> SplitParts(std::string_view text, std::string_view open, std::string_view close) {
  std::vector<Part> parts(1);
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    const std::string_view line = text.substr(0, nl == std::string_view::npos ? text.size() : nl + 1);
    text.remove_prefix(line.size());
    std::string_view bare = line;
    while (!bare.empty() && (bare.back() == '\n' || bare.back() == '\r')) bare.remove_suffix(1);
    if (bare.size() > open.size() + close.size() && bare.starts_with(open) && bare.ends_with(close)) {
      parts.push_back({std::string(bare.substr(open.size(), bare.size() - open.size() - close.size())), ""});
    } else {
      parts.back().text += line;
    }
  }
  return parts;
}

}  // namespace mixsim::fuzz
