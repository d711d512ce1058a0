// The reproducibility contract (docs/reliability.md, "Reproducibility"): the same build
// on the same machine writes the same bytes; on another machine of the project's kind
// every number of a run agrees with this one within the tolerance of its unit, given
// here once. Names carry their unit as a suffix (`hv_p_m`, `max_decel_mps2`), so the
// tolerance of a trajectory column or a metric follows from its name.
//
// The tolerances are 30 to 100 times the largest difference measured between a CPU's
// fast libm paths and the generic ones over every shipped world (the table in
// docs/reliability.md); a field without a known unit (a count, a status, a name) must
// be equal.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "common/csv.h"

namespace mixsim::repro {

// The precision a run's numbers are computed in: the kinematic plant is double precision
// throughout; Debian's Bullet is single precision (a float's last bit at 650 m is 6e-5 m),
// so a Bullet run's tolerances are kSingleScale times the double ones.
enum class Precision { kDouble, kSingle };
inline constexpr double kSingleScale = 1e3;

// The absolute tolerance for a quantity named `name` (its unit suffix decides) in a run
// of `precision`, 0 for a field that must be equal.
double Tolerance(std::string_view name, Precision precision = Precision::kDouble);

// Whether `actual` equals `expected` within `tolerance`: two numbers within it, or two
// texts that are the same.
bool FieldsAgree(std::string_view actual, std::string_view expected, double tolerance);

// Compares the CSV `actual` with `expected`, where `expected` may hold a subset of the
// columns and of the rows (a golden file): rows are matched by their first column's
// text (t_s), every column of `expected` must be in `actual`, and every field must
// agree within Tolerance(column). When `all_rows` is set the two must also have the same
// rows, in the same order (two runs of one world). Returns the first disagreement as
//   "trajectory.csv:413:11: hv_p_m at t_s = 41.2: expected 1234.5 within 1e-06
//    (golden.csv:43:11), got 1234.6 (off by 0.1)"
// or nothing when they agree.
std::optional<std::string> CompareCsv(const CsvTable& actual, const CsvTable& expected,
                                      bool all_rows, Precision precision = Precision::kDouble);

// Compares two JSON documents (metrics.json, comparison.json) key by key: the same keys
// and types, numbers within the Tolerance of the innermost key with a unit (min_ttc_s.av1_av2:
// min_ttc_s's; first_collision.impact_speed_mps: its own), everything else equal.
// Top-level keys in `skip` (the wall-clock measurements) are left out. Returns the
// first disagreement ("metrics.json: min_ttc_s.av2_hv: expected 1.44 within 1e-06
// (golden.json), got 1.45 (off by 0.01)") or nothing. Throws ConfigError for text that
// is not JSON.
std::optional<std::string> CompareJson(const std::string& actual, const std::string& actual_source,
                                       const std::string& expected, const std::string& expected_source,
                                       const std::set<std::string>& skip,
                                       Precision precision = Precision::kDouble);

// The largest difference of each numeric field between two runs of one world: a
// trajectory column (rows in order) or a flattened JSON key ("min_ttc_s.av2_hv"), with
// where it happened (the row's first field) and the field's tolerance. Fields that are
// equal everywhere are left out; non-numbers are not measured (CompareCsv says whether
// they agree). For measuring the contract (docs/reliability.md) and `mixsim diff --report`.
struct LargestDifference {
  std::string name;
  double abs = 0.0;
  std::string at;  // "t_s = 41.2", or empty for a JSON key
  double tolerance = 0.0;
};
std::vector<LargestDifference> LargestCsvDifferences(const CsvTable& a, const CsvTable& b, Precision precision);
std::vector<LargestDifference> LargestJsonDifferences(const std::string& a, const std::string& b,
                                                      const std::set<std::string>& skip, Precision precision);

}  // namespace mixsim::repro
