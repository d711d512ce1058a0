#include "models/human_prior.h"

#include <stdexcept>

#include "common/error.h"
#include "models/gap_learned/model_file.h"
#include "models/idm/driver_type.h"
#include "models/idm/model_file.h"

namespace mixsim {
namespace {

IdmParams Profile(const HumanModel& m, const std::string& profile) {
  if (profile == "pooled") return m.pooled;
  const auto it = m.profiles.find(profile);
  if (it != m.profiles.end()) return it->second;
  std::string names = "pooled";
  for (const auto& [name, p] : m.profiles) names += ", " + name;
  throw std::out_of_range("expected one of " + names + ", got '" + profile + "'");
}

}  // namespace

std::shared_ptr<const IdmHuman> ReadHumanPrior(const std::string& path, const std::string& profile) {
  const std::optional<std::string> format = ModelFileFormat(path);
  IdmDriverOptions o;
  if (format == std::string(kHumanModelFormat)) {
    const HumanModel m = ReadHumanModel(path);
    o.params = Profile(m, profile);
    o.limits = m.limits;
    o.ou = m.ou;
    return IdmHumanOf(o, nullptr);
  }
  if (format == std::string(kGapLearnedModelFormat)) {
    auto m = std::make_shared<const GapLearnedModel>(ReadGapLearnedModel(path));
    o.params = Profile(m->nominal, profile);
    o.limits = m->nominal.limits;
    o.ou = m->nominal.ou;
    return IdmHumanOf(o, std::shared_ptr<const AccelerationCorrection>(m, &m->correction));
  }
  throw ConfigError(SourceMark{path, 0, 0}, "",
                    "expected a " + std::string(kHumanModelFormat) + " or " + std::string(kGapLearnedModelFormat) +
                        " file (mixsim train --type idm or gap_learned), got " +
                        (format ? "format '" + *format + "'" : std::string("no format")));
}

}  // namespace mixsim
