// The pseudo-terminal `hoikit device-sim` answers on: a serial port for the host
// (its slave side, /dev/pts/N) with the device on the master side.
//
// The slave is put in raw mode (no echo, no line editing, no newline translation)
// when it is opened, and the simulator keeps one slave descriptor open itself, so
// the terminal lives on while no host has it open (a host that closes and reopens
// the port finds it again; the device's lines wait in the slave's input buffer,
// about 4 KiB, and are dropped beyond that) and the master never reads EIO.
//
// Hosts: libserialport 0.1.1 (Debian's) refuses a pseudo-terminal (its
// sp_get_port_by_name() looks the port up in /sys/class/tty), so a host opens the
// path with open(2) and termios, as any terminal.
#pragma once

#include <cstddef>
#include <string>

namespace hoikit {

class PseudoTerminal {
 public:
  // Opens a new pseudo-terminal (posix_openpt, grantpt, unlockpt, ptsname); throws
  // Error(kIo) when the system has none to give.
  static PseudoTerminal Open();

  PseudoTerminal() = default;
  PseudoTerminal(PseudoTerminal&& other) noexcept;
  PseudoTerminal& operator=(PseudoTerminal&& other) noexcept;
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;
  ~PseudoTerminal();

  bool is_open() const { return master_ >= 0; }
  const std::string& path() const { return path_; }  // the slave, for the host
  int fd() const { return master_; }                 // non-blocking

  // What the host has written, up to `size` bytes; 0 when nothing is waiting.
  std::size_t Read(char* buffer, std::size_t size);
  // Writes what the terminal takes now (0 when its buffer is full).
  std::size_t Write(const char* data, std::size_t size);
  // Hangs up: the host's reads end (EOF or EIO) and the path disappears.
  void Close();

 private:
  int master_ = -1;
  int slave_ = -1;  // kept open: see the header comment
  std::string path_;
};

// Makes `link` a symbolic link to `target`, atomically (a temporary link renamed
// over it), so a host opening `link` finds the old terminal or the new one, never
// nothing. Refuses (Error(kUsage)) to replace anything but a symbolic link.
void PointLinkAt(const std::string& link, const std::string& target);

// Removes `link` if it still points at `target`.
void RemoveLinkIfAt(const std::string& link, const std::string& target);

}  // namespace hoikit
