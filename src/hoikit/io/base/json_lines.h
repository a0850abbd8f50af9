// JSON lines (one JSON object per line): the line loop that hoikit's JSON-lines readers
// share. Each non-empty line is parsed on its own and must be a JSON object; the
// reader's callback turns it into its record with the typed getters of json_value.h,
// naming `where` = {file, 1-based line number} in its errors.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "hoikit/core/error.h"

namespace hoikit {

using JsonLineFn = std::function<void(const nlohmann::json& object, const ErrorLocation& where)>;

// Calls `on_line` for every non-empty line of `path`, in order. A line that is not valid
// JSON, or not an object, is Error(kBadInput) naming the file and line; a file that
// cannot be opened or read is ThrowCannotRead(path, cannot_read), e.g. "cannot read the
// true hand meshes".
void ForEachJsonLine(const std::filesystem::path& path, const JsonLineFn& on_line,
                     const std::string& cannot_read = "cannot read");

}  // namespace hoikit
