// The line a key of a block-style YAML file stands on, for errors about a key's value:
// cv::FileStorage reports no line numbers for nodes (file_storage.h), so a reader that
// finds a bad value looks its key up in the text to say "session.yaml:30: fingertips".
#pragma once

#include <filesystem>
#include <string_view>

namespace hoikit {

// The 1-based line of `key_path` ("capture.num_steps": `num_steps:` indented below
// `capture:`) in the block-style YAML `text`, as OpenCV writes it; 0 when the key is
// not found (a flow-style map, a key path with sequence indices).
int YamlKeyLine(std::string_view text, std::string_view key_path);

// YamlKeyLine of the file at `path`; 0 when it cannot be read.
int YamlKeyLineInFile(const std::filesystem::path& path, std::string_view key_path);

}  // namespace hoikit
