#include "hoikit/device/device_pty.h"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void ThrowSystem(const std::string& what) {
  ThrowIo(what + ": " + std::strerror(errno), {}, "device-sim needs /dev/ptmx");
}

}  // namespace

PseudoTerminal PseudoTerminal::Open() {
  PseudoTerminal pty;
  pty.master_ = posix_openpt(O_RDWR | O_NOCTTY);
  if (pty.master_ < 0) ThrowSystem("cannot open a pseudo-terminal");
  if (grantpt(pty.master_) != 0 || unlockpt(pty.master_) != 0) {
    ThrowSystem("cannot unlock the pseudo-terminal");
  }
  char name[128];
  if (ptsname_r(pty.master_, name, sizeof(name)) != 0) {
    ThrowSystem("cannot name the pseudo-terminal");
  }
  pty.path_ = name;
  pty.slave_ = ::open(name, O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (pty.slave_ < 0) ThrowSystem("cannot open " + pty.path_);
  termios raw{};
  if (tcgetattr(pty.slave_, &raw) != 0) ThrowSystem("cannot configure " + pty.path_);
  cfmakeraw(&raw);
  cfsetispeed(&raw, B115200);
  cfsetospeed(&raw, B115200);
  if (tcsetattr(pty.slave_, TCSANOW, &raw) != 0) {
    ThrowSystem("cannot configure " + pty.path_);
  }
  const int flags = fcntl(pty.master_, F_GETFL);
  fcntl(pty.master_, F_SETFL, flags | O_NONBLOCK);
  fcntl(pty.master_, F_SETFD, FD_CLOEXEC);
  return pty;
}

PseudoTerminal::PseudoTerminal(PseudoTerminal&& other) noexcept
    : master_(other.master_), slave_(other.slave_), path_(std::move(other.path_)) {
  other.master_ = other.slave_ = -1;
}

PseudoTerminal& PseudoTerminal::operator=(PseudoTerminal&& other) noexcept {
  if (this != &other) {
    Close();
    master_ = other.master_;
    slave_ = other.slave_;
    path_ = std::move(other.path_);
    other.master_ = other.slave_ = -1;
  }
  return *this;
}

PseudoTerminal::~PseudoTerminal() { Close(); }

std::size_t PseudoTerminal::Read(char* buffer, std::size_t size) {
  if (master_ < 0) return 0;
  const ssize_t n = ::read(master_, buffer, size);
  return n > 0 ? static_cast<std::size_t>(n) : 0;  // EAGAIN: nothing waiting
}

std::size_t PseudoTerminal::Write(const char* data, std::size_t size) {
  if (master_ < 0) return 0;
  const ssize_t n = ::write(master_, data, size);
  return n > 0 ? static_cast<std::size_t>(n) : 0;  // EAGAIN: the buffer is full
}

void PseudoTerminal::Close() {
  if (slave_ >= 0) ::close(slave_);
  if (master_ >= 0) ::close(master_);
  master_ = slave_ = -1;
}

void PointLinkAt(const std::string& link, const std::string& target) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(link, ec);
  if (fs::exists(status) && !fs::is_symlink(status)) {
    ThrowUsage("--link " + link + " exists and is not a symbolic link",
               "name a new path, or remove the file");
  }
  const std::string temporary = link + ".new";
  fs::remove(temporary, ec);
  fs::create_symlink(target, temporary, ec);
  if (!ec) fs::rename(temporary, link, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    ThrowIo("cannot point " + link + " at " + target + ": " + ec.message(),
            ErrorLocation(link));
  }
}

void RemoveLinkIfAt(const std::string& link, const std::string& target) {
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(link, ec)) && fs::read_symlink(link, ec) == target) {
    fs::remove(link, ec);
  }
}

}  // namespace hoikit
