#include "hoikit/pipeline/image_pairing.h"

#include <cctype>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

namespace hoikit {
namespace {

// The last run of decimal digits in the stem, without leading zeros ("0" for zeros).
std::optional<std::string> LastNumber(const std::string& file_name) {
  const std::string stem = std::filesystem::path(file_name).stem().string();
  std::size_t end = stem.size();
  while (end > 0 && !std::isdigit(static_cast<unsigned char>(stem[end - 1]))) --end;
  if (end == 0) return std::nullopt;
  std::size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1]))) --begin;
  std::size_t first = begin;
  while (first + 1 < end && stem[first] == '0') ++first;
  return stem.substr(first, end - first);
}

bool AnyNameShared(const std::vector<std::vector<std::string>>& file_names) {
  std::map<std::string, std::set<std::size_t>> cameras_by_name;
  for (std::size_t c = 0; c < file_names.size(); ++c) {
    for (const std::string& name : file_names[c]) cameras_by_name[name].insert(c);
  }
  for (const auto& [name, cameras] : cameras_by_name) {
    if (cameras.size() > 1) return true;
  }
  return false;
}

}  // namespace

MomentNames MatchMoments(const std::vector<std::vector<std::string>>& file_names) {
  MomentNames out;
  out.keys = file_names;
  if (AnyNameShared(file_names)) {
    out.match = MomentMatch::kFileName;
    return out;
  }
  std::vector<std::vector<std::string>> numbers(file_names.size());
  for (std::size_t c = 0; c < file_names.size(); ++c) {
    std::set<std::string> seen;
    for (const std::string& name : file_names[c]) {
      const std::optional<std::string> number = LastNumber(name);
      if (!number || !seen.insert(*number).second) return out;  // kNone
      numbers[c].push_back(*number);
    }
  }
  out.keys = std::move(numbers);
  out.match = AnyNameShared(out.keys) ? MomentMatch::kNumberInName : MomentMatch::kNone;
  if (out.match == MomentMatch::kNone) out.keys = file_names;
  return out;
}

const char* MomentMatchName(MomentMatch match) {
  switch (match) {
    case MomentMatch::kFileName:
      return "file name";
    case MomentMatch::kNumberInName:
      return "number in the file name";
    case MomentMatch::kNone:
      break;
  }
  return "none";
}

}  // namespace hoikit
