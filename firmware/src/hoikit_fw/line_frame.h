// The framing of one protocol line (docs/protocol.md "Link and framing"):
// `BODY*CCCC\n`, CCCC the CRC-16/CCITT-FALSE of BODY in four hexadecimal digits, at
// most kMaxLineBytes bytes with the terminator.
//
// CheckFrame() verifies a received line; LineWriter builds one in a fixed buffer
// (no heap: the device answers from the stack). Both sides of the link use them: the
// firmware and hoikit's host code share this one definition of the framing.
#pragma once

#include <cstddef>
#include <cstdint>

namespace hoikit::firmware {

// The longest line, terminator included.
inline constexpr std::size_t kMaxLineBytes = 200;
// The longest body: the line minus "*CCCC\n".
inline constexpr std::size_t kMaxBodyBytes = kMaxLineBytes - 6;

enum class FrameStatus {
  kOk,               // the checksum matches; the body is line[0, body_size)
  kEmpty,            // nothing but an optional '\r': ignore the line
  kMissingChecksum,  // no "*CCCC" at the end
  kBadChecksum,      // "*CCCC" present but wrong (or not hexadecimal)
};

// Checks `line` (without its '\n'; one trailing '\r' is ignored). Upper- and
// lower-case hexadecimal digits are accepted; the checksum is the last '*' and the
// four characters after it, which must end the line.
FrameStatus CheckFrame(const char* line, std::size_t size, std::size_t* body_size);

// Builds "BODY*CCCC\n" field by field: each Add* puts one space before its field
// unless it is the first. A line that would exceed kMaxLineBytes is marked
// overflowed() and Finish() returns nullptr, so a caller never sends half a line.
class LineWriter {
 public:
  LineWriter() { Clear(); }

  void Clear();
  LineWriter& AddText(const char* text);  // a field; must not contain '*' or '\n'
  LineWriter& AddText(const char* text, std::size_t size);
  // Continues the last field (no space): a comma-separated list.
  LineWriter& AppendText(const char* text);
  LineWriter& AddInt(std::int64_t value);
  LineWriter& AddUint(std::uint64_t value);
  // Rounded to `decimals` (0-6) places, always with them: AddFixed(1.5, 2) = "1.50".
  LineWriter& AddFixed(double value, int decimals);
  // Two upper-case hexadecimal digits: AddHex2(5) = "05".
  LineWriter& AddHex2(std::uint8_t value);

  // Appends "*CCCC\n" and returns the whole line (its size in *size), or nullptr when
  // it overflowed. The writer keeps the line until the next Clear(); a field added
  // after Finish() overflows the line.
  const char* Finish(std::size_t* size);

  bool overflowed() const { return overflowed_; }
  std::size_t body_size() const { return size_; }

 private:
  void Separate();
  void Put(char c);
  void PutUint(std::uint64_t value);

  char buffer_[kMaxLineBytes + 1];
  std::size_t size_ = 0;
  bool overflowed_ = false;
  bool finished_ = false;
};

}  // namespace hoikit::firmware
