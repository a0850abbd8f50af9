// Reading a whole file into memory: the one way every reader of hoikit's and other
// tools' files takes a file's bytes.
#pragma once

#include <filesystem>
#include <string>

namespace hoikit {

// The bytes of the file at `path`, as they are (no newline translation). Throws
// hoikit::Error "<what>: <why>" at the path, with `hint`, when the file cannot be
// opened: kBadInput when it is missing or a folder, kIo when the system refuses it
// (core/input_file.h); kIo "read failed" when reading fails part way.
std::string ReadWholeFile(const std::filesystem::path& path,
                          std::string what = "cannot read the file", std::string hint = {});

}  // namespace hoikit
