#include "common/error.h"

namespace mixsim {

std::string FormatConfigError(const SourceMark& mark, std::string_view key_path,
                              std::string_view what) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on chained operator+.
  std::string out;
  out.append(mark.file);
  if (mark.line > 0) {
    out.append(":").append(std::to_string(mark.line));
    out.append(":").append(std::to_string(mark.col));
  }
  if (!out.empty()) out.append(": ");
  if (!key_path.empty()) out.append(key_path).append(": ");
  out.append(what);
  return out;
}

}  // namespace mixsim
