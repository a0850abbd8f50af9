// What the device client reads and writes through: a byte link cut into lines. The
// serial port (serial_transport.h) is one; tests use a pseudo-terminal with a fake
// device on its other side (acquire/testing/fake_box_device.h), the way ninja keeps
// the outside world behind a narrow interface.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace hoikit {

using SteadyClock = std::chrono::steady_clock;

class LineTransport {
 public:
  virtual ~LineTransport() = default;

  // Sends `bytes` (a framed line). Throws Error(kIo) when the link is gone.
  virtual void Write(std::string_view bytes) = 0;
  // The next line received, without its `\n`, or nullopt when none is complete at
  // `deadline`. A line longer than the protocol's 200 bytes is returned cut there
  // (the parser rejects it). Throws Error(kIo) when the link is gone (a USB device
  // unplugged, the simulator's pseudo-terminal closed).
  virtual std::optional<std::string> ReadLine(SteadyClock::time_point deadline) = 0;
  // Drops whatever has been received and not read yet.
  virtual void DiscardInput() = 0;
  // The port's name, for messages (e.g. "/dev/ttyUSB0").
  virtual const std::string& Name() const = 0;
};

// Opens the link anew (the first connection and every reconnection). Throws
// Error(kIo) when the port cannot be opened.
using TransportOpener = std::function<std::unique_ptr<LineTransport>()>;

}  // namespace hoikit
