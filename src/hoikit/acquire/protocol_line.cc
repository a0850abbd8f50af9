#include "hoikit/acquire/protocol_line.h"

#include <charconv>
#include <cstdio>

#include "hoikit/acquire/crc16.h"

namespace hoikit {
namespace {

std::vector<std::string_view> SplitSpaces(std::string_view text) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = text.find(' ', start);
    const std::size_t stop = end == std::string_view::npos ? text.size() : end;
    fields.push_back(text.substr(start, stop - start));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return fields;
}

bool ParseDecimal(std::string_view text, int* value) {
  if (text.empty() || text.size() > 6) return false;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, *value);
  return ec == std::errc() && ptr == end && text[0] != '-' && text[0] != '+';
}

bool ParseHex16(std::string_view text, std::uint16_t* value) {
  if (text.size() != 4) return false;
  std::uint16_t v = 0;
  for (const char c : text) {
    int digit;
    if (c >= '0' && c <= '9') {
      digit = c - '0';
    } else if (c >= 'A' && c <= 'F') {
      digit = c - 'A' + 10;
    } else {
      return false;  // upper case only, as docs/protocol.md has it
    }
    v = static_cast<std::uint16_t>(v * 16 + digit);
  }
  *value = v;
  return true;
}

}  // namespace

int NextSeq(int seq) { return seq >= 65535 ? 1 : seq + 1; }

std::string FrameLine(std::string_view body) {
  char crc[8];
  std::snprintf(crc, sizeof(crc), "*%04X\n", Crc16CcittFalse(body));
  std::string line(body);
  line += crc;
  return line;
}

std::string RequestBody(int seq, std::string_view verb,
                        const std::vector<std::string>& args) {
  std::string body = std::to_string(seq);
  body += ' ';
  body += verb;
  for (const std::string& arg : args) {
    body += ' ';
    body += arg;
  }
  return body;
}

DeviceLine ParseDeviceLine(std::string_view line) {
  DeviceLine parsed;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (line.size() + 1 > kMaxLineBytes) {
    parsed.problem = LineProblem::kSyntax;
    return parsed;
  }
  const std::size_t star = line.rfind('*');
  std::uint16_t crc = 0;
  if (star == std::string_view::npos || !ParseHex16(line.substr(star + 1), &crc) ||
      Crc16CcittFalse(line.substr(0, star)) != crc) {
    parsed.problem = LineProblem::kChecksum;
    return parsed;
  }
  const std::string_view body = line.substr(0, star);
  parsed.body = std::string(body);
  const std::vector<std::string_view> fields = SplitSpaces(body);
  if (fields.size() < 2 || !ParseDecimal(fields[0], &parsed.seq) ||
      parsed.seq > 65535) {
    parsed.problem = LineProblem::kSyntax;
    return parsed;
  }
  for (const std::string_view f : fields) {
    if (f.empty()) {  // two spaces in a row, or a trailing space
      parsed.problem = LineProblem::kSyntax;
      return parsed;
    }
  }
  const std::string_view kind = fields[1];
  if (kind == "OK") {
    parsed.kind = DeviceLineKind::kOk;
    for (std::size_t i = 2; i < fields.size(); ++i) parsed.values.emplace_back(fields[i]);
  } else if (kind == "ERR") {
    parsed.kind = DeviceLineKind::kError;
    if (fields.size() < 3 || !ParseDecimal(fields[2], &parsed.error_code)) {
      parsed.problem = LineProblem::kSyntax;
      return parsed;
    }
    const std::size_t text_start = fields[0].size() + fields[1].size() + fields[2].size() + 3;
    if (text_start < body.size()) parsed.error_text = std::string(body.substr(text_start));
  } else if (kind == "EVT" && parsed.seq == 0 && fields.size() >= 3) {
    parsed.kind = DeviceLineKind::kEvent;
    parsed.event = std::string(fields[2]);
    for (std::size_t i = 3; i < fields.size(); ++i) parsed.values.emplace_back(fields[i]);
  } else {
    parsed.problem = LineProblem::kSyntax;
  }
  return parsed;
}

}  // namespace hoikit
