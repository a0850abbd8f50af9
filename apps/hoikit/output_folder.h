// The output folder of a `hoikit simulate` world: refused when it is not empty unless
// --force; with --force only what an earlier run of the same world wrote is removed
// (recognised by its `marker` file), so foreign files are never deleted.
#pragma once

#include <filesystem>
#include <initializer_list>

namespace hoikit::cli {

// Creates `out`. Throws Error(kUsage) when it exists and is not a folder, or is not
// empty and !force; Error(kIo) when an entry cannot be removed or the folder cannot be
// created. With `force`, removes `entries` only when `out / marker` exists.
void PrepareOutputFolder(const std::filesystem::path& out, bool force, const char* marker,
                         std::initializer_list<const char*> entries);

}  // namespace hoikit::cli
