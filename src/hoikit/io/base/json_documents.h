// Reading the JSON that other keypoint tools write: one file holding one JSON value,
// a JSON-lines file (one value per line; malformed lines reported and skipped), or a
// folder of per-frame .json files (OpenPose, MMPose per image), whose frame number is
// the last run of digits in the file name ("clip_000000000012_keypoints.json" -> 12).
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/io/base/line_issue.h"

namespace hoikit {

struct JsonDocument {
  nlohmann::json value;
  std::string source;                         // file name (and line)
  std::optional<std::int64_t> frame_in_name;  // from the file name's digits
};

struct JsonDocuments {
  std::vector<JsonDocument> documents;  // files in name order, lines in file order
  std::vector<LineIssue> skipped;       // malformed lines of a JSON-lines file
};

// Throws Error(kBadInput) when the path does not exist, Error(kIo) when it cannot be
// read (core/input_file.h); a folder without .json files or a file that is neither
// JSON nor JSON lines is Error(kBadInput).
JsonDocuments ReadJsonDocuments(const std::filesystem::path& path);

// The last run of decimal digits in a file name's stem, if any.
std::optional<std::int64_t> FrameNumberInName(const std::filesystem::path& path);

}  // namespace hoikit
