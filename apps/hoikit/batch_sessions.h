// The SESSIONS of `hoikit batch`: each argument a session folder, a glob pattern
// (quoted, so hoikit expands it: "data/*/session"), or a list file (a regular file
// with one folder per line; blank lines and lines starting with '#' are skipped;
// relative paths are relative to the list file's folder).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hoikit::cli {

// In the order given (a glob's matches sorted). A pattern matching nothing, or an
// unreadable list file, is Error(kBadInput) naming it; a folder that does not exist
// is kept (the batch reports it and goes on with the others).
std::vector<std::filesystem::path> ExpandSessions(const std::vector<std::string>& arguments);

}  // namespace hoikit::cli
