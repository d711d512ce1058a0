// Reading and writing an IdmParams map, shared by the world's hv.driver keys and the
// model file's profiles, so both spell and check the keys the same way.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "common/params.h"
#include "models/idm/idm_driver.h"

namespace mixsim {

// Reads the eight IDM keys (v0_mps, time_gap_s, s0_m, a_max_mps2, b_comf_mps2,
// reaction_s, lag_s, departure_s). `required`: every key must be present (a model
// file); otherwise a missing key keeps `defaults`' value (a world file).
IdmParams ReadIdmParams(ParamReader* r, const IdmParams& defaults, bool required);

// The eight keys, in the order above (and of the model file).
inline constexpr std::array<std::string_view, 8> kIdmParamKeys = {
    "v0_mps", "time_gap_s", "s0_m", "a_max_mps2", "b_comf_mps2", "reaction_s", "lag_s", "departure_s"};
// The field of `p` named `key`; throws std::invalid_argument for a name not in kIdmParamKeys.
double* IdmParamRef(IdmParams* p, std::string_view key);
double IdmParamValue(const IdmParams& p, std::string_view key);
bool IsIdmParamKey(std::string_view key);

// "{v0_mps: 31.03, time_gap_s: ...}", shortest round-trip numbers.
std::string IdmParamsFlow(const IdmParams& p);

}  // namespace mixsim
