#include "common/reproducibility.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/format.h"

namespace mixsim::repro {
namespace {

// Longest suffix first where one ends another (`_m_s` before `_s`, `_mps2` before `_mps`).
const std::vector<std::pair<std::string_view, double>>& Tolerances() {
  static const std::vector<std::pair<std::string_view, double>> t = {
      {"_m_s", 1e-6},      // an integral of a gap over time
      {"_mps3", 1e-3},     // jerks: differences of accelerations over one step
      {"_mps2", 1e-5},     // accelerations
      {"_mps", 1e-6},      // speeds
      {"_rad", 1e-6},      // steering angles
      {"_rpm", 1e-3},      // engine speeds
      {"_throttle", 1e-6}, {"_brake", 1e-6},  // pedal fractions
      {"_m", 1e-6},        // positions, gaps, slack, lateral offsets
      {"_s", 1e-6},        // times: TTC, time below a threshold
      {"_l2", 1e-6}, {"_linf", 1e-6},  // ratios of speed-deviation norms (string stability)
      {"_j", 1.0},         // energies (MJ over a run; sums of force x speed x dt)
  };
  return t;
}

bool EndsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

std::string Quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

std::string Mismatch(std::string_view actual, std::string_view expected, double tolerance,
                     const std::string& expected_where) {
  double a = 0.0, e = 0.0;
  if (tolerance > 0.0 && ParseFiniteDouble(actual, &a) && ParseFiniteDouble(expected, &e)) {
    return "expected " + std::string(expected) + " within " + FormatShortest(tolerance) + " (" +
           expected_where + "), got " + std::string(actual) + " (off by " +
           FormatSignificant(std::abs(a - e), 2) + ")";
  }
  return "expected " + Quoted(expected) + " (" + expected_where + "), got " + Quoted(actual);
}

std::string Where(const SourceMark& m) {
  return m.line > 0 ? m.file + ":" + std::to_string(m.line) + ":" + std::to_string(m.col) : m.file;
}

using Json = nlohmann::ordered_json;

Json ParseJson(const std::string& text, const std::string& source) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw ConfigError(SourceMark{source, 0, 0}, "", std::string("expected JSON: ") + e.what());
  }
}

std::string Text(const Json& j) {
  if (j.is_number_float()) return FormatShortest(j.get<double>());
  return j.dump();
}

// The first disagreement under `path` ("a.b[2]"), or nothing.
std::optional<std::string> CompareValue(const Json& a, const Json& e, const std::string& path,
                                        double tolerance, const std::string& expected_source, Precision precision) {
  if (a.is_number() && e.is_number()) {
    if (FieldsAgree(Text(a), Text(e), tolerance)) return std::nullopt;
    return path + ": " + Mismatch(Text(a), Text(e), tolerance, expected_source);
  }
  if (a.type() != e.type()) {
    return path + ": expected " + Text(e) + " (" + expected_source + "), got " + Text(a);
  }
  if (e.is_object()) {
    for (const auto& [k, v] : e.items()) {
      if (!a.contains(k)) return path + ": expected a key '" + k + "' (" + expected_source + "), got none";
      // A key with a unit of its own (first_collision.impact_speed_mps) sets the
      // tolerance below it; an entry name (min_ttc_s.av1_av2) keeps its parent's.
      const double t = Tolerance(k) > 0.0 ? Tolerance(k, precision) : tolerance;
      if (auto d = CompareValue(a.at(k), v, path + "." + k, t, expected_source, precision)) return d;
    }
    for (const auto& [k, v] : a.items()) {
      if (!e.contains(k)) return path + ": expected no key '" + k + "' (" + expected_source + "), got one";
    }
    return std::nullopt;
  }
  if (e.is_array()) {
    if (a.size() != e.size()) {
      return path + ": expected " + std::to_string(e.size()) + " elements (" + expected_source + "), got " +
             std::to_string(a.size());
    }
    for (std::size_t i = 0; i < e.size(); ++i) {
      if (auto d = CompareValue(a[i], e[i], path + "[" + std::to_string(i) + "]", tolerance, expected_source,
                                precision)) {
        return d;
      }
    }
    return std::nullopt;
  }
  if (a == e) return std::nullopt;
  return path + ": expected " + Text(e) + " (" + expected_source + "), got " + Text(a);
}

void CollectJson(const Json& a, const Json& b, const std::string& path, double tolerance, Precision precision,
                 std::vector<LargestDifference>* out) {
  if (a.is_number() && b.is_number()) {
    const double d = std::abs(a.get<double>() - b.get<double>());
    if (d > 0.0 && std::isfinite(d)) out->push_back({path, d, "", tolerance});
  } else if (a.is_object() && b.is_object()) {
    for (const auto& [k, v] : a.items()) {
      if (!b.contains(k)) continue;
      const double t = Tolerance(k) > 0.0 ? Tolerance(k, precision) : tolerance;
      CollectJson(v, b.at(k), path.empty() ? k : path + "." + k, t, precision, out);
    }
  } else if (a.is_array() && b.is_array()) {
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
      CollectJson(a[i], b[i], path + "[" + std::to_string(i) + "]", tolerance, precision, out);
    }
  }
}

}  // namespace

double Tolerance(std::string_view name, Precision precision) {
  for (const auto& [suffix, tol] : Tolerances()) {
    if (EndsWith(name, suffix)) return precision == Precision::kSingle ? tol * kSingleScale : tol;
  }
  return 0.0;
}

bool FieldsAgree(std::string_view actual, std::string_view expected, double tolerance) {
  if (actual == expected) return true;
  double a = 0.0, e = 0.0;
  return tolerance > 0.0 && ParseFiniteDouble(actual, &a) && ParseFiniteDouble(expected, &e) &&
         std::abs(a - e) <= tolerance;
}

