#include "hoikit/io/batch/session_files.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <system_error>

#include "hoikit/core/error.h"
#include "hoikit/io/dataset/file_sha256.h"

namespace hoikit {
namespace fs = std::filesystem;

std::vector<FileStamp> StampSessionFiles(const fs::path& session,
                                         const std::vector<FileStamp>& previous) {
  std::map<std::string, const FileStamp*> known;
  for (const FileStamp& f : previous) known[f.path] = &f;
  std::vector<FileStamp> stamps;
  std::error_code error;
  fs::recursive_directory_iterator it(
      session, fs::directory_options::follow_directory_symlink, error);
  if (error) ThrowIo("cannot list " + session.string() + ": " + error.message());
  for (; it != fs::recursive_directory_iterator(); it.increment(error)) {
    if (error) ThrowIo("cannot list " + session.string() + ": " + error.message());
    if (it.depth() == 0 && it->path().filename() == kBatchFolder) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file()) continue;
    FileStamp stamp;
    stamp.path = it->path().lexically_relative(session).generic_string();
    stamp.bytes = it->file_size();
    stamp.mtime_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                         it->last_write_time().time_since_epoch())
                         .count();
    const auto old = known.find(stamp.path);
    if (old != known.end() && old->second->bytes == stamp.bytes &&
        old->second->mtime_ns == stamp.mtime_ns) {
      stamp.sha256 = old->second->sha256;
    } else {
      stamp.sha256 = Sha256OfFile(it->path()).sha256;
    }
    stamps.push_back(std::move(stamp));
  }
  std::sort(stamps.begin(), stamps.end(),
            [](const FileStamp& a, const FileStamp& b) { return a.path < b.path; });
  return stamps;
}

bool SameFiles(const std::vector<FileStamp>& a, const std::vector<FileStamp>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const FileStamp& x, const FileStamp& y) { return x.SameContent(y); });
}

}  // namespace hoikit
