#include "hoikit/core/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

// Throws when `path` is missing, a folder or unreadable; returns when it can be read.
void Classify(const std::filesystem::path& path, const std::string& what,
              const std::string& hint) {
  const std::string prefix = what.empty() ? "" : what + ": ";
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) {
      ThrowBadInput(prefix + "no such file", {path.string()}, hint);
    }
    ThrowIo(prefix + std::strerror(errno), {path.string()});
  }
  if (S_ISDIR(st.st_mode)) {
    ThrowBadInput(prefix + "it is a folder, not a file", {path.string()}, "name a file");
  }
  // Non-blocking, so that a FIFO without a writer does not wait here.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) ThrowIo(prefix + std::strerror(errno), {path.string()});
  ::close(fd);
}

}  // namespace

void RequireInputFile(const std::filesystem::path& path, const std::string& hint) {
  Classify(path, "", hint);
}

void ThrowCannotRead(const std::filesystem::path& path, const std::string& what,
                     const std::string& hint) {
  Classify(path, what, hint);
  // Readable now, yet the reader's open failed (the file changed in between).
  ThrowIo(what, {path.string()});
}

}  // namespace hoikit
