// A small CSV reader and writer that remembers line numbers, so that a malformed value
// becomes an Error naming file, line and column ("markers/box.csv:14: x2: not a
// number: '0.1.2'"). Used by every CSV format of docs/formats.md and reusable for
// others (forces, timestamps).
//
// Dialect: comma-separated; the first line that is neither blank nor a comment is the
// header; blank lines and lines whose first non-space character is '#' are ignored;
// spaces around fields are trimmed; a field may be double-quoted ("a, b"; "" is a
// quote) but may not span lines. Every row must have as many fields as the header.
#pragma once

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "hoikit/core/error.h"

namespace hoikit {

class CsvTable {
 public:
  // Parses `text`; `source` names the file in error messages. Throws Error(kBadInput)
  // for an empty table (no header), an empty or repeated column name, an unterminated
  // quote, or a row with the wrong number of fields.
  static CsvTable Parse(std::string_view text, std::string source);
  // Reads and parses a file; a missing file is Error(kBadInput), an unreadable one
  // Error(kIo), naming it (core/input_file.h).
  static CsvTable Read(const std::filesystem::path& path);

  const std::string& source() const { return source_; }
  const std::vector<std::string>& header() const { return header_; }
  int header_line() const { return header_line_; }
  std::size_t num_rows() const { return rows_.size(); }

  // Column index of `name`, or -1.
  int ColumnIndex(std::string_view name) const;
  bool HasColumn(std::string_view name) const { return ColumnIndex(name) >= 0; }
  // Throws Error(kBadInput) at the header line naming the first missing column.
  void RequireColumns(std::initializer_list<std::string_view> names) const;

  // 1-based line number of a data row in the file.
  int Line(std::size_t row) const { return rows_[row].line; }
  const std::vector<std::string>& Row(std::size_t row) const { return rows_[row].fields; }

  // Typed access to one field. Errors name source, line and column.
  const std::string& String(std::size_t row, std::string_view column) const;
  // A finite double (strtod syntax, whole field); "nan"/"inf" are refused.
  double Double(std::size_t row, std::string_view column) const;
  // A decimal integer that fits an int (whole field).
  int Int(std::size_t row, std::string_view column) const;

  // The location of a field, for callers that raise their own errors.
  ErrorLocation Where(std::size_t row, std::string_view column) const;

 private:
  struct Row_ {
    int line = 0;
    std::vector<std::string> fields;
  };
  int RequireColumn(std::size_t row, std::string_view column) const;

  std::string source_;
  std::vector<std::string> header_;
  int header_line_ = 0;
  std::vector<Row_> rows_;
};

// Builds CSV text: a header, then rows. Fields that contain a comma, a quote, '#' at
// the start, or surrounding spaces are quoted.
class CsvWriter {
 public:
  explicit CsvWriter(std::vector<std::string> header);

  // Adds a `# text` comment line (before or between rows).
  void AddComment(std::string_view text);
  // Adds a row; asserts it has as many fields as the header.
  void AddRow(const std::vector<std::string>& fields);

  const std::string& str() const { return text_; }

 private:
  std::size_t num_columns_;
  std::string text_;
};

// The shortest decimal text that reads back to exactly `value` (std::to_chars); e.g.
// 0.1 -> "0.1", 1e-20 -> "1e-20". Throws an internal Error on NaN or infinity (a
// writer's bug: writers refuse non-finite values first, naming the row).
std::string FormatDouble(double value);

}  // namespace hoikit
