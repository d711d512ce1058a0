// Errors in user input (world files, controller parameters, model files, CSV logs).
// Bad input throws ConfigError; the CLI prints what() and exits with code 2.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace mixsim {

// Where a value sits in a source file; line and col are 1-based, 0 when unknown.
struct SourceMark {
  std::string file;
  int line = 0;
  int col = 0;
};

// "file:line:col: key.path: what" (the position parts are dropped when unknown).
std::string FormatConfigError(const SourceMark& mark, std::string_view key_path,
                              std::string_view what);

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const SourceMark& mark, std::string_view key_path, std::string_view what)
      : std::runtime_error(FormatConfigError(mark, key_path, what)) {}
  explicit ConfigError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace mixsim
