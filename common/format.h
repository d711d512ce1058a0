// Number formatting, one rule each, for every file and table the project writes.
#pragma once

#include <string>

namespace mixsim {

// Shortest decimal text that reads back to the same double (std::to_chars): "0" for
// both zeros, "nan", "inf", "-inf" for the non-finite. Locale-independent.
std::string FormatShortest(double v);

// Fixed-point with `decimals` digits after the point ("12.30"); "nan", "inf", "-inf"
// for the non-finite; "-0.00" is printed as "0.00". Locale-independent.
std::string FormatFixed(double v, int decimals);

// `digits` significant digits, %g-style ("1.2e-06", "0.0099"); "nan", "inf", "-inf" for
// the non-finite. Locale-independent.
std::string FormatSignificant(double v, int digits);

// `s` as a double-quoted YAML (and JSON-compatible) scalar: '"' and '\\' escaped.
std::string QuoteYaml(const std::string& s);

}  // namespace mixsim
