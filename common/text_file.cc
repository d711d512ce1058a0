#include "common/text_file.h"

#include <fstream>
#include <sstream>

#include "common/error.h"

namespace mixsim {

std::string ReadTextFile(const std::string& path, std::string_view cannot_read) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(SourceMark{path, 0, 0}, "", cannot_read);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace mixsim
