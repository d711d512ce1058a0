#include "common/csv.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <system_error>

#include "common/text_file.h"

namespace mixsim {
namespace {

bool IsBlank(std::string_view line) { return line.find_first_not_of(" \t") == std::string_view::npos; }

}  // namespace

bool ParseFiniteDouble(std::string_view text, double* out) {
  if (text.empty()) return false;
  // from_chars rejects a leading '+', which spreadsheets and humans write.
  if (text.front() == '+') text.remove_prefix(1);
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

CsvTable CsvTable::Read(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ConfigError(SourceMark{path, 0, 0}, "", "expected a CSV file, got a directory");
  }
  return Parse(ReadTextFile(path, "cannot read the file"), path);
}

CsvTable CsvTable::Parse(std::string text, std::string source) {
  CsvTable t;
  t.text_ = std::move(text);
  t.source_ = std::move(source);
  const std::string_view all(t.text_);
  std::size_t pos = all.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  std::vector<Row> lines;
  std::vector<bool> blank;
  for (int line_no = 1; pos < all.size(); ++line_no) {
    std::size_t eol = all.find('\n', pos);
    if (eol == std::string_view::npos) eol = all.size();
    std::size_t end = eol;
    if (end > pos && all[end - 1] == '\r') --end;
    const std::string_view line = all.substr(pos, end - pos);
    Row row;
    row.line = line_no;
    blank.push_back(IsBlank(line));
    for (std::size_t start = 0;;) {
      const std::size_t comma = std::min(line.find(',', start), line.size());
      std::size_t b = start, e = comma;
      while (b < e && (line[b] == ' ' || line[b] == '\t')) ++b;
      while (e > b && (line[e - 1] == ' ' || line[e - 1] == '\t')) --e;
      // Columns count characters of the line as written, the BOM not included.
      const int col = static_cast<int>(b) + 1;
      row.fields.push_back({pos + b, e - b, col});
      if (comma == line.size()) break;
      start = comma + 1;
    }
    lines.push_back(std::move(row));
    pos = eol + 1;
  }
  while (!lines.empty() && blank.back()) {  // an editor's trailing newlines
    lines.pop_back();
    blank.pop_back();
  }
  if (lines.empty()) {
    throw ConfigError(SourceMark{t.source_, 1, 1}, "", "expected a header line, got an empty file");
  }
  if (blank.front()) {
    throw ConfigError(SourceMark{t.source_, 1, 1}, "", "expected a header line, got a blank line");
  }
  t.header_row_ = std::move(lines.front());
  for (const Field& f : t.header_row_.fields) t.header_.emplace_back(all.substr(f.begin, f.size));
  const std::size_t n = t.header_.size();
  for (std::size_t i = 1; i < lines.size(); ++i) {
    Row& row = lines[i];
    if (blank[i]) {
      throw ConfigError(SourceMark{t.source_, row.line, 1}, "",
                        "expected " + std::to_string(n) + " fields, got an empty line");
    }
    if (row.fields.size() != n) {
      // The first surplus field, or just past the end when fields are missing.
      const Field& last = row.fields.back();
      const int col = row.fields.size() > n ? row.fields[n].col
                                            : last.col + static_cast<int>(last.size);
      throw ConfigError(SourceMark{t.source_, row.line, col}, "",
                        "expected " + std::to_string(n) + " fields, got " +
                            std::to_string(row.fields.size()));
    }
    t.rows_.push_back(std::move(row));
  }
  return t;
}

int CsvTable::Find(std::string_view name) const {
  int found = -1;
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] != name) continue;
    if (found >= 0) {
      Fail(kHeader, static_cast<int>(i), "duplicate column '" + std::string(name) + "'");
    }
    found = static_cast<int>(i);
  }
  return found;
}

int CsvTable::Require(std::string_view name, std::string_view expected) const {
  const int i = Find(name);
  if (i < 0) {
    throw ConfigError(SourceMark{source_, header_row_.line, 1}, "",
                      "missing column '" + std::string(name) + "'; expected a header with " +
                          std::string(expected));
  }
  return i;
}

const CsvTable::Field& CsvTable::At(std::size_t row, int col) const {
  const Row& r = row == kHeader ? header_row_ : rows_.at(row);
  return r.fields.at(static_cast<std::size_t>(col));
}

std::string_view CsvTable::Text(std::size_t row, int col) const {
  const Field& f = At(row, col);
  return std::string_view(text_).substr(f.begin, f.size);
}

SourceMark CsvTable::Mark(std::size_t row, int col) const {
  const int line = row == kHeader ? header_row_.line : rows_.at(row).line;
  return SourceMark{source_, line, At(row, col).col};
}

void CsvTable::Fail(std::size_t row, int col, std::string_view what) const {
  throw ConfigError(Mark(row, col), "", what);
}

double CsvTable::Number(std::size_t row, int col) const {
  const std::string_view s = Text(row, col);
  double v = 0.0;
  if (!ParseFiniteDouble(s, &v)) {
    throw ConfigError(Mark(row, col), header_.at(static_cast<std::size_t>(col)),
                      "expected a finite number, got '" + std::string(s) + "'");
  }
  return v;
}

long long CsvTable::Integer(std::size_t row, int col) const {
  const std::string_view s = Text(row, col);
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size()) {
    throw ConfigError(Mark(row, col), header_.at(static_cast<std::size_t>(col)),
                      "expected an integer, got '" + std::string(s) + "'");
  }
  return v;
}

}  // namespace mixsim
