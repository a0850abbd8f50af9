// The lines of the device protocol (docs/protocol.md "Link and framing"): the host
// frames each request as `SEQ VERB [ARG ...]*CCCC\n` (CCCC the CRC-16/CCITT-FALSE of
// the body in upper-case hex, crc16.h) and reads the device's replies
// `SEQ OK [VALUE ...]`, `SEQ ERR CODE TEXT` and events `0 EVT NAME [VALUE ...]`.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hoikit {

inline constexpr int kProtocolVersion = 1;
// A line is at most 200 bytes including its terminator.
inline constexpr std::size_t kMaxLineBytes = 200;

// Error codes of `ERR` replies (docs/protocol.md "Error codes").
enum class DeviceErrorCode {
  kChecksum = 1,
  kSyntax = 2,
  kUnknownVerb = 3,
  kBadArgument = 4,
  kBusy = 5,
  kFault = 6,
  kUnsupportedVersion = 7,
  kNotHomed = 8,
};

// The next sequence number after `seq`: 1..65535, wrapping from 65535 to 1.
int NextSeq(int seq);

// `BODY*CCCC\n`.
std::string FrameLine(std::string_view body);
// The body of a request: `SEQ VERB ARG ...` (arguments joined by one space).
std::string RequestBody(int seq, std::string_view verb,
                        const std::vector<std::string>& args);

enum class LineProblem {
  kNone,
  kChecksum,  // no `*CCCC` suffix, or a CRC that does not match the body
  kSyntax,    // not `SEQ OK|ERR|EVT ...`, a SEQ outside 0..65535, or over 200 bytes
};

enum class DeviceLineKind { kOk, kError, kEvent };

// One line received from the device.
struct DeviceLine {
  LineProblem problem = LineProblem::kNone;
  int seq = 0;  // 0 for events and for errors about an unparsable request
  DeviceLineKind kind = DeviceLineKind::kOk;
  std::string event;                // kEvent: NAME
  std::vector<std::string> values;  // kOk: the values; kEvent: the values after NAME
  int error_code = 0;               // kError
  std::string error_text;           // kError: the rest of the line
  std::string body;                 // the checked body, for messages
};

// Parses one received line (without its `\n`; a `\r` before it is ignored).
DeviceLine ParseDeviceLine(std::string_view line);

}  // namespace hoikit
