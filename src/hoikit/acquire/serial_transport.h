// The serial port to the acquisition box: 115200 baud, 8N1, no flow control
// (docs/protocol.md "Link and framing"), cut into lines.
//
// Ports are opened with libserialport. libserialport 0.1.1 (Debian 12) refuses a port
// it finds no sysfs entry for (its Linux port metadata reads /sys/class/tty/<name>),
// which is the case of every pseudo-terminal, so of `hoikit device-sim`; a path that
// libserialport refuses but that is a terminal (isatty) is then opened with POSIX
// termios instead, with the same settings. Either way the path is opened as given, so
// a symbolic link that the simulator re-creates on reconnection is followed anew.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hoikit/acquire/line_transport.h"

namespace hoikit {

// Opens `path`. Throws Error(kIo) naming the path when it does not exist, is not a
// serial port or terminal, or cannot be opened or configured.
std::unique_ptr<LineTransport> OpenSerialPort(const std::string& path);

// The serial ports libserialport lists (USB CDC, USB serial adapters, on-board UARTs),
// by name. Empty when there are none.
std::vector<std::string> ListSerialPorts();

}  // namespace hoikit
