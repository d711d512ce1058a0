#include "sim/run_diff.h"

#include <filesystem>
#include <vector>

#include "common/csv.h"
#include "common/reproducibility.h"
#include "common/run_files.h"
#include "common/text_file.h"
#include "sim/metric_list.h"

namespace mixsim {
namespace {

namespace rf = run_files;

std::string In(const std::string& dir, const char* file) { return (std::filesystem::path(dir) / file).string(); }

std::string Read(const std::string& dir, const char* file) { return ReadTextFile(In(dir, file), "cannot read the file"); }

// The set-up both runs must share: a run of another world, seed or controller differs
// by design, not by the machine.
std::optional<std::string> SameSetUp(const rf::Manifest& a, const std::string& a_dir, const rf::Manifest& e,
                                     const std::string& e_dir) {
  auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : " ") + x;
    return "[" + s + "]";
  };
  const struct {
    const char* key;
    std::string a, e;
  } fields[] = {
      {"world_sha256", a.world_sha256, e.world_sha256},
      {"overrides", join(a.overrides), join(e.overrides)},
      {"seed", std::to_string(a.seed), std::to_string(e.seed)},
      {"plant", a.plant, e.plant},
      {"controller_name", a.controller_name, e.controller_name},
  };
  for (const auto& f : fields) {
    if (f.a != f.e) {
      return In(a_dir, rf::kManifestJson) + ": " + f.key + ": expected " + f.e + " (" + In(e_dir, rf::kManifestJson) +
             "), got " + f.a + ": the runs are of different set-ups";
    }
  }
  return std::nullopt;
}

}  // namespace

repro::Precision PlantPrecision(const std::string& plant) {
  return plant == "bullet" ? repro::Precision::kSingle : repro::Precision::kDouble;
}

RunDiff DiffRunDirectories(const std::string& actual_dir, const std::string& expected_dir) {
  RunDiff d;
  const rf::Manifest am = rf::ParseManifest(Read(actual_dir, rf::kManifestJson), In(actual_dir, rf::kManifestJson));
  const rf::Manifest em =
      rf::ParseManifest(Read(expected_dir, rf::kManifestJson), In(expected_dir, rf::kManifestJson));
  d.difference = SameSetUp(am, actual_dir, em, expected_dir);
  if (d.difference) return d;
  const repro::Precision precision = PlantPrecision(em.plant);
  d.byte_identical = true;

  std::vector<const char*> csvs = {rf::kTrajectoryCsv};
  const bool a_plan = std::filesystem::exists(In(actual_dir, rf::kPlanCsv));
  const bool e_plan = std::filesystem::exists(In(expected_dir, rf::kPlanCsv));
  if (a_plan != e_plan) {
    d.byte_identical = false;
    d.difference = In(actual_dir, rf::kPlanCsv) + ": expected " + (e_plan ? "a plan" : "no plan") + " (" +
                   In(expected_dir, rf::kPlanCsv) + "), got " + (a_plan ? "one" : "none");
    return d;
  }
  if (a_plan) csvs.push_back(rf::kPlanCsv);
  for (const char* name : csvs) {
    const std::string a = Read(actual_dir, name), e = Read(expected_dir, name);
    d.byte_identical = d.byte_identical && a == e;
    const CsvTable at = CsvTable::Parse(a, In(actual_dir, name));
    const CsvTable et = CsvTable::Parse(e, In(expected_dir, name));
    d.summary += std::string(d.summary.empty() ? "" : ", ") + name + " (" + std::to_string(et.num_rows()) +
                 " rows, " + std::to_string(et.num_columns()) + " columns)";
    if (name == std::string(rf::kTrajectoryCsv)) d.largest = repro::LargestCsvDifferences(at, et, precision);
    d.difference = repro::CompareCsv(at, et, /*all_rows=*/true, precision);
    if (d.difference) {
      d.byte_identical = false;
      return d;
    }
  }
  const std::string ajs = Read(actual_dir, rf::kMetricsJson), ejs = Read(expected_dir, rf::kMetricsJson);
  d.difference = repro::CompareJson(ajs, In(actual_dir, rf::kMetricsJson), ejs, In(expected_dir, rf::kMetricsJson),
                                    WallClockMetricKeys(), precision);
  for (auto& l : repro::LargestJsonDifferences(ajs, ejs, WallClockMetricKeys(), precision)) {
    l.name = std::string(rf::kMetricsJson) + ": " + l.name;
    d.largest.push_back(std::move(l));
  }
  d.summary += std::string(", ") + rf::kMetricsJson + " (but its wall-clock times)";
  if (d.difference) d.byte_identical = false;
  return d;
}

}  // namespace mixsim
