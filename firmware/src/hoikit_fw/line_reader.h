// Splits the bytes from the serial port into lines (docs/protocol.md "Link and
// framing"), in a fixed buffer of kMaxLineBytes. Any byte value is accepted; a line
// longer than kMaxLineBytes (terminator included; a '\r' before the '\n' does not
// count) is dropped whole and reported once, when its '\n' arrives, so garbage
// without newlines costs nothing but the wait for the next '\n'.
#pragma once

#include <cstddef>

#include "hoikit_fw/line_frame.h"

namespace hoikit::firmware {

class LineReader {
 public:
  enum class Event {
    kNone,     // the byte was stored (or dropped as part of a long line)
    kLine,     // a line is complete: line() and size() (without '\n')
    kTooLong,  // a line longer than kMaxLineBytes ended; its bytes were dropped
  };

  // Takes one byte. The line returned by kLine stays valid until the next Push().
  Event Push(char byte);

  const char* line() const { return buffer_; }
  std::size_t size() const { return line_size_; }

 private:
  // Content bytes (kMaxLineBytes - 1) plus one '\r'.
  char buffer_[kMaxLineBytes];
  std::size_t size_ = 0;       // bytes of the line being received
  std::size_t line_size_ = 0;  // bytes of the last complete line
  bool discarding_ = false;
};

}  // namespace hoikit::firmware
