#include "hoikit/io/base/csv.h"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <system_error>

#include "hoikit/core/input_file.h"
#include "hoikit/io/base/whole_file.h"

namespace hoikit {
namespace {

std::string_view Trim(std::string_view s) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// Splits one line into fields; false on an unterminated or misplaced quote.
bool SplitLine(std::string_view line, std::vector<std::string>* fields) {
  fields->clear();
  std::size_t i = 0;
  while (true) {
    // Skip leading spaces of the field.
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    std::string field;
    if (i < line.size() && line[i] == '"') {
      ++i;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            field += '"';
            i += 2;
          } else {
            ++i;
            closed = true;
            break;
          }
        } else {
          field += line[i++];
        }
      }
      if (!closed) return false;
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      if (i < line.size() && line[i] != ',') return false;
    } else {
      const std::size_t end = line.find(',', i);
      const std::string_view raw = line.substr(
          i, end == std::string_view::npos ? std::string_view::npos : end - i);
      if (raw.find('"') != std::string_view::npos) return false;
      field = std::string(Trim(raw));
      i = end == std::string_view::npos ? line.size() : end;
    }
    fields->push_back(std::move(field));
    if (i >= line.size()) return true;
    ++i;  // the comma
  }
}

}  // namespace

CsvTable CsvTable::Parse(std::string_view text, std::string source) {
  CsvTable table;
  table.source_ = std::move(source);
  int line_number = 0;
  std::size_t pos = 0;
  std::vector<std::string> fields;
  while (pos <= text.size()) {
    const std::size_t end = text.find('\n', pos);
    const std::string_view line = text.substr(
        pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
    pos = end == std::string_view::npos ? text.size() + 1 : end + 1;
    ++line_number;
    const std::string_view trimmed = Trim(line);
    if (trimmed.empty() || trimmed.front() == '#') continue;
    if (!SplitLine(trimmed, &fields)) {
      ThrowBadInput("malformed quoted field", {table.source_, line_number},
                    "a quoted field starts and ends with \" and \"\" stands for a quote");
    }
    if (table.header_.empty()) {
      for (std::size_t c = 0; c < fields.size(); ++c) {
        if (fields[c].empty()) {
          ThrowBadInput("empty column name (column " + std::to_string(c + 1) + ")",
                        {table.source_, line_number});
        }
        if (std::find(fields.begin(), fields.begin() + c, fields[c]) !=
            fields.begin() + c) {
          ThrowBadInput("column '" + fields[c] + "' appears twice",
                        {table.source_, line_number});
        }
      }
      table.header_ = fields;
      table.header_line_ = line_number;
      continue;
    }
    if (fields.size() != table.header_.size()) {
      ThrowBadInput("expected " + std::to_string(table.header_.size()) + " fields (" +
                        "as the header), found " + std::to_string(fields.size()),
                    {table.source_, line_number});
    }
    table.rows_.push_back({line_number, fields});
  }
  if (table.header_.empty()) {
    ThrowBadInput("the file has no header line", {table.source_},
                  "the first line that is not blank or a # comment names the columns");
  }
  return table;
}

CsvTable CsvTable::Read(const std::filesystem::path& path) {
  RequireInputFile(path);
  return Parse(ReadWholeFile(path), path.string());
}

int CsvTable::ColumnIndex(std::string_view name) const {
  const auto it = std::find(header_.begin(), header_.end(), name);
  return it == header_.end() ? -1 : static_cast<int>(it - header_.begin());
}

void CsvTable::RequireColumns(std::initializer_list<std::string_view> names) const {
  for (std::string_view name : names) {
    if (!HasColumn(name)) {
      ThrowBadInput("missing column", {source_, header_line_, std::string(name)});
    }
  }
}

int CsvTable::RequireColumn(std::size_t row, std::string_view column) const {
  const int c = ColumnIndex(column);
  if (c < 0) ThrowBadInput("missing column", {source_, Line(row), std::string(column)});
  return c;
}

ErrorLocation CsvTable::Where(std::size_t row, std::string_view column) const {
  return {source_, Line(row), std::string(column)};
}

const std::string& CsvTable::String(std::size_t row, std::string_view column) const {
  return rows_[row].fields[RequireColumn(row, column)];
}

double CsvTable::Double(std::size_t row, std::string_view column) const {
  const std::string& text = String(row, column);
  if (text.empty()) ThrowBadInput("empty value, expected a number", Where(row, column));
  // from_chars: exact and independent of the C locale (strtod is neither).
  double value = 0.0;
  const char* begin = text.data() + (text.front() == '+' ? 1 : 0);
  const auto [end, ec] = std::from_chars(begin, text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range) {
    ThrowBadInput("number out of the range of a double: '" + text + "'",
                  Where(row, column));
  }
  if (ec != std::errc() || end != text.data() + text.size()) {
    ThrowBadInput("not a number: '" + text + "'", Where(row, column));
  }
  if (!std::isfinite(value)) {
    ThrowBadInput("value is not finite: '" + text + "'", Where(row, column));
  }
  return value;
}

int CsvTable::Int(std::size_t row, std::string_view column) const {
  const std::string& text = String(row, column);
  if (text.empty()) ThrowBadInput("empty value, expected an integer", Where(row, column));
  int value = 0;
  const char* begin = text.data() + (text.front() == '+' ? 1 : 0);
  const auto [end, ec] = std::from_chars(begin, text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range) {
    ThrowBadInput("integer out of range: '" + text + "'", Where(row, column));
  }
  if (ec != std::errc() || end != text.data() + text.size()) {
    ThrowBadInput("not an integer: '" + text + "'", Where(row, column));
  }
  return value;
}

CsvWriter::CsvWriter(std::vector<std::string> header) : num_columns_(header.size()) {
  AddRow(header);
}

void CsvWriter::AddComment(std::string_view text) {
  text_ += "# ";
  text_ += text;
  text_ += '\n';
}

void CsvWriter::AddRow(const std::vector<std::string>& fields) {
  assert(fields.size() == num_columns_);
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) text_ += ',';
    const std::string& f = fields[i];
    const bool quote =
        f.find_first_of(",\"\n\r") != std::string::npos ||
        (!f.empty() && (f.front() == '#' || f.front() == ' ' || f.front() == '\t' ||
                        f.back() == ' ' || f.back() == '\t'));
    if (!quote) {
      text_ += f;
      continue;
    }
    assert(f.find_first_of("\n\r") == std::string::npos);  // no multi-line fields
    text_ += '"';
    for (char c : f) {
      if (c == '"') text_ += '"';
      text_ += c;
    }
    text_ += '"';
  }
  text_ += '\n';
}

std::string FormatDouble(double value) {
  // Writers check their values first and name the row; this is the last line of
  // defence, in every build type, so that no "nan" or "inf" ever reaches a file.
  if (!std::isfinite(value)) {
    throw Error(ErrorKind::kInternal, "refusing to write a non-finite value");
  }
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  assert(ec == std::errc());
  (void)ec;
  return std::string(buffer, end);
}

}  // namespace hoikit
