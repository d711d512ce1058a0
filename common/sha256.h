#pragma once

#include <string>
#include <string_view>

namespace mixsim {

// SHA-256 (FIPS 180-4) of `data` as 64 lower-case hex digits, the same as
// `sha256sum` prints, so users can check a manifest against a file.
std::string Sha256Hex(std::string_view data);

}  // namespace mixsim
