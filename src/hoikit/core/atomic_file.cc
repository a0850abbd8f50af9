#include "hoikit/core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "hoikit/core/error.h"

namespace hoikit {

void WriteFileAtomic(const std::filesystem::path& path, std::string_view content) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  if (ec) {
    ThrowIo("cannot create folder: " + ec.message(), {path.parent_path().string()});
  }
  std::string tmp = path.string() + ".tmpXXXXXX";
  const int fd = mkstemp(tmp.data());
  if (fd < 0) {
    ThrowIo(std::string("cannot write: ") + std::strerror(errno), {path.string()},
            "check that the folder exists and is writable");
  }
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string reason = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      ThrowIo("write failed: " + reason, {path.string()});
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  fchmod(fd, 0644);
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(tmp.c_str());
    ThrowIo("write failed while flushing", {path.string()});
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(tmp.c_str());
    ThrowIo("cannot rename temporary file: " + reason, {path.string()});
  }
}

}  // namespace hoikit
