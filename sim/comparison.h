// `mixsim compare`: the same world run with several controllers, summarised as the
// paper's tables (distances and minimum AV-HV gap: Tables II/III; controller time:
// Table IV).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sim/metrics.h"
#include "sim/world_spec.h"

namespace mixsim {

struct ComparisonEntry {
  std::string controller;
  RunMetrics metrics;
};

// {"<controller>": {metrics...}, ..., "time_ratio": {"<controller>": mean / first's mean}}
std::string ComparisonJson(const WorldSpec& world, const std::vector<ComparisonEntry>& runs);

// Markdown with the two tables, the paper's values where the world lists them.
std::string ComparisonMarkdown(const WorldSpec& world, const std::vector<ComparisonEntry>& runs);

}  // namespace mixsim
