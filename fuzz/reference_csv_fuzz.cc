// Reference speed profiles (sim/reference.h, ReadProfileCsv), then both interpolations
// the loader builds from them, evaluated at and between the samples.
#include <cmath>
#include <cstdlib>

#include "common/error.h"
#include "fuzz/fuzz_util.h"
#include "sim/reference.h"

namespace {

void Check(const mixsim::ReferenceProfile& p, const mixsim::ProfileSamples& s) {
  for (std::size_t i = 0; i < s.t_s.size(); ++i) {
    for (double t : {s.t_s[i], s.t_s[i] - 0.5, s.t_s[i] + 0.5}) {
      if (!std::isfinite(p.At(t))) std::abort();  // finite samples must give finite speeds
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mixsim::fuzz::WriteTemp("reference.csv", mixsim::fuzz::AsText(data, size));
  try {
    const mixsim::ProfileSamples s = mixsim::ReadProfileCsv(path);
    Check(mixsim::ReferenceProfile::Linear(s.t_s, s.v_mps), s);
    Check(mixsim::ReferenceProfile::Pchip(s.t_s, s.v_mps), s);
  } catch (const mixsim::ConfigError&) {
  }
  return 0;
}
