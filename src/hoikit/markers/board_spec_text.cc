#include "hoikit/markers/board_spec_text.h"

#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

namespace hoikit {

std::vector<std::string_view> SplitBoardSpec(std::string_view text) {
  std::vector<std::string_view> fields;
  for (;;) {
    const std::size_t colon = text.find(':');
    fields.push_back(text.substr(0, colon));
    if (colon == std::string_view::npos) return fields;
    text.remove_prefix(colon + 1);
  }
}

bool ParseSpecInt(std::string_view text, int* value) {
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return ec == std::errc() && end == text.data() + text.size();
}

bool ParseSpecPositive(std::string_view text, double* value) {
  if (text.empty()) return false;
  const std::string s(text);
  char* end = nullptr;
  *value = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(*value) && *value > 0;
}

bool ParseSpecSize(std::string_view text, int* cols, int* rows) {
  const std::size_t x = text.find('x');
  return x != std::string_view::npos && ParseSpecInt(text.substr(0, x), cols) &&
         ParseSpecInt(text.substr(x + 1), rows);
}

std::string FormatSpecNumber(double value) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  assert(ec == std::errc());
  return std::string(buffer, end);
}

}  // namespace hoikit
