#include "hoikit_fw/line_reader.h"

namespace hoikit::firmware {

LineReader::Event LineReader::Push(char byte) {
  if (byte == '\n') {
    const bool too_long = discarding_;
    discarding_ = false;
    line_size_ = size_;
    size_ = 0;
    if (too_long) {
      line_size_ = 0;
      return Event::kTooLong;
    }
    return Event::kLine;
  }
  if (discarding_) return Event::kNone;
  // kMaxLineBytes - 1 content bytes fit; one more is allowed only as the '\r' of a
  // "\r\n" ending, which CheckFrame() strips.
  const bool fits = size_ < kMaxLineBytes - 1 ||
                    (size_ == kMaxLineBytes - 1 && byte == '\r');
  if (!fits) {
    discarding_ = true;
    size_ = 0;
    return Event::kNone;
  }
  buffer_[size_++] = byte;
  return Event::kNone;
}

}  // namespace hoikit::firmware
