// The ARX+GP model file (format mixsim-hv-model, version 1): ARX coefficients, kernel
// hyperparameters, the exact GP's training set and the FITC inducing inputs Z. FITC's
// w and B are NOT stored: they are recomputed from Z, the training set and the
// hyperparameters at load (O(n m^2), milliseconds). One source of truth means a file
// cannot hold a w that disagrees with its Z, and a hand-edited Z takes effect; since
// the numbers are written with shortest round-trip precision, a reloaded model predicts
// bit for bit what the saved one did.
#pragma once

#include <string>
#include <string_view>

#include "models/arx_gp/arx_gp_model.h"

namespace mixsim {

inline constexpr std::string_view kHvModelFormat = "mixsim-hv-model";
inline constexpr int kHvModelVersion = 1;

std::string HvModelToYaml(const HvModel& model);
// Throws ConfigError if the file cannot be written.
void WriteHvModel(const HvModel& model, const std::string& path);
// Strict: wrong format or version, unknown or duplicate keys, wrong shapes, non-numbers
// and non-positive hyperparameters throw ConfigError with "source:line:col: key.path: ...".
HvModel HvModelFromYaml(std::string_view yaml, const std::string& source);
HvModel ReadHvModel(const std::string& path);

}  // namespace mixsim
