#include "common/text_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.h"

namespace mixsim {

std::string ReadTextFile(const std::string& path, std::string_view cannot_read) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ConfigError(SourceMark{path, 0, 0}, "", std::string(cannot_read) + "; expected a file, got a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(SourceMark{path, 0, 0}, "", cannot_read);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace mixsim
