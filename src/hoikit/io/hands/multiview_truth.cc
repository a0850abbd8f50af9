#include "hoikit/io/hands/multiview_truth.h"

#include <cassert>
#include <fstream>
#include <nlohmann/json.hpp>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/core/input_file.h"
#include "hoikit/io/base/csv.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path TruthDir(const fs::path& dir) { return dir / "ground_truth"; }
fs::path CamerasCsv(const fs::path& dir) { return TruthDir(dir) / "cameras.csv"; }
fs::path LabelsCsv(const fs::path& dir, const std::string& camera) {
  return TruthDir(dir) / "labels" / (camera + ".csv");
}
fs::path PointsJsonl(const fs::path& dir) { return TruthDir(dir) / "keypoints3d.jsonl"; }

}  // namespace

void WriteMultiviewTruth(const fs::path& dir, const MultiviewTruth& truth) {
  CsvWriter cameras({"camera", "offset_s", "first_true_frame"});
  for (const std::string& name : truth.camera_names) {
    const auto it = truth.cameras.find(name);
    assert(it != truth.cameras.end());
    const CameraTruth& camera = it->second;
    CsvWriter labels({"frame", "left", "right"});
    for (const auto& [frame, sides] : camera.labels) {
      labels.AddRow({std::to_string(frame), sides[0], sides[1]});
    }
    WriteFileAtomic(LabelsCsv(dir, name), labels.str());
    cameras.AddRow(
        {name, FormatDouble(camera.offset_s), std::to_string(camera.first_true_frame)});
  }
  WriteFileAtomic(CamerasCsv(dir), cameras.str());

  std::string text;
  for (std::size_t k = 0; k < truth.points.size(); ++k) {
    json hands = json::array();
    for (int s = 0; s < 2; ++s) {
      json points = json::array();
      for (const Eigen::Vector3d& p : truth.points[k][s]) {
        points.push_back({p.x(), p.y(), p.z()});
      }
      hands.push_back({{"side", s == 0 ? "left" : "right"}, {"keypoints", points}});
    }
    text += json{{"true_frame", k}, {"t", truth.true_time[k]}, {"hands", hands}}.dump();
    text += '\n';
  }
  WriteFileAtomic(PointsJsonl(dir), text);
}

bool HasMultiviewTruth(const fs::path& dir) {
  std::error_code error;
  return fs::exists(CamerasCsv(dir), error);
}

MultiviewTruth ReadMultiviewTruth(const fs::path& dir) {
  MultiviewTruth truth;
  const CsvTable cameras = CsvTable::Read(CamerasCsv(dir));
  cameras.RequireColumns({"camera", "offset_s", "first_true_frame"});
  for (std::size_t row = 0; row < cameras.num_rows(); ++row) {
    CameraTruth camera;
    camera.offset_s = cameras.Double(row, "offset_s");
    camera.first_true_frame = cameras.Int(row, "first_true_frame");
    const std::string& name = cameras.String(row, "camera");
    const CsvTable labels = CsvTable::Read(LabelsCsv(dir, name));
    labels.RequireColumns({"frame", "left", "right"});
    for (std::size_t i = 0; i < labels.num_rows(); ++i) {
      camera.labels[labels.Int(i, "frame")] = {labels.String(i, "left"),
                                               labels.String(i, "right")};
    }
    truth.camera_names.push_back(name);
    truth.cameras[name] = std::move(camera);
  }
  const fs::path path = PointsJsonl(dir);
  std::ifstream in(path);
  if (!in) ThrowCannotRead(path, "cannot read ground truth");
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    try {
      const json object = json::parse(line);
      std::array<std::array<Eigen::Vector3d, kNumHandKeypoints>, 2> hands;
      for (const json& hand : object.at("hands")) {
        const int s = hand.at("side") == "left" ? 0 : 1;
        for (int k = 0; k < kNumHandKeypoints; ++k) {
          const json& p = hand.at("keypoints").at(k);
          hands[s][k] = {p.at(0).get<double>(), p.at(1).get<double>(),
                         p.at(2).get<double>()};
        }
      }
      truth.true_time.push_back(object.at("t").get<double>());
      truth.points.push_back(hands);
    } catch (const json::exception& e) {
      ThrowBadInput(e.what(), {path.string(), number});
    }
  }
  return truth;
}

}  // namespace hoikit
