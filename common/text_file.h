// Reading a whole input file as text, with the error a user sees when it cannot be read.
#pragma once

#include <string>
#include <string_view>

namespace mixsim {

// The bytes of `path`. Throws ConfigError "path: <cannot_read>" when it cannot be opened.
std::string ReadTextFile(const std::string& path, std::string_view cannot_read);

}  // namespace mixsim
