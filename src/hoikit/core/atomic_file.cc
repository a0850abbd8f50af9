#include "hoikit/core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;

// Symbolic links followed before giving up (Linux's own limit, ELOOP).
constexpr int kMaxLinkHops = 40;

// Writes all of `content` to the open `fd`; false with errno set on failure.
bool WriteAll(int fd, std::string_view content) {
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

void WriteStandardOutput(std::string_view content) {
  if (std::fwrite(content.data(), 1, content.size(), stdout) != content.size() ||
      std::fflush(stdout) != 0) {
    ThrowIo(std::string("cannot write to standard output: ") + std::strerror(errno),
            {"-"});
  }
}

// A FIFO or a character device: opened as it is and written, never created,
// truncated or renamed.
void WriteThrough(const fs::path& path, std::string_view content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0)
    ThrowIo(std::string("cannot open: ") + std::strerror(errno), {path.string()});
  if (!WriteAll(fd, content)) {
    const std::string reason = std::strerror(errno);
    ::close(fd);
    ThrowIo("write failed: " + reason, {path.string()});
  }
  if (::close(fd) != 0) {
    ThrowIo(std::string("write failed: ") + std::strerror(errno), {path.string()});
  }
}

// The file a path that does not exist (yet) would create: the path itself, or the
// final target of a chain of dangling symbolic links.
fs::path DanglingTarget(const fs::path& path) {
  fs::path p = path;
  for (int hops = 0; hops < kMaxLinkHops; ++hops) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    std::error_code ec;
    const fs::path target = fs::read_symlink(p, ec);
    if (ec) ThrowIo("cannot read the symbolic link: " + ec.message(), {p.string()});
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
  ThrowIo("too many levels of symbolic links", {path.string()});
}

// Temporary file beside `target`, flushed, renamed over it; `mode` for a new file.
void ReplaceRegularFile(const fs::path& target, std::string_view content, mode_t mode,
                        const fs::path& named) {
  if (target.has_parent_path()) CreateOutputFolder(target.parent_path());
  std::string tmp = target.string() + ".tmpXXXXXX";
  const int fd = mkstemp(tmp.data());
  if (fd < 0) {
    ThrowIo(std::string("cannot write: ") + std::strerror(errno), {named.string()},
            "check that the folder exists and is writable");
  }
  if (!WriteAll(fd, content)) {
    const std::string reason = std::strerror(errno);
    ::close(fd);
    ::unlink(tmp.c_str());
    ThrowIo("write failed: " + reason, {named.string()});
  }
  fchmod(fd, mode);
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(tmp.c_str());
    ThrowIo("write failed while flushing", {named.string()});
  }
  if (std::rename(tmp.c_str(), target.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(tmp.c_str());
    ThrowIo("cannot rename temporary file: " + reason, {named.string()});
  }
}

}  // namespace

void CreateOutputFolder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    ThrowIo("cannot create folder: " + (ec ? ec.message() : std::string("not a folder")),
            {dir.string()}, "check the path and its permissions");
  }
}

void WriteFileAtomic(const fs::path& path, std::string_view content) {
  if (path == "-") return WriteStandardOutput(content);
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {  // nothing there yet, or a dangling link
    if (errno != ENOENT) {
      ThrowIo(std::string("cannot write: ") + std::strerror(errno), {path.string()});
    }
    return ReplaceRegularFile(DanglingTarget(path), content, 0644, path);
  }
  if (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode)) return WriteThrough(path, content);
  if (S_ISDIR(st.st_mode)) {
    ThrowIo("cannot write: it is a folder", {path.string()}, "name a file");
  }
  if (!S_ISREG(st.st_mode)) {
    ThrowIo("cannot write: not a regular file, FIFO or character device",
            {path.string()});
  }
  std::error_code ec;
  const fs::path target = fs::canonical(path, ec);  // every link followed
  if (ec) ThrowIo("cannot resolve the path: " + ec.message(), {path.string()});
  ReplaceRegularFile(target, content, st.st_mode & 07777, path);
}

}  // namespace hoikit
