#include "hoikit_fw/line_frame.h"

#include <cmath>

#include "hoikit_fw/crc16.h"

namespace hoikit::firmware {
namespace {

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

constexpr char kHexDigits[] = "0123456789ABCDEF";

}  // namespace

FrameStatus CheckFrame(const char* line, std::size_t size, std::size_t* body_size) {
  if (size > 0 && line[size - 1] == '\r') --size;
  if (size == 0) return FrameStatus::kEmpty;
  if (size < 5 || line[size - 5] != '*') {
    // A '*' elsewhere with fewer than four characters after it is a damaged
    // checksum, not a missing one.
    for (std::size_t i = size >= 5 ? size - 4 : 0; i < size; ++i) {
      if (line[i] == '*') return FrameStatus::kBadChecksum;
    }
    return FrameStatus::kMissingChecksum;
  }
  std::uint16_t sent = 0;
  for (std::size_t i = size - 4; i < size; ++i) {
    const int digit = HexValue(line[i]);
    if (digit < 0) return FrameStatus::kBadChecksum;
    sent = static_cast<std::uint16_t>((sent << 4) | digit);
  }
  const std::size_t body = size - 5;
  if (Crc16(line, body) != sent) return FrameStatus::kBadChecksum;
  *body_size = body;
  return FrameStatus::kOk;
}

void LineWriter::Clear() {
  size_ = 0;
  overflowed_ = false;
  finished_ = false;
  buffer_[0] = '\0';
}

void LineWriter::Put(char c) {
  if (finished_ || size_ >= kMaxBodyBytes) {
    overflowed_ = true;
    return;
  }
  buffer_[size_++] = c;
}

void LineWriter::Separate() {
  if (size_ > 0) Put(' ');
}

LineWriter& LineWriter::AddText(const char* text, std::size_t size) {
  Separate();
  for (std::size_t i = 0; i < size; ++i) Put(text[i]);
  return *this;
}

LineWriter& LineWriter::AddText(const char* text) {
  Separate();
  return AppendText(text);
}

LineWriter& LineWriter::AppendText(const char* text) {
  for (; *text != '\0'; ++text) Put(*text);
  return *this;
}

void LineWriter::PutUint(std::uint64_t value) {
  char digits[20];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value != 0);
  while (n > 0) Put(digits[--n]);
}

LineWriter& LineWriter::AddUint(std::uint64_t value) {
  Separate();
  PutUint(value);
  return *this;
}

LineWriter& LineWriter::AddInt(std::int64_t value) {
  Separate();
  if (value < 0) Put('-');
  // The magnitude in unsigned arithmetic: well defined for INT64_MIN too.
  const auto bits = static_cast<std::uint64_t>(value);
  PutUint(value < 0 ? ~bits + 1 : bits);
  return *this;
}

LineWriter& LineWriter::AddFixed(double value, int decimals) {
  if (decimals < 0) decimals = 0;
  if (decimals > 6) decimals = 6;
  if (!std::isfinite(value) || std::fabs(value) > 9.0e12) {
    overflowed_ = true;  // never a number the protocol allows: refuse the line
    return *this;
  }
  std::uint64_t scale = 1;
  for (int i = 0; i < decimals; ++i) scale *= 10;
  const auto scaled = static_cast<std::uint64_t>(
      std::llround(std::fabs(value) * static_cast<double>(scale)));
  Separate();
  if (value < 0 && scaled != 0) Put('-');
  PutUint(scaled / scale);
  if (decimals > 0) {
    Put('.');
    std::uint64_t fraction = scaled % scale;
    char digits[6];
    for (int i = decimals - 1; i >= 0; --i) {
      digits[i] = static_cast<char>('0' + fraction % 10);
      fraction /= 10;
    }
    for (int i = 0; i < decimals; ++i) Put(digits[i]);
  }
  return *this;
}

LineWriter& LineWriter::AddHex2(std::uint8_t value) {
  Separate();
  Put(kHexDigits[value >> 4]);
  Put(kHexDigits[value & 0xF]);
  return *this;
}

const char* LineWriter::Finish(std::size_t* size) {
  if (overflowed_) return nullptr;
  if (!finished_) {
    const std::uint16_t crc = Crc16(buffer_, size_);
    std::size_t n = size_;
    buffer_[n++] = '*';
    for (int shift = 12; shift >= 0; shift -= 4) {
      buffer_[n++] = kHexDigits[(crc >> shift) & 0xF];
    }
    buffer_[n++] = '\n';
    buffer_[n] = '\0';
    finished_ = true;
  }
  *size = size_ + 6;
  return buffer_;
}

}  // namespace hoikit::firmware
