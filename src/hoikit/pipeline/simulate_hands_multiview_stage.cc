#include "hoikit/pipeline/simulate_hands_multiview_stage.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/hands/keypoints_jsonl.h"
#include "hoikit/io/hands/sync_files.h"
#include "hoikit/io/base/csv.h"
#include "hoikit/io/calibration/rig_yaml.h"

namespace hoikit {

namespace fs = std::filesystem;
using nlohmann::json;

void WriteHandsMultiviewSession(const fs::path& dir, const HandsMultiviewWorld& world) {
  for (const char* sub : {"timestamps", "sync", "keypoints", "ground_truth/labels"}) {
    fs::create_directories(dir / sub);
  }
  RigFile rig;
  rig.rig = world.rig;
  rig.frame = "table";
  WriteRigYaml(dir / "rig.yaml", rig);
  WriteEventsCsv(dir / "sync" / "events.csv", world.event_times);

  CsvWriter cameras({"camera", "offset_s", "first_true_frame"});
  for (std::size_t c = 0; c < world.cameras.size(); ++c) {
    const CameraCapture& capture = world.cameras[c];
    const std::string& name = world.rig.cameras[c].name;
    WriteTimestampsCsv(dir / "timestamps" / (name + ".csv"), capture.times);
    WriteKeypointsJsonl(dir / "keypoints" / (name + ".jsonl"), capture.keypoints);
    CsvWriter labels({"frame", "left", "right"});
    for (std::size_t i = 0; i < capture.labels.size(); ++i) {
      labels.AddRow({std::to_string(capture.times.frames[i]), capture.labels[i][0],
                     capture.labels[i][1]});
    }
    WriteFileAtomic(dir / "ground_truth" / "labels" / (name + ".csv"), labels.str());
    cameras.AddRow(
        {name, FormatDouble(capture.offset_s), std::to_string(capture.first_true_frame)});
  }
  WriteFileAtomic(dir / "ground_truth" / "cameras.csv", cameras.str());

  std::string text;
  for (std::size_t k = 0; k < world.truth.size(); ++k) {
    json hands = json::array();
    for (int s = 0; s < 2; ++s) {
      json points = json::array();
      for (const Eigen::Vector3d& p : world.truth[k][s]) {
        points.push_back({p.x(), p.y(), p.z()});
      }
      hands.push_back({{"side", s == 0 ? "left" : "right"}, {"keypoints", points}});
    }
    text += json{{"true_frame", k}, {"t", world.true_time[k]}, {"hands", hands}}.dump();
    text += '\n';
  }
  WriteFileAtomic(dir / "ground_truth" / "keypoints3d.jsonl", text);
}

bool HasMultiviewTruth(const fs::path& dir) {
  std::error_code error;
  return fs::exists(dir / "ground_truth" / "cameras.csv", error);
}

MultiviewTruth ReadMultiviewTruth(const fs::path& dir) {
  MultiviewTruth truth;
  const CsvTable cameras = CsvTable::Read(dir / "ground_truth" / "cameras.csv");
  cameras.RequireColumns({"camera", "offset_s", "first_true_frame"});
  for (std::size_t row = 0; row < cameras.num_rows(); ++row) {
    CameraTruth camera;
    camera.offset_s = cameras.Double(row, "offset_s");
    camera.first_true_frame = cameras.Int(row, "first_true_frame");
    const std::string& name = cameras.String(row, "camera");
    const CsvTable labels =
        CsvTable::Read(dir / "ground_truth" / "labels" / (name + ".csv"));
    labels.RequireColumns({"frame", "left", "right"});
    for (std::size_t i = 0; i < labels.num_rows(); ++i) {
      camera.labels[labels.Int(i, "frame")] = {labels.String(i, "left"),
                                               labels.String(i, "right")};
    }
    truth.cameras[name] = std::move(camera);
  }
  const fs::path path = dir / "ground_truth" / "keypoints3d.jsonl";
  std::ifstream in(path);
  if (!in) ThrowIo("cannot read ground truth", {path.string()});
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
