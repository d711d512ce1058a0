#include "common/format.h"

#include <charconv>
#include <cmath>

namespace mixsim {
namespace {

const char* NonFinite(double v) { return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf"); }

}  // namespace

std::string FormatShortest(double v) {
  if (!std::isfinite(v)) return NonFinite(v);
  if (v == 0.0) return "0";  // also folds -0 into 0
  char buf[32];
  const auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, p);
}

std::string FormatFixed(double v, int decimals) {
  if (!std::isfinite(v)) return NonFinite(v);
  char buf[400];  // |v| <= 1.8e308: 309 digits, the point, the decimals
  const auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  std::string s(buf, p);
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string FormatSignificant(double v, int digits) {
  if (!std::isfinite(v)) return NonFinite(v);
  if (v == 0.0) return "0";
  char buf[64];
  const auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits);
  return std::string(buf, p);
}

std::string QuoteYaml(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace mixsim
