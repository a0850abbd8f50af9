#include "hoikit/acquire/serial_transport.h"

#include <fcntl.h>
#include <libserialport.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "hoikit/acquire/protocol_line.h"
#include "hoikit/core/error.h"

namespace hoikit {
namespace {

constexpr int kBaud = 115200;

int MillisecondsUntil(SteadyClock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
      deadline - SteadyClock::now());
  return static_cast<int>(std::max<std::int64_t>(0, left.count()));
}

// Cuts the byte stream into lines; the two ports below supply the bytes.
class BufferedLines : public LineTransport {
 public:
  explicit BufferedLines(std::string name) : name_(std::move(name)) {}

  std::optional<std::string> ReadLine(SteadyClock::time_point deadline) override {
    for (;;) {
      if (std::optional<std::string> line = PopLine()) return line;
      const int ms = MillisecondsUntil(deadline);
      if (ms <= 0) return std::nullopt;
      char chunk[256];
      const std::size_t n = ReadSome(chunk, sizeof(chunk), ms);
      buffer_.append(chunk, n);
    }
  }

  void DiscardInput() override {
    char chunk[256];
    while (ReadSome(chunk, sizeof(chunk), 0) > 0) {
    }
    buffer_.clear();
    skipping_ = false;
  }

  const std::string& Name() const override { return name_; }

 protected:
  // Up to `size` bytes, waiting at most `timeout_ms` (0: only what is there); 0 when
  // nothing arrived. Throws Error(kIo) when the link is gone.
  virtual std::size_t ReadSome(char* data, std::size_t size, int timeout_ms) = 0;

  [[noreturn]] void ThrowGone(const std::string& why) const {
    ThrowIo("the serial link is gone: " + why, {name_},
            "the device was unplugged or the simulator stopped");
  }

 private:
  std::optional<std::string> PopLine() {
    for (;;) {
      const std::size_t newline = buffer_.find('\n');
      if (skipping_) {  // the rest of an over-long line
        if (newline == std::string::npos) {
          buffer_.clear();
          return std::nullopt;
        }
        buffer_.erase(0, newline + 1);
        skipping_ = false;
        continue;
      }
      if (newline != std::string::npos) {
        std::string line = buffer_.substr(0, newline);
        buffer_.erase(0, newline + 1);
        return line;
      }
      if (buffer_.size() >= kMaxLineBytes) {
        std::string line = buffer_.substr(0, kMaxLineBytes);
        buffer_.clear();
        skipping_ = true;
        return line;
      }
      return std::nullopt;
    }
  }

  std::string name_;
  std::string buffer_;
  bool skipping_ = false;
};

class LibSerialPort final : public BufferedLines {
 public:
  LibSerialPort(std::string name, sp_port* port)
      : BufferedLines(std::move(name)), port_(port) {}
  ~LibSerialPort() override {
    sp_close(port_);
    sp_free_port(port_);
  }

  void Write(std::string_view bytes) override {
    const sp_return n = sp_blocking_write(port_, bytes.data(), bytes.size(), 1000);
    if (n < 0) ThrowGone(sp_last_error_message());
    if (static_cast<std::size_t>(n) != bytes.size()) ThrowGone("write timed out");
  }

 private:
  std::size_t ReadSome(char* data, std::size_t size, int timeout_ms) override {
    const sp_return n =
        timeout_ms == 0 ? sp_nonblocking_read(port_, data, size)
                        : sp_blocking_read_next(port_, data, size,
                                                static_cast<unsigned>(timeout_ms));
    if (n < 0) ThrowGone(sp_last_error_message());
    return static_cast<std::size_t>(n);
  }

  sp_port* port_;
};

class TerminalPort final : public BufferedLines {
 public:
  TerminalPort(std::string name, int fd) : BufferedLines(std::move(name)), fd_(fd) {}
  ~TerminalPort() override { close(fd_); }

  void Write(std::string_view bytes) override {
    while (!bytes.empty()) {
      const ssize_t n = write(fd_, bytes.data(), bytes.size());
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) ThrowGone(std::strerror(errno));
      bytes.remove_prefix(static_cast<std::size_t>(n));
    }
  }

 private:
  std::size_t ReadSome(char* data, std::size_t size, int timeout_ms) override {
    pollfd p{fd_, POLLIN, 0};
    const int ready = poll(&p, 1, timeout_ms);
    if (ready < 0 && errno == EINTR) return 0;
    if (ready <= 0) return 0;
    const ssize_t n = read(fd_, data, size);
    if (n > 0) return static_cast<std::size_t>(n);
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) return 0;
    // A closed pseudo-terminal master reads as EIO (or end of file).
    ThrowGone(n == 0 ? "end of file" : std::strerror(errno));
  }

  int fd_;
};

std::unique_ptr<LineTransport> OpenTerminal(const std::string& path) {
  const int fd = open(path.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    ThrowIo(std::string("cannot open the serial port: ") + std::strerror(errno), {path},
            "check --port (hoikit device-sim prints its path), or use --port auto");
  }
  termios tty{};
  if (!isatty(fd) || tcgetattr(fd, &tty) != 0) {
    close(fd);
    ThrowIo("not a serial port or terminal", {path}, "check --port");
  }
  cfmakeraw(&tty);
  cfsetispeed(&tty, B115200);
  cfsetospeed(&tty, B115200);
  tty.c_cflag |= CLOCAL | CREAD;
  tty.c_cc[VMIN] = 0;
  tty.c_cc[VTIME] = 0;
  if (tcsetattr(fd, TCSANOW, &tty) != 0) {
    const std::string why = std::strerror(errno);
    close(fd);
    ThrowIo("cannot configure the serial port: " + why, {path});
  }
  tcflush(fd, TCIFLUSH);
  return std::make_unique<TerminalPort>(path, fd);
}

}  // namespace

std::unique_ptr<LineTransport> OpenSerialPort(const std::string& path) {
  sp_port* port = nullptr;
  if (sp_get_port_by_name(path.c_str(), &port) != SP_OK) {
    return OpenTerminal(path);  // pseudo-terminals and other ports without sysfs data
  }
  if (sp_open(port, SP_MODE_READ_WRITE) != SP_OK) {
    const std::string why = sp_last_error_message();
    sp_free_port(port);
    ThrowIo("cannot open the serial port: " + why, {path},
            "is another program using it? Is the user in the dialout group?");
  }
  if (sp_set_baudrate(port, kBaud) != SP_OK || sp_set_bits(port, 8) != SP_OK ||
      sp_set_parity(port, SP_PARITY_NONE) != SP_OK ||
      sp_set_stopbits(port, 1) != SP_OK ||
      sp_set_flowcontrol(port, SP_FLOWCONTROL_NONE) != SP_OK) {
    const std::string why = sp_last_error_message();
    sp_close(port);
    sp_free_port(port);
    ThrowIo("cannot configure the serial port (115200 8N1): " + why, {path});
  }
  sp_flush(port, SP_BUF_INPUT);
  return std::make_unique<LibSerialPort>(path, port);
}

std::vector<std::string> ListSerialPorts() {
  std::vector<std::string> names;
  sp_port** ports = nullptr;
  if (sp_list_ports(&ports) != SP_OK) return names;
  for (int i = 0; ports[i] != nullptr; ++i) names.emplace_back(sp_get_port_name(ports[i]));
  sp_free_port_list(ports);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace hoikit
