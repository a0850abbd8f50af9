// Atomic writes: the content goes to a temporary file in the target's folder, is
// flushed, then renamed over the target, so an interrupted run never leaves a
// half-written result (DESIGN.md "Writes").
//
// What the path names decides how it is written:
//   a regular file, or nothing yet    temporary file beside it, renamed over it
//   a symbolic link (to any of these) followed: the temporary file goes beside the
//                                     link's final target and is renamed over that
//                                     target, so the link is kept and its target
//                                     written (a dangling link's target is created)
//   a FIFO or a character device      written directly, never renamed or replaced (a
//                                     reader waiting on the FIFO gets the content;
//                                     /dev/null stays /dev/null, even as root)
//   "-"                               standard output
//   a folder, socket or block device  refused: Error(kIo) naming the path
#pragma once

#include <filesystem>
#include <string_view>

namespace hoikit {

// Writes `content` to `path` as the table above says, creating the parent folders of a
// file that does not exist yet. Throws Error(kIo) naming the path when it cannot be
// written.
void WriteFileAtomic(const std::filesystem::path& path, std::string_view content);

// Creates the folder `dir` with its parents (nothing when it exists). Throws
// Error(kIo) naming `dir` with the system's reason when it cannot be created (a parent
// is a file, no permission, a read-only file system).
void CreateOutputFolder(const std::filesystem::path& dir);

}  // namespace hoikit
