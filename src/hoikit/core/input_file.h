// Inputs that cannot be read, by one rule for every reader (README.md "Exit codes",
// docs/architecture.md "Errors and exit codes"):
//
//   the input does not exist, or is a folder where a file   Error(kBadInput), exit 3:
//   is expected                                             what was named is wrong
//   it exists but the system will not or cannot read it     Error(kIo), exit 4: the
//   (permission denied, a read error, a link loop)          machine, not the data
//
// A missing input is bad input like a malformed one because the user's remedy is the
// same (fix the path or produce the file: "run hoikit calibrate first"); exit 4 is kept
// for what the data cannot fix: permissions, disks, devices, outputs that cannot be
// written.
#pragma once

#include <filesystem>
#include <string>

namespace hoikit {

// Returns when `path` names a file (or FIFO, or device) that can be opened for
// reading; otherwise throws by the rule above, naming the path, with `hint` for a
// missing file.
void RequireInputFile(const std::filesystem::path& path,
                      const std::string& hint = "check the path");

// For a reader whose open of `path` failed: throws by the rule above, "<what>: <why>"
// naming the path.
[[noreturn]] void ThrowCannotRead(const std::filesystem::path& path,
                                  const std::string& what = "cannot read",
                                  const std::string& hint = "check the path");

}  // namespace hoikit
