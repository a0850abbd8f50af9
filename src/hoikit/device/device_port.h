// A test host for `hoikit device-sim`: opens the simulator's terminal like a serial
// port (raw termios), frames requests with the protocol's CRC and reads framed
// lines, retrying a request with the same SEQ when its reply is garbled or late
// (docs/protocol.md "Reliability"). Only the device tests link it.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace hoikit::testing {

class DevicePort {
 public:
  explicit DevicePort(const std::string& path);  // throws std::runtime_error
  ~DevicePort();
  DevicePort(const DevicePort&) = delete;
  DevicePort& operator=(const DevicePort&) = delete;

  void SendRaw(const std::string& bytes);
  void Send(const std::string& body);  // appends "*CCCC\n"

  // The next line (without '\n', checksum included) within `timeout_ms`; nullopt on
  // timeout or when the device hung up (then hung_up() is true).
  std::optional<std::string> ReadLine(int timeout_ms);

  // "SEQ BODY" until a reply with that SEQ and a good checksum arrives, at most
  // 1 + `retries` sends `timeout_ms` apart, resent at once after a garbled line.
  // Returns the reply's body without the checksum ("4 OK 160 733"); events seen
  // meanwhile are kept in events.
  std::optional<std::string> Request(int seq, const std::string& body,
                                     int timeout_ms = 250, int retries = 5);

  // Waits for the event "0 EVT NAME …" and returns its body.
  std::optional<std::string> WaitForEvent(const std::string& name, int timeout_ms);

  bool hung_up() const { return hung_up_; }

  std::vector<std::string> events;  // event bodies, in order
  int resends = 0;                  // requests sent again
  int bad_lines = 0;                // lines with a wrong checksum

 private:
  int fd_ = -1;
  std::string pending_;  // bytes after the last complete line
  bool hung_up_ = false;
};

// The body of a framed line when its checksum is right.
std::optional<std::string> CheckedBody(const std::string& line);

}  // namespace hoikit::testing
