// `mixsim compare`: the same world run with several controllers, summarised as the
// paper's tables (distances and minimum AV-HV gap: Tables II/III; controller time:
// Table IV). Both files come from the metric list (sim/metric_list.h).
#pragma once

#include <string>
#include <vector>

#include "sim/metric_list.h"
#include "sim/metrics.h"
#include "sim/world_spec.h"

namespace mixsim {

struct ComparisonEntry {
  std::string controller;
  RunMetrics metrics;
};

// comparison.json: {"<controller>": {metrics.json's object}, ..., "time_ratio":
// {"<controller>": mean controller time / the first's}}, controllers in run order.
std::string ComparisonJson(const WorldSpec& world, const std::vector<ComparisonEntry>& runs,
                           const std::vector<MetricDef>& metrics = BuiltinMetrics());

// report.md: one table per report section of the metric list, the paper's values
// where the world lists them.
std::string ComparisonMarkdown(const WorldSpec& world, const std::vector<ComparisonEntry>& runs,
                               const std::vector<MetricDef>& metrics = BuiltinMetrics());

}  // namespace mixsim
