// The files of a session folder as `hoikit batch` compares them between runs: every
// regular file below the folder (links followed, the batch folder itself left out) with
// its size, modification time and SHA-256. A file whose path, size and modification
// time equal the previous stamp's keeps that stamp's digest without being read again,
// as git's index and make trust a timestamp; any other file is hashed (io/dataset,
// about 0.5 GB/s). A session is unchanged when every file has the same content.
#pragma once

#include <filesystem>
#include <vector>

#include "hoikit/io/batch/batch_manifest.h"

namespace hoikit {

// Sorted by path. `previous` (any order) supplies digests to reuse. A folder that
// cannot be listed is Error(kIo) naming it.
std::vector<FileStamp> StampSessionFiles(const std::filesystem::path& session,
                                         const std::vector<FileStamp>& previous = {});

// Same paths with the same content (FileStamp::SameContent), in the same order.
bool SameFiles(const std::vector<FileStamp>& a, const std::vector<FileStamp>& b);

}  // namespace hoikit
