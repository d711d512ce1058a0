#include "models/idm/idm_params_io.h"

#include <stdexcept>

#include "common/format.h"

namespace mixsim {

IdmParams ReadIdmParams(ParamReader* r, const IdmParams& defaults, bool required) {
  auto get = [&](const char* key, double def, bool positive, const char* what) {
    if (required) r->Require(key, what);
    return positive ? r->PositiveDouble(key, def) : r->Double(key, def, 0.0);
  };
  IdmParams p;
  p.v0_mps = get("v0_mps", defaults.v0_mps, true, "the desired speed in m/s");
  p.time_gap_s = get("time_gap_s", defaults.time_gap_s, false, "the time gap T in s");
  p.s0_m = get("s0_m", defaults.s0_m, false, "the standstill gap in m");
  p.a_max_mps2 = get("a_max_mps2", defaults.a_max_mps2, true, "the IDM's maximum acceleration in m/s^2");
  p.b_comf_mps2 = get("b_comf_mps2", defaults.b_comf_mps2, true, "the comfortable deceleration in m/s^2");
  p.reaction_s = get("reaction_s", defaults.reaction_s, false, "the reaction delay in s");
  p.lag_s = get("lag_s", defaults.lag_s, true, "the actuation lag in s");
  p.departure_s = get("departure_s", defaults.departure_s, false, "the departure reaction time in s");
  return p;
}

double* IdmParamRef(IdmParams* p, std::string_view key) {
  if (key == "v0_mps") return &p->v0_mps;
  if (key == "time_gap_s") return &p->time_gap_s;
  if (key == "s0_m") return &p->s0_m;
  if (key == "a_max_mps2") return &p->a_max_mps2;
  if (key == "b_comf_mps2") return &p->b_comf_mps2;
  if (key == "reaction_s") return &p->reaction_s;
  if (key == "lag_s") return &p->lag_s;
  if (key == "departure_s") return &p->departure_s;
  throw std::invalid_argument("unknown IDM key '" + std::string(key) + "'");
}

double IdmParamValue(const IdmParams& p, std::string_view key) {
  IdmParams copy = p;
  return *IdmParamRef(&copy, key);
}

bool IsIdmParamKey(std::string_view key) {
  for (std::string_view k : kIdmParamKeys) {
    if (k == key) return true;
  }
  return false;
}

std::string IdmParamsFlow(const IdmParams& p) {
  return "{v0_mps: " + FormatShortest(p.v0_mps) + ", time_gap_s: " + FormatShortest(p.time_gap_s) +
         ", s0_m: " + FormatShortest(p.s0_m) + ", a_max_mps2: " + FormatShortest(p.a_max_mps2) +
         ", b_comf_mps2: " + FormatShortest(p.b_comf_mps2) + ", reaction_s: " + FormatShortest(p.reaction_s) +
         ", lag_s: " + FormatShortest(p.lag_s) + ", departure_s: " + FormatShortest(p.departure_s) + "}";
}

}  // namespace mixsim
