// Atomic writes: the content goes to a temporary file in the target's folder, is
// flushed, then renamed over the target, so an interrupted run never leaves a
// half-written result (DESIGN.md "Writes").
#pragma once

#include <filesystem>
#include <string_view>

namespace hoikit {

// Writes `content` to `path` atomically, creating parent folders. Throws
// Error(kIo) naming the path when the folder is not writable.
void WriteFileAtomic(const std::filesystem::path& path, std::string_view content);

}  // namespace hoikit
