#include "hoikit/io/ranging/fit_files.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "hoikit/core/error.h"
#include "hoikit/core/input_file.h"
#include "hoikit/io/hands/keypoints_jsonl.h"

namespace hoikit {

std::vector<HandDetection> ReadFirstHandPerLine(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) ThrowCannotRead(path);
  KeypointLineReader reader(in, path.string());
  std::vector<HandDetection> hands;
  while (auto frame = reader.Next()) {
    hands.push_back(frame->hands.empty() ? HandDetection{} : frame->hands[0]);
  }
  return hands;
}

RangingFitTruth ReadRangingFitTruth(const std::filesystem::path& path) {
  const std::string source = path.string();
  std::ifstream in(path);
  if (!in) ThrowCannotRead(path);
  RangingFitTruth t;
  std::string line;
  int n = 0;
  bool all_hands = true;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("distance_m") ||
        !j["distance_m"].is_number()) {
      ThrowBadInput("needs a numeric \"distance_m\"", {source, n, "distance_m"});
    }
    t.distance.push_back(j["distance_m"].get<double>());
    if (j.contains("subject") && !j["subject"].is_number_integer()) {
      ThrowBadInput("must be an integer (whose hand)", {source, n, "subject"});
    }
    all_hands = all_hands && j.contains("subject");
    t.hand.push_back(j.contains("subject") ? j["subject"].get<int>() : 0);
  }
  if (!all_hands) t.hand.clear();  // one population of hands
  return t;
}

}  // namespace hoikit
