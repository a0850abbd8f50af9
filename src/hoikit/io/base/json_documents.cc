#include "hoikit/io/base/json_documents.h"

#include <algorithm>
#include <cctype>
#include <sstream>

#include "hoikit/core/error.h"
#include "hoikit/core/input_file.h"
#include "hoikit/io/base/whole_file.h"

namespace hoikit {

std::optional<std::int64_t> FrameNumberInName(const std::filesystem::path& path) {
  const std::string stem = path.stem().string();
  std::size_t end = stem.size();
  while (end > 0 && !std::isdigit(static_cast<unsigned char>(stem[end - 1]))) --end;
  if (end == 0) return std::nullopt;
  std::size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1]))) --begin;
  if (end - begin > 18) return std::nullopt;
  return std::stoll(stem.substr(begin, end - begin));
}

JsonDocuments ReadJsonDocuments(const std::filesystem::path& path) {
  std::error_code error;
  JsonDocuments out;
  if (std::filesystem::is_directory(path, error)) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(path)) {
      if (entry.is_regular_file() && entry.path().extension() == ".json") {
        files.push_back(entry.path());
      }
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) ThrowBadInput("no .json files in the folder", {path.string()});
    for (const std::filesystem::path& file : files) {
      try {
        out.documents.push_back({nlohmann::json::parse(ReadWholeFile(file, "cannot read")),
                                 file.string(), FrameNumberInName(file)});
      } catch (const nlohmann::json::exception& e) {
        out.skipped.push_back({0, file.filename().string() + ": " + e.what()});
      }
    }
    return out;
  }
  RequireInputFile(path);
  const std::string text = ReadWholeFile(path, "cannot read");
  try {
    out.documents.push_back({nlohmann::json::parse(text), path.string(), std::nullopt});
    return out;
  } catch (const nlohmann::json::exception&) {
    // Not one JSON value: JSON lines.
  }
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      out.documents.push_back({nlohmann::json::parse(line),
                               path.string() + ":" + std::to_string(number),
                               std::nullopt});
    } catch (const nlohmann::json::exception& e) {
      out.skipped.push_back({number, e.what()});
    }
  }
  if (out.documents.empty()) {
    ThrowBadInput("neither JSON nor JSON lines", {path.string()});
  }
  return out;
}

}  // namespace hoikit
