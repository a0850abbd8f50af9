#include "hoikit/device/device_port.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "hoikit_firmware.h"

namespace hoikit::testing {
namespace {

using Clock = std::chrono::steady_clock;

int MillisLeft(Clock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left > 0 ? static_cast<int>(left) : 0;
}

}  // namespace

std::optional<std::string> CheckedBody(const std::string& line) {
  std::size_t body = 0;
  if (firmware::CheckFrame(line.data(), line.size(), &body) != firmware::FrameStatus::kOk) {
    return std::nullopt;
  }
  return line.substr(0, body);
}

DevicePort::DevicePort(const std::string& path) {
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  termios raw{};
  tcgetattr(fd_, &raw);
  cfmakeraw(&raw);
  tcsetattr(fd_, TCSANOW, &raw);
  tcflush(fd_, TCIOFLUSH);  // what the device sent before we came (protocol.md)
}

DevicePort::~DevicePort() {
  if (fd_ >= 0) ::close(fd_);
}

void DevicePort::SendRaw(const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno != EAGAIN) {
      hung_up_ = true;
      return;
    }
    if (n > 0) done += static_cast<std::size_t>(n);
  }
}

void DevicePort::Send(const std::string& body) {
  char crc[8];
  std::snprintf(crc, sizeof(crc), "*%04X\n", firmware::Crc16(body.data(), body.size()));
  SendRaw(body + crc);
}

std::optional<std::string> DevicePort::ReadLine(int timeout_ms) {
  const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    const std::size_t newline = pending_.find('\n');
    if (newline != std::string::npos) {
      std::string line = pending_.substr(0, newline);
      pending_.erase(0, newline + 1);
      return line;
    }
    if (hung_up_) return std::nullopt;
    pollfd fd{fd_, POLLIN, 0};
    const int ready = ::poll(&fd, 1, MillisLeft(deadline));
    if (ready <= 0) return std::nullopt;  // timeout
    char buffer[512];
    const ssize_t n = ::read(fd_, buffer, sizeof(buffer));
    if (n > 0) {
      pending_.append(buffer, static_cast<std::size_t>(n));
    } else if (n == 0 || (errno != EAGAIN && errno != EINTR)) {
      hung_up_ = true;  // EOF or EIO: the device closed its side
    }
    if (MillisLeft(deadline) == 0 && pending_.find('\n') == std::string::npos) {
      return std::nullopt;
    }
  }
}

std::optional<std::string> DevicePort::Request(int seq, const std::string& body,
                                               int timeout_ms, int retries) {
  const std::string prefix = std::to_string(seq) + " ";
  for (int attempt = 0; attempt <= retries; ++attempt) {
    if (attempt > 0) ++resends;
    Send(prefix + body);
    const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
    while (MillisLeft(deadline) > 0) {
      const std::optional<std::string> line = ReadLine(MillisLeft(deadline));
      if (!line) break;
      const std::optional<std::string> checked = CheckedBody(*line);
      if (!checked) {
        ++bad_lines;
        break;  // garbled: most likely our reply; ask again now
      }
      if (checked->rfind("0 EVT ", 0) == 0) {
        events.push_back(*checked);
      } else if (checked->rfind(prefix, 0) == 0) {
        return checked;
      }
    }
    if (hung_up_) return std::nullopt;
  }
  return std::nullopt;
}

std::optional<std::string> DevicePort::WaitForEvent(const std::string& name,
                                                    int timeout_ms) {
  const std::string prefix = "0 EVT " + name + " ";
  for (auto it = events.begin(); it != events.end(); ++it) {
    if (it->rfind(prefix, 0) == 0) {
      std::string event = *it;
      events.erase(it);
      return event;
    }
  }
  const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  while (MillisLeft(deadline) > 0) {
    const std::optional<std::string> line = ReadLine(MillisLeft(deadline));
    if (!line) return std::nullopt;
    const std::optional<std::string> checked = CheckedBody(*line);
    if (!checked) {
      ++bad_lines;
      continue;
    }
    if (checked->rfind(prefix, 0) == 0) return checked;
    if (checked->rfind("0 EVT ", 0) == 0) events.push_back(*checked);
  }
  return std::nullopt;
}

}  // namespace hoikit::testing
