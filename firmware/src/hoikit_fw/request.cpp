#include "hoikit_fw/request.h"

namespace hoikit::firmware {

bool Field::Equals(const char* text) const {
  std::size_t i = 0;
  for (; i < size; ++i) {
    if (text[i] == '\0' || text[i] != data[i]) return false;
  }
  return text[i] == '\0';
}

bool ParseRequest(const char* body, std::size_t size, Request* request) {
  *request = Request{};
  Field fields[kMaxArgs + 2];
  int count = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= size; ++i) {
    if (i < size && body[i] != ' ') {
      const auto byte = static_cast<unsigned char>(body[i]);
      if (byte < 0x21 || byte > 0x7E) return false;
      continue;
    }
    if (i == start) return false;  // an empty field
    if (count < kMaxArgs + 2) {
      fields[count] = Field{body + start, i - start};
    } else {
      request->too_many_args = true;
    }
    ++count;
    start = i + 1;
  }
  if (count < 2) return false;
  std::int32_t seq = 0;
  // SEQ is plain digits: no sign.
  if (fields[0].data[0] < '0' || fields[0].data[0] > '9') return false;
  if (!ParseInt(fields[0], 1, 65535, &seq)) return false;
  request->seq = static_cast<std::uint16_t>(seq);
  request->verb = fields[1];
  request->num_args = count - 2 < kMaxArgs ? count - 2 : kMaxArgs;
  for (int i = 0; i < request->num_args; ++i) request->args[i] = fields[i + 2];
  return true;
}

bool ParseInt(const Field& field, std::int32_t min, std::int32_t max, std::int32_t* value) {
  std::size_t i = 0;
  bool negative = false;
  if (i < field.size && (field.data[i] == '-' || field.data[i] == '+')) {
    negative = field.data[i] == '-';
    ++i;
  }
  const std::size_t digits = field.size - i;
  if (digits == 0 || digits > 10) return false;
  std::int64_t magnitude = 0;
  for (; i < field.size; ++i) {
    const char c = field.data[i];
    if (c < '0' || c > '9') return false;
    magnitude = magnitude * 10 + (c - '0');
  }
  const std::int64_t result = negative ? -magnitude : magnitude;
  if (result < min || result > max) return false;
  *value = static_cast<std::int32_t>(result);
  return true;
}

bool ParseReal(const Field& field, double min, double max, double* value) {
  std::size_t i = 0;
  bool negative = false;
  if (i < field.size && (field.data[i] == '-' || field.data[i] == '+')) {
    negative = field.data[i] == '-';
    ++i;
  }
  std::int64_t whole = 0;
  int whole_digits = 0;
  for (; i < field.size && field.data[i] >= '0' && field.data[i] <= '9'; ++i) {
    if (++whole_digits > 9) return false;  // before the product can overflow
    whole = whole * 10 + (field.data[i] - '0');
  }
  if (whole_digits == 0 || whole_digits > 9) return false;
  std::int64_t fraction = 0, scale = 1;
  if (i < field.size && field.data[i] == '.') {
    ++i;
    int decimals = 0;
    for (; i < field.size && field.data[i] >= '0' && field.data[i] <= '9'; ++i) {
      if (++decimals > 6) return false;
      fraction = fraction * 10 + (field.data[i] - '0');
      scale *= 10;
    }
    if (decimals == 0 || decimals > 6) return false;
  }
  if (i != field.size) return false;
  double result = static_cast<double>(whole) +
                  static_cast<double>(fraction) / static_cast<double>(scale);
  if (negative) result = -result;
  if (result < min || result > max) return false;
  *value = result;
  return true;
}

}  // namespace hoikit::firmware
