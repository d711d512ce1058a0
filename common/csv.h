// The one CSV reader every file the project reads goes through: reference profiles,
// driving logs and the run files (trajectory.csv, plan.csv, timing.csv, track.csv).
//
// One rule set: a UTF-8 byte-order mark before the header is dropped; lines end in LF
// or CRLF; fields are split at ',' (no quoting: no file we read needs it) and trimmed
// of spaces and tabs; blank lines at the end of the file are ignored, blank lines
// elsewhere are an error; every row has as many fields as the header. Numbers are read
// with std::from_chars (locale-independent), must be finite, and an empty field is an
// error, never a silent NaN. Every error is a ConfigError "source:line:col: ...".
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "common/error.h"

namespace mixsim {

class CsvTable {
 public:
  // `text` is the whole file; `source` names it in messages. Throws ConfigError for an
  // empty file ("expected a header line ..."), a blank line inside the data, or a row
  // whose field count differs from the header's.
  static CsvTable Parse(std::string text, std::string source);
  // Reads `path` first; "path: cannot read the file" (or "... is a directory").
  static CsvTable Read(const std::string& path);

  const std::string& source() const { return source_; }
  const std::vector<std::string>& header() const { return header_; }
  std::size_t num_columns() const { return header_.size(); }
  std::size_t num_rows() const { return rows_.size(); }

  // Index of the column named `name`, or -1. Throws for a name the header repeats.
  int Find(std::string_view name) const;
  // Index of `name`; throws "source:1:1: missing column 'name'; expected a header with
  // <expected>" when absent.
  int Require(std::string_view name, std::string_view expected) const;

  std::string_view Text(std::size_t row, int col) const;
  // A finite number, else "source:line:col: <column>: expected a finite number, got '…'".
  double Number(std::size_t row, int col) const;
  // An integer, else "...: expected an integer, got '…'".
  long long Integer(std::size_t row, int col) const;
  // The file position of a field (row, col) or of the header (row = npos).
  SourceMark Mark(std::size_t row, int col) const;
  int Line(std::size_t row) const { return rows_[row].line; }

  [[noreturn]] void Fail(std::size_t row, int col, std::string_view what) const;

  static constexpr std::size_t kHeader = static_cast<std::size_t>(-1);

 private:
  struct Field {
    std::size_t begin = 0, size = 0;  // into text_
    int col = 1;                      // 1-based character column
  };
  struct Row {
    int line = 0;
    std::vector<Field> fields;
  };
  const Field& At(std::size_t row, int col) const;

  std::string text_, source_;
  std::vector<std::string> header_;
  Row header_row_;
  std::vector<Row> rows_;
};

// A number in a CSV or command-line field by the same rule: from_chars, the whole text,
// finite. False when `text` is not one.
bool ParseFiniteDouble(std::string_view text, double* out);

}  // namespace mixsim