std::optional<std::string> CompareCsv(const CsvTable& actual, const CsvTable& expected, bool all_rows,
                                      Precision precision) {
  const std::string& asrc = actual.source();
  if (all_rows && actual.header() != expected.header()) {
    std::string a, e;
    for (const auto& h : actual.header()) a += (a.empty() ? "" : ",") + h;
    for (const auto& h : expected.header()) e += (e.empty() ? "" : ",") + h;
    return FormatConfigError(actual.Mark(CsvTable::kHeader, 0), "",
                             "expected the header '" + e + "' (" + expected.source() + "), got '" + a + "'");
  }
  std::vector<int> cols;
  for (std::size_t c = 0; c < expected.num_columns(); ++c) {
    const int i = actual.Find(expected.header()[c]);
    if (i < 0) {
      return FormatConfigError(actual.Mark(CsvTable::kHeader, 0), "",
                               "expected a column '" + expected.header()[c] + "' (" +
                                   Where(expected.Mark(CsvTable::kHeader, static_cast<int>(c))) + "), got none");
    }
    cols.push_back(i);
  }
  if (all_rows && actual.num_rows() != expected.num_rows()) {
    auto last = [](const CsvTable& t) {
      return t.num_rows() == 0 ? std::string("none") : "the last at " + t.header()[0] + " = " +
                                                           std::string(t.Text(t.num_rows() - 1, 0));
    };
    return asrc + ": expected " + std::to_string(expected.num_rows()) + " rows, " + last(expected) + " (" +
           expected.source() + "), got " + std::to_string(actual.num_rows()) + ", " + last(actual);
  }
  std::unordered_map<std::string_view, std::size_t> by_key;
  if (!all_rows) {
    for (std::size_t r = 0; r < actual.num_rows(); ++r) by_key.emplace(actual.Text(r, 0), r);
  }
  const std::string key_name = expected.num_columns() > 0 ? expected.header()[0] : "";
  for (std::size_t r = 0; r < expected.num_rows(); ++r) {
    const std::string_view key = expected.Text(r, 0);
    std::size_t ar = r;
    if (!all_rows) {
      const auto it = by_key.find(key);
      if (it == by_key.end()) {
        return asrc + ": expected a row with " + key_name + " = " + std::string(key) + " (" +
               Where(expected.Mark(r, 0)) + "), got none";
      }
      ar = it->second;
    }
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const std::string& name = expected.header()[c];
      const double tol = Tolerance(name, precision);
      const std::string_view a = actual.Text(ar, cols[c]), e = expected.Text(r, static_cast<int>(c));
      if (FieldsAgree(a, e, tol)) continue;
      return FormatConfigError(actual.Mark(ar, cols[c]), "",
                               name + " at " + key_name + " = " + std::string(actual.Text(ar, 0)) + ": " +
                                   Mismatch(a, e, tol, Where(expected.Mark(r, static_cast<int>(c)))));
    }
  }
  return std::nullopt;
}

std::optional<std::string> CompareJson(const std::string& actual, const std::string& actual_source,
                                       const std::string& expected, const std::string& expected_source,
                                       const std::set<std::string>& skip, Precision precision) {
  Json a = ParseJson(actual, actual_source), e = ParseJson(expected, expected_source);
  if (a.is_object() && e.is_object()) {
    for (const auto& k : skip) {
      a.erase(k);
      e.erase(k);
    }
    for (const auto& [k, v] : e.items()) {
      if (!a.contains(k)) return actual_source + ": expected a key '" + k + "' (" + expected_source + "), got none";
      if (auto d = CompareValue(a.at(k), v, k, Tolerance(k, precision), expected_source, precision)) {
        return actual_source + ": " + *d;
      }
    }
    for (const auto& [k, v] : a.items()) {
      if (!e.contains(k)) return actual_source + ": expected no key '" + k + "' (" + expected_source + "), got one";
    }
    return std::nullopt;
  }
  if (auto d = CompareValue(a, e, "(top)", 0.0, expected_source, precision)) return actual_source + ": " + *d;
  return std::nullopt;
}

std::vector<LargestDifference> LargestCsvDifferences(const CsvTable& a, const CsvTable& b, Precision precision) {
  std::vector<LargestDifference> out;
  const std::size_t rows = std::min(a.num_rows(), b.num_rows());
  for (std::size_t c = 0; c < a.num_columns(); ++c) {
    const int bc = b.Find(a.header()[c]);
    if (bc < 0) continue;
    LargestDifference d{a.header()[c], 0.0, "", Tolerance(a.header()[c], precision)};
    for (std::size_t r = 0; r < rows; ++r) {
      double x = 0.0, y = 0.0;
      if (!ParseFiniteDouble(a.Text(r, static_cast<int>(c)), &x) || !ParseFiniteDouble(b.Text(r, bc), &y)) continue;
      if (std::abs(x - y) > d.abs) {
        d.abs = std::abs(x - y);
        d.at = a.header()[0] + " = " + std::string(a.Text(r, 0));
      }
    }
    if (d.abs > 0.0) out.push_back(d);
  }
  return out;
}

std::vector<LargestDifference> LargestJsonDifferences(const std::string& a, const std::string& b,
                                                      const std::set<std::string>& skip, Precision precision) {
  Json ja = ParseJson(a, "a"), jb = ParseJson(b, "b");
  for (const auto& k : skip) {
    if (ja.is_object()) ja.erase(k);
  }
  std::vector<LargestDifference> out;
  CollectJson(ja, jb, "", 0.0, precision, &out);
  return out;
}

}  // namespace mixsim::repro
