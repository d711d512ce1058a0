// The message of the ConfigError that `f` throws, or "(no error)": tests compare it
// with the exact text a user would see.
#pragma once

#include <functional>
#include <string>

#include "common/error.h"

namespace mixsim::test_support {

inline std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace mixsim::test_support
